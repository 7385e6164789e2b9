#include "phasespeedchart.h"

#include <algorithm>
#include <cmath>

#include <QLineSeries>
#include <QValueAxis>

#include "chartstyle.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr double kPlausibleSpeed = 100.0; // |a| of a working CPG is below 1

} // namespace

const QColor PhaseSpeedChart::kSpeedColor(0x17, 0xbe, 0xcf);

PhaseSpeedChart::PhaseSpeedChart(QWidget *parent)
    : ChartView(ChartStyle::makeChart(tr("Phase speed a(t) and −1/T")), parent)
{
    QChart *chart = this->chart();
    ChartStyle::prepareView(this);

    m_target = new QLineSeries;
    m_target->setName(tr("−1/T (CPG)"));
    m_target->setPen(ChartStyle::pen(QColor(0x55, 0x55, 0x55), 1.5, Qt::DashLine));
    chart->addSeries(m_target);
    m_speed = new QLineSeries;
    m_speed->setName(tr("a(t)"));
    // Not a leg colour: those mean legs in every view.
    m_speed->setPen(ChartStyle::pen(kSpeedColor, 2.0));
    chart->addSeries(m_speed);

    m_axisX = ChartStyle::makeAxis(tr("t (s)"));
    m_axisY = ChartStyle::makeAxis(tr("a"));
    ChartStyle::attachAxes(chart, m_axisX, m_axisY);
}

void PhaseSpeedChart::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(
        this, previous, simulation, [this] { refresh(); }, 250);
}

void PhaseSpeedChart::refresh()
{
    if (!m_simulation)
        return;
    const Simulation &sim = *m_simulation;
    const auto &history = sim.slowHistory();
    const LearnerState &state = sim.state();
    const bool plm = sim.method() == Method::Plm;
    QList<QPointF> speed;
    speed.reserve(int(history.size()) + 1);
    double lo = -0.6, hi = 0.05;
    for (std::size_t i = 0; i < history.size(); ++i) {
        speed.append(QPointF(history.at(i).time, history.at(i).a));
        // A diverging run grows for a while before it is non-finite: the axes keep to the
        // values a phase speed can have.
        if (!plausible(history.at(i).a, kPlausibleSpeed))
            continue;
        lo = std::min(lo, history.at(i).a);
        hi = std::max(hi, history.at(i).a);
    }
    if (speed.isEmpty() || speed.last().x() != state.time)
        speed.append(QPointF(state.time, state.a));
    m_speed->replace(speed);
    m_speed->setVisible(plm);

    const double end = std::max(state.time, 1.0);
    const double period = sim.cpgPeriod();
    if (period > 0.0) {
        const double target = -1.0 / period;
        m_target->replace(QList<QPointF>{{0.0, target}, {end, target}});
        lo = std::min(lo, target);
    } else {
        m_target->clear();
    }
    m_axisX->setRange(0.0, end);
    const double pad = 0.08 * (hi - lo);
    m_axisY->setRange(std::floor((lo - pad) * 10.0) / 10.0, std::ceil((hi + pad) * 10.0) / 10.0);
    QString title = tr("Phase speed a(t) and −1/T");
    if (!plm)
        title = tr("−1/T of the CPG (a(t) is PLM only)");
    else if (period > 0.0 && state.started)
        title = tr("Phase speed a = %1 vs −1/T = %2")
                    .arg(state.a, 0, 'f', 4)
                    .arg(-1.0 / period, 0, 'f', 4);
    chart()->setTitle(title);
    finishRefresh();
}

void PhaseSpeedChart::showEvent(QShowEvent *event)
{
    ChartView::showEvent(event);
    refresh();
}
