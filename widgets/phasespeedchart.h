#pragma once

#include "chartview.h"
#include <QPointer>

class QLineSeries;
class QValueAxis;
class Simulation;

// The PLM's phase speed a(t) over the whole run (decimated history) against the line -1/T of
// the measured CPG period T, which a converges to (thesis Fig. 22c).
class PhaseSpeedChart : public ChartView
{
    Q_OBJECT

public:
    static const QColor kSpeedColor;

    explicit PhaseSpeedChart(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    QLineSeries *speedSeries() const { return m_speed; }
    QLineSeries *targetSeries() const { return m_target; }

    void refresh() override;

protected:
    void showEvent(QShowEvent *event) override;

private:
    QPointer<Simulation> m_simulation;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    QLineSeries *m_speed = nullptr;
    QLineSeries *m_target = nullptr;
};
