#pragma once

#include <cstddef>

#include "lanebuffer.h"

namespace gaitlab {

// Whether every component of lanes [begin, end) (one block) of lanes.next() is finite: the
// divergence check after each block's step, summed in registers (finitecheck.cpp).
bool allFinite(const LaneBuffer &lanes, std::size_t begin, std::size_t end);

} // namespace gaitlab
