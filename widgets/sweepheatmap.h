#pragma once

#include <QRectF>
#include <QWidget>

#include <functional>
#include <vector>

#include "gaitsweep.h"

class QPainter;

// A 2-D sweep over the gait plane (SPEC §12) as a heat map: Δφ across, θ up, one cell per
// (Δφ, θ), coloured by the success rate, the mirrored rate or the median convergence
// iteration. A lightness ramp, so it reads under every colour-vision deficiency.
class SweepHeatMap : public QWidget
{
    Q_OBJECT

public:
    enum class Quantity
    {
        Success,
        Mirrored,
        Convergence
    };

    explicit SweepHeatMap(QWidget *parent = nullptr);

    void setSummaries(const std::vector<gaitlab::SweepSummary> &summaries, std::int64_t iterations);
    const std::vector<gaitlab::SweepSummary> &summaries() const { return m_summaries; }
    void setQuantity(Quantity quantity);
    Quantity quantity() const { return m_quantity; }

    QRectF plotRect() const;
    QPointF pointFor(double dphi, double theta) const;
    // The value a cell shows, in [0, 1] (convergence: the share of the iterations it took),
    // or a negative value for "never".
    static double cellValue(const gaitlab::SweepSummary &summary, Quantity quantity,
                            std::int64_t iterations);
    static QColor cellColor(double value);
    // Paints the cells into plot, a cell per summary centred on where position() puts it.
    static void paintCells(QPainter &painter, const QRectF &plot,
                           const std::vector<gaitlab::SweepSummary> &summaries,
                           const std::function<QPointF(double dphi, double theta)> &position,
                           const std::function<QColor(const gaitlab::SweepSummary &)> &color);

    // The gait plane's ticks in fractions of pi (Δφ in [0, π] below, θ in [0, 2π] left of
    // plot, labels right-aligned in the margin of width left), in the painter's pen.
    static void paintPlaneTicks(QPainter &painter, const QRectF &plot, double left);

    QSize sizeHint() const override { return {420, 320}; }
    QSize minimumSizeHint() const override { return {200, 160}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    std::vector<gaitlab::SweepSummary> m_summaries;
    std::int64_t m_iterations = 1;
    Quantity m_quantity = Quantity::Success;
};
