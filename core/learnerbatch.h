#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "lanebuffer.h"
#include "learnerstate.h"
#include "settings.h"

namespace gaitlab {

class SeededRandom;

// N independent CPG + learner instances stepped together (structure of arrays). The single
// learner the GUI shows is a batch of one, so there is one implementation of the equations.
// Settings and dphi are shared by all instances and may change between steps without a reset.
class LearnerBatch
{
public:
    // Lanes are stepped in blocks of this many, every kernel in turn, so that a block's
    // state stays in L1 for any N. A multiple of the alignment keeps vector loads aligned.
    static constexpr std::size_t kBlockLanes = 64;

    virtual ~LearnerBatch() = default;

    static std::unique_ptr<LearnerBatch> create(Method method, std::size_t instances,
                                                const Settings &settings, double dphi);

    Method method() const { return m_method; }
    std::size_t size() const { return m_lanes.lanes(); }
    std::int64_t iteration() const { return m_iteration; }
    double time() const { return static_cast<double>(m_iteration) * m_settings.dt; }
    const Settings &settings() const { return m_settings; }
    double dphi() const { return m_dphi; }

    // The caller validates (validate(), validateDphi()); the batch trusts its input.
    void setSettings(const Settings &settings);
    void setDphi(double dphi);

    // Re-initialises every instance; instance i draws its random numbers from seeds[i] alone.
    void reset(const std::vector<std::uint64_t> &seeds);

    // One iteration of every instance that has not diverged.
    void step();
    void run(std::int64_t iterations);

    LearnerState instanceState(std::size_t lane) const;
    // Restores a state captured by instanceState(); the batch clock takes its iteration.
    void setInstanceState(std::size_t lane, const LearnerState &state);

    Vec4 cpgState(std::size_t lane) const;
    std::array<Vec4, kLegCount> legWeights(std::size_t lane) const;
    void perturbCpg(std::size_t lane, const Vec4 &kick);

    const std::optional<Divergence> &divergence(std::size_t lane) const
    {
        return m_divergence[lane];
    }
    bool anyDiverged() const { return m_divergedCount > 0; }

protected:
    // Components shared by both methods; each subclass appends its own after them.
    static constexpr int kY = 0;
    static constexpr int kW = kY + kCpgDim;
    static constexpr int kSharedComponents = kW + kLegCount * kCpgDim;
    static constexpr int wComponent(int leg, int dim) { return kW + leg * kCpgDim + dim; }

    LearnerBatch(Method method, int components, std::size_t instances, const Settings &settings,
                 double dphi);

    // Reads every component of lanes [begin, end) of m_lanes.cur() and writes every
    // component of those lanes of next().
    virtual void computeNext(std::size_t begin, std::size_t end) = 0;
    // The CPG part of computeNext(), the same for both methods: y of lanes [begin, end).
    void stepCpg(std::size_t begin, std::size_t end);
    virtual void initialiseLane(std::size_t lane, SeededRandom &random) = 0;
    virtual void gatherLane(std::size_t lane, LearnerState &state) const = 0;
    virtual void scatterLane(std::size_t lane, const LearnerState &state) = 0;
    virtual const char *componentName(int component) const = 0;
    virtual void parametersChanged() {}

    LaneBuffer m_lanes;
    Settings m_settings;
    double m_dphi = 0.0;
    std::int64_t m_iteration = 0;

private:
    void checkFinite(std::size_t begin, std::size_t end);

    Method m_method;
    std::vector<std::optional<Divergence>> m_divergence;
    std::size_t m_divergedCount = 0;
};

} // namespace gaitlab
