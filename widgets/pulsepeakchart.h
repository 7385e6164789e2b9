#pragma once

#include <array>

#include "chartview.h"
#include <QPointer>

#include "leglayout.h"

class QLineSeries;
class QValueAxis;
class Simulation;

// The peak of each leg's output pulse per CPG cycle over the whole run (thesis Figs. 26, 27):
// learning has finished when none of the six lines moves any more.
class PulsePeakChart : public ChartView
{
    Q_OBJECT

public:
    explicit PulsePeakChart(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    QLineSeries *peakSeries(int leg) const { return m_peaks[leg]; }

    void refresh() override;

protected:
    void showEvent(QShowEvent *event) override;

private:
    QPointer<Simulation> m_simulation;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    std::array<QLineSeries *, gaitlab::kMaxLegs> m_peaks{};
};
