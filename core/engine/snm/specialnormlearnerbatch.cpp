#include "specialnormlearnerbatch.h"

#include <cmath>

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
    m_pairCount = 0;
    int working = 0;
    for (int i = 0; i < m_legs.count(); ++i) {
        if (m_failed[i])
            continue;
        ++working;
        for (int j = i + 1; j < m_legs.count(); ++j)
            if (!m_failed[j])
                m_pairs[m_pairCount++] = {i, j, chordDistance(std::fabs(phase[i] - phase[j]))};
    }
    m_share = working > 0 ? 1.0 / working : 0.0;
}

void SpecialNormLearnerBatch::computeNext(std::size_t begin, std::size_t end)
{
    stepCpg(begin, end);
    stepWeights(begin, end);
}

// Lane-vectorised: every loop below runs over the lanes of one block with the pair or leg
// fixed, so the compiler keeps G and D_ij in registers and steps 4 (AVX2) lanes at a time.
// The operations and their order are those of the one-instance formula, so every lane gets
// the bits a single learner would.
GAITLAB_LANE_KERNEL
void SpecialNormLearnerBatch::stepWeights(std::size_t begin, std::size_t end)
{
    const std::size_t n = end - begin;
    const double rate = m_settings.dt * learningRate(time(), m_settings);
    const double dt = m_settings.dt;
    const Eigen::Matrix4d &g = m_norm.metric();
    // All 16 entries, not the 10 of a symmetric G: the row sums below must use exactly the
    // entries the formula uses, and G computed in floating point need not be bit-symmetric.
    const double g00 = g(0, 0), g01 = g(0, 1), g02 = g(0, 2), g03 = g(0, 3);
    const double g10 = g(1, 0), g11 = g(1, 1), g12 = g(1, 2), g13 = g(1, 3);
    const double g20 = g(2, 0), g21 = g(2, 1), g22 = g(2, 2), g23 = g(2, 3);
    const double g30 = g(3, 0), g31 = g(3, 1), g32 = g(3, 2), g33 = g(3, 3);
    const double share = m_share;
    const int legCount = m_legs.count();

    // Pairwise forces (Eq. 19-20): r_i^j pulls w_i towards w_j when they are further apart
    // than D_ij in the special norm, pushes it away when closer; r_j^i = -r_i^j. Pairs are
    // visited in the order (0,1), (0,2), ..., so each leg's force sums its terms in the order
    // of the one-instance loop.
    alignas(64) double force[kMaxLegs][kCpgDim][kBlockLanes];
    for (int leg = 0; leg < legCount; ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            for (std::size_t l = 0; l < n; ++l)
                force[leg][k][l] = 0.0;
    for (int pair = 0; pair < m_pairCount; ++pair) {
        const int i = m_pairs[pair].i;
        const int j = m_pairs[pair].j;
        const double target = m_pairs[pair].target;
        const double *__restrict wi0 = m_lanes.cur(wComponent(i, 0), begin);
        const double *__restrict wi1 = m_lanes.cur(wComponent(i, 1), begin);
        const double *__restrict wi2 = m_lanes.cur(wComponent(i, 2), begin);
        const double *__restrict wi3 = m_lanes.cur(wComponent(i, 3), begin);
        double *__restrict fi0 = force[i][0];
        double *__restrict fi1 = force[i][1];
        double *__restrict fi2 = force[i][2];
        double *__restrict fi3 = force[i][3];
        const double *__restrict wj0 = m_lanes.cur(wComponent(j, 0), begin);
        const double *__restrict wj1 = m_lanes.cur(wComponent(j, 1), begin);
        const double *__restrict wj2 = m_lanes.cur(wComponent(j, 2), begin);
        const double *__restrict wj3 = m_lanes.cur(wComponent(j, 3), begin);
        double *__restrict fj0 = force[j][0];
        double *__restrict fj1 = force[j][1];
        double *__restrict fj2 = force[j][2];
        double *__restrict fj3 = force[j][3];
        GAITLAB_LANE_LOOP
        for (std::size_t l = 0; l < n; ++l) {
            const double d0 = wj0[l] - wi0[l], d1 = wj1[l] - wi1[l], d2 = wj2[l] - wi2[l],
                         d3 = wj3[l] - wi3[l];
            // (G d)_r summed over c in order. A row sum could only differ from the
            // formula's 0 + ... in the sign of a zero, which the +0 start of the
            // quadratic form absorbs.
            const double row0 = g00 * d0 + g01 * d1 + g02 * d2 + g03 * d3;
            const double row1 = g10 * d0 + g11 * d1 + g12 * d2 + g13 * d3;
            const double row2 = g20 * d0 + g21 * d1 + g22 * d2 + g23 * d3;
            const double row3 = g30 * d0 + g31 * d1 + g32 * d2 + g33 * d3;
            const double quadratic = 0.0 + d0 * row0 + d1 * row1 + d2 * row2 + d3 * row3;
            const double strength = clip(std::sqrt(quadratic) - target, -2.0, 2.0) * share;
            const double r0 = strength * d0, r1 = strength * d1, r2 = strength * d2,
                         r3 = strength * d3;
            fi0[l] += r0;
            fi1[l] += r1;
            fi2[l] += r2;
            fi3[l] += r3;
            fj0[l] -= r0;
            fj1[l] -= r1;
            fj2[l] -= r2;
            fj3[l] -= r3;
        }
    }

    // Attraction to y inside the vicinity, blended with the pair forces (Eq. 27-28).
    const double *__restrict y0 = m_lanes.cur(kY + 0, begin);
    const double *__restrict y1 = m_lanes.cur(kY + 1, begin);
    const double *__restrict y2 = m_lanes.cur(kY + 2, begin);
    const double *__restrict y3 = m_lanes.cur(kY + 3, begin);
    const VicinityParameters vicinity = VicinityParameters::from(m_settings);
    for (int leg = 0; leg < legCount; ++leg) {
        if (m_failed[leg]) { // frozen: w_i and eps_i stay
            for (int c = 0; c < kCpgDim + 1; ++c) {
                const int component = c < kCpgDim ? wComponent(leg, c) : epsComponent(leg);
                for (std::size_t l = 0; l < n; ++l)
                    *m_lanes.next(component, begin + l) = *m_lanes.cur(component, begin + l);
            }
            continue;
        }
        const double *__restrict w0 = m_lanes.cur(wComponent(leg, 0), begin);
        const double *__restrict w1 = m_lanes.cur(wComponent(leg, 1), begin);
        const double *__restrict w2 = m_lanes.cur(wComponent(leg, 2), begin);
        const double *__restrict w3 = m_lanes.cur(wComponent(leg, 3), begin);
        const double *__restrict eps = m_lanes.cur(epsComponent(leg), begin);
        double *__restrict wn0 = m_lanes.next(wComponent(leg, 0), begin);
        double *__restrict wn1 = m_lanes.next(wComponent(leg, 1), begin);
        double *__restrict wn2 = m_lanes.next(wComponent(leg, 2), begin);
        double *__restrict wn3 = m_lanes.next(wComponent(leg, 3), begin);
        double *__restrict epsNext = m_lanes.next(epsComponent(leg), begin);
        const double *__restrict f0 = force[leg][0];
        const double *__restrict f1 = force[leg][1];
        const double *__restrict f2 = force[leg][2];
        const double *__restrict f3 = force[leg][3];
        GAITLAB_LANE_LOOP
        for (std::size_t l = 0; l < n; ++l) {
            const double t0 = y0[l] - w0[l], t1 = y1[l] - w1[l], t2 = y2[l] - w2[l],
                         t3 = y3[l] - w3[l];
            // Squares are never -0, so starting the sum at the first one is exact.
            const double distance = std::sqrt(t0 * t0 + t1 * t1 + t2 * t2 + t3 * t3);
            const double e = eps[l];
            const double c = bump(distance / e);
            const double keep = 1.0 - c;
            wn0[l] = w0[l] + rate * (c * t0 + keep * f0[l]);
            wn1[l] = w1[l] + rate * (c * t1 + keep * f1[l]);
            wn2[l] = w2[l] + rate * (c * t2 + keep * f2[l]);
            wn3[l] = w3[l] + rate * (c * t3 + keep * f3[l]);
            epsNext[l] = nextRadius(e, vicinityRate(distance, e, vicinity), dt);
        }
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
