#include "batchrunner.h"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <thread>

namespace gaitlab {

BatchRunner::BatchRunner(Method method, const Settings &settings, const LegLayout &legs,
                         const GaitSpec &gait, const std::vector<std::uint64_t> &seeds, int threads)
    : m_size(seeds.size())
{
    // Blocks of whole vectors (8 lanes) where possible, so no block ends in a scalar tail
    // that another thread's block would not have.
    const std::size_t vectors = (m_size + 7) / 8;
    const std::size_t blocks = std::max<std::size_t>(
        1, std::min<std::size_t>(static_cast<std::size_t>(std::max(threads, 1)), vectors));
    std::size_t start = 0;
    for (std::size_t b = 0; b < blocks && start < m_size; ++b) {
        const std::size_t vectorsHere = vectors / blocks + (b < vectors % blocks ? 1 : 0);
        const std::size_t count = std::min(vectorsHere * 8, m_size - start);
        auto batch = LearnerBatch::create(method, count, settings, legs, gait);
        batch->reset(
            std::vector<std::uint64_t>(seeds.begin() + static_cast<std::ptrdiff_t>(start),
                                       seeds.begin() + static_cast<std::ptrdiff_t>(start + count)));
        m_blockStart.push_back(start);
        m_blocks.push_back(std::move(batch));
        start += count;
    }
}

void BatchRunner::run(std::int64_t iterations)
{
    parallelFor(m_blocks.size(), threads(),
                [this, iterations](std::size_t b) { m_blocks[b]->run(iterations); });
}

BatchRunner::Location BatchRunner::locate(std::size_t instance) const
{
    const auto next = std::upper_bound(m_blockStart.begin(), m_blockStart.end(), instance);
    const auto b = static_cast<std::size_t>(next - m_blockStart.begin()) - 1;
    return {m_blocks[b].get(), instance - m_blockStart[b]};
}

LearnerState BatchRunner::instanceState(std::size_t instance) const
{
    const Location at = locate(instance);
    return at.batch->instanceState(at.lane);
}

Vec4 BatchRunner::cpgState(std::size_t instance) const
{
    const Location at = locate(instance);
    return at.batch->cpgState(at.lane);
}

std::array<Vec4, kMaxLegs> BatchRunner::legWeights(std::size_t instance) const
{
    const Location at = locate(instance);
    return at.batch->legWeights(at.lane);
}

const std::optional<Divergence> &BatchRunner::divergence(std::size_t instance) const
{
    const Location at = locate(instance);
    return at.batch->divergence(at.lane);
}

void BatchRunner::parallelFor(std::size_t count, int threads,
                              const std::function<void(std::size_t)> &task)
{
    std::atomic<std::size_t> nextIndex{0};
    std::exception_ptr failure;
    std::mutex failureMutex;
    const auto worker = [&]() {
        for (;;) {
            const std::size_t i = nextIndex.fetch_add(1);
            if (i >= count)
                return;
            try {
                task(i);
            } catch (...) {
                const std::lock_guard<std::mutex> lock(failureMutex);
                if (!failure)
                    failure = std::current_exception();
                nextIndex = count; // stop handing out work
            }
        }
    };
    const std::size_t helpers =
        std::min<std::size_t>(count, static_cast<std::size_t>(std::max(threads, 1))) -
        (count > 0 ? 1 : 0);
    std::vector<std::thread> pool;
    pool.reserve(helpers);
    for (std::size_t t = 0; t < helpers; ++t)
        pool.emplace_back(worker);
    worker();
    for (std::thread &thread : pool)
        thread.join();
    if (failure)
        std::rethrow_exception(failure);
}

} // namespace gaitlab
