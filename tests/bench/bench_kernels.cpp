// One block (N = 64) through each part of a learner step, for each body and kernel path: the
// breakdown behind README's "where the time goes". Numbers only; nothing here asserts a time.
// Run: build/tests/bench/bench_kernels [--benchmark_filter=Plm]
// Time / 64 is the ns per instance-step of that part.

#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <numeric>
#include <vector>

#include "circular.h"
#include "finitecheck.h"
#include "learnerbatch.h"
#include "matsuoka.h"
#include "phaselearnerbatch.h"
#include "plmkernel.h"
#include "seededrandom.h"
#include "snmkernel.h"
#include "specialnorm.h"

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

// Both buffers of a block of `method` learners after kLearnedIterations and one more (seeds
// 1 to 64, defaults), lane by lane through instanceState(); `batch` is left after the second.
LaneBuffer learnedLanes(Method method, const LegLayout &body, std::unique_ptr<LearnerBatch> &batch)
{
    batch = LearnerBatch::create(method, kLanes, Settings{}, body, GaitSpec{kLearnedDphi, kPi});
    std::vector<std::uint64_t> seeds(kLanes);
    std::iota(seeds.begin(), seeds.end(), 1);
    batch->reset(seeds);
    batch->run(kLearnedIterations);
    const int legs = body.count();
    const PlmComponents c(legs);
    LaneBuffer lanes(method == Method::Plm ? c.count : LearnerBatch::sharedComponents(legs) + legs,
                     kLanes);
    for (int pass = 0; pass < 2; ++pass) {
        for (std::size_t i = 0; i < kLanes; ++i) {
            const LearnerState s = batch->instanceState(i);
            for (int k = 0; k < kCpgDim; ++k) {
                lanes.at(LearnerBatch::kY + k, i) = s.y[k];
                for (int leg = 0; leg < legs; ++leg)
                    lanes.at(LearnerBatch::wComponent(leg, k), i) = s.w[leg][k];
            }
            if (method == Method::Snm) {
                for (int leg = 0; leg < legs; ++leg)
                    lanes.at(snmEpsComponent(legs, leg), i) = s.eps[leg];
                continue;
            }
            for (int leg = 0; leg < legs; ++leg)
                lanes.at(c.m + leg, i) = s.m[leg];
            for (int k = 0; k < kCpgDim; ++k)
                lanes.at(c.wSig + k, i) = s.wSig[k];
            lanes.at(c.epsSig, i) = s.epsSig;
            lanes.at(c.p, i) = s.p;
            lanes.at(c.a, i) = s.a;
            lanes.at(c.started, i) = s.started ? 1.0 : 0.0;
            lanes.at(c.resets, i) = static_cast<double>(s.resets);
            lanes.at(c.s, i) = s.s;
            lanes.at(c.sPrev, i) = s.sPrev;
            lanes.at(c.sPrev2, i) = s.sPrev2;
        }
        lanes.commit();
        batch->step();
    }
    return lanes;
}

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
    std::unique_ptr<LearnerBatch> batch;
    LaneBuffer lanes = learnedLanes(Method::Plm, legs, batch);
    const PhaseCouplings couplings = phaseCouplings(legs, GaitSpec{kLearnedDphi, kPi}, LegMask{});
    const PlmStepInput input{&batch->settings(), &couplings, LegMask{}, batch->time()};
    const PlmBlockKernel kernel = plmBlockKernel(legs.pairs(), pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(lanes, 0), kLanes);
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
    std::unique_ptr<LearnerBatch> batch;
    LaneBuffer lanes = learnedLanes(Method::Snm, body, batch);
    const Settings &settings = batch->settings();
    SnmStepInput input =
        snmInput(settings, legs, settings.dt * learningRate(batch->time(), settings));
    const std::array<double, kMaxLegs> phase = targetPhases(body, GaitSpec{kLearnedDphi, kPi});
    int pair = 0;
    for (int leg = 0; leg < legs; ++leg) {
        for (int other = leg + 1; other < legs; ++other)
            input.target[pair++] = chordDistance(std::fabs(phase[leg] - phase[other]));
    }
    const SnmBlockKernel kernel = snmBlockKernel(legs, input.allLegs, pathOf(state));
    for (auto _ : state) {
        kernel(input, BlockRows(lanes, 0), kLanes);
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
