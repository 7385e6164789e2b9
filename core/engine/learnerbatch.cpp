#include "learnerbatch.h"

#include <cmath>

#include "fastexp.h"
#include "finitecheck.h"
#include "matsuoka.h"
#include "phaselearnerbatch.h"
#include "seededrandom.h"
#include "specialnormlearnerbatch.h"

namespace gaitlab {

LearnerBatch::LearnerBatch(Method method, int components, std::size_t instances,
                           const Settings &settings, const LegLayout &legs, const GaitSpec &gait)
    : m_lanes(components, instances), m_settings(settings), m_legs(legs), m_gait(gait),
      m_method(method), m_divergence(instances)
{}

std::unique_ptr<LearnerBatch> LearnerBatch::create(Method method, std::size_t instances,
                                                   const Settings &settings, const LegLayout &legs,
                                                   const GaitSpec &gait)
{
    if (method == Method::Plm)
        return std::make_unique<PhaseLearnerBatch>(instances, settings, legs, gait);
    return std::make_unique<SpecialNormLearnerBatch>(instances, settings, legs, gait);
}

void LearnerBatch::setSettings(const Settings &settings)
{
    m_settings = settings;
    parametersChanged();
}

void LearnerBatch::setGait(const GaitSpec &gait)
{
    m_gait = gait;
    parametersChanged();
}

void LearnerBatch::setFailedLegs(const LegMask &failed)
{
    m_failed = failed & m_legs.all();
    parametersChanged();
}

void LearnerBatch::reset(const std::vector<std::uint64_t> &seeds)
{
    m_iteration = 0;
    m_divergedCount = 0;
    for (std::size_t lane = 0; lane < size(); ++lane) {
        m_divergence[lane].reset();
        // Seeds missing from the list continue it: seed of the last one + the lane's offset.
        const std::uint64_t seed = lane < seeds.size() ? seeds[lane]
                                   : seeds.empty()     ? lane
                                                       : seeds.back() + (lane - seeds.size() + 1);
        SeededRandom random(seed);
        // Always draw the noise so that the draws that follow do not depend on its size.
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(kY + k, lane) =
                kMatsuokaInitialState[k] + m_settings.cpgNoise * random.uniform(-1.0, 1.0);
        initialiseLane(lane, random);
    }
}

void LearnerBatch::step()
{
    const std::size_t n = size();
    for (std::size_t begin = 0; begin < n; begin += kBlockLanes) {
        const std::size_t end = begin + kBlockLanes < n ? begin + kBlockLanes : n;
        computeNext(begin, end);
        if (m_divergedCount > 0)
            for (std::size_t lane = begin; lane < end; ++lane)
                if (m_divergence[lane])
                    m_lanes.holdLane(lane);
        checkFinite(begin, end);
    }
    m_lanes.commit();
    // Once every instance has diverged, nothing moves: the clock stays at the last finite state.
    if (m_divergedCount < n)
        ++m_iteration;
}

void LearnerBatch::stepCpg(std::size_t begin, std::size_t end)
{
    const double *cur[kCpgDim];
    double *next[kCpgDim];
    for (int k = 0; k < kCpgDim; ++k) {
        cur[k] = m_lanes.cur(kY + k, begin);
        next[k] = m_lanes.next(kY + k, begin);
    }
    matsuokaStepLanes(cur, next, end - begin, MatsuokaParameters::from(m_settings), m_settings.dt);
}

void LearnerBatch::run(std::int64_t iterations)
{
    for (std::int64_t i = 0; i < iterations; ++i)
        step();
}

// Checks the block while it is still in L1.
void LearnerBatch::checkFinite(std::size_t begin, std::size_t end)
{
    if (allFinite(m_lanes, begin, end))
        return;
    for (std::size_t lane = begin; lane < end; ++lane) {
        if (m_divergence[lane])
            continue;
        for (int c = 0; c < m_lanes.components(); ++c) {
            if (!std::isfinite(*m_lanes.next(c, lane))) {
                m_divergence[lane] = Divergence{componentName(c), m_iteration};
                break;
            }
        }
        if (!m_divergence[lane])
            continue; // every component is finite
        m_lanes.holdLane(lane);
        ++m_divergedCount;
    }
}

LearnerState LearnerBatch::instanceState(std::size_t lane) const
{
    LearnerState state;
    state.method = m_method;
    state.iteration = m_iteration;
    state.time = time();
    state.legCount = m_legs.count();
    state.failed = m_failed;
    state.y = cpgState(lane);
    state.w = legWeights(lane);
    for (int leg = 0; leg < m_legs.count(); ++leg) {
        if (m_failed[leg])
            continue; // a silent neuron: pulse 0
        double distance2 = 0.0;
        for (int k = 0; k < kCpgDim; ++k) {
            const double d = state.y[k] - state.w[leg][k];
            distance2 += d * d;
        }
        state.pulses[leg] = deterministicExp(-m_settings.epsOut * distance2);
    }
    gatherLane(lane, state);
    return state;
}

void LearnerBatch::setInstanceState(std::size_t lane, const LearnerState &state)
{
    m_iteration = state.iteration;
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(kY + k, lane) = state.y[k];
    for (int leg = 0; leg < m_legs.count(); ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(wComponent(leg, k), lane) = state.w[leg][k];
    scatterLane(lane, state);
    if (m_divergence[lane]) {
        m_divergence[lane].reset();
        --m_divergedCount;
    }
}

Vec4 LearnerBatch::cpgState(std::size_t lane) const
{
    Vec4 y;
    for (int k = 0; k < kCpgDim; ++k)
        y[k] = m_lanes.at(kY + k, lane);
    return y;
}

std::array<Vec4, kMaxLegs> LearnerBatch::legWeights(std::size_t lane) const
{
    std::array<Vec4, kMaxLegs> w{};
    for (int leg = 0; leg < m_legs.count(); ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            w[leg][k] = m_lanes.at(wComponent(leg, k), lane);
    return w;
}

void LearnerBatch::perturbCpg(std::size_t lane, const Vec4 &kick)
{
    for (int k = 0; k < kCpgDim; ++k)
        m_lanes.at(kY + k, lane) += kick[k];
}

} // namespace gaitlab
