#pragma once

#include <string>

#include "learnerstate.h"

namespace gaitlab {

// One CSV column per quantity of a LearnerState, for traces from the CLI and the GUI; the
// per-leg columns follow the body (a state's legCount).
std::string stateCsvHeader(int legCount);
std::string stateCsvRow(const LearnerState &state);

} // namespace gaitlab
