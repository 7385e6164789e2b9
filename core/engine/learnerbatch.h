#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <vector>

#include "gaitspec.h"
#include "lanebuffer.h"
#include "learnerstate.h"
#include "leglayout.h"
#include "settings.h"

namespace gaitlab {

class SeededRandom;

// N independent CPG + learner instances stepped together (structure of arrays). The single
// learner the GUI shows is a batch of one, so there is one implementation of the equations.
// The body, the gait, the failed legs and the settings are shared by all instances; all but
// the body may change between steps without a reset.
class LearnerBatch
{
public:
    // Lanes are stepped in blocks of this many, every kernel in turn, so that a block's
    // state stays in L1 for any N. A multiple of the alignment keeps vector loads aligned.
    static constexpr std::size_t kBlockLanes = LaneBuffer::kBlockLanes;

    virtual ~LearnerBatch() = default;

    static std::unique_ptr<LearnerBatch> create(Method method, std::size_t instances,
                                                const Settings &settings, const LegLayout &legs,
                                                const GaitSpec &gait);
    // Six legs, theta = pi: the thesis.
    static std::unique_ptr<LearnerBatch> create(Method method, std::size_t instances,
                                                const Settings &settings, double dphi)
    {
        return create(method, instances, settings, LegLayout::hexapod(), GaitSpec{dphi, kPi});
    }

    Method method() const { return m_method; }
    std::size_t size() const { return m_lanes.lanes(); }
    std::int64_t iteration() const { return m_iteration; }
    double time() const { return static_cast<double>(m_iteration) * m_settings.dt; }
    const Settings &settings() const { return m_settings; }
    const LegLayout &legs() const { return m_legs; }
    const GaitSpec &gait() const { return m_gait; }
    double dphi() const { return m_gait.dphi; }
    const LegMask &failedLegs() const { return m_failed; }

    // The caller validates (validate(), validateDphi(), validateTheta()); the batch trusts
    // its input.
    void setSettings(const Settings &settings);
    void setGait(const GaitSpec &gait);
    void setDphi(double dphi) { setGait({dphi, m_gait.theta}); }
    // A failed leg's neuron falls silent (pulse 0), its weights freeze and it leaves the
    // coupling (SPEC §12); restoring it lets it learn again from where it was frozen. At
    // least one leg must stay.
    void setFailedLegs(const LegMask &failed);

    // Re-initialises every instance; instance i draws its random numbers from seeds[i] alone.
    void reset(const std::vector<std::uint64_t> &seeds);

    // One iteration of every instance that has not diverged.
    void step();
    void run(std::int64_t iterations);

    LearnerState instanceState(std::size_t lane) const;
    // Restores a state captured by instanceState(); the batch clock takes its iteration.
    void setInstanceState(std::size_t lane, const LearnerState &state);

    Vec4 cpgState(std::size_t lane) const;
    std::array<Vec4, kMaxLegs> legWeights(std::size_t lane) const;
    void perturbCpg(std::size_t lane, const Vec4 &kick);

    const std::optional<Divergence> &divergence(std::size_t lane) const
    {
        return m_divergence[lane];
    }
    bool anyDiverged() const { return m_divergedCount > 0; }

    // Lane components shared by both methods, y then the w_i; each appends its own after them.
    static constexpr int kY = 0;
    static constexpr int kW = kY + kCpgDim;
    static constexpr int wComponent(int leg, int dim) { return kW + leg * kCpgDim + dim; }
    static constexpr int sharedComponents(int legCount) { return kW + legCount * kCpgDim; }
    static int sharedComponents(const LegLayout &legs) { return sharedComponents(legs.count()); }

protected:
    LearnerBatch(Method method, int components, std::size_t instances, const Settings &settings,
                 const LegLayout &legs, const GaitSpec &gait);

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
    LegLayout m_legs;
    GaitSpec m_gait;
    LegMask m_failed;
    std::int64_t m_iteration = 0;

private:
    void checkFinite(std::size_t begin, std::size_t end);

    Method m_method;
    std::vector<std::optional<Divergence>> m_divergence;
    std::size_t m_divergedCount = 0;
};

} // namespace gaitlab
