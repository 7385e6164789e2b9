#include "chartview.h"

#include <algorithm>
#include <cmath>

#include <QLegend>
#include <QMouseEvent>
#include <QValueAxis>
#include <QWheelEvent>

ChartView::ChartView(QChart *chart, QWidget *parent) : QChartView(chart, parent)
{
    setRubberBand(QChartView::NoRubberBand);
    setDragMode(QGraphicsView::NoDrag);
    m_titlePointSize = chart->titleFont().pointSizeF();
    setToolTip(tr("Wheel: zoom · drag: pan · double-click: follow the data again"));
}

QValueAxis *ChartView::horizontalAxis() const
{
    const auto axes = chart()->axes(Qt::Horizontal);
    return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis *>(axes.first());
}

QValueAxis *ChartView::verticalAxis() const
{
    const auto axes = chart()->axes(Qt::Vertical);
    return axes.isEmpty() ? nullptr : qobject_cast<QValueAxis *>(axes.first());
}

double ChartView::niceStep(double span, int ticks)
{
    if (!(span > 0.0) || !std::isfinite(span))
        return 1.0;
    const double raw = span / std::max(1, ticks);
    const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
    for (double m : {1.0, 2.0, 2.5, 5.0, 10.0})
        if (raw <= m * magnitude * 1.0000001)
            return m * magnitude;
    return 10.0 * magnitude;
}

void ChartView::captureRanges()
{
    if (QValueAxis *x = horizontalAxis())
        m_rangeX = QPointF(x->min(), x->max());
    if (QValueAxis *y = verticalAxis())
        m_rangeY = QPointF(y->min(), y->max());
    m_autoX = m_rangeX;
    m_autoY = m_rangeY;
}

void ChartView::zoomBy(double factor, QPointF at)
{
    if (!(factor > 0.0))
        return;
    if (!m_zoomed)
        captureRanges();
    const QPointF centre = chart()->mapToValue(chart()->mapFromScene(mapToScene(at.toPoint())));
    const auto scale = [factor](QPointF range, double c) {
        return QPointF(c + (range.x() - c) * factor, c + (range.y() - c) * factor);
    };
    const QPointF x = scale(m_rangeX, centre.x()), y = scale(m_rangeY, centre.y());
    // Not below a millionth of a unit, not into nonsense.
    if (!(std::abs(x.y() - x.x()) > 1e-9 && std::abs(y.y() - y.x()) > 1e-9) ||
        !std::isfinite(x.x() + x.y() + y.x() + y.y()))
        return;
    m_rangeX = x;
    m_rangeY = y;
    const bool was = m_zoomed;
    m_zoomed = true;
    applyZoom();
    if (!was)
        emit zoomChanged(true);
}

void ChartView::panBy(QPointF pixels)
{
    if (!m_zoomed)
        captureRanges();
    const QRectF area = chart()->plotArea();
    if (area.width() <= 0 || area.height() <= 0)
        return;
    const double dx = -pixels.x() / area.width() * (m_rangeX.y() - m_rangeX.x());
    const double dy = pixels.y() / area.height() * (m_rangeY.y() - m_rangeY.x());
    m_rangeX += QPointF(dx, dx);
    m_rangeY += QPointF(dy, dy);
    const bool was = m_zoomed;
    m_zoomed = true;
    applyZoom();
    if (!was)
        emit zoomChanged(true);
}

void ChartView::resetZoom()
{
    if (!m_zoomed)
        return;
    m_zoomed = false;
    // The ranges from before the zoom, then whatever the data says now (a subclass's refresh).
    if (QValueAxis *x = horizontalAxis())
        x->setRange(m_autoX.x(), m_autoX.y());
    if (QValueAxis *y = verticalAxis())
        y->setRange(m_autoY.x(), m_autoY.y());
    refresh();
    applyTicks();
    emit zoomChanged(false);
}

void ChartView::applyZoom()
{
    if (QValueAxis *x = horizontalAxis())
        x->setRange(m_rangeX.x(), m_rangeX.y());
    if (QValueAxis *y = verticalAxis())
        y->setRange(m_rangeY.x(), m_rangeY.y());
    applyTicks();
}

void ChartView::applyTicks()
{
    const QRectF area = chart()->plotArea();
    const auto tick = [](QValueAxis *axis, double pixels, double spacing) {
        if (!axis || axis->property("gaitlabFixedTicks").toBool())
            return;
        const int ticks = std::clamp(int(pixels / spacing), 3, 8);
        const double step = niceStep(axis->max() - axis->min(), ticks);
        const int decimals = std::clamp(int(std::ceil(-std::log10(step) - 1e-9)), 0, 8);
        // Each setter relayouts the chart even when the value is the same: only changes.
        const double anchor = std::floor(axis->min() / step) * step;
        const QString format = QStringLiteral("%.%1f").arg(decimals);
        if (axis->tickType() != QValueAxis::TicksDynamic)
            axis->setTickType(QValueAxis::TicksDynamic);
        if (axis->tickAnchor() != anchor)
            axis->setTickAnchor(anchor);
        if (axis->tickInterval() != step)
            axis->setTickInterval(step);
        if (axis->labelFormat() != format)
            axis->setLabelFormat(format);
    };
    // Before the first layout the plot area is empty: assume a modest chart.
    tick(horizontalAxis(), area.width() > 0 ? area.width() : 300.0, 70.0);
    tick(verticalAxis(), area.height() > 0 ? area.height() : 200.0, 45.0);
}

void ChartView::finishRefresh()
{
    if (m_zoomed)
        applyZoom();
    else
        applyTicks();
}

void ChartView::updateCompact()
{
    const bool compact = width() < 430 || height() < 250;
    const bool tiny = width() < 280 || height() < 190;
    if (compact != m_compact || tiny != m_tiny) {
        m_compact = compact;
        m_tiny = tiny;
        chart()->legend()->setVisible(!compact);
        for (QAbstractAxis *axis : chart()->axes())
            axis->setTitleVisible(!tiny);
        QFont title = chart()->titleFont();
        title.setPointSizeF(tiny ? m_titlePointSize * 0.85 : m_titlePointSize);
        chart()->setTitleFont(title);
        chart()->setMargins(tiny ? QMargins(1, 1, 1, 1) : QMargins(4, 4, 4, 4));
    }
}

void ChartView::resizeEvent(QResizeEvent *event)
{
    updateCompact();
    QChartView::resizeEvent(event);
    applyTicks();
}

void ChartView::wheelEvent(QWheelEvent *event)
{
    const double notches = event->angleDelta().y() / 120.0;
    if (notches == 0.0) {
        event->ignore();
        return;
    }
    zoomBy(std::pow(0.8, notches), event->position());
    event->accept();
}

void ChartView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        m_dragFrom = event->position();
        setCursor(Qt::ClosedHandCursor);
        event->accept();
        return;
    }
    QChartView::mousePressEvent(event);
}

void ChartView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_dragFrom && (event->buttons() & Qt::LeftButton)) {
        const QPointF delta = event->position() - *m_dragFrom;
        if (delta.manhattanLength() >= 1.0) {
            panBy(delta);
            m_dragFrom = event->position();
        }
        event->accept();
        return;
    }
    QChartView::mouseMoveEvent(event);
}

void ChartView::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_dragFrom && event->button() == Qt::LeftButton) {
        m_dragFrom.reset();
        unsetCursor();
        event->accept();
        return;
    }
    QChartView::mouseReleaseEvent(event);
}

void ChartView::mouseDoubleClickEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        resetZoom();
        event->accept();
        return;
    }
    QChartView::mouseDoubleClickEvent(event);
}
