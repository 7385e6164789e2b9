// One block (N = 64) through each part of a learner step, for each body and kernel path: the
// breakdown behind README's "where the time goes". Numbers only; nothing here asserts a time.
// Run: build/tests/bench/bench_kernels [--benchmark_filter=Plm]
// Time / 64 is the ns per instance-step of that part.

#include <benchmark/benchmark.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "circular.h"
#include "finitecheck.h"
#include "matsuoka.h"
#include "phaselearnerbatch.h"
#include "plmkernel.h"
#include "seededrandom.h"
#include "snmkernel.h"
#include "specialnorm.h"
#include "specialnormlearnerbatch.h"

using namespace gaitlab;

namespace {

constexpr std::size_t kLanes = LaneBuffer::kBlockLanes;

// Plausible values in every component of both buffers. The kernels have no branches, but an
// operation may take longer on some values (subnormals): the *Learned benchmarks run the same
// kernels on the state of learners that have learned, to show that it does not.
void fill(LaneBuffer &lanes, double low, double high)
{
    SeededRandom random(5);
    for (int pass = 0; pass < 2; ++pass) {
        for (int c = 0; c < lanes.components(); ++c)
            for (std::size_t i = 0; i < lanes.lanes(); ++i)
                lanes.at(c, i) = random.uniform(low, high);
        lanes.commit();
    }
}

KernelPath pathOf(const benchmark::State &state)
{
    return static_cast<KernelPath>(state.range(1));
}

bool skipUnsupported(benchmark::State &state)
{
    if (kernelPathSupported(pathOf(state)))
        return false;
    state.SkipWithError("kernel path not supported on this CPU");
    return true;
}

void perInstance(benchmark::State &state)
{
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kLanes));
    state.SetLabel(kernelPathName(pathOf(state)));
}

constexpr double kLearnedDphi = 2.0 * kPi / 3.0; // the transition gait
constexpr std::int64_t kLearnedIterations = 20000;

// A block of learners (seeds 1 to 64, defaults, the transition gait) after
// kLearnedIterations, with its lanes in reach: a kernel timed on them runs on learned state.
template <typename Batch> class LearnedBlock : public Batch
{
public:
    explicit LearnedBlock(const LegLayout &body)
        : Batch(kLanes, Settings{}, body, GaitSpec{kLearnedDphi, kPi})
    {
        std::vector<std::uint64_t> seeds(kLanes);
        std::iota(seeds.begin(), seeds.end(), 1);
        this->reset(seeds);
        this->run(kLearnedIterations);
    }

    LaneBuffer &lanes() { return this->m_lanes; }
};

void Cpg(benchmark::State &state)
{
    LaneBuffer lanes(kCpgDim, kLanes);
    fill(lanes, 0.0, 0.5);
    const double *cur[kCpgDim];
    double *next[kCpgDim];
    for (int k = 0; k < kCpgDim; ++k) {
        cur[k] = lanes.cur(k, 0);
        next[k] = lanes.next(k, 0);
    }
    for (auto _ : state) {
        matsuokaStepLanes(cur, next, kLanes, MatsuokaParameters{}, 0.01);
        benchmark::ClobberMemory();
    }
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kLanes));
}

void PlmKernel(benchmark::State &state)
{
    if (skipUnsupported(state))
        return;
    const LegLayout legs = LegLayout::symmetric(static_cast<int>(state.range(0)));
    const PlmComponents c(legs);
    LaneBuffer lanes(c.count, kLanes);
    fill(lanes, 0.0, 1.0);
    for (std::size_t i = 0; i < kLanes; ++i)
        lanes.at(c.started, i) = 1.0; // every exp does its work
    const Settings settings;
    const PhaseCouplings couplings = phaseCouplings(legs, GaitSpec{kPi / 2, kPi}, LegMask{});
    const PlmStepInput input{&settings, &couplings, LegMask{}, 10.0};
    const PlmBlockKernel kernel = plmBlockKernel(legs.pairs(), pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(lanes, 0), kLanes);
        benchmark::ClobberMemory();
    }
    perInstance(state);
}

