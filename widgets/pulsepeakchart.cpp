#include "pulsepeakchart.h"

#include <algorithm>

#include <QLineSeries>
#include <QValueAxis>

#include "chartstyle.h"
#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

PulsePeakChart::PulsePeakChart(QWidget *parent)
    : ChartView(ChartStyle::makeChart(tr("Pulse peak per cycle")), parent)
{
    QChart *chart = this->chart();
    ChartStyle::prepareView(this);
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        auto *series = new QLineSeries;
        series->setPen(ChartStyle::pen(LegPalette::color(leg), 1.8));
        chart->addSeries(series);
        m_peaks[leg] = series;
    }
    m_axisX = ChartStyle::makeAxis(tr("t (s)"));
    m_axisY = ChartStyle::makeUnitAxis(tr("peak"));
    ChartStyle::attachAxes(chart, m_axisX, m_axisY);
}

void PulsePeakChart::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(
        this, previous, simulation, [this] { refresh(); }, 250);
}

void PulsePeakChart::refresh()
{
    if (!m_simulation)
        return;
    const auto &history = m_simulation->peakHistory();
    const LegLayout &legs = m_simulation->legs();
    ChartStyle::showLegs(m_peaks, legs,
                         [&legs](int leg) { return LegPalette::shortLabel(legs, leg); });
    for (int leg = 0; leg < legs.count(); ++leg) {
        QList<QPointF> points;
        points.reserve(int(history.size()));
        for (std::size_t i = 0; i < history.size(); ++i)
            points.append(QPointF(history.at(i).time, history.at(i).peaks[leg]));
        m_peaks[leg]->replace(points);
    }
    m_axisX->setRange(0.0, std::max(1.0, m_simulation->state().time));
    finishRefresh();
}

void PulsePeakChart::showEvent(QShowEvent *event)
{
    ChartView::showEvent(event);
    refresh();
}
