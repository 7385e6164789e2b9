#include "specialnormlearnerbatch.h"

#include <cmath>

#include "circular.h"
#include "matsuoka.h"
#include "seededrandom.h"
#include "vicinity.h"

namespace gaitlab {

SpecialNormLearnerBatch::SpecialNormLearnerBatch(std::size_t instances, const Settings &settings,
                                                 double dphi)
    : LearnerBatch(Method::Snm, kComponents, instances, settings, dphi)
{
    parametersChanged();
    reset(std::vector<std::uint64_t>(instances, 1));
}

void SpecialNormLearnerBatch::parametersChanged()
{
    const auto sameCpg = [](const Settings &a, const Settings &b) {
        return a.dt == b.dt && a.tau == b.tau && a.gamma == b.gamma && a.alpha == b.alpha &&
               a.beta == b.beta;
    };
    if (!m_normValid || !sameCpg(m_normSettings, m_settings)) {
        m_norm = SpecialNorm::fromCpg(m_settings);
        m_normSettings = m_settings;
        m_normValid = true;
    }
    const std::array<double, kLegCount> phase = targetPhases(m_dphi);
    int pair = 0;
    for (int i = 0; i < kLegCount; ++i)
        for (int j = i + 1; j < kLegCount; ++j)
            m_targetDistance[pair++] = chordDistance(std::fabs(phase[i] - phase[j]));
}

void SpecialNormLearnerBatch::computeNext()
{
    const double *cur[kCpgDim];
    double *next[kCpgDim];
    for (int k = 0; k < kCpgDim; ++k) {
        cur[k] = m_lanes.cur(kY + k);
        next[k] = m_lanes.next(kY + k);
    }
    matsuokaStepLanes(cur, next, size(), MatsuokaParameters::from(m_settings), m_settings.dt);
    stepWeights();
}

void SpecialNormLearnerBatch::stepWeights()
{
    const std::size_t n = size();
    const double dt = m_settings.dt;
    const double eta = learningRate(time(), m_settings);
    const Eigen::Matrix4d &g = m_norm.metric();
    const double share = 1.0 / kLegCount;
    for (std::size_t lane = 0; lane < n; ++lane) {
        double y[kCpgDim], w[kLegCount][kCpgDim], force[kLegCount][kCpgDim] = {};
        for (int k = 0; k < kCpgDim; ++k)
            y[k] = m_lanes.cur(kY + k)[lane];
        for (int leg = 0; leg < kLegCount; ++leg)
            for (int k = 0; k < kCpgDim; ++k)
                w[leg][k] = m_lanes.cur(wComponent(leg, k))[lane];
        // Pairwise forces (Eq. 19-20): r_i^j pulls w_i towards w_j when they are further apart
        // than D_ij in the special norm, pushes it away when closer; r_j^i = -r_i^j.
        int pair = 0;
        for (int i = 0; i < kLegCount; ++i) {
            for (int j = i + 1; j < kLegCount; ++j, ++pair) {
                double d[kCpgDim];
                for (int k = 0; k < kCpgDim; ++k)
                    d[k] = w[j][k] - w[i][k];
                double quadratic = 0.0;
                for (int r = 0; r < kCpgDim; ++r) {
                    double row = 0.0;
                    for (int c = 0; c < kCpgDim; ++c)
                        row += g(r, c) * d[c];
                    quadratic += d[r] * row;
                }
                const double strength =
                    clip(std::sqrt(quadratic) - m_targetDistance[pair], -2.0, 2.0) * share;
                for (int k = 0; k < kCpgDim; ++k) {
                    force[i][k] += strength * d[k];
                    force[j][k] -= strength * d[k];
                }
            }
        }
        // Attraction to y inside the vicinity, blended with the pair forces (Eq. 27-28).
        for (int leg = 0; leg < kLegCount; ++leg) {
            double toY[kCpgDim], distance2 = 0.0;
            for (int k = 0; k < kCpgDim; ++k) {
                toY[k] = y[k] - w[leg][k];
                distance2 += toY[k] * toY[k];
            }
            const double distance = std::sqrt(distance2);
            const double eps = m_lanes.cur(kEps + leg)[lane];
            const double c = bump(distance / eps);
            for (int k = 0; k < kCpgDim; ++k)
                m_lanes.next(wComponent(leg, k))[lane] =
                    w[leg][k] + dt * eta * (c * toY[k] + (1.0 - c) * force[leg][k]);
            m_lanes.next(kEps + leg)[lane] = eps + dt * vicinityRate(distance, eps, m_settings);
        }
    }
}

void SpecialNormLearnerBatch::initialiseLane(std::size_t lane, SeededRandom &random)
{
    for (int leg = 0; leg < kLegCount; ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(wComponent(leg, k), lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < kLegCount; ++leg)
        m_lanes.at(kEps + leg, lane) = m_settings.eps0;
}

void SpecialNormLearnerBatch::gatherLane(std::size_t lane, LearnerState &state) const
{
    state.eta = learningRate(state.time, m_settings);
    for (int leg = 0; leg < kLegCount; ++leg)
        state.eps[leg] = m_lanes.at(kEps + leg, lane);
}

void SpecialNormLearnerBatch::scatterLane(std::size_t lane, const LearnerState &state)
{
    for (int leg = 0; leg < kLegCount; ++leg)
        m_lanes.at(kEps + leg, lane) = state.eps[leg];
}

const char *SpecialNormLearnerBatch::componentName(int component) const
{
    if (component < kW)
        return "y";
    if (component < kEps)
        return "w_i";
    return "eps_i";
}

} // namespace gaitlab
