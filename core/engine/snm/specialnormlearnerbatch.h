#pragma once

#include <array>

#include "learnerbatch.h"
#include "snmkernel.h"
#include "specialnorm.h"

namespace gaitlab {

// The special-norm method (SNM, thesis §3.1, Eq. 16-28): each w_i is drawn to the CPG state
// inside its dynamic vicinity and otherwise kept at distance d(phi_ij) from every other
// weight, measured in the CPG's special norm.
class SpecialNormLearnerBatch : public LearnerBatch
{
public:
    static constexpr int kMaxPairs = SnmStepInput::kMaxPairs;

    SpecialNormLearnerBatch(std::size_t instances, const Settings &settings, const LegLayout &legs,
                            const GaitSpec &gait);

    const SpecialNorm &specialNorm() const { return m_norm; }

protected:
    void computeNext(std::size_t begin, std::size_t end) override;
    void initialiseLane(std::size_t lane, SeededRandom &random) override;
    void gatherLane(std::size_t lane, LearnerState &state) const override;
    void scatterLane(std::size_t lane, const LearnerState &state) override;
    const char *componentName(int component) const override;
    void parametersChanged() override;

private:
    // eps_i follows the shared components, one per leg.
    int epsComponent(int leg) const { return snmEpsComponent(m_legs.count(), leg); }

    SpecialNorm m_norm;
    Settings m_normSettings; // the CPG settings m_norm was fitted for
    bool m_normValid = false;
    // G, the working legs, their pairs' D_ij and the share for the fused kernel.
    SnmStepInput m_input{};
};

} // namespace gaitlab
