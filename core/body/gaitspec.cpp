#include "gaitspec.h"

#include <cmath>
#include <sstream>

#include "circular.h"

namespace gaitlab {

std::array<double, kMaxLegs> targetPhases(const LegLayout &legs, const GaitSpec &gait)
{
    std::array<double, kMaxLegs> phase{};
    for (int leg = 0; leg < legs.count(); ++leg) {
        const double steps = static_cast<double>(legs.rank(leg));
        const double sideShift = legs.isLeft(leg) ? gait.theta : 0.0;
        phase[leg] = wrapTwoPi(steps * gait.dphi + sideShift);
    }
    return phase;
}

std::vector<NamedGait> namedGaits(const LegLayout &legs)
{
    const int k = legs.pairs();
    // Wave: one leg in the air at a time, 2pi / 2k apart (pi / 3 for six legs, as before).
    std::vector<NamedGait> gaits{{"wave", {kTwoPi / (2.0 * k), kPi}}, {"alternating", {kPi, kPi}}};
    if (k == 3) {
        gaits.push_back({"tripod", {kPi, kPi}});
        gaits.push_back({"transition", {2.0 * kPi / 3.0, kPi}});
        gaits.push_back({"ripple", {2.0 * kPi / 3.0, 4.0 * kPi / 3.0}});
    } else if (k == 2) {
        gaits.push_back({"trot", {kPi, kPi}});
        gaits.push_back({"walk", {kPi / 2.0, kPi}});
        gaits.push_back({"bound", {kPi, 0.0}});
    }
    return gaits;
}

bool isGaitName(const std::string &name)
{
    for (int pairs = LegLayout::kMinPairs; pairs <= LegLayout::kMaxPairs; ++pairs)
        if (findGait(LegLayout::symmetric(pairs), name))
            return true;
    return false;
}

std::optional<GaitSpec> findGait(const LegLayout &legs, const std::string &name)
{
    for (const NamedGait &named : namedGaits(legs))
        if (name == named.name)
            return named.gait;
    return std::nullopt;
}

std::string gaitNames(const LegLayout &legs)
{
    std::string names;
    for (const NamedGait &named : namedGaits(legs))
        names += (names.empty() ? "" : ", ") + std::string(named.name);
    return names;
}

std::string gaitName(const LegLayout &legs, const GaitSpec &gait)
{
    // The body's own name first: a hexapod's alternating gait is the tripod.
    std::string found;
    for (const NamedGait &named : namedGaits(legs))
        if (named.gait == gait && (found.empty() || found == "alternating"))
            found = named.name;
    return found;
}

std::optional<std::string> validateTheta(double theta)
{
    if (!std::isfinite(theta) || theta < 0.0 || theta >= kTwoPi) {
        std::ostringstream out;
        out << "theta = " << theta << " is outside the allowed range [0, 2pi)";
        return out.str();
    }
    return std::nullopt;
}

} // namespace gaitlab
