#pragma once

#include <array>

#include "chartview.h"
#include <QPointer>

#include "leglayout.h"

class QLineSeries;
class QValueAxis;
class Simulation;

// The six output pulses p_i = exp(-eps_out |y - w_i|^2) over a scrolling time window, with the
// PLM's training signal s-hat(t) and learned phase course p(t) (thesis Figs. 15, 22b, 24).
class PulseChart : public ChartView
{
    Q_OBJECT

public:
    explicit PulseChart(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    // Width of the scrolling window in CPG time units.
    double window() const { return m_window; }
    void setWindow(double timeUnits);

    QLineSeries *pulseSeries(int leg) const { return m_pulses[leg]; }
    QLineSeries *signalSeries() const { return m_signal; }
    QLineSeries *phaseSeries() const { return m_phase; }
    QValueAxis *timeAxis() const { return m_axisX; }

    void refresh() override;

protected:
    void showEvent(QShowEvent *event) override;

private:
    QPointer<Simulation> m_simulation;
    double m_window = 10.0;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    std::array<QLineSeries *, gaitlab::kMaxLegs> m_pulses{};
    QLineSeries *m_signal = nullptr;
    QLineSeries *m_phase = nullptr;
};
