#include "specialnormlearnerbatch.h"

#include <cmath>

#include "blockrows.h"
#include "circular.h"
#include "lanebuffer.h"
#include "seededrandom.h"
#include "vicinity.h"

namespace gaitlab {

SpecialNormLearnerBatch::SpecialNormLearnerBatch(std::size_t instances, const Settings &settings,
                                                 const LegLayout &legs, const GaitSpec &gait)
    : LearnerBatch(Method::Snm, sharedComponents(legs) + legs.count(), instances, settings, legs,
                   gait)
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
    // Failed legs leave the pair forces; the share divides among the legs that are left.
    const std::array<double, kMaxLegs> phase = targetPhases(m_legs, m_gait);
    SnmStepInput &input = m_input;
    const Eigen::Matrix4d &g = m_norm.metric();
    // All 16 entries, not the 10 of a symmetric G: the row sums must use exactly the entries
    // the formula uses, and G computed in floating point need not be bit-symmetric.
    for (int r = 0; r < kCpgDim; ++r)
        for (int k = 0; k < kCpgDim; ++k)
            input.g[r][k] = g(r, k);
    input.dt = m_settings.dt;
    input.vicinity = VicinityParameters::from(m_settings);
    int working = 0, pairs = 0;
    for (int i = 0; i < m_legs.count(); ++i) {
        if (m_failed[i])
            continue;
        input.wRow[working] = wComponent(i, 0);
        input.epsRow[working] = epsComponent(i);
        ++working;
        for (int j = i + 1; j < m_legs.count(); ++j)
            if (!m_failed[j])
                input.target[pairs++] = chordDistance(std::fabs(phase[i] - phase[j]));
    }
    input.workingLegs = working;
    input.allLegs = working == m_legs.count();
    input.share = working > 0 ? 1.0 / working : 0.0;
}

void SpecialNormLearnerBatch::computeNext(std::size_t begin, std::size_t end)
{
    stepCpg(begin, end);
    const BlockRows rows(m_lanes, begin);
    m_input.rate = m_settings.dt * learningRate(time(), m_settings);
    if (m_input.workingLegs > 0)
        snmBlockKernel(m_input.workingLegs, m_input.allLegs, kernelPath())(m_input, rows,
                                                                           end - begin);
    // A failed leg's w_i and eps_i stay where they were.
    for (int leg = 0; leg < m_legs.count(); ++leg)
        if (m_failed[leg]) {
            for (int k = 0; k < kCpgDim; ++k)
                rows.copy(wComponent(leg, k), end - begin);
            rows.copy(epsComponent(leg), end - begin);
        }
}

void SpecialNormLearnerBatch::initialiseLane(std::size_t lane, SeededRandom &random)
{
    for (int leg = 0; leg < m_legs.count(); ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            m_lanes.at(wComponent(leg, k), lane) = random.uniform(-0.5, 0.5);
    for (int leg = 0; leg < m_legs.count(); ++leg)
        m_lanes.at(epsComponent(leg), lane) = m_settings.eps0;
}

void SpecialNormLearnerBatch::gatherLane(std::size_t lane, LearnerState &state) const
{
    state.eta = learningRate(state.time, m_settings);
    for (int leg = 0; leg < m_legs.count(); ++leg)
        state.eps[leg] = m_lanes.at(epsComponent(leg), lane);
}

void SpecialNormLearnerBatch::scatterLane(std::size_t lane, const LearnerState &state)
{
    for (int leg = 0; leg < m_legs.count(); ++leg)
        m_lanes.at(epsComponent(leg), lane) = state.eps[leg];
}

const char *SpecialNormLearnerBatch::componentName(int component) const
{
    // A CPG that does not oscillate at these settings leaves no cycle to fit the norm to.
    if (!m_norm.metric().allFinite())
        return "G (special norm: the CPG diverges at this dt)";
    if (component < kW)
        return "y";
    if (component < epsComponent(0))
        return "w_i";
    return "eps_i";
}

} // namespace gaitlab
