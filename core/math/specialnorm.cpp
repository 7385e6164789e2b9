#include "specialnorm.h"

#include <algorithm>
#include <cmath>

#include "matsuoka.h"

namespace gaitlab {

SpecialNorm::SpecialNorm()
    : m_axes(Eigen::Matrix4d::Identity()), m_metric(Eigen::Matrix4d::Identity())
{}

SpecialNorm SpecialNorm::fromSamples(const std::vector<Vec4> &samples)
{
    Eigen::Matrix<double, kCpgDim, Eigen::Dynamic> points(kCpgDim, samples.size());
    for (std::size_t j = 0; j < samples.size(); ++j)
        points.col(static_cast<Eigen::Index>(j)) =
            Eigen::Map<const Eigen::Vector4d>(samples[j].data());

    SpecialNorm result;
    for (int k = 0; k < kCpgDim; ++k) {
        Eigen::Vector4d axis = Eigen::Vector4d::Zero();
        if (points.cols() > 0) {
            Eigen::Index best = 0;
            points.colwise().squaredNorm().maxCoeff(&best);
            axis = points.col(best);
        }
        if (axis.norm() < kMinimumAxis) {
            // A flat cycle: take the coordinate direction least covered by the axes so far.
            Eigen::Matrix4d rejected = Eigen::Matrix4d::Identity();
            for (int prior = 0; prior < k; ++prior) {
                const Eigen::Vector4d b = result.m_axes.col(prior).normalized();
                rejected -= b * (b.transpose() * rejected);
            }
            Eigen::Index best = 0;
            rejected.colwise().norm().maxCoeff(&best);
            axis = rejected.col(best).normalized() * kMinimumAxis;
        }
        result.m_axes.col(k) = axis;
        // Reject every point by the axis: project onto the subspace perpendicular to it.
        const Eigen::Vector4d unit = axis / axis.squaredNorm();
        points -= axis * (unit.transpose() * points);
    }
    const Eigen::Matrix4d inverse = result.m_axes.inverse();
    result.m_metric = inverse.transpose() * inverse;
    return result;
}

SpecialNorm SpecialNorm::fromCpg(const Settings &settings)
{
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    const auto settle = static_cast<long>(std::ceil(kSettleTime / settings.dt - 1e-9));
    const long stride = std::max(1L, std::lround(kSampleTime / (kSampleCount * settings.dt)));
    Vec4 y = kMatsuokaInitialState;
    for (long i = 0; i < settle; ++i)
        y = matsuokaStep(y, cpg, settings.dt);
    std::vector<Vec4> samples;
    samples.reserve(kSampleCount);
    for (int i = 0; i < kSampleCount; ++i) {
        samples.push_back(y);
        for (long k = 0; k < stride; ++k)
            y = matsuokaStep(y, cpg, settings.dt);
    }
    return fromSamples(samples);
}

double SpecialNorm::norm(const Vec4 &v) const
{
    const Eigen::Map<const Eigen::Vector4d> x(v.data());
    return std::sqrt(x.dot(m_metric * x));
}

} // namespace gaitlab
