#pragma once

#include <array>
#include <vector>

#include "gaitreadout.h"
#include "learnerstate.h"
#include "settings.h"

namespace gaitlab {

// measureGait() (SPEC §7) split in two so that a sweep can afford it every K iterations: the
// frozen-weight CPG period and trajectory depend only on the CPG state y, so they are computed
// once per distinct y (with no CPG noise every instance of a batch has the same y), and the
// pulses of each instance's weights are then evaluated over that stored trajectory in a loop
// that vectorises. The operations are those of measureGait(), so the result is identical.
class GaitProbe
{
public:
    GaitProbe() = default;
    GaitProbe(const Vec4 &y, const Settings &settings);

    const Vec4 &cpgState() const { return m_y; }
    // True when y is bit for bit the state this probe was built for.
    bool isFor(const Vec4 &y) const;

    GaitMeasurement measure(const std::array<Vec4, kMaxLegs> &w, const LegLayout &legs,
                            const GaitSpec &gait, const LegMask &failed = {}) const;
    // The gaits of n sets of weights at once: w[leg][k][i] is component k of leg's weight of
    // set i (legs [0, legs.count())). Writes gaits[0, n).
    void measure(const double *const w[kMaxLegs][kCpgDim], std::size_t n, const LegLayout &legs,
                 const GaitSpec &gait, const LegMask &failed, GaitMeasurement *gaits) const;

private:
    Vec4 m_y{};
    double m_dt = 0.0;
    double m_epsOut = 0.0;
    double m_period = 0.0;
    // The CPG states of one period, structure of arrays: component k of step i at [k][i].
    std::array<std::vector<double>, kCpgDim> m_trajectory;
};

} // namespace gaitlab
