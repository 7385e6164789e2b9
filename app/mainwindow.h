#pragma once

#include <QMainWindow>

#include "sessionfile.h"

class Autosave;
class GaitDiagram;
class HexapodView;
class LimitCycleView;
class MessageBanner;
class BodyPanel;
class MetricsPanel;
class ParameterPanel;
class PhaseCircleView;
class PhaseSpeedChart;
class PulseChart;
class PulsePeakChart;
class QDockWidget;
class QLabel;
class QSplitter;
class QTabWidget;
class Simulation;
class SweepPanel;

// The GaitLab window: the views of one Simulation around the parameter panel and metrics,
// menus for sessions, presets and export, a banner for diverged runs. Layout and the last
// settings persist in QSettings when setPersistent(true) (the executable; tests leave it off).
class MainWindow : public QMainWindow
{
    Q_OBJECT

public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    Simulation *simulation() const { return m_simulation; }
    LimitCycleView *limitCycleView() const { return m_limitCycle; }
    PhaseCircleView *phaseCircleView() const { return m_phaseCircle; }
    PulseChart *pulseChart() const { return m_pulses; }
    PhaseSpeedChart *phaseSpeedChart() const { return m_phaseSpeed; }
    PulsePeakChart *pulsePeakChart() const { return m_pulsePeaks; }
    HexapodView *hexapodView() const { return m_hexapod; }
    GaitDiagram *gaitDiagram() const { return m_gaitDiagram; }
    ParameterPanel *parameterPanel() const { return m_panel; }
    MetricsPanel *metricsPanel() const { return m_metrics; }
    MessageBanner *banner() const { return m_banner; }
    SweepPanel *sweepPanel() const { return m_sweep; }

    Session currentSession() const;
    // Refused sessions keep the current state; the reason goes to *error and the banner.
    bool applySession(const Session &session, QString *error = nullptr);
    bool openSession(const QString &path, QString *error = nullptr);
    bool saveSession(const QString &path, QString *error = nullptr);
    bool exportTraces(const QString &path, QString *error = nullptr);
    // The thesis figures (all when ids is empty) with the window's seed, behind a progress
    // dialog that can cancel (File > Export thesis figures).
    bool exportThesisFigures(const QString &directory, const QStringList &ids = {},
                             QString *error = nullptr);

    // Pulls every view up to date now (the screenshot mode; normally the frame timer does).
    void refreshViews();

    void setPersistent(bool persistent) { m_persistent = persistent; }
    void restorePersistentState();
    void savePersistentState() const;
    // Autosave every minute into the application data folder; offer a crash's leftovers.
    void startAutosave();
    void offerRecovery();
    // This window's autosave, made on first use.
    Autosave *autosave();

protected:
    void closeEvent(QCloseEvent *event) override;

private:
    void buildViews();
    void buildDocks();
    void buildMenus();
    void updateStatus();
    void showProblem(const QString &message);
    void openSessionInteractively();
    void saveSessionInteractively();
    void exportTracesInteractively();
    void exportWindowInteractively();
    void exportThesisFiguresInteractively();
    void loadPreset(const QString &resource);

    Simulation *m_simulation = nullptr;
    LimitCycleView *m_limitCycle = nullptr;
    PhaseCircleView *m_phaseCircle = nullptr;
    PulseChart *m_pulses = nullptr;
    PulsePeakChart *m_pulsePeaks = nullptr;
    QTabWidget *m_slowTabs = nullptr;
    PhaseSpeedChart *m_phaseSpeed = nullptr;
    HexapodView *m_hexapod = nullptr;
    GaitDiagram *m_gaitDiagram = nullptr;
    ParameterPanel *m_panel = nullptr;
    MetricsPanel *m_metrics = nullptr;
    MessageBanner *m_banner = nullptr;
    QTabWidget *m_tabs = nullptr;
    SweepPanel *m_sweep = nullptr;
    QSplitter *m_rows = nullptr;
    QSplitter *m_top = nullptr;
    QSplitter *m_bottom = nullptr;
    QSplitter *m_bottomRight = nullptr;
    QDockWidget *m_panelDock = nullptr;
    QDockWidget *m_metricsDock = nullptr;
    QDockWidget *m_bodyDock = nullptr;
    BodyPanel *m_body = nullptr;
    QLabel *m_statusLabel = nullptr;
    Autosave *m_autosave = nullptr;
    QString m_sessionName;
    bool m_persistent = false;
};
