#pragma once

#include <QPointF>
#include <QPointer>
#include <QWidget>

#include "hexapoddraw.h"

class Simulation;

// The Box2D hexapod seen from above, drawn with QPainter through the core's HexapodDraw
// interface: trunk, legs, stance feet filled and swing feet hollow, the support polygon
// (green when statically stable, red when not), the centre of mass and its trail. The camera
// rides on the trunk: forwards is up and the ground grid turns when the robot does. A click
// on a foot breaks that leg (it is lifted and drawn grey) or mends it.
class HexapodView : public QWidget
{
    Q_OBJECT

public:
    explicit HexapodView(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);

    // Pixels per metre and the world point at the centre of the view (the trunk).
    double scale() const;
    // The scale bar's length: the largest 1, 2 or 5 × 10^k metres not above about.
    static double scaleBarMetres(double about);
    gaitlab::Point2 cameraCentre() const;
    double cameraHeading() const; // the trunk's heading: the view turns with the robot
    // Where a world point (metres) is drawn in this widget.
    QPointF toView(gaitlab::Point2 world) const;
    double footRadius() const; // pixels
    // The leg whose foot is drawn within a few pixels of a point, or -1.
    int legAt(QPointF point) const;

    QSize sizeHint() const override { return {360, 360}; }
    QSize minimumSizeHint() const override { return {200, 200}; }

signals:
    // A click on a foot failed or restored its leg (SPEC §12); refusal is empty when done.
    void legToggled(int leg, bool failed, const QString &refusal);

protected:
    void paintEvent(QPaintEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;

private:
    class Painter;

    QPointer<Simulation> m_simulation;
};
