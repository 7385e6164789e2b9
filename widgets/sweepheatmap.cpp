#include "sweepheatmap.h"

#include <QPainter>

#include <algorithm>

#include "circular.h"

using namespace gaitlab;

namespace {

constexpr double kLeft = 48.0;
constexpr double kTop = 24.0;
constexpr double kRight = 64.0; // the colour key
constexpr double kBottom = 32.0;

// The smallest spacing of the distinct values, or a twelfth of the whole range for one value.
double spacing(std::vector<double> values, double whole)
{
    std::sort(values.begin(), values.end());
    values.erase(std::unique(values.begin(), values.end()), values.end());
    double step = whole;
    for (std::size_t i = 1; i < values.size(); ++i)
        step = std::min(step, values[i] - values[i - 1]);
    return values.size() > 1 ? step : whole / 12.0;
}

} // namespace

SweepHeatMap::SweepHeatMap(QWidget *parent) : QWidget(parent)
{
    setToolTip(tr("The gait plane swept: Δφ across, θ up; dark = high"));
}

void SweepHeatMap::setSummaries(const std::vector<SweepSummary> &summaries, std::int64_t iterations)
{
    m_summaries = summaries;
    m_iterations = std::max<std::int64_t>(1, iterations);
    update();
}

void SweepHeatMap::setQuantity(Quantity quantity)
{
    m_quantity = quantity;
    update();
}

QRectF SweepHeatMap::plotRect() const
{
    return QRectF(kLeft, kTop, std::max(10.0, width() - kLeft - kRight),
                  std::max(10.0, height() - kTop - kBottom));
}

QPointF SweepHeatMap::pointFor(double dphi, double theta) const
{
    const QRectF plot = plotRect();
    return {plot.left() + dphi / kPi * plot.width(),
            plot.bottom() - theta / kTwoPi * plot.height()};
}

double SweepHeatMap::cellValue(const SweepSummary &summary, Quantity quantity,
                               std::int64_t iterations)
{
    if (summary.seeds <= 0)
        return -1.0;
    switch (quantity) {
    case Quantity::Success:
        return summary.successRate;
    case Quantity::Mirrored:
        return static_cast<double>(summary.mirrored) / summary.seeds;
    case Quantity::Convergence:
        return summary.medianConvergedIteration < 0
                   ? -1.0
                   : static_cast<double>(summary.medianConvergedIteration) /
                         static_cast<double>(std::max<std::int64_t>(1, iterations));
    }
    return -1.0;
}

QColor SweepHeatMap::cellColor(double value)
{
    if (value < 0.0)
        return QColor(0xd8, 0xd8, 0xd8); // never: a neutral grey, hatched by the caller's eye
    // White (0) to a dark bluish green (1): lightness carries the value.
    const double v = std::clamp(value, 0.0, 1.0);
    return QColor::fromRgbF(float(1.0 - 0.9 * v), float(1.0 - 0.55 * v), float(1.0 - 0.7 * v));
}

void SweepHeatMap::paintCells(QPainter &painter, const QRectF &plot,
                              const std::vector<SweepSummary> &summaries,
                              const std::function<QPointF(double, double)> &position,
                              const std::function<QColor(const SweepSummary &)> &color)
{
    if (summaries.empty())
        return;
    std::vector<double> dphis, thetas;
    for (const SweepSummary &s : summaries) {
        dphis.push_back(s.dphi);
        thetas.push_back(s.theta);
    }
    const QPointF origin = position(0.0, 0.0);
    const QPointF unit = position(spacing(dphis, kPi), spacing(thetas, kTwoPi));
    const double cellW = std::abs(unit.x() - origin.x());
    const double cellH = std::abs(unit.y() - origin.y());
    painter.save();
    painter.setPen(Qt::NoPen);
    for (const SweepSummary &s : summaries) {
        const QPointF at = position(s.dphi, s.theta);
        painter.setBrush(color(s));
        painter.drawRect(
            QRectF(at.x() - cellW / 2, at.y() - cellH / 2, cellW, cellH).intersected(plot));
    }
    painter.restore();
}

void SweepHeatMap::paintPlaneTicks(QPainter &painter, const QRectF &plot, double left)
{
    const QStringList xTicks{QStringLiteral("0"), QStringLiteral("π/4"), QStringLiteral("π/2"),
                             QStringLiteral("3π/4"), QStringLiteral("π")};
    for (int i = 0; i < xTicks.size(); ++i) {
        const double x = plot.left() + i / 4.0 * plot.width();
        painter.drawLine(QPointF(x, plot.bottom()), QPointF(x, plot.bottom() + 3));
        painter.drawText(QRectF(x - 20, plot.bottom() + 3, 40, 14), Qt::AlignCenter, xTicks[i]);
    }
    const QStringList yTicks{QStringLiteral("0"), QStringLiteral("π/2"), QStringLiteral("π"),
                             QStringLiteral("3π/2"), QStringLiteral("2π")};
    for (int i = 0; i < yTicks.size(); ++i) {
        const double y = plot.bottom() - i / 4.0 * plot.height();
        painter.drawLine(QPointF(plot.left() - 3, y), QPointF(plot.left(), y));
        painter.drawText(QRectF(0, y - 7, left - 6, 14), Qt::AlignRight | Qt::AlignVCenter,
                         yTicks[i]);
    }
}

void SweepHeatMap::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), palette().base());
    const QRectF plot = plotRect();
    paintCells(
        painter, plot, m_summaries, [this](double d, double t) { return pointFor(d, t); },
        [this](const SweepSummary &s) {
            return cellColor(cellValue(s, m_quantity, m_iterations));
        });
    painter.setPen(QPen(QColor(0x88, 0x88, 0x88), 1.0));
    painter.drawRect(plot);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    SweepHeatMap::paintPlaneTicks(painter, plot, kLeft);
    painter.drawText(QRectF(plot.left(), height() - 16, plot.width(), 14), Qt::AlignCenter,
                     tr("Δφ"));
    const QString title = m_quantity == Quantity::Success    ? tr("success rate")
                          : m_quantity == Quantity::Mirrored ? tr("mirrored rate")
                                                             : tr("median convergence");
    painter.drawText(QRectF(4, 2, width() - 8, 18), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("θ    %1").arg(title));
    // The key: 0 at the bottom, 1 at the top (convergence: iteration 0 to the last).
    const QRectF key(plot.right() + 14, plot.top(), 14, plot.height());
    for (int i = 0; i < 32; ++i) {
        const double v = (i + 0.5) / 32.0;
        painter.fillRect(QRectF(key.left(), key.bottom() - (i + 1) * key.height() / 32.0,
                                key.width(), key.height() / 32.0 + 1.0),
                         cellColor(v));
    }
    painter.setPen(QColor(0x88, 0x88, 0x88));
    painter.drawRect(key);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    const bool convergence = m_quantity == Quantity::Convergence;
    painter.drawText(QRectF(key.right() + 2, key.top() - 7, 40, 14), Qt::AlignLeft,
                     convergence ? QString::number(m_iterations) : QStringLiteral("1"));
    painter.drawText(QRectF(key.right() + 2, key.bottom() - 7, 40, 14), Qt::AlignLeft,
                     QStringLiteral("0"));
}
