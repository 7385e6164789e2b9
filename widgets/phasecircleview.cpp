#include "phasecircleview.h"

#include <algorithm>
#include <array>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

#include "circular.h"
#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr double kLegendWidth = 150.0;
constexpr double kTitleHeight = 22.0;
constexpr double kSpacing = 2.0 * PhaseCircleView::kDotRadius + 2.0; // between stacked markers
constexpr double kRing = PhaseCircleView::kDotRadius + 3.0;          // target ring radius
constexpr double kLabelOffset = 2.0 * kSpacing + kRing + 14.0;       // angle labels
constexpr double kOutside = kLabelOffset + 10.0;

QPointF polar(QPointF centre, double radius, double angle)
{
    return centre + QPointF(radius * std::cos(angle), -radius * std::sin(angle));
}

// Radial offsets so that markers at (nearly) the same angle stack outwards instead of
// hiding each other, as the thesis's multi-coloured dots do.
std::array<int, kMaxLegs> stacking(const std::array<double, kMaxLegs> &angles, int count,
                                   double radius, double spacing)
{
    std::array<int, kMaxLegs> level{};
    for (int i = 0; i < count; ++i)
        for (int j = 0; j < i; ++j)
            if (std::abs(circularDifference(wrapTwoPi(angles[i]) - wrapTwoPi(angles[j]))) * radius <
                    spacing &&
                level[j] >= level[i])
                level[i] = level[j] + 1;
    for (int &l : level)
        l = std::min(l, 2); // three rings fit outside the circle; more would leave the view
    return level;
}

} // namespace

PhaseCircleView::PhaseCircleView(QWidget *parent) : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Leg phases: filled dots are the learned phases, rings the targets (SPEC §1) "
                  "aligned to leg 4."));
}

void PhaseCircleView::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(this, previous, simulation, [this] { update(); });
}

QRectF PhaseCircleView::circleArea() const
{
    const bool legendRight = width() - kLegendWidth > 180.0;
    QRectF area(0, kTitleHeight, width() - (legendRight ? kLegendWidth : 0.0),
                height() - kTitleHeight - (legendRight ? 0.0 : 6.0 * 15.0 + 10.0));
    return area;
}

QPointF PhaseCircleView::circleCentre() const
{
    return circleArea().center();
}

double PhaseCircleView::circleRadius() const
{
    const QRectF area = circleArea();
    // Room outside the circle for three stacked markers and the angle labels beyond them.
    return std::max(20.0, 0.5 * std::min(area.width(), area.height()) - kOutside);
}

