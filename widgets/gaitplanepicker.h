#pragma once

#include <QMetaType>
#include <QPointer>
#include <QRectF>
#include <QWidget>

#include <vector>

#include "gaitspec.h"
#include "gaitsweep.h"
#include "leglayout.h"

class Simulation;

// The gait plane (SPEC §12): dphi across, theta up. The named gaits of the body are marked and
// clickable, the current gait is a point to drag, and a 2-D sweep's success rate, when one
// was run, is the picture behind it.
class GaitPlanePicker : public QWidget
{
    Q_OBJECT

public:
    explicit GaitPlanePicker(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    // The success rate per (dphi, theta) of a sweep; empty clears the picture.
    void setSweep(const std::vector<gaitlab::SweepSummary> &summaries);
    const std::vector<gaitlab::SweepSummary> &sweep() const { return m_sweep; }

    // Where a gait is drawn, and the gait at a point of the widget (clamped to the plane).
    QPointF pointFor(const gaitlab::GaitSpec &gait) const;
    gaitlab::GaitSpec gaitAt(QPointF point) const;
    QRectF plotRect() const;

    QSize sizeHint() const override { return {300, 260}; }
    QSize minimumSizeHint() const override { return {180, 160}; }

signals:
    // The user chose a gait: clicked a named one, clicked the plane or dropped the point.
    void gaitPicked(const gaitlab::GaitSpec &gait);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;

private:
    gaitlab::LegLayout legs() const;
    gaitlab::GaitSpec current() const;
    // The named gait whose marker is under the point, if any.
    const gaitlab::NamedGait *namedAt(QPointF point) const;

    QPointer<Simulation> m_simulation;
    std::vector<gaitlab::SweepSummary> m_sweep;
    std::vector<gaitlab::NamedGait> m_named;
    bool m_dragging = false;
    gaitlab::GaitSpec m_dragged;
};

Q_DECLARE_METATYPE(gaitlab::GaitSpec)
