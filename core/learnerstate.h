#pragma once

#include <array>
#include <cstdint>
#include <string>

#include "constants.h"
#include "leglayout.h"
#include "settings.h"

namespace gaitlab {

// Everything a view or a session file needs to know about one learner after a step. Plain
// data: reading it copies nothing the learner keeps as history.
struct LearnerState
{
    Method method = Method::Plm;
    std::int64_t iteration = 0;
    double time = 0.0;
    double eta = 0.0;
    // The body: legs [0, legCount) of the arrays below are used; a failed leg's weights are
    // frozen and its pulse is 0 (SPEC §12).
    int legCount = 6;
    LegMask failed;
    Vec4 y{};
    std::array<Vec4, kMaxLegs> w{};
    std::array<double, kMaxLegs> eps{};    // SNM: vicinity radius of each w_i
    std::array<double, kMaxLegs> m{};      // PLM: weights within the phase
    std::array<double, kMaxLegs> pulses{}; // output pulses exp(-eps_out |y - w_i|^2)
    // PLM training signal and phase learner.
    Vec4 wSig{};
    double epsSig = 0.0;
    double s = 0.0;
    double sPrev = 0.0;
    double sPrev2 = 0.0;
    double sHat = 0.0;
    double p = 0.0;
    double a = 0.0;
    double phiHat = 0.0;
    bool started = false;
    std::int64_t resets = 0;
};

// The first quantity that became non-finite, and the iteration whose step produced it. The
// learner keeps the state from before that step.
struct Divergence
{
    std::string quantity;
    std::int64_t iteration = 0;
};

} // namespace gaitlab
