// One step of each learner at N = 1, 4, ..., 64, 256, 1024 instances (the batch engine, one
// thread).
// Run: build/tests/bench/bench_learnerstep [--benchmark_filter=Plm]
// Time / N (or 1e9 / items_per_second) is the ns per instance-step that thesis Table 6
// compares with.

#include <benchmark/benchmark.h>

#include <numeric>
#include <vector>

#include "learnerbatch.h"

using namespace gaitlab;

namespace {

void stepLearners(benchmark::State &state, Method method)
{
    const auto n = static_cast<std::size_t>(state.range(0));
    auto batch = LearnerBatch::create(method, n, Settings{}, 2.0 * kPi / 3.0);
    std::vector<std::uint64_t> seeds(n);
    std::iota(seeds.begin(), seeds.end(), 1);
    batch->reset(seeds);
    batch->run(1000); // past the start of phase learning, so every kernel does its full work
    for (auto _ : state)
        batch->step();
    benchmark::DoNotOptimize(batch->cpgState(0));
    state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(n));
}

void PlmStep(benchmark::State &state)
{
    stepLearners(state, Method::Plm);
}
void SnmStep(benchmark::State &state)
{
    stepLearners(state, Method::Snm);
}

} // namespace

BENCHMARK(PlmStep)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(256)->Arg(1024);
BENCHMARK(SnmStep)->Arg(1)->Arg(4)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Arg(256)->Arg(1024);

BENCHMARK_MAIN();
