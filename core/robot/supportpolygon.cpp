#include "supportpolygon.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gaitlab {

namespace {

double cross(Point2 o, Point2 a, Point2 b)
{
    return (a.x - o.x) * (b.y - o.y) - (a.y - o.y) * (b.x - o.x);
}

double distanceToSegment(Point2 p, Point2 a, Point2 b)
{
    const double dx = b.x - a.x;
    const double dy = b.y - a.y;
    const double length2 = dx * dx + dy * dy;
    double t = 0.0;
    if (length2 > 0.0)
        t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / length2, 0.0, 1.0);
    const double ex = p.x - (a.x + t * dx);
    const double ey = p.y - (a.y + t * dy);
    return std::sqrt(ex * ex + ey * ey);
}

} // namespace

std::vector<Point2> convexHull(std::vector<Point2> points)
{
    std::sort(points.begin(), points.end(),
              [](Point2 a, Point2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
    points.erase(std::unique(points.begin(), points.end(),
                             [](Point2 a, Point2 b) { return a.x == b.x && a.y == b.y; }),
                 points.end());
    if (points.size() < 3)
        return points;
    std::vector<Point2> hull(2 * points.size());
    std::size_t k = 0;
    for (const Point2 &p : points) { // lower chain
        while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0)
            --k;
        hull[k++] = p;
    }
    const std::size_t lower = k + 1;
    for (std::size_t i = points.size() - 1; i-- > 0;) { // upper chain
        while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
            --k;
        hull[k++] = points[i];
    }
    hull.resize(k - 1); // the last point is the first
    return hull;
}

double stabilityMargin(const std::vector<Point2> &hull, Point2 p)
{
    if (hull.empty())
        return -std::numeric_limits<double>::infinity();
    if (hull.size() == 1)
        return -distanceToSegment(p, hull[0], hull[0]);
    if (hull.size() == 2)
        return -distanceToSegment(p, hull[0], hull[1]);
    bool inside = true;
    double nearest = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < hull.size(); ++i) {
        const Point2 a = hull[i];
        const Point2 b = hull[(i + 1) % hull.size()];
        if (cross(a, b, p) <= 0.0)
            inside = false;
        nearest = std::min(nearest, distanceToSegment(p, a, b));
    }
    return inside ? nearest : -nearest;
}

bool staticallyStable(const std::vector<Point2> &hull, Point2 p)
{
    return hull.size() >= 3 && stabilityMargin(hull, p) > 0.0;
}

} // namespace gaitlab
