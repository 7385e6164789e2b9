#include "gaitdiagram.h"

#include <algorithm>
#include <cmath>

#include <QPainter>

#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr double kLeft = 58.0;
constexpr double kTop = 24.0;
constexpr double kBottom = 22.0;
constexpr double kRight = 10.0;
constexpr double kFallbackPeriod = 2.216; // SPEC §2, before the CPG period is measured

} // namespace

GaitDiagram::GaitDiagram(QWidget *parent) : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("Footfall diagram: coloured bars are swings, blank is stance (thesis Fig. 3)"));
}

void GaitDiagram::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(
        this, previous, simulation, [this] { update(); }, 100);
}

void GaitDiagram::setCycles(double cycles)
{
    m_cycles = std::clamp(cycles, 1.0, 20.0);
    update();
}

QRectF GaitDiagram::plotRect() const
{
    return QRectF(kLeft, kTop, std::max(10.0, width() - kLeft - kRight),
                  std::max(10.0, height() - kTop - kBottom));
}

QRectF GaitDiagram::rowRect(int leg) const
{
    const QRectF plot = plotRect();
    // Rows top to bottom in the thesis's order of Fig. 3: leg 1 first.
    const int rows = m_simulation ? m_simulation->legs().count() : LegLayout::hexapod().count();
    const double h = plot.height() / rows;
    return QRectF(plot.left(), plot.top() + leg * h, plot.width(), h);
}

double GaitDiagram::windowLength() const
{
    double period = m_simulation ? m_simulation->learner().learnedPeriod() : 0.0;
    if (!(period > 0.2 && period < 50.0))
        period = kFallbackPeriod;
    return m_cycles * period;
}

double GaitDiagram::windowEnd() const
{
    return m_simulation ? std::max(m_simulation->world().time(), windowLength()) : windowLength();
}

double GaitDiagram::windowStart() const
{
    return windowEnd() - windowLength();
}

double GaitDiagram::xForTime(double time) const
{
    const QRectF plot = plotRect();
    return plot.left() + (time - windowStart()) / windowLength() * plot.width();
}

void GaitDiagram::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), Qt::white);
    if (!m_simulation)
        return;
    const Simulation &sim = *m_simulation;
    const QRectF plot = plotRect();
    const double start = windowStart(), end = windowEnd();

    QFont titleFont = font();
    titleFont.setBold(true);
    painter.setFont(titleFont);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    painter.drawText(QRectF(6, 2, width() - 12, kTop - 4), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("Gait diagram (swing bars, last %1 cycles)").arg(m_cycles, 0, 'g', 3));
    painter.setFont(font());

    // Time grid: a line per robot second, a label wherever there is room for one.
    const double labelWidth =
        painter.fontMetrics().horizontalAdvance(QStringLiteral("0000 s")) + 8.0;
    double lastLabel = -1e9;
    for (double t = std::ceil(start); t <= end; t += 1.0) {
        const double x = xForTime(t);
        painter.setPen(QPen(QColor(0xe8, 0xe8, 0xe8), 1.0));
        painter.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        if (x - lastLabel >= labelWidth && x + 0.5 * labelWidth <= width()) {
            painter.setPen(QColor(0x88, 0x88, 0x88));
            painter.drawText(
                QRectF(x - 0.5 * labelWidth, plot.bottom() + 2, labelWidth, kBottom - 4),
                Qt::AlignCenter, QStringLiteral("%1 s").arg(t, 0, 'f', 0));
            lastLabel = x;
        }
    }

    const LegLayout legs = m_simulation ? m_simulation->legs() : LegLayout::hexapod();
    for (int leg = 0; leg < legs.count(); ++leg) {
        const QRectF row = rowRect(leg);
        painter.setPen(QColor(0x33, 0x33, 0x33));
        painter.drawText(
            QRectF(4, row.top(), kLeft - 8, row.height()), Qt::AlignRight | Qt::AlignVCenter,
            QStringLiteral("%1 %2").arg(leg + 1).arg(LegPalette::shortLabel(legs, leg)));
        // Stance: a thin baseline; swing: a bar.
        painter.setPen(QPen(QColor(0xd0, 0xd0, 0xd0), 1.0));
        painter.drawLine(QPointF(plot.left(), row.center().y()),
                         QPointF(plot.right(), row.center().y()));
        const bool enabled = sim.world().legEnabled(leg);
        const QColor color = enabled ? LegPalette::color(leg) : QColor(0xc0, 0xc0, 0xc0);
        const auto &swings = sim.swings(leg);
        painter.setPen(Qt::NoPen);
        painter.setBrush(color);
        for (std::size_t i = 0; i < swings.size(); ++i) {
            const SwingInterval &swing = swings.at(i);
            const double to = swing.end < 0.0 ? end : swing.end;
            if (to < start || swing.start > end)
                continue;
            const double x0 = xForTime(std::max(swing.start, start));
            const double x1 = std::max(x0 + 1.0, xForTime(std::min(to, end)));
            painter.drawRect(
                QRectF(x0, row.top() + 0.18 * row.height(), x1 - x0, 0.64 * row.height()));
        }
    }
    painter.setPen(QPen(QColor(0xa0, 0xa0, 0xa0), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(plot);
}
