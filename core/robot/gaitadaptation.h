#pragma once

#include <array>
#include <optional>
#include <string>

#include "gaitspec.h"
#include "hexapodworld.h"
#include "leglayout.h"

namespace gaitlab {

// The static stability of a gait planned on the robot's nominal foot positions (SPEC §12):
// over one cycle every working leg swings from its target phase for dphi / 2pi of the cycle,
// its foot moving from the posterior to the anterior extreme, and walks back in stance; the
// centre of mass is the trunk's centre. The smallest margin to the support polygon over
// the cycle is the gait's margin (negative: the robot tips at some moment).
double nominalStabilityMargin(const HexapodConfig &robot, const GaitSpec &gait,
                              const LegMask &failed, int samples = 144);

// A statically stable margin below this is too thin for the real walk (the learned phases
// are exact to about one iteration and the feet lag their nominal positions).
constexpr double kRequiredMargin = 0.008; // m

struct GaitChoice
{
    GaitSpec gait;
    // Foot shifts (HexapodConfig::footShift) that go with the gait: the feet next to a failed
    // leg move into its gap.
    std::array<double, kMaxLegs> footShift{};
    double margin = 0.0;        // nominal stability margin of the choice, m
    bool stable = false;        // margin >= kRequiredMargin
    double relativeSpeed = 0.0; // nominal speed against the requested gait's
    int candidates = 0;         // gaits judged
};

// The fastest gait of the (dphi, theta) family (nominal speed stepLength / stance duration,
// so the largest dphi) that is statically stable with the legs that are left, with the
// smallest foot shift that makes it so; ties go to the larger margin. When none is stable
// (a quadruped that lost a leg) the choice with the largest margin, stable = false.
GaitChoice chooseStableGait(const HexapodConfig &robot, const LegMask &failed,
                            const GaitSpec &requested);

class Learner;

// A leg failure as the gait generator meets it (SPEC §12): the learner drops the legs without
// a reset; with adapt it is re-targeted to chooseStableGait() for the robot, whose feet are
// shifted to match (robot.footShift). Returns the choice when one was made. The caller has
// validated `failed` (Learner::setFailedLegs refuses a bad mask and nothing changes then).
std::optional<GaitChoice> failLegs(Learner &learner, HexapodConfig &robot, const LegMask &failed,
                                   bool adapt);

// "dphi = 2.0944, theta = 3.1416 (transition), margin 1.2 cm": for messages.
std::string describeChoice(const LegLayout &legs, const GaitChoice &choice);

} // namespace gaitlab
