#pragma once

#include <functional>

#include <QElapsedTimer>
#include <QMainWindow>
#include <QTimer>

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
class QMenu;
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
    // The smallest window (and --size) the views are laid out for.
    static constexpr QSize kMinimumSize{640, 480};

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

    // Docks for a window of this size: below 1400 pixels wide the metrics tab with the
    // parameters on the left, so that the views keep their width.
    void arrangeForSize(const QSize &size);
    // The transient status message (plain text, elided; empty when none).
    QString statusMessage() const { return m_statusText; }
    void showStatus(const QString &message, int timeoutMs = 0);
    void clearStatus();
    // Learner state or settings changed since the last save or open.
    bool hasUnsavedChanges() const { return m_modified; }
    QMenu *speedMenu() const { return m_speedMenu; }
    void addRecentFile(const QString &path);
    QStringList recentFiles() const;
    // Saves the set-up (not the run) as a preset the Presets menu lists.
    bool savePreset(const QString &name, QString *error = nullptr);
    static QString userPresetFolder();
    QString aboutHtml() const;
    QString manualHtml() const;
    QString shortcutsHtml() const;

    // The views an animation or image can show, by the names --view takes ("hexapod",
    // "pulses", …, "window" for the whole window); null for an unknown name.
    QWidget *viewByName(const QString &name);
    static QStringList viewNames();
    // Records seconds of the named view as GIF or MP4 (by the suffix) while the run goes on;
    // progress goes to the window's progress bar and to onProgress (if given).
    bool recordAnimation(const QString &viewName, const QString &path, double seconds,
                         QString *error = nullptr,
                         const std::function<void(int, int)> &onProgress = {});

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
    void savePresetInteractively();
    void updateRecentMenu();
    void showHelpText(const QString &title, const QString &html);
    void recordInteractively();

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
    QLabel *m_messageLabel = nullptr;
    QTimer m_messageTimer;
    QElapsedTimer m_statusClock;
    QString m_statusText;
    QMenu *m_speedMenu = nullptr;
    QMenu *m_recentMenu = nullptr;
    QMenu *m_presetMenu = nullptr;
    class QProgressBar *m_recordProgress = nullptr;
    class AnimationRecorder *m_recorder = nullptr;
    bool m_modified = false;
    Autosave *m_autosave = nullptr;
    QString m_sessionName;
    bool m_persistent = false;
};
