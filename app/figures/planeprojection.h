#pragma once

#include <vector>

#include <QPointF>

#include "principalplane.h"

// The principal plane of a set of CPG states (the window's default limit-cycle projection)
// as chart coordinates, for figure panels that project paths themselves.
class PlaneProjection
{
public:
    explicit PlaneProjection(const std::vector<gaitlab::Vec4> &points)
        : m_plane(gaitlab::PrincipalPlane::of(points))
    {}

    QPointF project(const gaitlab::Vec4 &point) const
    {
        const auto xy = m_plane.project(point);
        return {xy[0], xy[1]};
    }

private:
    gaitlab::PrincipalPlane m_plane;
};
