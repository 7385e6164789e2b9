#include "phaselearnerbatch.h"

#include <cmath>

#include "circular.h"
#include "fastexp.h"
#include "seededrandom.h"
#include "vicinity.h"

namespace gaitlab {

double estimatedPhase(double p)
{
    const double x = kTwoPi * (1.0 - p);
    // A finite but huge p (a session file may hold one) overflows x and would wrap to NaN.
    return std::isfinite(x) ? wrapTwoPi(x) : kTwoPi * ((1.0 - p) - std::floor(1.0 - p));
}

PhaseLearnerBatch::PhaseLearnerBatch(std::size_t instances, const Settings &settings, double dphi)
    : LearnerBatch(Method::Plm, kComponents, instances, settings, dphi)
{
    reset(std::vector<std::uint64_t>(instances, 1));
}

void PhaseLearnerBatch::computeNext(std::size_t begin, std::size_t end)
{
    stepCpg(begin, end); // first: the training signal reads the new y
    stepCycleWeights(m_lanes, m_settings, begin, end);
    stepPhaseWeights(m_lanes, m_settings, m_dphi, begin, end);
    stepTrainingSignal(m_lanes, m_settings, time(), begin, end);
}

void PhaseLearnerBatch::initialiseLane(std::size_t lane, SeededRandom &random)
{
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(kWSig + k, lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < kLegCount; ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(wComponent(leg, k), lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < kLegCount; ++leg)
        m_lanes.at(kM + leg, lane) = random.uniform(0.0, kTwoPi);
    m_lanes.at(kEpsSig, lane) = m_settings.eps0;
    m_lanes.at(kP, lane) = 0.0;
    m_lanes.at(kA, lane) = 0.0;
    m_lanes.at(kStarted, lane) = 0.0;
    m_lanes.at(kResets, lane) = 0.0;
    double distance2 = 0.0;
    for (int k = 0; k < kCpgDim; ++k) {
        const double d = m_lanes.at(kY + k, lane) - m_lanes.at(kWSig + k, lane);
        distance2 += d * d;
    }
    const double s = deterministicExp(-m_settings.epsSig * distance2);
    m_lanes.at(kS, lane) = s;
    m_lanes.at(kSPrev, lane) = s;
    m_lanes.at(kSPrev2, lane) = s;
}

void PhaseLearnerBatch::gatherLane(std::size_t lane, LearnerState &state) const
{
    state.eta = learningRate(state.time, m_settings);
    for (int leg = 0; leg < kLegCount; ++leg)
        state.m[leg] = m_lanes.at(kM + leg, lane);
    for (int k = 0; k < kCpgDim; ++k)
        state.wSig[k] = m_lanes.at(kWSig + k, lane);
    state.epsSig = m_lanes.at(kEpsSig, lane);
    state.p = m_lanes.at(kP, lane);
    state.a = m_lanes.at(kA, lane);
    state.started = m_lanes.at(kStarted, lane) != 0.0;
    state.resets = static_cast<std::int64_t>(m_lanes.at(kResets, lane));
    state.s = m_lanes.at(kS, lane);
    state.sPrev = m_lanes.at(kSPrev, lane);
    state.sPrev2 = m_lanes.at(kSPrev2, lane);
    state.sHat = signalGate(state.s, m_settings);
    state.phiHat = estimatedPhase(state.p);
}

void PhaseLearnerBatch::scatterLane(std::size_t lane, const LearnerState &state)
{
    for (int leg = 0; leg < kLegCount; ++leg)
        m_lanes.at(kM + leg, lane) = state.m[leg];
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(kWSig + k, lane) = state.wSig[k];
    m_lanes.at(kEpsSig, lane) = state.epsSig;
    m_lanes.at(kP, lane) = state.p;
    m_lanes.at(kA, lane) = state.a;
    m_lanes.at(kStarted, lane) = state.started ? 1.0 : 0.0;
    m_lanes.at(kResets, lane) = static_cast<double>(state.resets);
    m_lanes.at(kS, lane) = state.s;
    m_lanes.at(kSPrev, lane) = state.sPrev;
    m_lanes.at(kSPrev2, lane) = state.sPrev2;
}

const char *PhaseLearnerBatch::componentName(int component) const
{
    if (component < kW)
        return "y";
    if (component < kM)
        return "w_i";
    if (component < kWSig)
        return "m_i";
    if (component < kEpsSig)
        return "w_sig";
    switch (component) {
    case kEpsSig:
        return "eps_sig";
    case kP:
        return "p";
    case kA:
        return "a";
    case kS:
    case kSPrev:
    case kSPrev2:
        return "s";
    default:
        return "phase learner";
    }
}

} // namespace gaitlab
