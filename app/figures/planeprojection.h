#pragma once

#include <vector>

#include <QPointF>

#include "constants.h"

// The plane of the two largest principal components of a set of CPG states (the window's
// default limit-cycle projection), for figure panels that project paths themselves.
class PlaneProjection
{
public:
    explicit PlaneProjection(const std::vector<gaitlab::Vec4> &points);

    QPointF project(const gaitlab::Vec4 &point) const;

private:
    gaitlab::Vec4 m_mean{};
    gaitlab::Vec4 m_axes[2]{};
};
