#pragma once

#include <cstddef>

#include "lanebuffer.h"

namespace gaitlab {

// Whether every component of lanes [begin, end) of lanes.next() is finite, the range within one
// block: the divergence check after each block's step (finitecheck.cpp). False also when the
// values are so large that their sum overflows; the caller then tests each lane exactly.
bool allFinite(const LaneBuffer &lanes, std::size_t begin, std::size_t end);

} // namespace gaitlab