void PhaseCircleView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), Qt::white);
    painter.setRenderHint(QPainter::Antialiasing);
    if (!m_simulation)
        return;

    const Simulation &sim = *m_simulation;
    const LearnerState &state = sim.state();
    const GaitMeasurement &gait = sim.gait();
    const bool plm = sim.method() == Method::Plm;
    const QPointF centre = circleCentre();
    const double radius = circleRadius();

    // Title.
    QFont titleFont = font();
    titleFont.setBold(true);
    painter.setFont(titleFont);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    painter.drawText(QRectF(6, 2, width() - 12, kTitleHeight), Qt::AlignLeft | Qt::AlignVCenter,
                     plm ? tr("Phase circle: m_i and φ̂") : tr("Phase circle: measured phases"));
    painter.setFont(font());

    // The circle, quarter ticks and labels.
    painter.setPen(QPen(QColor(0x60, 0x60, 0x60), 1.5));
    painter.setBrush(Qt::NoBrush);
    painter.drawEllipse(centre, radius, radius);
    painter.setPen(QPen(QColor(0xdd, 0xdd, 0xdd), 1.0, Qt::DashLine));
    painter.drawLine(polar(centre, radius, 0), polar(centre, radius, kPi));
    painter.drawLine(polar(centre, radius, 0.5 * kPi), polar(centre, radius, 1.5 * kPi));
    painter.setPen(QColor(0x80, 0x80, 0x80));
    const QStringList tickLabels{QStringLiteral("0"), QStringLiteral("π/2"), QStringLiteral("π"),
                                 QStringLiteral("3π/2")};
    for (int q = 0; q < 4; ++q) {
        const QPointF at = polar(centre, radius + kLabelOffset, q * 0.5 * kPi);
        painter.drawText(QRectF(at.x() - 20, at.y() - 8, 40, 16), Qt::AlignCenter, tickLabels[q]);
    }

    // The dots: PLM m_i; SNM the measured phases relative to leg 4 (leg 4 at 0).
    const LegLayout &legs = sim.legs();
    const int count = legs.count();
    const int reference = std::max(0, legs.reference(state.failed));
    std::array<double, kMaxLegs> dots{};
    std::array<double, kMaxLegs> targets{};
    const std::array<double, kMaxLegs> phi = targetPhases(legs, sim.gaitSpec());
    const double anchor = plm ? state.m[reference] : 0.0;
    for (int leg = 0; leg < count; ++leg) {
        dots[leg] = plm ? state.m[leg] : gait.phase[leg];
        targets[leg] = wrapTwoPi(anchor + phi[leg] - phi[reference]);
    }
    const bool haveDots = plm || gait.valid;
    const double spacing = kSpacing;
    const auto dotLevel = stacking(dots, count, radius, spacing);
    const auto targetLevel = stacking(targets, count, radius, spacing);

    // Error arcs from target to dot, just inside the circle.
    if (haveDots) {
        for (int leg = 0; leg < count; ++leg) {
            const double from = targets[leg];
            const double delta = circularDifference(wrapTwoPi(dots[leg]) - from);
            const double r = radius - 2.5 * kDotRadius - 3.0 * leg;
            if (r <= 4.0 || std::abs(delta) < 1e-3)
                continue;
            const QRectF box(centre.x() - r, centre.y() - r, 2 * r, 2 * r);
            painter.setPen(QPen(LegPalette::color(leg), 2.0, Qt::SolidLine, Qt::FlatCap));
            painter.drawArc(box, int(from * 180.0 / kPi * 16.0), int(delta * 180.0 / kPi * 16.0));
        }
    }

    // Target rings.
    for (int leg = 0; leg < count; ++leg) {
        const QPointF at = polar(centre, radius + targetLevel[leg] * spacing, targets[leg]);
        painter.setPen(QPen(LegPalette::color(leg), 2.0));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(at, kRing, kRing);
    }

    // The phi-hat hand (PLM, once phase learning has started).
    if (plm && state.started) {
        const QPointF tip = polar(centre, radius - kDotRadius - 2.0, state.phiHat);
        painter.setPen(QPen(QColor(0x30, 0x30, 0x30), 2.0, Qt::SolidLine, Qt::RoundCap));
        painter.drawLine(centre, tip);
        painter.setBrush(QColor(0x30, 0x30, 0x30));
        painter.drawEllipse(centre, 3.0, 3.0);
        const QPointF label = polar(centre, 0.55 * radius, state.phiHat + 0.25);
        painter.drawText(QRectF(label.x() - 10, label.y() - 8, 20, 16), Qt::AlignCenter,
                         QStringLiteral("φ̂"));
    }

    // Dots.
    if (haveDots) {
        for (int leg = 0; leg < count; ++leg) {
            const QPointF at = polar(centre, radius + dotLevel[leg] * spacing, dots[leg]);
            painter.setPen(QPen(leg == 6 ? QColor(0x60, 0x60, 0x60) : QColor(Qt::white), 1.0));
            painter.setBrush(LegPalette::color(leg));
            drawLegMarker(painter, leg, at, kDotRadius);
        }
        painter.setFont(font());
    } else {
        painter.setPen(QColor(0x90, 0x90, 0x90));
        painter.drawText(QRectF(centre.x() - radius, centre.y() - 10, 2 * radius, 20),
                         Qt::AlignCenter, tr("no oscillation to measure"));
    }

    // Legend with the per-leg gait error.
    const bool legendRight = width() - kLegendWidth > 180.0;
    QPointF origin = legendRight ? QPointF(width() - kLegendWidth + 4, kTitleHeight + 10)
                                 : QPointF(10, circleArea().bottom() + 4);
    const double line = 15.0;
    painter.setFont(font());
    for (int leg = 0; leg < count; ++leg) {
        const QPointF at = origin + QPointF(0, leg * line);
        painter.setPen(Qt::NoPen);
        painter.setBrush(LegPalette::color(leg));
        drawLegMarker(painter, leg, at + QPointF(5, 7), 4.5);
        painter.setPen(QColor(0x33, 0x33, 0x33));
        const QString error = gait.valid
                                  ? QStringLiteral("%1%2 rad")
                                        .arg(gait.error[leg] >= 0 ? QStringLiteral("+") : QString())
                                        .arg(gait.error[leg], 0, 'f', 3)
                                  : QStringLiteral("–");
        painter.drawText(QRectF(at.x() + 14, at.y(), kLegendWidth - 18, line),
                         Qt::AlignLeft | Qt::AlignVCenter,
                         QStringLiteral("%1  %2").arg(LegPalette::shortLabel(legs, leg), error));
    }
    const QPointF summary = origin + QPointF(0, count * line + 6);
    if (gait.valid && legendRight) {
        const QString verdict = gait.correct    ? tr("correct")
                                : gait.mirrored ? tr("mirrored")
                                                : tr("not yet");
        painter.setPen(gait.correct    ? QColor(0x2c, 0xa0, 0x2c)
                       : gait.mirrored ? QColor(0xcc, 0x88, 0x00)
                                       : QColor(0xa0, 0x30, 0x30));
        painter.drawText(QRectF(summary.x(), summary.y(), kLegendWidth - 8, line),
                         Qt::AlignLeft | Qt::AlignVCenter,
                         tr("max %1 rad, %2").arg(gait.gaitError, 0, 'f', 3).arg(verdict));
    }
    painter.setPen(QColor(0x80, 0x80, 0x80));
    painter.setBrush(Qt::NoBrush);
    if (legendRight) {
        const QPointF key = summary + QPointF(0, 2 * line);
        painter.setPen(QPen(QColor(0x80, 0x80, 0x80), 1.5));
        painter.drawEllipse(key + QPointF(5, 7), 5.0, 5.0);
        painter.drawText(QRectF(key.x() + 14, key.y(), kLegendWidth - 18, line),
                         Qt::AlignLeft | Qt::AlignVCenter, tr("target"));
        painter.setPen(Qt::NoPen);
        painter.setBrush(QColor(0x80, 0x80, 0x80));
        painter.drawEllipse(key + QPointF(5, 7 + line), 4.5, 4.5);
        painter.setPen(QColor(0x80, 0x80, 0x80));
        painter.drawText(QRectF(key.x() + 14, key.y() + line, kLegendWidth - 18, line),
                         Qt::AlignLeft | Qt::AlignVCenter, plm ? tr("m_i") : tr("measured"));
    }
}

void PhaseCircleView::drawLegMarker(QPainter &painter, int leg, QPointF at, double radius)
{
    // The side's shape as well as the colour (LegPalette::markerShape): left legs are
    // circles, right legs diamonds.
    if (LegPalette::markerShape(leg) == QScatterSeries::MarkerShapeCircle) {
        painter.drawEllipse(at, radius, radius);
        return;
    }
    const double r = radius * 1.2;
    painter.drawPolygon(QPolygonF{at + QPointF(0, -r), at + QPointF(r, 0), at + QPointF(0, r),
                                  at + QPointF(-r, 0)});
}
