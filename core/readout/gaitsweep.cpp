#include "gaitsweep.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include "batchrunner.h"
#include "gaitprobe.h"
#include "learnerbatch.h"

namespace gaitlab {

namespace {

// One dphi and a contiguous block of seeds: one LearnerBatch.
struct SweepUnit
{
    GaitSpec gait;
    std::uint64_t firstSeed;
    std::size_t count;
};

} // namespace

GaitSweep::GaitSweep(SweepSpec spec) : m_spec(std::move(spec))
{
    m_spec.checkEvery = std::max<std::int64_t>(1, m_spec.checkEvery);
}

std::size_t GaitSweep::instanceCount() const
{
    return m_spec.dphis.size() * m_spec.thetas.size() *
           static_cast<std::size_t>(m_spec.seedTo - m_spec.seedFrom + 1);
}

std::vector<SweepSummary> GaitSweep::summarize(const std::vector<SweepRow> &rows)
{
    std::vector<SweepSummary> summaries;
    std::size_t i = 0;
    while (i < rows.size()) {
        SweepSummary summary;
        summary.dphi = rows[i].dphi;
        summary.theta = rows[i].theta;
        std::vector<std::int64_t> converged;
        std::size_t j = i;
        for (; j < rows.size() && rows[j].dphi == rows[i].dphi && rows[j].theta == rows[i].theta;
             ++j) {
            ++summary.seeds;
            summary.correct += rows[j].correct ? 1 : 0;
            summary.mirrored += rows[j].mirrored ? 1 : 0;
            if (rows[j].convergedIteration >= 0)
                converged.push_back(rows[j].convergedIteration);
        }
        summary.successRate = static_cast<double>(summary.correct) / summary.seeds;
        if (!converged.empty()) {
            std::sort(converged.begin(), converged.end());
            summary.medianConvergedIteration = converged[(converged.size() - 1) / 2];
        }
        summaries.push_back(summary);
        i = j;
    }
    return summaries;
}

std::vector<double> GaitSweep::dphiValues(double from, double to, double step)
{
    std::vector<double> values;
    if (!(step > 0.0) || !(to >= from))
        return values;
    const auto count = static_cast<std::int64_t>(std::floor((to - from) / step + 1e-9));
    // Rounded to 12 decimals, so 0.1:3.0:0.1 gives 0.3 rather than 0.30000000000000004 in the
    // table and on the axis; never past `to` (which may be pi exactly).
    for (std::int64_t i = 0; i <= count; ++i) {
        const double value = std::round((from + static_cast<double>(i) * step) * 1e12) / 1e12;
        values.push_back(std::min(value, to));
    }
    return values;
}

std::vector<SweepRow> GaitSweep::run(const Progress &progress, const std::atomic<bool> *cancel)
{
    m_cancelled = false;
    const std::size_t seedCount = static_cast<std::size_t>(m_spec.seedTo - m_spec.seedFrom + 1);
    std::vector<SweepUnit> units;
    for (double dphi : m_spec.dphis)
        for (double theta : m_spec.thetas)
            for (std::size_t first = 0; first < seedCount; first += LearnerBatch::kBlockLanes)
                units.push_back({{dphi, theta},
                                 m_spec.seedFrom + first,
                                 std::min(LearnerBatch::kBlockLanes, seedCount - first)});
    // Fewer, larger units leave threads idle; split seed blocks until every thread has work.
    while (units.size() < static_cast<std::size_t>(m_spec.threads)) {
        const auto largest = std::max_element(
            units.begin(), units.end(),
            [](const SweepUnit &a, const SweepUnit &b) { return a.count < b.count; });
        if (largest == units.end() || largest->count < 16)
            break;
        const std::size_t half = (largest->count / 2 + 7) / 8 * 8;
        const SweepUnit second{largest->gait, largest->firstSeed + half, largest->count - half};
        largest->count = half;
        units.insert(largest + 1, second);
    }

    const std::int64_t total = static_cast<std::int64_t>(instanceCount()) * m_spec.iterations;
    std::atomic<std::int64_t> done{0};
    std::vector<std::vector<SweepRow>> unitRows(units.size());
    std::atomic<bool> cancelled{false};
    const auto isCancelled = [&]() {
        if (cancel && cancel->load(std::memory_order_relaxed))
            cancelled = true;
        return cancelled.load();
    };

    BatchRunner::parallelFor(units.size(), m_spec.threads, [&](std::size_t u) {
        const SweepUnit &unit = units[u];
        if (isCancelled())
            return;
        auto batch = LearnerBatch::create(m_spec.method, unit.count, m_spec.settings, m_spec.legs,
                                          unit.gait);
        std::vector<std::uint64_t> seeds(unit.count);
        for (std::size_t i = 0; i < unit.count; ++i)
            seeds[i] = unit.firstSeed + i;
        batch->reset(seeds);
        std::vector<SweepRow> rows(unit.count);
        for (std::size_t i = 0; i < unit.count; ++i) {
            rows[i].dphi = unit.gait.dphi;
            rows[i].theta = unit.gait.theta;
            rows[i].seed = seeds[i];
        }
        // The weights of all lanes as columns, for the probe's lane loop.
        const LegLayout &legs = m_spec.legs;
        std::vector<double> weights(static_cast<std::size_t>(legs.count() * kCpgDim) * unit.count);
        const double *columns[kMaxLegs][kCpgDim] = {};
        for (int leg = 0; leg < legs.count(); ++leg)
            for (int k = 0; k < kCpgDim; ++k)
                columns[leg][k] = weights.data() + (leg * kCpgDim + k) * unit.count;
        std::vector<GaitMeasurement> gaits(unit.count);
        std::unique_ptr<GaitProbe> probe;
        const auto measureLanes = [&]() {
            // Lanes with the same CPG state (all of them without CPG noise) share one probe.
            std::size_t first = 0;
            while (first < unit.count) {
                const Vec4 y = batch->cpgState(first);
                if (!probe || !probe->isFor(y))
                    probe = std::make_unique<GaitProbe>(y, m_spec.settings);
                std::size_t last = first;
                for (; last < unit.count && probe->isFor(batch->cpgState(last)); ++last) {
                    const std::array<Vec4, kMaxLegs> w = batch->legWeights(last);
                    for (int leg = 0; leg < legs.count(); ++leg)
                        for (int k = 0; k < kCpgDim; ++k)
                            weights[(leg * kCpgDim + k) * unit.count + last] = w[leg][k];
                }
                const double *shifted[kMaxLegs][kCpgDim] = {};
                for (int leg = 0; leg < legs.count(); ++leg)
                    for (int k = 0; k < kCpgDim; ++k)
                        shifted[leg][k] = columns[leg][k] + first;
                probe->measure(shifted, last - first, legs, unit.gait, batch->failedLegs(),
                               gaits.data() + first);
                first = last;
            }
            for (std::size_t lane = 0; lane < unit.count; ++lane) {
                const GaitMeasurement &gait = gaits[lane];
                SweepRow &row = rows[lane];
                if (!gait.correct)
                    row.convergedIteration = -1;
                else if (row.convergedIteration < 0)
                    row.convergedIteration = batch->iteration();
                row.correct = gait.correct;
                row.mirrored = gait.mirrored;
                row.gaitError = gait.gaitError;
                row.mirroredError = gait.mirroredError;
                row.amplitude = gait.minimumAmplitude();
            }
        };
        if (m_spec.iterations == 0)
            measureLanes();
        const bool failing = m_spec.failed.any();
        if (failing && m_spec.failAt <= 0)
            batch->setFailedLegs(m_spec.failed);
        // Counted here, not by the batch clock: that stops once every lane has diverged.
        std::int64_t ran = 0;
        while (ran < m_spec.iterations) {
            std::int64_t chunk = std::min(m_spec.checkEvery, m_spec.iterations - ran);
            if (failing && ran < m_spec.failAt)
                chunk = std::min(chunk, m_spec.failAt - ran);
            else if (failing && batch->failedLegs().none())
                batch->setFailedLegs(m_spec.failed);
            batch->run(chunk);
            ran += chunk;
            measureLanes();
            bool allDiverged = true;
            for (std::size_t lane = 0; lane < unit.count && allDiverged; ++lane)
                allDiverged = batch->divergence(lane).has_value();
            if (allDiverged) {
                // Nothing moves any more: the rows are final and the rest of the work is done.
                chunk += m_spec.iterations - ran;
                ran = m_spec.iterations;
            }
            const std::int64_t work = chunk * static_cast<std::int64_t>(unit.count);
            const std::int64_t now = done.fetch_add(work) + work;
            if (progress)
                progress(now, total);
            if (isCancelled())
                return;
        }
        for (std::size_t lane = 0; lane < unit.count; ++lane)
            rows[lane].diverged = batch->divergence(lane).has_value();
        unitRows[u] = std::move(rows);
    });

    m_cancelled = cancelled.load();
    std::vector<SweepRow> result;
    for (auto &rows : unitRows)
        result.insert(result.end(), rows.begin(), rows.end());
    return result;
}

} // namespace gaitlab