void PlmKernelLearned(benchmark::State &state)
{
    if (skipUnsupported(state))
        return;
    const LegLayout legs = LegLayout::symmetric(static_cast<int>(state.range(0)));
    LearnedBlock<PhaseLearnerBatch> batch(legs);
    const PhaseCouplings couplings = phaseCouplings(legs, batch.gait(), LegMask{});
    const PlmStepInput input{&batch.settings(), &couplings, LegMask{}, batch.time()};
    const PlmBlockKernel kernel = plmBlockKernel(legs.pairs(), pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(batch.lanes(), 0), kLanes);
        benchmark::ClobberMemory();
    }
    perInstance(state);
}

// An SNM step's input for a whole body of `legs` legs at `settings`, with the rows of
// LearnerBatch and its SNM (targets left to the caller).
SnmStepInput snmInput(const Settings &settings, int legs, double rate)
{
    SnmStepInput input{};
    const Eigen::Matrix4d g = SpecialNorm::fromCpg(settings).metric();
    for (int r = 0; r < kCpgDim; ++r)
        for (int k = 0; k < kCpgDim; ++k)
            input.g[r][k] = g(r, k);
    input.share = 1.0 / legs;
    input.rate = rate;
    input.dt = settings.dt;
    input.vicinity = VicinityParameters::from(settings);
    input.workingLegs = legs;
    input.allLegs = true;
    for (int leg = 0; leg < legs; ++leg) {
        input.wRow[leg] = LearnerBatch::wComponent(leg, 0);
        input.epsRow[leg] = snmEpsComponent(legs, leg);
    }
    return input;
}

void SnmKernel(benchmark::State &state)
{
    if (skipUnsupported(state))
        return;
    const int legs = 2 * static_cast<int>(state.range(0));
    LaneBuffer lanes(kCpgDim + legs * kCpgDim + legs, kLanes);
    fill(lanes, 0.05, 0.5);
    const Settings settings;
    SnmStepInput input = snmInput(settings, legs, settings.dt * 0.5);
    input.target.fill(1.0);
    const SnmBlockKernel kernel = snmBlockKernel(legs, input.allLegs, pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(lanes, 0), kLanes);
        benchmark::ClobberMemory();
    }
    perInstance(state);
}

void SnmKernelLearned(benchmark::State &state)
{
    if (skipUnsupported(state))
        return;
    const LegLayout body = LegLayout::symmetric(static_cast<int>(state.range(0)));
    const int legs = body.count();
    LearnedBlock<SpecialNormLearnerBatch> batch(body);
    const Settings &settings = batch.settings();
    SnmStepInput input =
        snmInput(settings, legs, settings.dt * learningRate(batch.time(), settings));
    const std::array<double, kMaxLegs> phase = targetPhases(body, batch.gait());
    int pair = 0;
    for (int leg = 0; leg < legs; ++leg) {
        for (int other = leg + 1; other < legs; ++other)
            input.target[pair++] = chordDistance(std::fabs(phase[leg] - phase[other]));
    }
    const SnmBlockKernel kernel = snmBlockKernel(legs, input.allLegs, pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(batch.lanes(), 0), kLanes);
        benchmark::ClobberMemory();
    }
    perInstance(state);
}

void FiniteCheck(benchmark::State &state)
{
    // The PLM's component count for the body: the larger of the two methods.
    LaneBuffer lanes(PlmComponents(LegLayout::symmetric(static_cast<int>(state.range(0)))).count,
                     kLanes);
    fill(lanes, -1.0, 1.0);
    for (auto _ : state)
        benchmark::DoNotOptimize(allFinite(lanes, 0, kLanes));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kLanes));
}

void kernelArguments(benchmark::internal::Benchmark *b)
{
    b->ArgNames({"pairs", "path"});
    for (int pairs : {2, 3, 4})
        for (KernelPath path : {KernelPath::Portable, KernelPath::Avx2, KernelPath::Avx512})
            b->Args({pairs, static_cast<int>(path)});
}

} // namespace

BENCHMARK(Cpg);
BENCHMARK(PlmKernel)->Apply(kernelArguments);
BENCHMARK(SnmKernel)->Apply(kernelArguments);
BENCHMARK(PlmKernelLearned)->Apply(kernelArguments);
BENCHMARK(SnmKernelLearned)->Apply(kernelArguments);
BENCHMARK(FiniteCheck)->ArgName("pairs")->Arg(2)->Arg(3)->Arg(4);

BENCHMARK_MAIN();
