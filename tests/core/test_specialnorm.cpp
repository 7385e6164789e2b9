#include <gtest/gtest.h>

#include <cmath>

#include "matsuoka.h"
#include "specialnorm.h"

using namespace gaitlab;

namespace {

std::vector<Vec4> ellipse(const Vec4 &centre, double a, double b, int count)
{
    std::vector<Vec4> points;
    for (int i = 0; i < count; ++i) {
        const double t = kTwoPi * i / count;
        points.push_back(
            {centre[0] + a * std::cos(t), centre[1] + b * std::sin(t), centre[2], centre[3]});
    }
    return points;
}

} // namespace

TEST(SpecialNorm, AxesOfAnEllipseAtTheOriginGiveNormOneOnIt)
{
    // Thin in the third and fourth coordinates so the guard is exercised too.
    const SpecialNorm norm = SpecialNorm::fromSamples(ellipse({0, 0, 0, 0}, 2.0, 0.5, 720));
    EXPECT_NEAR(std::fabs(norm.axes()(0, 0)), 2.0, 1e-9);
    EXPECT_NEAR(std::fabs(norm.axes()(1, 1)), 0.5, 1e-4);
    EXPECT_NEAR(norm.norm({2.0, 0.0, 0.0, 0.0}), 1.0, 1e-9);
    EXPECT_NEAR(norm.norm({0.0, 0.5, 0.0, 0.0}), 1.0, 1e-4);
    EXPECT_NEAR(norm.norm({std::sqrt(2.0), 0.5 / std::sqrt(2.0), 0.0, 0.0}), 1.0, 1e-3);
}

TEST(SpecialNorm, DegenerateAxesAreGuardedSoTheMetricStaysFinite)
{
    const SpecialNorm norm = SpecialNorm::fromSamples(ellipse({0, 0, 0, 0}, 1.0, 1.0, 360));
    EXPECT_TRUE(norm.metric().allFinite());
    EXPECT_NEAR(std::fabs(norm.axes().col(2).norm()), SpecialNorm::kMinimumAxis, 1e-12);
    EXPECT_NEAR(std::fabs(norm.axes().col(3).norm()), SpecialNorm::kMinimumAxis, 1e-12);
    EXPECT_GT(std::fabs(norm.axes().determinant()), 0.0);
    // A step out of the cycle's plane is long in this norm.
    EXPECT_NEAR(norm.norm({0.0, 0.0, 1e-3, 0.0}), 1.0, 1e-6);
}

// E5: Algorithm 1 runs on the raw points. For a circle around (1, 0, 0, 0) the first axis is
// the point farthest from the origin, (2, 0, 0, 0), not a radius of the circle.
TEST(SpecialNorm, RunsOnRawPointsNotCentred)
{
    const SpecialNorm norm = SpecialNorm::fromSamples(ellipse({1.0, 0, 0, 0}, 1.0, 1.0, 720));
    EXPECT_NEAR(norm.axes()(0, 0), 2.0, 1e-9);
    EXPECT_NEAR(norm.axes()(1, 0), 0.0, 1e-9);
}

TEST(SpecialNorm, MatsuokaCycleHasNormNearOne)
{
    const Settings settings;
    const SpecialNorm norm = SpecialNorm::fromCpg(settings);
    EXPECT_TRUE(norm.metric().allFinite());
    // G is symmetric positive definite.
    EXPECT_NEAR((norm.metric() - norm.metric().transpose()).norm(), 0.0, 1e-9);
    // A Cholesky factor exists only for a positive definite matrix (and is far cheaper to
    // compile than the general eigensolver, which took this file half a minute).
    EXPECT_EQ(Eigen::LLT<Eigen::Matrix4d>(norm.metric()).info(), Eigen::Success);
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    Vec4 y = kMatsuokaInitialState;
    for (int i = 0; i < 3000; ++i)
        y = matsuokaStep(y, cpg, settings.dt);
    double minNorm = 1e9, maxNorm = 0.0;
    for (int i = 0; i < 222; ++i) {
        y = matsuokaStep(y, cpg, settings.dt);
        minNorm = std::min(minNorm, norm.norm(y));
        maxNorm = std::max(maxNorm, norm.norm(y));
    }
    // Algorithm 1 approximates a wrapper, not the minimal one: the cycle lies near the unit
    // sphere of the norm, and its farthest point (the first semi-axis) is exactly on it.
    const Eigen::Vector4d first = norm.axes().col(0);
    EXPECT_NEAR(norm.norm({first[0], first[1], first[2], first[3]}), 1.0, 1e-12);
    EXPECT_GT(minNorm, 0.5);
    EXPECT_LT(maxNorm, 1.5);
}

// The fit sees the same stretch of cycle whatever dt is: at the smallest validated step the
// cycle still lies near the norm's unit sphere.
TEST(SpecialNorm, FitDoesNotDependOnTheStepSize)
{
    for (double dt : {0.02, 0.01, 1e-3, 1e-4}) {
        Settings settings;
        settings.dt = dt;
        const SpecialNorm norm = SpecialNorm::fromCpg(settings);
        const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
        Vec4 y = kMatsuokaInitialState;
        const int settle = static_cast<int>(30.0 / dt);
        for (int i = 0; i < settle; ++i)
            y = matsuokaStep(y, cpg, dt);
        double lo = 1e9, hi = 0.0;
        for (int i = 0; i < static_cast<int>(2.3 / dt); ++i) {
            y = matsuokaStep(y, cpg, dt);
            lo = std::min(lo, norm.norm(y));
            hi = std::max(hi, norm.norm(y));
        }
        EXPECT_GT(lo, 0.5) << "dt " << dt;
        EXPECT_LT(hi, 1.5) << "dt " << dt;
    }
}
