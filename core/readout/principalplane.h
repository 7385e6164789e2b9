#pragma once

#include <array>
#include <cstddef>
#include <vector>

#include "constants.h"

namespace gaitlab {

// The plane of the two largest principal components of a set of CPG states: the window's
// limit-cycle projection and the figures' use it, so that both show the cycle the same way.
struct PrincipalPlane
{
    Vec4 mean{};
    // Unit vectors, largest variance first; each with its largest component positive, so
    // that the picture does not flip between updates. With no points: the y1, y2 plane.
    std::array<Vec4, 2> axes{Vec4{1, 0, 0, 0}, Vec4{0, 1, 0, 0}};

    static PrincipalPlane of(const std::vector<Vec4> &points);

    // Coordinates of a point in the plane, relative to the mean.
    std::array<double, 2> project(const Vec4 &point) const;
};

} // namespace gaitlab
