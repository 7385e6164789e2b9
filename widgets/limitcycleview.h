#pragma once

#include <array>
#include <vector>

#include "chartview.h"
#include <QPointer>

#include "learnerstate.h"
#include "principalplane.h"

class QComboBox;
class QLineSeries;
class QScatterSeries;
class QValueAxis;
class Simulation;

// The CPG's limit cycle in a 2D projection (thesis Figs. 14, 23): the last cycles of y as a
// line, the six w_i in leg colours with short trails, w_sig (PLM) and the current state y.
// The projection is any pair of (u1, u2, v1, v2) or the plane of the two largest principal
// components of the recent trajectory.
class LimitCycleView : public ChartView
{
    Q_OBJECT

public:
    enum Projection
    {
        U1U2,
        U1V1,
        U1V2,
        U2V1,
        U2V2,
        V1V2,
        Principal,
        ProjectionCount
    };
    Q_ENUM(Projection)

    explicit LimitCycleView(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    Projection projection() const { return m_projection; }
    void setProjection(Projection projection);
    static QString projectionName(Projection projection);

    // The projection of a CPG-space point into the chart's plane.
    QPointF project(const gaitlab::Vec4 &point) const;
    // Where a CPG-space point is drawn, in this view's coordinates.
    QPointF viewPosition(const gaitlab::Vec4 &point) const;

    QLineSeries *trajectorySeries() const { return m_trajectory; }
    QScatterSeries *weightSeries(int leg) const { return m_weights[leg]; }

    // Pulls the simulation's histories into the series (one replace() each).
    void refresh() override;

signals:
    void projectionChanged(LimitCycleView::Projection projection);

protected:
    void showEvent(QShowEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;

private:
    void updatePrincipalAxes();
    void placeSelector();

    QPointer<Simulation> m_simulation;
    Projection m_projection = Principal;
    gaitlab::PrincipalPlane m_plane;
    std::vector<gaitlab::Vec4> m_recentStates; // the states the plane is fitted to
    QComboBox *m_selector = nullptr;
    QValueAxis *m_axisX = nullptr;
    QValueAxis *m_axisY = nullptr;
    QLineSeries *m_trajectory = nullptr;
    std::array<QLineSeries *, gaitlab::kMaxLegs> m_trails{};
    std::array<QScatterSeries *, gaitlab::kMaxLegs> m_weights{};
    QScatterSeries *m_signalWeight = nullptr;
    QScatterSeries *m_current = nullptr;
};
