#pragma once

#include <array>

#include "learnerbatch.h"
#include "phaseestimator.h"

namespace gaitlab {

// Where the PLM's own components sit in a lane, after the shared y and w_i: they follow the
// leg count, so they are computed once per body.
struct PlmComponents
{
    constexpr explicit PlmComponents(int legCount)
        : m(kCpgDim + legCount * kCpgDim), wSig(m + legCount), epsSig(wSig + kCpgDim),
          p(epsSig + 1), a(p + 1), started(a + 1), resets(started + 1), s(resets + 1), sPrev(s + 1),
          sPrev2(sPrev + 1), count(sPrev2 + 1)
    {}
    explicit PlmComponents(const LegLayout &legs) : PlmComponents(legs.count()) {}

    int m;       // m_i, one per leg
    int wSig;    // w_sig, kCpgDim rows
    int epsSig;  // its vicinity radius
    int p;       // the phase learner's p(t)
    int a;       // and its rate a
    int started; // 1 once the first reset happened
    int resets;
    int s; // s(t), s one and two steps ago
    int sPrev;
    int sPrev2;
    int count;
};

// How one leg's m_i is coupled (SPEC §12, for six legs Eq. 30-38). Along its side's chain a
// leg keeps `offset` = (rank - neighbour's rank) dphi from `neighbour` (the hub has none);
// against its contralateral twin it is repelled from the shift theta - pi. Failed legs are
// frozen and leave the coupling: their chain neighbours couple across the gap.
struct PhaseCoupling
{
    bool frozen = false;
    int neighbour = -1; // ipsilateral leg it keeps its offset from, -1: none (the hub)
    double offset = 0.0;
    int twin = -1; // contralateral leg, -1 when it failed
    double shift = 0.0;
};
using PhaseCouplings = std::array<PhaseCoupling, kMaxLegs>;

PhaseCouplings phaseCouplings(const LegLayout &legs, const GaitSpec &gait, const LegMask &failed);

// The phase-learning method (PLM, thesis §3.2) in three parts, one fused kernel
// (plmkernel.cpp):
//  - the weights within the phase m_i (phaseweights.h, Eq. 30-38),
//  - the training signal w_sig with the phase learner p(t), a (trainingsignal.h,
//    phaseestimator.h, Eq. 39-48),
//  - the weights on the limit cycle w_i (cycleweights.h, Eq. 49-50).
class PhaseLearnerBatch : public LearnerBatch
{
public:
    PhaseLearnerBatch(std::size_t instances, const Settings &settings, const LegLayout &legs,
                      const GaitSpec &gait);

    const PlmComponents &components() const { return m_components; }

protected:
    void computeNext(std::size_t begin, std::size_t end) override;
    void initialiseLane(std::size_t lane, SeededRandom &random) override;
    void gatherLane(std::size_t lane, LearnerState &state) const override;
    void scatterLane(std::size_t lane, const LearnerState &state) override;
    const char *componentName(int component) const override;
    void parametersChanged() override;

private:
    PlmComponents m_components;
    PhaseCouplings m_couplings{};
};

// Training-signal helpers shared by the kernel and the state readout.
inline double signalGate(double s, const Settings &settings)
{
    return signalGate(s, settings.sigThreshold, settings.sigGain);
}

// phi_hat = 2 pi (1 - p) mod 2 pi (Eq. 48).
double estimatedPhase(double p);

} // namespace gaitlab
