#include "learnerbatch.h"

#include <cmath>

#include "fastexp.h"
#include "matsuoka.h"
#include "phaselearnerbatch.h"
#include "seededrandom.h"
#include "specialnormlearnerbatch.h"

namespace gaitlab {

LearnerBatch::LearnerBatch(Method method, int components, std::size_t instances,
                           const Settings &settings, double dphi)
    : m_lanes(components, instances), m_settings(settings), m_dphi(dphi), m_method(method),
      m_divergence(instances), m_finiteProbe(instances, 0.0)
{
}

std::unique_ptr<LearnerBatch> LearnerBatch::create(Method method, std::size_t instances,
                                                   const Settings &settings, double dphi)
{
    if (method == Method::Plm)
        return std::make_unique<PhaseLearnerBatch>(instances, settings, dphi);
    return std::make_unique<SpecialNormLearnerBatch>(instances, settings, dphi);
}

void LearnerBatch::setSettings(const Settings &settings)
{
    m_settings = settings;
    parametersChanged();
}

void LearnerBatch::setDphi(double dphi)
{
    m_dphi = dphi;
    parametersChanged();
}

void LearnerBatch::reset(const std::vector<std::uint64_t> &seeds)
{
    m_iteration = 0;
    m_divergedCount = 0;
    for (std::size_t lane = 0; lane < size(); ++lane) {
        m_divergence[lane].reset();
        SeededRandom random(lane < seeds.size() ? seeds[lane] : seeds.back() + lane);
        // Always draw the noise so that the draws that follow do not depend on its size.
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(kY + k, lane) =
                kMatsuokaInitialState[k] + m_settings.cpgNoise * random.uniform(-1.0, 1.0);
        initialiseLane(lane, random);
    }
}

void LearnerBatch::step()
{
    computeNext();
    if (m_divergedCount > 0)
        for (std::size_t lane = 0; lane < size(); ++lane)
            if (m_divergence[lane])
                m_lanes.holdLane(lane);
    checkFinite();
    m_lanes.commit();
    ++m_iteration;
}

void LearnerBatch::run(std::int64_t iterations)
{
    for (std::int64_t i = 0; i < iterations; ++i)
        step();
}

// x - x is 0 for a finite x and NaN otherwise; summing it per lane is one vectorised pass.
void LearnerBatch::checkFinite()
{
    const std::size_t n = size();
    double *__restrict probe = m_finiteProbe.data();
    for (std::size_t lane = 0; lane < n; ++lane)
        probe[lane] = 0.0;
    for (int c = 0; c < m_lanes.components(); ++c) {
        const double *__restrict x = m_lanes.next(c);
        for (std::size_t lane = 0; lane < n; ++lane)
            probe[lane] += x[lane] - x[lane];
    }
    for (std::size_t lane = 0; lane < n; ++lane) {
        if (probe[lane] == 0.0)
            continue;
        for (int c = 0; c < m_lanes.components(); ++c) {
            if (!std::isfinite(m_lanes.next(c)[lane])) {
                m_divergence[lane] = Divergence{componentName(c), m_iteration};
                break;
            }
        }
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
    state.y = cpgState(lane);
    state.w = legWeights(lane);
    for (int leg = 0; leg < kLegCount; ++leg) {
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
    for (int leg = 0; leg < kLegCount; ++leg)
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

std::array<Vec4, kLegCount> LearnerBatch::legWeights(std::size_t lane) const
{
    std::array<Vec4, kLegCount> w;
    for (int leg = 0; leg < kLegCount; ++leg)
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
