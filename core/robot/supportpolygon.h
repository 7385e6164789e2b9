#pragma once

#include <vector>

#include "hexapoddraw.h"

namespace gaitlab {

// The convex hull of points, counter-clockwise, without collinear or repeated points
// (Andrew's monotone chain). 0, 1 or 2 points come back for degenerate input.
std::vector<Point2> convexHull(std::vector<Point2> points);

// Static stability margin of p against a support polygon given as convexHull() returns it
// (SPEC §8): the signed distance of p to the polygon's boundary, positive inside, negative
// outside. A degenerate polygon (a segment or a point) gives minus the distance to it, so
// never a positive margin; an empty one gives -infinity.
double stabilityMargin(const std::vector<Point2> &hull, Point2 p);

// Statically stable: a proper polygon (3 or more corners) with p strictly inside.
bool staticallyStable(const std::vector<Point2> &hull, Point2 p);

} // namespace gaitlab
