#pragma once

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "leglayout.h"

namespace gaitlab {

// A gait of the family (dphi, theta) of SPEC §12: on the right side the hind leg is at phase
// 0 and each pair further forward dphi later; each left leg is its right twin + theta.
// theta = pi is the thesis's Table 5.
struct GaitSpec
{
    double dphi = 2.0 * kPi / 3.0;
    double theta = kPi;

    bool operator==(const GaitSpec &other) const
    {
        return dphi == other.dphi && theta == other.theta;
    }
    bool operator!=(const GaitSpec &other) const { return !(*this == other); }
};

// Target phase of every leg of the body, in [0, 2pi); entries past legs.count() are 0.
std::array<double, kMaxLegs> targetPhases(const LegLayout &legs, const GaitSpec &gait);

struct NamedGait
{
    const char *name;
    GaitSpec gait;
};

// The named gaits of a body (SPEC §12): wave, alternating (and its body's own name for it:
// tripod, trot), transition and ripple for six legs, walk and bound for four.
std::vector<NamedGait> namedGaits(const LegLayout &legs);
// Whether `name` names a gait of any body (so a caller can say "does not fit" vs "unknown").
bool isGaitName(const std::string &name);
std::optional<GaitSpec> findGait(const LegLayout &legs, const std::string &name);
// "wave, alternating, tripod, transition, ripple" for the body.
std::string gaitNames(const LegLayout &legs);
// The name of the gait of the body equal to `gait`, or "" if it has none.
std::string gaitName(const LegLayout &legs, const GaitSpec &gait);

// theta must be finite and in [0, 2pi).
std::optional<std::string> validateTheta(double theta);

} // namespace gaitlab
