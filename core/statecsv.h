#pragma once

#include <string>

#include "learnerstate.h"

namespace gaitlab {

// One CSV column per quantity of a LearnerState, for traces from the CLI and the GUI.
std::string stateCsvHeader();
std::string stateCsvRow(const LearnerState &state);

} // namespace gaitlab
