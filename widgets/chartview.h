#pragma once

#include <optional>

#include <QChartView>
#include <QPointF>

class QValueAxis;

// The base of every chart in the window: wheel zooms around the cursor, a left drag pans,
// a double-click goes back to following the data (as in the Qt Charts examples); ticks fall
// on round values (1, 2, 2.5, 5 × 10^k) whatever the range; and a chart that gets small
// goes compact before it clips: the legend goes first, then the axis titles, then the title
// shrinks. Subclasses set their automatic ranges in refresh() and end it with finishRefresh().
class ChartView : public QChartView
{
    Q_OBJECT

public:
    explicit ChartView(QChart *chart, QWidget *parent = nullptr);

    // Pulls the data into the series and the automatic ranges into the axes.
    virtual void refresh() {}

    bool isZoomed() const { return m_zoomed; }
    // factor < 1 zooms in, around the view position at.
    void zoomBy(double factor, QPointF at);
    // Moves the visible ranges by a distance in pixels.
    void panBy(QPointF pixels);
    void resetZoom();

    // Compact: no legend; tiny: no axis titles either and a smaller title.
    bool isCompact() const { return m_compact; }
    bool isTiny() const { return m_tiny; }

    QValueAxis *horizontalAxis() const;
    QValueAxis *verticalAxis() const;

    // A round tick interval for a span shown with about ticks intervals.
    static double niceStep(double span, int ticks);
    // Whether a value can belong to the chart's automatic range: finite and at most limit in
    // magnitude (a run that diverges reaches 1e8 before it is non-finite; the axes stay on
    // the data from before).
    static bool plausible(double value, double limit)
    {
        return value == value && value >= -limit && value <= limit;
    }

signals:
    void zoomChanged(bool zoomed);

protected:
    // The zoomed ranges over the automatic ones, the round ticks, the compact look.
    void finishRefresh();

    void wheelEvent(QWheelEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void captureRanges();
    void applyZoom();
    void applyTicks();
    void updateCompact();

    bool m_zoomed = false;
    QPointF m_rangeX;
    QPointF m_rangeY;
    QPointF m_autoX;
    QPointF m_autoY;
    std::optional<QPointF> m_dragFrom;
    bool m_compact = false;
    bool m_tiny = false;
    double m_titlePointSize = 0.0;
};
