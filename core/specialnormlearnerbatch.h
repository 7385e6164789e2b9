#pragma once

#include <array>

#include "learnerbatch.h"
#include "specialnorm.h"

namespace gaitlab {

// The special-norm method (SNM, thesis §3.1, Eq. 16-28): each w_i is drawn to the CPG state
// inside its dynamic vicinity and otherwise kept at distance d(phi_ij) from every other
// weight, measured in the CPG's special norm.
class SpecialNormLearnerBatch : public LearnerBatch
{
public:
    static constexpr int kEps = kSharedComponents;
    static constexpr int kComponents = kEps + kLegCount;
    static constexpr int kPairs = kLegCount * (kLegCount - 1) / 2;

    SpecialNormLearnerBatch(std::size_t instances, const Settings &settings, double dphi);

    const SpecialNorm &specialNorm() const { return m_norm; }

protected:
    void computeNext(std::size_t begin, std::size_t end) override;
    void initialiseLane(std::size_t lane, SeededRandom &random) override;
    void gatherLane(std::size_t lane, LearnerState &state) const override;
    void scatterLane(std::size_t lane, const LearnerState &state) override;
    const char *componentName(int component) const override;
    void parametersChanged() override;

private:
    void stepWeights(std::size_t begin, std::size_t end);

    SpecialNorm m_norm;
    Settings m_normSettings; // the CPG settings m_norm was fitted for
    bool m_normValid = false;
    std::array<double, kPairs> m_targetDistance{}; // D_ij = d(|phi_i - phi_j|), i < j
};

} // namespace gaitlab
