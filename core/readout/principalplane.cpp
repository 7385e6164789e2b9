#include "principalplane.h"

#include <Eigen/Dense>

namespace gaitlab {

PrincipalPlane PrincipalPlane::of(const std::vector<Vec4> &points)
{
    PrincipalPlane plane;
    if (points.empty())
        return plane;
    for (const Vec4 &p : points)
        for (int k = 0; k < kCpgDim; ++k)
            plane.mean[k] += p[k] / double(points.size());
    Eigen::Matrix4d covariance = Eigen::Matrix4d::Zero();
    for (const Vec4 &p : points) {
        Eigen::Vector4d d;
        for (int k = 0; k < kCpgDim; ++k)
            d[k] = p[k] - plane.mean[k];
        covariance += d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix4d> solver(covariance);
    for (int axis = 0; axis < 2; ++axis) {
        Eigen::Vector4d v = solver.eigenvectors().col(3 - axis); // ascending eigenvalues
        Eigen::Index largest = 0;
        v.cwiseAbs().maxCoeff(&largest);
        if (v[largest] < 0)
            v = -v;
        for (int k = 0; k < kCpgDim; ++k)
            plane.axes[axis][k] = v[k];
    }
    return plane;
}

std::array<double, 2> PrincipalPlane::project(const Vec4 &point) const
{
    double x = 0.0, y = 0.0;
    for (int k = 0; k < kCpgDim; ++k) {
        x += (point[k] - mean[k]) * axes[0][k];
        y += (point[k] - mean[k]) * axes[1][k];
    }
    return {x, y};
}

} // namespace gaitlab
