#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <vector>

#include "gaitspec.h"
#include "leglayout.h"
#include "settings.h"

namespace gaitlab {

// One instance of a sweep: the gait after the last iteration and when it became stable.
struct SweepRow
{
    double dphi = 0.0;
    double theta = kPi;
    std::uint64_t seed = 0;
    bool correct = false;
    bool mirrored = false;
    double gaitError = 0.0;
    double mirroredError = 0.0;
    // The first checkpoint from which every later checkpoint, the last included, measured a
    // correct gait; -1 if the last one is not correct.
    std::int64_t convergedIteration = -1;
    double amplitude = 0.0; // smallest pulse maximum over the legs
    bool diverged = false;
};

// The seeds of one gait (dphi, theta) together: what the sweep plot shows.
struct SweepSummary
{
    double dphi = 0.0;
    double theta = kPi;
    int seeds = 0;
    int correct = 0;
    int mirrored = 0;
    double successRate = 0.0; // correct / seeds
    // Median (the lower one for an even count) of convergedIteration over the seeds that
    // converged; -1 if none did.
    std::int64_t medianConvergedIteration = -1;
};

struct SweepSpec
{
    Method method = Method::Plm;
    Settings settings;
    LegLayout legs = LegLayout::hexapod();
    std::vector<double> dphis;
    std::vector<double> thetas{kPi};
    // Legs that fail at iteration failAt; the swept gait is kept (no adaptation: that would
    // replace the very gait being swept).
    LegMask failed;
    std::int64_t failAt = 0;
    std::uint64_t seedFrom = 1;
    std::uint64_t seedTo = 1; // inclusive
    std::int64_t iterations = 20000;
    std::int64_t checkEvery = 100; // K: the gait is measured at K, 2K, ... and at the end
    int threads = 1;
};

// "Which gaits are learnt, and how fast": every (dphi, theta, seed) of a spec learns for the
// given iterations as a lane of a LearnerBatch (one batch per gait and block of seeds, blocks
// spread over threads), and measureGait() is evaluated every K
// iterations. Each lane gives the numbers a single Learner with that seed gives.
class GaitSweep
{
public:
    // progress(done, total) counts instance-iterations; it is called from the worker threads.
    using Progress = std::function<void(std::int64_t done, std::int64_t total)>;

    explicit GaitSweep(SweepSpec spec);

    const SweepSpec &spec() const { return m_spec; }
    std::size_t instanceCount() const;

    // Rows ordered by dphi, then theta, then seed. When cancel becomes true the blocks not yet
    // finished are dropped and wasCancelled() is true; the rows returned are complete ones.
    std::vector<SweepRow> run(const Progress &progress = {},
                              const std::atomic<bool> *cancel = nullptr);
    bool wasCancelled() const { return m_cancelled; }

    // One summary per run of equal (dphi, theta) in rows (as run() orders them).
    static std::vector<SweepSummary> summarize(const std::vector<SweepRow> &rows);

    // FROM, FROM + STEP, ... up to TO inclusive (TO itself when within 1e-9 STEP).
    static std::vector<double> dphiValues(double from, double to, double step);

private:
    SweepSpec m_spec;
    bool m_cancelled = false;
};

} // namespace gaitlab
