#include "planeprojection.h"

#include <Eigen/Dense>

PlaneProjection::PlaneProjection(const std::vector<gaitlab::Vec4> &points)
{
    using namespace gaitlab;
    if (points.empty()) {
        m_axes[0] = {1, 0, 0, 0};
        m_axes[1] = {0, 1, 0, 0};
        return;
    }
    for (const Vec4 &p : points)
        for (int k = 0; k < kCpgDim; ++k)
            m_mean[k] += p[k] / double(points.size());
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
    for (const Vec4 &p : points) {
        Eigen::Vector4d d;
        for (int k = 0; k < kCpgDim; ++k)
            d[k] = p[k] - m_mean[k];
        covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(covariance);
    for (int axis = 0; axis < 2; ++axis) {
        Eigen::Vector4d v = solver.eigenvectors().col(3 - axis);
        // A fixed sign: the component of largest magnitude is positive.
        Eigen::Index largest = 0;
        v.cwiseAbs().maxCoeff(&largest);
        if (v[largest] < 0)
            v = -v;
        for (int k = 0; k < kCpgDim; ++k)
            m_axes[axis][k] = v[k];
    }
}

QPointF PlaneProjection::project(const gaitlab::Vec4 &point) const
{
    double x = 0.0, y = 0.0;
    for (int k = 0; k < gaitlab::kCpgDim; ++k) {
        x += (point[k] - m_mean[k]) * m_axes[0][k];
        y += (point[k] - m_mean[k]) * m_axes[1][k];
    }
    return {x, y};
}
