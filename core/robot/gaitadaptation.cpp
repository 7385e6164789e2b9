#include "gaitadaptation.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "circular.h"
#include "learner.h"
#include "supportpolygon.h"

namespace gaitlab {

namespace {

// Nominal speed of a gait relative to the step length and period: 1 / stance share.
double nominalSpeed(const GaitSpec &gait)
{
    return 1.0 / (1.0 - gait.dphi / kTwoPi);
}

// The feet next to a failed leg, on its side, move into its gap by `amount`.
std::array<double, kMaxLegs> gapShifts(const LegLayout &legs, const LegMask &failed, double amount)
{
    std::array<double, kMaxLegs> shift{};
    for (int leg = 0; leg < legs.count(); ++leg) {
        if (!failed[leg])
            continue;
        const int behind = legs.posterior(leg);
        const int ahead = legs.anterior(leg);
        if (behind >= 0 && !failed[behind])
            shift[behind] += amount;
        if (ahead >= 0 && !failed[ahead])
            shift[ahead] -= amount;
    }
    return shift;
}

} // namespace

double nominalStabilityMargin(const HexapodConfig &robot, const GaitSpec &gait,
                              const LegMask &failed, int samples)
{
    const LegLayout &legs = robot.legs;
    const std::array<double, kMaxLegs> phase = targetPhases(legs, gait);
    const double swingShare = std::min(gait.dphi, kPi) / kTwoPi;
    const double half = 0.5 * robot.stepLength;
    double margin = std::numeric_limits<double>::infinity();
    std::vector<Point2> feet;
    for (int sample = 0; sample < samples; ++sample) {
        const double cycle = static_cast<double>(sample) / samples; // in periods
        feet.clear();
        for (int leg = 0; leg < legs.count(); ++leg) {
            if (failed[leg])
                continue;
            // Time since this leg's lift-off, in periods.
            double since = cycle - phase[leg] / kTwoPi;
            since -= std::floor(since);
            // In the air; at the very end of its swing a foot is down again, as the robot
            // lands it on the iteration the next leg lifts (a tripod's handover).
            if (since < swingShare - 1e-9)
                continue;
            const double stance = std::max(0.0, since - swingShare) / (1.0 - swingShare);
            const Point2 neutral = HexapodWorld::nominalNeutral(robot, leg);
            feet.push_back({neutral.x + half - 2.0 * half * stance, neutral.y});
        }
        const std::vector<Point2> hull = convexHull(feet);
        margin = std::min(margin, hull.empty() ? -std::numeric_limits<double>::infinity()
                                               : stabilityMargin(hull, {0.0, 0.0}));
    }
    return margin;
}

GaitChoice chooseStableGait(const HexapodConfig &robot, const LegMask &failed,
                            const GaitSpec &requested)
{
    const LegLayout &legs = robot.legs;
    // dphi from the fastest down in steps of pi/36 (and the named gaits exactly), theta all
    // round in steps of pi/12; foot shifts from none up to 3 cm.
    std::vector<GaitSpec> gaits;
    for (const NamedGait &named : namedGaits(legs))
        gaits.push_back(named.gait);
    for (int d = 36; d >= 4; --d)
        for (int t = 0; t < 24; ++t)
            gaits.push_back({kPi * d / 36.0, kTwoPi * t / 24.0});
    const double shifts[] = {0.0, 0.01, 0.02, 0.03};

    GaitChoice best;
    best.margin = -std::numeric_limits<double>::infinity();
    bool haveStable = false;
    int candidates = 0;
    for (double amount : shifts) {
        if (amount > 0.0 && failed.none())
            break;
        HexapodConfig shifted = robot;
        shifted.footShift = gapShifts(legs, failed, amount);
        if (HexapodWorld::validate(shifted))
            continue;
        for (const GaitSpec &gait : gaits) {
            ++candidates;
            const double margin = nominalStabilityMargin(shifted, gait, failed);
            const bool stable = margin >= kRequiredMargin;
            // Stable beats unstable; then faster; then the larger margin (on a tie the smaller
            // shift, which comes first).
            bool better;
            if (stable != haveStable)
                better = stable;
            else if (stable && gait.dphi != best.gait.dphi)
                better = gait.dphi > best.gait.dphi;
            else
                better = margin > best.margin + 1e-9;
            if (!better)
                continue;
            haveStable = haveStable || stable;
            best.gait = gait;
            best.footShift = shifted.footShift;
            best.margin = margin;
            best.stable = stable;
        }
    }
    best.candidates = candidates;
    best.relativeSpeed = nominalSpeed(best.gait) / nominalSpeed(requested);
    return best;
}

std::optional<GaitChoice> failLegs(Learner &learner, HexapodConfig &robot, const LegMask &failed,
                                   bool adapt)
{
    if (learner.setFailedLegs(failed))
        return std::nullopt;
    for (int leg = 0; leg < robot.legs.count(); ++leg)
        robot.disabled[leg] = robot.disabled[leg] || failed[leg];
    if (!adapt)
        return std::nullopt;
    const GaitChoice choice = chooseStableGait(robot, learner.failedLegs(), learner.gait());
    learner.setGait(choice.gait);
    robot.footShift = choice.footShift;
    return choice;
}

std::string describeChoice(const LegLayout &legs, const GaitChoice &choice)
{
    char text[160];
    const std::string name = gaitName(legs, choice.gait);
    std::snprintf(text, sizeof text, "dphi = %.4f, theta = %.4f%s, nominal margin %.1f cm",
                  choice.gait.dphi, choice.gait.theta,
                  name.empty() ? "" : (" (" + name + ")").c_str(), 100.0 * choice.margin);
    return text;
}

} // namespace gaitlab
