#pragma once

#include <vector>

#include <Eigen/Dense>

#include "constants.h"
#include "settings.h"

namespace gaitlab {

// The CPG-specific norm |v|_cpg = sqrt(v' G v) of the SNM (§3.1, Appendix A): an ellipsoid
// whose semi-axes are found by Algorithm 1 on limit-cycle samples, so that points of the
// cycle have norm about one.
class SpecialNorm
{
public:
    // In CPG time units, so the fit sees the same stretch of the cycle at every dt: 20 time
    // units to settle (about 9 periods), then 3000 states spread over 30 (about 13 periods).
    static constexpr double kSettleTime = 20.0;
    static constexpr double kSampleTime = 30.0;
    static constexpr int kSampleCount = 3000;
    static constexpr double kMinimumAxis = 1e-3;

    SpecialNorm();

    // Algorithm 1 on the raw points (erratum E5: not centred). The points are copied.
    static SpecialNorm fromSamples(const std::vector<Vec4> &samples);
    // Runs the CPG from its initial state, lets it settle, and fits the norm to 3000 states.
    // At dt = 0.01 these are 3000 consecutive iterations; at smaller dt every k-th.
    static SpecialNorm fromCpg(const Settings &settings);

    double norm(const Vec4 &v) const;
    const Eigen::Matrix4d &metric() const { return m_metric; }
    const Eigen::Matrix4d &axes() const { return m_axes; }

private:
    Eigen::Matrix4d m_axes;   // B: one semi-axis per column
    Eigen::Matrix4d m_metric; // G = (B^-1)' B^-1
};

} // namespace gaitlab
