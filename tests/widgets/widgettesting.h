#pragma once

#include <cmath>
#include <cstdlib>

#include <QColor>
#include <QImage>
#include <QPoint>
#include <QString>
#include <QWidget>

#include "learnerstate.h"
#include "simulation.h"

// Helpers shared by the widget tests: colour comparison with a tolerance for antialiasing,
// and a state placed at known values.
namespace widgettesting {

inline bool near(const QColor &a, const QColor &b, int tolerance = 24)
{
    return std::abs(a.red() - b.red()) <= tolerance &&
           std::abs(a.green() - b.green()) <= tolerance &&
           std::abs(a.blue() - b.blue()) <= tolerance;
}

inline QString describe(const QColor &c)
{
    return c.name();
}

// The pixel at a widget position of a grab (device pixel ratio 1 offscreen).
inline QColor pixel(const QImage &image, QPointF at)
{
    return image.pixelColor(QPoint(int(std::lround(at.x())), int(std::lround(at.y()))));
}

// Like the learner's own state, with the phase weights m_i replaced (PLM).
inline QString placePhases(Simulation &simulation, const std::array<double, gaitlab::kMaxLegs> &m)
{
    gaitlab::LearnerState state = simulation.state();
    state.m = m;
    return simulation.configure(simulation.method(), simulation.dphi(), simulation.seed(),
                                simulation.settings(), state);
}

} // namespace widgettesting

namespace widgettesting {

// Whether some pixel within radius pixels of at carries the colour.
inline bool colourAround(const QImage &image, QPointF at, const QColor &color, int radius = 1,
                         int tolerance = 24)
{
    for (int dx = -radius; dx <= radius; ++dx)
        for (int dy = -radius; dy <= radius; ++dy) {
            const QPoint p(int(std::lround(at.x())) + dx, int(std::lround(at.y())) + dy);
            if (image.rect().contains(p) && near(image.pixelColor(p), color, tolerance))
                return true;
        }
    return false;
}

} // namespace widgettesting
