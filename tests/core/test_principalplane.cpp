#include <gtest/gtest.h>

#include <cmath>

#include "principalplane.h"

using namespace gaitlab;

namespace {

// An ellipse with semi-axes 3 (along u) and 1 (along v) around `centre`, in the plane of two
// orthonormal 4-vectors u and v that are not coordinate axes.
std::vector<Vec4> tiltedEllipse(const Vec4 &centre, const Vec4 &u, const Vec4 &v)
{
    std::vector<Vec4> points;
    for (int i = 0; i < 360; ++i) {
        const double t = kTwoPi * i / 360;
        Vec4 p;
        for (int k = 0; k < kCpgDim; ++k)
            p[k] = centre[k] + 3.0 * std::cos(t) * u[k] + std::sin(t) * v[k];
        points.push_back(p);
    }
    return points;
}

double dot(const Vec4 &a, const Vec4 &b)
{
    double s = 0.0;
    for (int k = 0; k < kCpgDim; ++k)
        s += a[k] * b[k];
    return s;
}

} // namespace

TEST(PrincipalPlane, FindsThePlaneOfAnEllipseLargestAxisFirst)
{
    const double h = 0.5;
    const Vec4 u{h, h, h, h};   // unit
    const Vec4 v{h, -h, h, -h}; // unit, orthogonal to u
    const Vec4 centre{0.2, -0.1, 0.4, 0.3};
    const PrincipalPlane plane = PrincipalPlane::of(tiltedEllipse(centre, u, v));
    for (int k = 0; k < kCpgDim; ++k)
        EXPECT_NEAR(plane.mean[k], centre[k], 1e-12);
    // Up to sign the axes are u and v, in that order (the sign rule has its own test).
    EXPECT_NEAR(std::fabs(dot(plane.axes[0], u)), 1.0, 1e-9);
    EXPECT_NEAR(std::fabs(dot(plane.axes[1], v)), 1.0, 1e-9);
    EXPECT_NEAR(dot(plane.axes[0], plane.axes[1]), 0.0, 1e-9);
    // A point 3 along u and 1 along v from the centre projects to (+-3, +-1).
    Vec4 p;
    for (int k = 0; k < kCpgDim; ++k)
        p[k] = centre[k] + 3.0 * u[k] + v[k];
    const auto xy = plane.project(p);
    EXPECT_NEAR(std::fabs(xy[0]), 3.0, 1e-9);
    EXPECT_NEAR(std::fabs(xy[1]), 1.0, 1e-9);
    EXPECT_NEAR(plane.project(centre)[0], 0.0, 1e-12);
}

TEST(PrincipalPlane, EachAxisHasItsLargestComponentPositive)
{
    const Vec4 u{0.0, -0.8, 0.6, 0.0};
    const Vec4 v{0.0, 0.6, 0.8, 0.0};
    const PrincipalPlane plane = PrincipalPlane::of(tiltedEllipse({}, u, v));
    for (const Vec4 &axis : plane.axes) {
        int largest = 0;
        for (int k = 1; k < kCpgDim; ++k)
            if (std::fabs(axis[k]) > std::fabs(axis[largest]))
                largest = k;
        EXPECT_GT(axis[largest], 0.0);
    }
    EXPECT_NEAR(plane.axes[0][1], 0.8, 1e-9); // -u: its largest component, -0.8, made positive
}

TEST(PrincipalPlane, NoPointsGiveTheFirstTwoCoordinates)
{
    const PrincipalPlane plane = PrincipalPlane::of({});
    const auto xy = plane.project({0.25, -0.5, 7.0, 9.0});
    EXPECT_EQ(xy[0], 0.25);
    EXPECT_EQ(xy[1], -0.5);
}
