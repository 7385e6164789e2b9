#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include "gaitreadout.h"
#include "learnerbatch.h"
#include "perioddetector.h"

namespace gaitlab {

// The last iteration a learner reaches: integers beyond 2^53 are not exact in JSON (a session
// file could not hold the state), and time = iteration * dt stops being exact too.
constexpr std::int64_t kMaxIteration = std::int64_t(1) << 53;

// The first field of state that is not finite ("phiHat", "w[2][0]"), empty if all are.
std::string firstNonFiniteField(const LearnerState &state);

// One CPG with one learner, the object a view or the CLI drives: validated settings, gait
// and failed legs that can change between steps, the state after each step, the measured CPG
// period, and a divergence report. Internally a LearnerBatch of one instance.
class Learner
{
public:
    // Throws std::invalid_argument for settings or a gait that validation refuses.
    Learner(Method method, const Settings &settings, const LegLayout &legs, const GaitSpec &gait,
            std::uint64_t seed);
    // Six legs, theta = pi: the thesis.
    Learner(Method method, const Settings &settings, double dphi, std::uint64_t seed)
        : Learner(method, settings, LegLayout::hexapod(), GaitSpec{dphi, kPi}, seed)
    {}

    Method method() const { return m_batch->method(); }
    const Settings &settings() const { return m_batch->settings(); }
    const LegLayout &legs() const { return m_batch->legs(); }
    const GaitSpec &gait() const { return m_batch->gait(); }
    double dphi() const { return m_batch->dphi(); }
    const LegMask &failedLegs() const { return m_batch->failedLegs(); }
    std::uint64_t seed() const { return m_seed; }

    // Refused input changes nothing and returns the reason.
    std::optional<std::string> setSettings(const Settings &settings);
    std::optional<std::string> setDphi(double dphi);
    std::optional<std::string> setGait(const GaitSpec &gait);
    // Fails or restores legs without a reset (SPEC §12); refused when it names a leg outside
    // the body or leaves no leg.
    std::optional<std::string> setFailedLegs(const LegMask &failed);

    void reset(std::uint64_t seed);
    void reset() { reset(m_seed); }

    // Steps up to n iterations; stops early once diverged or at kMaxIteration. Returns the
    // iterations advanced.
    std::int64_t step(std::int64_t n = 1);

    const LearnerState &state() const;
    std::int64_t iteration() const { return m_batch->iteration(); }
    const std::optional<Divergence> &divergence() const { return m_batch->divergence(0); }

    // The CPG period measured on the running oscillator (0 until two cycles have passed).
    double cpgPeriod() const { return m_period.period(); }
    // The period the learner itself believes: PLM -1/a once started, else the CPG's.
    double learnedPeriod() const;

    GaitMeasurement measureGait() const;

    void perturbCpg(const Vec4 &kick);
    // Restores a full state (a session file). Refused, changing nothing, unless every field
    // of the state and of what follows from it (phiHat, pulses, ...) is finite and the
    // iteration is at most kMaxIteration.
    std::optional<std::string> restore(const LearnerState &state);

private:
    std::unique_ptr<LearnerBatch> m_batch;
    std::uint64_t m_seed = 0;
    PeriodDetector m_period;
    mutable LearnerState m_state;
    mutable bool m_stateDirty = true;
};

} // namespace gaitlab
