#pragma once

#include <string>

#include "learnerstate.h"

// The window's trace export: one column per quantity the method has (an SNM row has no
// m_i, training-signal or phase-learner columns, a PLM row no eps_i), numbers in their
// shortest form that reads back to the same double, and the time t = iteration · dt with as
// many decimals as dt has (872.98 at dt = 0.01, not 872.98000000000002).
class TraceCsv
{
public:
    static std::string header(gaitlab::Method method, int legCount);
    static std::string row(const gaitlab::LearnerState &state, double dt);
    static std::string time(double time, double dt);
    static std::string number(double value);
};
