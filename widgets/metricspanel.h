#pragma once

#include <QElapsedTimer>
#include <QPointer>
#include <QWidget>

#include "leglayout.h"

class QLabel;
class QTableWidget;
class Simulation;

// The numbers of the run: iteration and time, periods, a against −1/T, the measured gait per
// leg (phase, target, error, amplitude), correct/mirrored, walking speed and stability margin.
// Refreshes at most ten times a second.
class MetricsPanel : public QWidget
{
    Q_OBJECT

public:
    explicit MetricsPanel(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);
    void refresh();

    QString value(const QString &name) const;
    QTableWidget *legTable() const { return m_legs; }

private:
    // One table row per leg of the body, the rest hidden.
    void showLegs(const gaitlab::LegLayout &legs);

    QLabel *addRow(const QString &name, const QString &tip);

    QPointer<Simulation> m_simulation;
    QElapsedTimer m_sinceRefresh;
    QWidget *m_form = nullptr;
    QList<QPair<QString, QLabel *>> m_values;
    QTableWidget *m_legs = nullptr;
    gaitlab::LegLayout m_shownLegs = gaitlab::LegLayout::hexapod();
};
