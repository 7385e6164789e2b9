#pragma once

class QPainter;

#include <QPointF>
#include <QPointer>
#include <QWidget>

class Simulation;

// The legs on the phase circle (thesis Figs. 2, 17c): for PLM the weights m_i as coloured
// dots and the estimated phase phi-hat as a hand; for SNM the measured leg phases. Targets
// (SPEC §1) are hollow rings aligned to leg 4; the legend lists each leg's gait error.
// Angles run counter-clockwise from the 3 o'clock position.
class PhaseCircleView : public QWidget
{
    Q_OBJECT

public:
    explicit PhaseCircleView(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);

    QPointF circleCentre() const;
    double circleRadius() const;
    static constexpr double kDotRadius = 7.0;

    QSize sizeHint() const override { return {420, 320}; }
    QSize minimumSizeHint() const override { return {220, 180}; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    static void drawLegMarker(QPainter &painter, int leg, QPointF at, double radius);
    QRectF circleArea() const;

    QPointer<Simulation> m_simulation;
};
