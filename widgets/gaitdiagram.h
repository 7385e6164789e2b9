#pragma once

#include <QPointer>
#include <QRectF>
#include <QWidget>

class Simulation;

// The footfall chart of the walking robot (thesis Fig. 3): one row per leg, a bar in the
// leg's colour for each swing over the last cycles, stance left blank; time runs to the
// right and the newest moment is at the right edge.
class GaitDiagram : public QWidget
{
    Q_OBJECT

public:
    explicit GaitDiagram(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    // How many CPG periods the chart shows.
    double cycles() const { return m_cycles; }
    void setCycles(double cycles);

    // Layout, for probing: the row of a leg and the x of a robot time.
    QRectF rowRect(int leg) const;
    double xForTime(double time) const;
    double windowStart() const;
    double windowEnd() const;

    QSize sizeHint() const override { return {420, 200}; }
    QSize minimumSizeHint() const override { return {220, 140}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    QRectF plotRect() const;
    double windowLength() const;

    QPointer<Simulation> m_simulation;
    double m_cycles = 4.0;
};
