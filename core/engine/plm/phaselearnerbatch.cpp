#include "phaselearnerbatch.h"

#include <cmath>
#include <cstdlib>

#include "circular.h"
#include "fastexp.h"
#include "plmkernel.h"
#include "seededrandom.h"
#include "vicinity.h"

namespace gaitlab {

double estimatedPhase(double p)
{
    const double x = kTwoPi * (1.0 - p);
    // A finite but huge p (a session file may hold one) overflows x and would wrap to NaN.
    return std::isfinite(x) ? wrapTwoPi(x) : kTwoPi * ((1.0 - p) - std::floor(1.0 - p));
}

PhaseCouplings phaseCouplings(const LegLayout &legs, const GaitSpec &gait, const LegMask &failed)
{
    PhaseCouplings couplings{};
    for (Side side : {Side::Left, Side::Right}) {
        const auto alive = [&](int rank) { return !failed[legs.legAt(side, rank)]; };
        // The hub, or the working leg nearest to it (the posterior one on a tie).
        int hub = -1;
        for (int distance = 0; distance < legs.pairs() && hub < 0; ++distance)
            for (int rank : {legs.hubRank() - distance, legs.hubRank() + distance})
                if (hub < 0 && rank >= 0 && rank < legs.pairs() && alive(rank))
                    hub = rank;
        for (int rank = 0; rank < legs.pairs(); ++rank) {
            const int leg = legs.legAt(side, rank);
            PhaseCoupling &c = couplings[leg];
            c.frozen = failed[leg];
            if (c.frozen)
                continue;
            // Towards the hub, across failed legs.
            const int step = rank > hub ? -1 : 1;
            for (int other = rank + step; rank != hub && other >= 0 && other < legs.pairs();
                 other += step)
                if (alive(other)) {
                    c.neighbour = legs.legAt(side, other);
                    c.offset = static_cast<double>(rank - other) * gait.dphi;
                    // Across a gap the summed offset can pass pi; the offset term only
                    // settles for an offset in (-pi, pi]. Neighbours keep the thesis's value.
                    if (std::abs(rank - other) > 1)
                        c.offset = circularDifference(wrapTwoPi(c.offset));
                    break;
                }
            const int twin = legs.contralateral(leg);
            c.twin = failed[twin] ? -1 : twin;
            c.shift = side == Side::Left ? gait.theta - kPi : kPi - gait.theta;
        }
    }
    return couplings;
}

PhaseLearnerBatch::PhaseLearnerBatch(std::size_t instances, const Settings &settings,
                                     const LegLayout &legs, const GaitSpec &gait)
    : LearnerBatch(Method::Plm, PlmComponents(legs).count, instances, settings, legs, gait),
      m_components(legs)
{
    parametersChanged();
    reset(std::vector<std::uint64_t>(instances, 1));
}

void PhaseLearnerBatch::parametersChanged()
{
    m_couplings = phaseCouplings(m_legs, m_gait, m_failed);
}

void PhaseLearnerBatch::computeNext(std::size_t begin, std::size_t end)
{
    stepCpg(begin, end); // first: the training signal reads the new y
    const PlmStepInput input{&m_settings, &m_couplings, m_failed, time()};
    plmBlockKernel(m_legs.pairs(), kernelPath())(input, BlockRows(m_lanes, begin), end - begin);
}

void PhaseLearnerBatch::initialiseLane(std::size_t lane, SeededRandom &random)
{
    const PlmComponents &c = m_components;
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(c.wSig + k, lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < m_legs.count(); ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(wComponent(leg, k), lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < m_legs.count(); ++leg)
        m_lanes.at(c.m + leg, lane) = random.uniform(0.0, kTwoPi);
    m_lanes.at(c.epsSig, lane) = m_settings.eps0;
    m_lanes.at(c.p, lane) = 0.0;
    m_lanes.at(c.a, lane) = 0.0;
    m_lanes.at(c.started, lane) = 0.0;
    m_lanes.at(c.resets, lane) = 0.0;
    double distance2 = 0.0;
    for (int k = 0; k < kCpgDim; ++k) {
        const double d = m_lanes.at(kY + k, lane) - m_lanes.at(c.wSig + k, lane);
        distance2 += d * d;
    }
    const double s = deterministicExp(-m_settings.epsSig * distance2);
    m_lanes.at(c.s, lane) = s;
    m_lanes.at(c.sPrev, lane) = s;
    m_lanes.at(c.sPrev2, lane) = s;
}

void PhaseLearnerBatch::gatherLane(std::size_t lane, LearnerState &state) const
{
    const PlmComponents &c = m_components;
    state.eta = learningRate(state.time, m_settings);
    for (int leg = 0; leg < m_legs.count(); ++leg)
        state.m[leg] = m_lanes.at(c.m + leg, lane);
    for (int k = 0; k < kCpgDim; ++k)
        state.wSig[k] = m_lanes.at(c.wSig + k, lane);
    state.epsSig = m_lanes.at(c.epsSig, lane);
    state.p = m_lanes.at(c.p, lane);
    state.a = m_lanes.at(c.a, lane);
    state.started = m_lanes.at(c.started, lane) != 0.0;
    state.resets = static_cast<std::int64_t>(m_lanes.at(c.resets, lane));
    state.s = m_lanes.at(c.s, lane);
    state.sPrev = m_lanes.at(c.sPrev, lane);
    state.sPrev2 = m_lanes.at(c.sPrev2, lane);
    state.sHat = signalGate(state.s, m_settings);
    state.phiHat = estimatedPhase(state.p);
}

void PhaseLearnerBatch::scatterLane(std::size_t lane, const LearnerState &state)
{
    const PlmComponents &c = m_components;
    for (int leg = 0; leg < m_legs.count(); ++leg)
        m_lanes.at(c.m + leg, lane) = state.m[leg];
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(c.wSig + k, lane) = state.wSig[k];
    m_lanes.at(c.epsSig, lane) = state.epsSig;
    m_lanes.at(c.p, lane) = state.p;
    m_lanes.at(c.a, lane) = state.a;
    m_lanes.at(c.started, lane) = state.started ? 1.0 : 0.0;
    m_lanes.at(c.resets, lane) = static_cast<double>(state.resets);
    m_lanes.at(c.s, lane) = state.s;
    m_lanes.at(c.sPrev, lane) = state.sPrev;
    m_lanes.at(c.sPrev2, lane) = state.sPrev2;
}

const char *PhaseLearnerBatch::componentName(int component) const
{
    const PlmComponents &c = m_components;
    if (component < kW)
        return "y";
    if (component < c.m)
        return "w_i";
    if (component < c.wSig)
        return "m_i";
    if (component < c.epsSig)
        return "w_sig";
    if (component == c.epsSig)
        return "eps_sig";
    if (component == c.p)
        return "p";
    if (component == c.a)
        return "a";
    if (component == c.s || component == c.sPrev || component == c.sPrev2)
        return "s";
    return "phase learner";
}

} // namespace gaitlab
