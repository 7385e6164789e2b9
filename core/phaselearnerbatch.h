#pragma once

#include "learnerbatch.h"
#include "phaseestimator.h"

namespace gaitlab {

// The phase-learning method (PLM, thesis §3.2) in three parts, each its own kernel:
//  - the weights within the phase m_i (phaseweights.cpp, Eq. 30-38),
//  - the training signal w_sig with the phase learner p(t), a (trainingsignal.cpp, Eq. 39-48),
//  - the weights on the limit cycle w_i (cycleweights.cpp, Eq. 49-50).
class PhaseLearnerBatch : public LearnerBatch
{
public:
    // Lane components after the shared y and w_i.
    static constexpr int kM = kSharedComponents;
    static constexpr int kWSig = kM + kLegCount;
    static constexpr int kEpsSig = kWSig + kCpgDim;
    static constexpr int kP = kEpsSig + 1;
    static constexpr int kA = kP + 1;
    static constexpr int kStarted = kA + 1;
    static constexpr int kResets = kStarted + 1;
    static constexpr int kS = kResets + 1;
    static constexpr int kSPrev = kS + 1;
    static constexpr int kSPrev2 = kSPrev + 1;
    static constexpr int kComponents = kSPrev2 + 1;
    using LearnerBatch::kW;
    using LearnerBatch::kY;
    using LearnerBatch::wComponent;

    PhaseLearnerBatch(std::size_t instances, const Settings &settings, double dphi);

protected:
    void computeNext(std::size_t begin, std::size_t end) override;
    void initialiseLane(std::size_t lane, SeededRandom &random) override;
    void gatherLane(std::size_t lane, LearnerState &state) const override;
    void scatterLane(std::size_t lane, const LearnerState &state) override;
    const char *componentName(int component) const override;
};

// The three PLM kernels. Each reads lanes [begin, end) of lanes.cur() and writes its own
// components of those lanes of next().
void stepPhaseWeights(LaneBuffer &lanes, const Settings &settings, double dphi, std::size_t begin,
                      std::size_t end);
void stepTrainingSignal(LaneBuffer &lanes, const Settings &settings, double time, std::size_t begin,
                        std::size_t end);
void stepCycleWeights(LaneBuffer &lanes, const Settings &settings, std::size_t begin,
                      std::size_t end);

// Training-signal helpers shared by the kernel and the state readout.
inline double signalGate(double s, const Settings &settings)
{
    return signalGate(s, settings.sigThreshold, settings.sigGain);
}

// phi_hat = 2 pi (1 - p) mod 2 pi (Eq. 48).
double estimatedPhase(double p);

} // namespace gaitlab
