#include "figurechart.h"

#include <algorithm>
#include <cmath>

#include <QAreaSeries>
#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

#include "chartstyle.h"

FigureChart::FigureChart(const QString &title, const QString &xTitle, const QString &yTitle,
                         QWidget *parent)
    : QChartView(ChartStyle::makeChart(title), parent)
{
    ChartStyle::prepareView(this);
    m_axisX = ChartStyle::makeAxis(xTitle);
    m_axisY = ChartStyle::makeAxis(yTitle);
    m_axisX->setLabelFormat(QStringLiteral("%g"));
    m_axisY->setLabelFormat(QStringLiteral("%g"));
    chart()->addAxis(m_axisX, Qt::AlignBottom);
    chart()->addAxis(m_axisY, Qt::AlignLeft);
}

void FigureChart::setYTicks(double interval, const QString &format)
{
    m_axisY->setTickType(QValueAxis::TicksDynamic);
    m_axisY->setTickAnchor(0.0);
    m_axisY->setTickInterval(interval);
    m_axisY->setLabelFormat(format);
}

void FigureChart::resizeEvent(QResizeEvent *event)
{
    QChartView::resizeEvent(event);
    if (!m_square)
        return;
    // Room for the title above, the axis labels left and below, and the legend.
    const double side = std::max(50.0, std::min(width() - 80.0, height() - 120.0));
    chart()->setPlotArea(QRectF((width() - side) / 2.0 + 15.0,
                                std::max(40.0, (height() - side) / 2.0 - 20.0), side, side));
}

void FigureChart::attach(QAbstractSeries *series, const QString &name)
{
    series->setName(name);
    chart()->addSeries(series);
    series->attachAxis(m_axisX);
    series->attachAxis(m_axisY);
    if (name.isEmpty())
        for (QLegendMarker *marker : chart()->legend()->markers(series))
            marker->setVisible(false);
}

QLineSeries *FigureChart::addLine(const QString &name, const QColor &color,
                                  const QList<QPointF> &points, double width, Qt::PenStyle style)
{
    auto *series = new QLineSeries;
    series->setPen(ChartStyle::pen(color, width, style));
    series->replace(points);
    for (const QPointF &p : points) {
        m_minX = std::min(m_minX, p.x());
        m_maxX = std::max(m_maxX, p.x());
        m_minY = std::min(m_minY, p.y());
        m_maxY = std::max(m_maxY, p.y());
    }
    attach(series, name);
    fitAxes();
    return series;
}

QScatterSeries *FigureChart::addScatter(const QString &name, const QColor &color,
                                        const QList<QPointF> &points, double size,
                                        QScatterSeries::MarkerShape shape)
{
    auto *series = new QScatterSeries;
    series->setMarkerShape(shape);
    series->setMarkerSize(size);
    series->setColor(color);
    series->setBorderColor(shape == QScatterSeries::MarkerShapeCircle ? color.darker(130) : color);
    series->replace(points);
    for (const QPointF &p : points) {
        m_minX = std::min(m_minX, p.x());
        m_maxX = std::max(m_maxX, p.x());
        m_minY = std::min(m_minY, p.y());
        m_maxY = std::max(m_maxY, p.y());
    }
    attach(series, name);
    fitAxes();
    return series;
}

QAreaSeries *FigureChart::addBand(const QColor &color, double x0, double x1, double y0, double y1)
{
    auto *upper = new QLineSeries(this);
    auto *lower = new QLineSeries(this);
    upper->append({QPointF(x0, y1), QPointF(x1, y1)});
    lower->append({QPointF(x0, y0), QPointF(x1, y0)});
    auto *band = new QAreaSeries(upper, lower);
    band->setColor(color);
    band->setBorderColor(color);
    attach(band, QString());
    return band;
}

void FigureChart::setRanges(double x0, double x1, double y0, double y1)
{
    setXRange(x0, x1);
    setYRange(y0, y1);
}

void FigureChart::setXRange(double x0, double x1)
{
    m_fixedX = true;
    m_axisX->setRange(x0, x1);
}

void FigureChart::setYRange(double y0, double y1)
{
    m_fixedY = true;
    m_axisY->setRange(y0, y1);
}

void FigureChart::setSquare(double x0, double x1, double y0, double y1)
{
    setRanges(x0, x1, y0, y1);
    m_square = true;
}

void FigureChart::hideLegend()
{
    chart()->legend()->hide();
}

QList<QAbstractSeries *> FigureChart::seriesList() const
{
    return chart()->series();
}

void FigureChart::fitAxes()
{
    if (m_minX > m_maxX)
        return;
    const double spanX = std::max(m_maxX - m_minX, 1e-9);
    const double spanY = std::max(m_maxY - m_minY, 1e-9);
    if (!m_fixedX) {
        m_axisX->setRange(m_minX - 0.03 * spanX, m_maxX + 0.03 * spanX);
        m_axisX->applyNiceNumbers();
    }
    if (!m_fixedY) {
        m_axisY->setRange(m_minY - 0.05 * spanY, m_maxY + 0.05 * spanY);
        m_axisY->applyNiceNumbers();
    }
}

QList<QPointF> FigureChart::envelope(const std::vector<double> &x, const std::vector<double> &v,
                                     int buckets)
{
    QList<QPointF> points;
    const std::size_t n = std::min(x.size(), v.size());
    if (n == 0)
        return points;
    if (n <= std::size_t(2 * buckets)) {
        for (std::size_t i = 0; i < n; ++i)
            points.append(QPointF(x[i], v[i]));
        return points;
    }
    const double per = double(n) / buckets;
    for (int b = 0; b < buckets; ++b) {
        const std::size_t lo = std::size_t(b * per);
        const std::size_t hi = std::min(n, std::size_t((b + 1) * per));
        if (lo >= hi)
            continue;
        std::size_t iMin = lo, iMax = lo;
        for (std::size_t i = lo; i < hi; ++i) {
            if (v[i] < v[iMin])
                iMin = i;
            if (v[i] > v[iMax])
                iMax = i;
        }
        const std::size_t first = std::min(iMin, iMax), second = std::max(iMin, iMax);
        points.append(QPointF(x[first], v[first]));
        if (second != first)
            points.append(QPointF(x[second], v[second]));
    }
    return points;
}
