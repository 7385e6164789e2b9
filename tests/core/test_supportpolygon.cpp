#include <gtest/gtest.h>

#include <cmath>

#include "supportpolygon.h"

using namespace gaitlab;

TEST(SupportPolygon, HullDropsInteriorAndCollinearPointsCounterClockwise)
{
    const std::vector<Point2> hull =
        convexHull({{0, 0}, {2, 0}, {1, 0}, {2, 2}, {0, 2}, {1, 1}, {0, 1}, {2, 2}});
    ASSERT_EQ(hull.size(), 4u);
    double area2 = 0.0;
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Point2 a = hull[i], b = hull[(i + 1) % hull.size()];
        area2 += a.x * b.y - a.y * b.x;
    }
    EXPECT_DOUBLE_EQ(area2, 8.0); // positive: counter-clockwise, area 4
}

TEST(SupportPolygon, MarginIsSignedDistanceToTheBoundary)
{
    const std::vector<Point2> square = convexHull({{0, 0}, {4, 0}, {4, 2}, {0, 2}});
    EXPECT_DOUBLE_EQ(stabilityMargin(square, {1, 1}), 1.0);
    EXPECT_DOUBLE_EQ(stabilityMargin(square, {3.5, 1}), 0.5);
    EXPECT_DOUBLE_EQ(stabilityMargin(square, {6, 1}), -2.0);
    EXPECT_DOUBLE_EQ(stabilityMargin(square, {7, 6}), -5.0); // corner: 3-4-5
    EXPECT_TRUE(staticallyStable(square, {1, 1}));
    EXPECT_FALSE(staticallyStable(square, {6, 1}));
    EXPECT_FALSE(staticallyStable(square, {4, 1})); // on the edge
}

TEST(SupportPolygon, DegeneratePolygonsAreNeverStable)
{
    const std::vector<Point2> segment = convexHull({{0, 0}, {2, 0}, {1, 0}});
    ASSERT_EQ(segment.size(), 2u);
    EXPECT_DOUBLE_EQ(stabilityMargin(segment, {1, 3}), -3.0);
    EXPECT_DOUBLE_EQ(stabilityMargin(segment, {1, 0}), -0.0);
    EXPECT_FALSE(staticallyStable(segment, {1, 0}));
    const std::vector<Point2> point = convexHull({{1, 1}, {1, 1}});
    ASSERT_EQ(point.size(), 1u);
    EXPECT_DOUBLE_EQ(stabilityMargin(point, {4, 5}), -5.0);
    EXPECT_TRUE(std::isinf(stabilityMargin({}, {0, 0})));
    EXPECT_FALSE(staticallyStable({}, {0, 0}));
}
