#pragma once

#include <vector>

#include <QChartView>
#include <QList>
#include <QPointF>
#include <QScatterSeries>

class QAreaSeries;
class QLineSeries;
class QValueAxis;

// A thesis-figure panel for a quantity the window has no live view of (the sine experiment,
// m_i over the first iterations, w_sig's path): a Qt Charts view in the window's ChartStyle,
// filled once with whole series. Axes follow the data unless a range is set.
class FigureChart : public QChartView
{
    Q_OBJECT

public:
    FigureChart(const QString &title, const QString &xTitle, const QString &yTitle,
                QWidget *parent = nullptr);

    // An empty name leaves the series out of the legend.
    QLineSeries *addLine(const QString &name, const QColor &color, const QList<QPointF> &points,
                         double width = 1.5, Qt::PenStyle style = Qt::SolidLine);
    QScatterSeries *
    addScatter(const QString &name, const QColor &color, const QList<QPointF> &points, double size,
               QScatterSeries::MarkerShape shape = QScatterSeries::MarkerShapeCircle);
    // A shaded band x in [x0, x1] over y in [y0, y1] (the close-up area of thesis Figs. 17-19).
    QAreaSeries *addBand(const QColor &color, double x0, double x1, double y0, double y1);

    void setRanges(double x0, double x1, double y0, double y1);
    void setXRange(double x0, double x1);
    void setYRange(double y0, double y1);
    // Equal scales on both axes (a circle stays round): a square plot area.
    void setSquare(double x0, double x1, double y0, double y1);
    // Ticks every `interval` from 0 with the given label format (e.g. pi/2 for a phase axis).
    void setYTicks(double interval, const QString &format);
    void hideLegend();

    QValueAxis *axisX() const { return m_axisX; }
    QValueAxis *axisY() const { return m_axisY; }
    QList<QAbstractSeries *> seriesList() const;

    // Min/max decimation of v(x) into at most `buckets` pairs: narrow pulses and resets survive.
    static QList<QPointF> envelope(const std::vector<double> &x, const std::vector<double> &v,
                                   int buckets = 1200);

protected:
    void resizeEvent(QResizeEvent *event) override;

private:
    void attach(QAbstractSeries *series, const QString &name);
    void fitAxes();

    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    bool m_fixedX = false;
    bool m_fixedY = false;
    bool m_square = false;
    double m_minX = 1e300, m_maxX = -1e300, m_minY = 1e300, m_maxY = -1e300;
};
