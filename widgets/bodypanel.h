#pragma once

#include <QPointer>
#include <QWidget>

#include <array>

#include "leglayout.h"

class QButtonGroup;
class QCheckBox;
class QLabel;
class GaitPlanePicker;
class Simulation;

// The body and its gait (SPEC §12): 4, 6 or 8 legs, the gait plane with the body's named
// gaits, a check box per leg to break it (as a click on its foot in the robot view does),
// whether the gait generator adapts to lost legs, and what the adaptation chose: the gait,
// the robot's stability before and after and its heading change.
class BodyPanel : public QWidget
{
    Q_OBJECT

public:
    explicit BodyPanel(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    void refresh();

    GaitPlanePicker *gaitPlane() const { return m_plane; }
    QCheckBox *legBox(int leg) const { return m_legBoxes[std::size_t(leg)]; }
    QCheckBox *adaptBox() const { return m_adapt; }
    // The adaptation summary as shown ("adapted: Δφ …").
    QString adaptationText() const;

signals:
    // A refused change (e.g. failing the last leg), to show where messages are shown.
    void refused(const QString &message);

private:
    void showBody();

    QPointer<Simulation> m_simulation;
    QButtonGroup *m_bodies = nullptr;
    GaitPlanePicker *m_plane = nullptr;
    QLabel *m_gait = nullptr;
    std::array<QCheckBox *, gaitlab::kMaxLegs> m_legBoxes{};
    QCheckBox *m_adapt = nullptr;
    QLabel *m_adaptation = nullptr;
};
