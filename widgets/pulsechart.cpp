#include "pulsechart.h"

#include <algorithm>

#include <QLegendMarker>
#include <QLineSeries>
#include <QValueAxis>

#include "chartstyle.h"
#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

// Keeps the shape of a signal with fewer points: per bucket of samples its first, minimum,
// maximum and last points in time order; the newest sample is always the last point.
template <typename Value>
QList<QPointF> decimate(const RingBuffer<LearnerState> &trace, std::size_t first, int maxPoints,
                        Value value)
{
    const std::size_t n = trace.size() - first;
    QList<QPointF> points;
    if (n == 0)
        return points;
    if (n <= std::size_t(maxPoints)) {
        points.reserve(int(n));
        for (std::size_t i = first; i < trace.size(); ++i)
            points.append(QPointF(trace.at(i).time, value(trace.at(i))));
        return points;
    }
    const std::size_t bucket = (n * 2 + maxPoints - 1) / maxPoints;
    points.reserve(int(2 * n / bucket) + 4);
    for (std::size_t start = first; start < trace.size(); start += bucket) {
        const std::size_t end = std::min(start + bucket, trace.size());
        std::size_t lo = start, hi = start;
        for (std::size_t i = start; i < end; ++i) {
            if (value(trace.at(i)) < value(trace.at(lo)))
                lo = i;
            if (value(trace.at(i)) > value(trace.at(hi)))
                hi = i;
        }
        const std::size_t a = std::min(lo, hi), b = std::max(lo, hi);
        points.append(QPointF(trace.at(a).time, value(trace.at(a))));
        if (b != a)
            points.append(QPointF(trace.at(b).time, value(trace.at(b))));
    }
    const LearnerState &last = trace.back();
    if (points.last().x() != last.time)
        points.append(QPointF(last.time, value(last)));
    return points;
}

} // namespace

PulseChart::PulseChart(QWidget *parent)
    : ChartView(ChartStyle::makeChart(tr("Output pulses p_i(t)")), parent)
{
    QChart *chart = this->chart();
    ChartStyle::prepareView(this);

    m_signal = new QLineSeries;
    m_signal->setName(tr("ŝ(t)"));
    m_signal->setPen(ChartStyle::pen(QColor(0xb0, 0xb0, 0xb0), 3.0));
    chart->addSeries(m_signal);
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        auto *pulse = new QLineSeries;
        pulse->setPen(ChartStyle::pen(LegPalette::color(leg), 1.8));
        chart->addSeries(pulse);
        m_pulses[leg] = pulse;
    }
    m_phase = new QLineSeries;
    m_phase->setName(tr("p(t)"));
    m_phase->setPen(ChartStyle::pen(QColor(0x20, 0x20, 0x20), 1.2, Qt::DashLine));
    chart->addSeries(m_phase);

    m_axisX = ChartStyle::makeAxis(tr("t (s) = iteration · dt"));
    m_axisY = ChartStyle::makeUnitAxis(QString());
    ChartStyle::attachAxes(chart, m_axisX, m_axisY);
}

void PulseChart::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(this, previous, simulation, [this] { refresh(); });
}

void PulseChart::setWindow(double timeUnits)
{
    m_window = std::max(0.5, timeUnits);
    refresh();
}

void PulseChart::refresh()
{
    if (!m_simulation)
        return;
    const Simulation &sim = *m_simulation;
    const LegLayout &legs = sim.legs();
    ChartStyle::showLegs(m_pulses, legs, [&legs](int leg) {
        return QStringLiteral("p%1 %2").arg(leg + 1).arg(LegPalette::shortLabel(legs, leg));
    });
    const auto &trace = sim.trace();
    const double now = sim.state().time;
    const double from = now - m_window;
    // The first sample inside the window (the trace is ordered by time).
    std::size_t lo = 0, hi = trace.size();
    while (lo < hi) {
        const std::size_t mid = (lo + hi) / 2;
        if (trace.at(mid).time < from)
            lo = mid + 1;
        else
            hi = mid;
    }
    // About a point per pixel of the plot (a minimum and a maximum every two pixels), at
    // least 300; 1000 while the plot area is empty (until the view is first shown).
    const double plotWidth = chart()->plotArea().width();
    const int maxPoints = plotWidth > 0.0 ? std::max(300, int(plotWidth)) : 1000;
    for (int leg = 0; leg < legs.count(); ++leg)
        m_pulses[leg]->replace(
            decimate(trace, lo, maxPoints, [leg](const LearnerState &s) { return s.pulses[leg]; }));
    const bool plm = sim.method() == Method::Plm;
    m_signal->setVisible(plm);
    m_phase->setVisible(plm);
    for (QAbstractSeries *series :
         {static_cast<QAbstractSeries *>(m_signal), static_cast<QAbstractSeries *>(m_phase)})
        for (QLegendMarker *marker : chart()->legend()->markers(series))
            marker->setVisible(plm);
    if (plm) {
        m_signal->replace(
            decimate(trace, lo, maxPoints, [](const LearnerState &s) { return s.sHat; }));
        m_phase->replace(decimate(trace, lo, maxPoints, [](const LearnerState &s) { return s.p; }));
    }
    m_axisX->setRange(std::max(0.0, from), std::max(m_window, now));
    chart()->setTitle(plm ? tr("Output pulses p_i(t), training signal ŝ(t), phase p(t)")
                          : tr("Output pulses p_i(t)"));
    finishRefresh();
}

void PulseChart::showEvent(QShowEvent *event)
{
    ChartView::showEvent(event);
    refresh();
}
