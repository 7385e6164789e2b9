#include "gaitplanepicker.h"

#include <QMouseEvent>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <string>

#include "simulation.h"
#include "sweepheatmap.h"

using namespace gaitlab;

namespace {

constexpr double kLeft = 44.0;
constexpr double kTop = 22.0;
constexpr double kRight = 10.0;
constexpr double kBottom = 30.0;
constexpr double kMarkerRadius = 5.5;
constexpr double kMinDphi = 0.05; // the plane starts just right of 0: dphi is in (0, pi]

} // namespace

GaitPlanePicker::GaitPlanePicker(QWidget *parent) : QWidget(parent)
{
    setMouseTracking(true);
    setToolTip(
        tr("Gait plane: Δφ across (offset between neighbouring legs), θ up (left side's "
           "offset from its right twin). Click a named gait or anywhere, or drag the point."));
    m_named = namedGaits(legs());
}

void GaitPlanePicker::setSimulation(Simulation *simulation)
{
    if (m_simulation)
        disconnect(m_simulation, nullptr, this, nullptr);
    m_simulation = simulation;
    if (simulation) {
        connect(simulation, &Simulation::bodyChanged, this, [this] {
            m_named = namedGaits(legs());
            update();
        });
        connect(simulation, &Simulation::configurationChanged, this, [this] { update(); });
    }
    m_named = namedGaits(legs());
    update();
}

void GaitPlanePicker::setSweep(const std::vector<SweepSummary> &summaries)
{
    m_sweep = summaries;
    update();
}

LegLayout GaitPlanePicker::legs() const
{
    return m_simulation ? m_simulation->legs() : LegLayout::hexapod();
}

GaitSpec GaitPlanePicker::current() const
{
    if (m_dragging)
        return m_dragged;
    return m_simulation ? m_simulation->requestedGait() : GaitSpec{};
}

QRectF GaitPlanePicker::plotRect() const
{
    return QRectF(kLeft, kTop, std::max(10.0, width() - kLeft - kRight),
                  std::max(10.0, height() - kTop - kBottom));
}

QPointF GaitPlanePicker::pointFor(const GaitSpec &gait) const
{
    const QRectF plot = plotRect();
    return {plot.left() + gait.dphi / kPi * plot.width(),
            plot.bottom() - gait.theta / kTwoPi * plot.height()};
}

GaitSpec GaitPlanePicker::gaitAt(QPointF point) const
{
    const QRectF plot = plotRect();
    const double dphi = std::clamp((point.x() - plot.left()) / plot.width() * kPi, kMinDphi, kPi);
    double theta = (plot.bottom() - point.y()) / plot.height() * kTwoPi;
    theta = std::clamp(theta, 0.0, std::nextafter(kTwoPi, 0.0));
    return {dphi, theta};
}

const NamedGait *GaitPlanePicker::namedAt(QPointF point) const
{
    for (const NamedGait &named : m_named) {
        const QPointF at = pointFor(named.gait);
        if (std::hypot(at.x() - point.x(), at.y() - point.y()) <= kMarkerRadius + 3.0)
            return &named;
    }
    return nullptr;
}

void GaitPlanePicker::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.fillRect(rect(), palette().base());
    const QRectF plot = plotRect();

    // The sweep behind: its success rate, as the sweep tab's heat map paints it.
    SweepHeatMap::paintCells(
        painter, plot, m_sweep,
        [this](double dphi, double theta) {
            return pointFor({dphi, theta});
        },
        [](const SweepSummary &summary) {
            return SweepHeatMap::cellColor(
                SweepHeatMap::cellValue(summary, SweepHeatMap::Quantity::Success, 1));
        });

    // Frame and ticks in fractions of pi.
    painter.setPen(QPen(QColor(0x88, 0x88, 0x88), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(plot);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    SweepHeatMap::paintPlaneTicks(painter, plot, kLeft);
    painter.drawText(QRectF(plot.left(), height() - 14, plot.width(), 14), Qt::AlignCenter,
                     tr("Δφ"));
    painter.drawText(QRectF(4, 2, kLeft + 60, 16), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("θ  (%1)").arg(QString::fromStdString(legs().bodyName())));

    // Named gaits: hollow squares with their names; one name per point, the body's own
    // (a hexapod's alternating gait is its tripod), above the marker at the right edge.
    for (std::size_t i = 0; i < m_named.size(); ++i) {
        const NamedGait &named = m_named[i];
        if (std::string(named.name) == "alternating" &&
            std::any_of(m_named.begin(), m_named.end(), [&](const NamedGait &other) {
                return &other != &named && other.gait == named.gait;
            }))
            continue;
        const QPointF at = pointFor(named.gait);
        painter.setPen(QPen(QColor(0x44, 0x44, 0x44), 1.5));
        painter.setBrush(palette().base());
        painter.drawRect(QRectF(at.x() - kMarkerRadius, at.y() - kMarkerRadius, 2 * kMarkerRadius,
                                2 * kMarkerRadius));
        const bool rightEdge = at.x() > plot.right() - 60;
        const QRectF label = rightEdge ? QRectF(at.x() - 76, at.y() - 24, 72, 14)
                                       : QRectF(at.x() + 8, at.y() - 18, 72, 14);
        painter.drawText(label, (rightEdge ? Qt::AlignRight : Qt::AlignLeft) | Qt::AlignVCenter,
                         QString::fromLatin1(named.name));
    }

    // The current gait: a filled dot; the adapted one, when legs are lost, a ring.
    const QPointF now = pointFor(current());
    painter.setPen(QPen(Qt::white, 1.5));
    painter.setBrush(QColor(0xd6, 0x27, 0x28));
    painter.drawEllipse(now, kMarkerRadius + 1.0, kMarkerRadius + 1.0);
    if (m_simulation && m_simulation->gaitSpec() != m_simulation->requestedGait()) {
        painter.setPen(QPen(QColor(0xd6, 0x27, 0x28), 2.0, Qt::DashLine));
        painter.setBrush(Qt::NoBrush);
        const QPointF adapted = pointFor(m_simulation->gaitSpec());
        painter.drawEllipse(adapted, kMarkerRadius + 3.0, kMarkerRadius + 3.0);
        painter.drawText(QRectF(adapted.x() + 10, adapted.y() + 2, 70, 14),
                         Qt::AlignLeft | Qt::AlignVCenter, tr("adapted"));
    }
}

void GaitPlanePicker::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton)
        return QWidget::mousePressEvent(event);
    const QPointF at = event->position();
    if (const NamedGait *named = namedAt(at)) {
        emit gaitPicked(named->gait);
        return;
    }
    m_dragging = true;
    m_dragged = gaitAt(at);
    update();
}

void GaitPlanePicker::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging)
        return QWidget::mouseMoveEvent(event);
    m_dragged = gaitAt(event->position());
    update();
}

void GaitPlanePicker::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragging || event->button() != Qt::LeftButton)
        return QWidget::mouseReleaseEvent(event);
    m_dragging = false;
    m_dragged = gaitAt(event->position());
    emit gaitPicked(m_dragged);
    update();
}
