#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "learnerbatch.h"

namespace gaitlab {

// N independent instances of one method, split into T contiguous blocks that are each a
// LearnerBatch of their own and are stepped by their own std::thread. Instance i draws its
// numbers from seeds[i] alone and no instance reads another's state, so the numbers do not
// depend on T: threads only change which core computes a block.
class BatchRunner
{
public:
    BatchRunner(Method method, const Settings &settings, const LegLayout &legs,
                const GaitSpec &gait, const std::vector<std::uint64_t> &seeds, int threads);
    BatchRunner(Method method, const Settings &settings, double dphi,
                const std::vector<std::uint64_t> &seeds, int threads)
        : BatchRunner(method, settings, LegLayout::hexapod(), GaitSpec{dphi, kPi}, seeds, threads)
    {}

    std::size_t size() const { return m_size; }
    int threads() const { return static_cast<int>(m_blocks.size()); }

    // Steps every instance `iterations` times; returns when all blocks are done.
    void run(std::int64_t iterations);

    LearnerState instanceState(std::size_t instance) const;
    Vec4 cpgState(std::size_t instance) const;
    std::array<Vec4, kMaxLegs> legWeights(std::size_t instance) const;
    const std::optional<Divergence> &divergence(std::size_t instance) const;

    // Calls task(i) once for every i in [0, count) on up to `threads` threads (the calling
    // thread is one of them), handing out indices in increasing order; returns when all are
    // done. The first exception a task throws is rethrown here.
    static void parallelFor(std::size_t count, int threads,
                            const std::function<void(std::size_t)> &task);

private:
    struct Location
    {
        const LearnerBatch *batch;
        std::size_t lane;
    };
    Location locate(std::size_t instance) const;

    std::size_t m_size = 0;
    std::vector<std::unique_ptr<LearnerBatch>> m_blocks;
    std::vector<std::size_t> m_blockStart; // first instance of each block
};

} // namespace gaitlab
