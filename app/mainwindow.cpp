#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QIcon>
#include <QInputDialog>
#include <QLabel>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressBar>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QScreen>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTextBrowser>
#include <QVBoxLayout>

#include <cmath>
#include <functional>

#include "animationrecorder.h"
#include "atomicfile.h"
#include "autosave.h"
#include "bodypanel.h"
#include "gaitdiagram.h"
#include "gaitplanepicker.h"
#include "hexapodview.h"
#include "limitcycleview.h"
#include "messagebanner.h"
#include "metricspanel.h"
#include "parameterpanel.h"
#include "phasecircleview.h"
#include "phasespeedchart.h"
#include "pulsechart.h"
#include "pulsepeakchart.h"
#include "simulation.h"
#include "sweeppanel.h"
#include "thesisfigures.h"
#include "tracecsv.h"
#include "viewexporter.h"

using namespace gaitlab;

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent)
{
    setWindowTitle(tr("GaitLab"));
    // The application icon (resources/icons, also installed into the hicolor theme).
    QIcon icon;
    for (const int size : {16, 22, 24, 32, 48, 64, 128, 256})
        icon.addFile(QStringLiteral(":/icons/gaitlab-%1.png").arg(size), QSize(size, size));
    setWindowIcon(icon);
    m_simulation = new Simulation(this);
    buildViews();
    buildDocks();
    buildMenus();

    // Messages left, elided to the room they have (the whole text in the tooltip); the run's
    // status right. Both plain text: names and file contents are never read as markup.
    m_messageLabel = new QLabel(this);
    m_messageLabel->setObjectName(QStringLiteral("statusMessage"));
    m_messageLabel->setTextFormat(Qt::PlainText);
    m_messageLabel->setMinimumWidth(40);
    m_messageLabel->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    statusBar()->addWidget(m_messageLabel, 1);
    m_messageTimer.setSingleShot(true);
    connect(&m_messageTimer, &QTimer::timeout, this, &MainWindow::clearStatus);
    m_recordProgress = new QProgressBar(this);
    m_recordProgress->setObjectName(QStringLiteral("recordProgress"));
    m_recordProgress->setMaximumWidth(220);
    m_recordProgress->setFormat(tr("recording %p%"));
    m_recordProgress->hide();
    // Not in the frames of a whole-window recording (ViewExporter leaves it out).
    m_recordProgress->setProperty("gaitlabExportHidden", true);
    statusBar()->addPermanentWidget(m_recordProgress);
    m_statusLabel = new QLabel(this);
    m_statusLabel->setObjectName(QStringLiteral("runStatus"));
    m_statusLabel->setTextFormat(Qt::PlainText);
    statusBar()->addPermanentWidget(m_statusLabel);
    connect(m_simulation, &Simulation::stateAdvanced, this, [this] {
        m_modified = true;
        if (!m_statusClock.isValid() || m_statusClock.elapsed() >= 100)
            updateStatus();
    });
    connect(m_simulation, &Simulation::runningChanged, this, &MainWindow::updateStatus);
    connect(m_simulation, &Simulation::speedChanged, this, &MainWindow::updateStatus);
    connect(m_simulation, &Simulation::configurationChanged, this, [this] {
        m_modified = true;
        updateStatus();
    });
    connect(m_simulation, &Simulation::diverged, this, [this](const QString &message) {
        m_banner->showMessage(tr("<b>The run diverged.</b> %1").arg(message.toHtmlEscaped()),
                              tr("Reset"));
        showStatus(message);
    });
    connect(m_simulation, &Simulation::runRefused, this, [this](const QString &reason) {
        m_banner->showMessage(tr("<b>Not resumed.</b> %1").arg(reason.toHtmlEscaped()),
                              tr("Reset"));
        showStatus(reason, 10000);
    });
    connect(m_simulation, &Simulation::resumed, this,
            [this](const QString &message) { showStatus(message, 8000); });
    // A reset, a new method or a resumed run makes every older message stale.
    connect(m_simulation, &Simulation::wasReset, this, [this] {
        if (!m_simulation->divergence())
            m_banner->hide();
        clearStatus();
    });
    connect(m_simulation, &Simulation::methodChanged, this, &MainWindow::clearStatus);
    connect(m_banner, &MessageBanner::actionTriggered, this, [this] {
        if (m_simulation->divergence())
            m_simulation->reset();
        m_banner->hide();
    });
    // Refused input is reported in one place, the parameter panel (it names the range).
    setMinimumSize(kMinimumSize);
    // The first window fits the screen it opens on (QT_SCALE_FACTOR=2 on a 2880x1800 screen
    // leaves 1440x900 logical pixels); restorePersistentState() may replace it.
    QSize first(1500, 940);
    if (const QScreen *screen = this->screen() ? this->screen() : QGuiApplication::primaryScreen())
        first = first.boundedTo(screen->availableGeometry().size() * 0.92)
                    .expandedTo(kMinimumSize)
                    .boundedTo(screen->availableGeometry().size());
    resize(first);
    arrangeForSize(first);
    updateStatus();
    m_modified = false;
}

MainWindow::~MainWindow() = default;

void MainWindow::buildViews()
{
    m_limitCycle = new LimitCycleView;
    m_phaseCircle = new PhaseCircleView;
    m_pulses = new PulseChart;
    m_phaseSpeed = new PhaseSpeedChart;
    m_hexapod = new HexapodView;
    m_gaitDiagram = new GaitDiagram;
    m_pulsePeaks = new PulsePeakChart;
    const struct
    {
        QWidget *view;
        const char *name;
    } views[] = {
        {m_limitCycle, QT_TR_NOOP("Limit cycle")},   {m_phaseCircle, QT_TR_NOOP("Phase circle")},
        {m_hexapod, QT_TR_NOOP("Hexapod")},          {m_pulses, QT_TR_NOOP("Pulses")},
        {m_gaitDiagram, QT_TR_NOOP("Gait diagram")}, {m_phaseSpeed, QT_TR_NOOP("Phase speed")},
        {m_pulsePeaks, QT_TR_NOOP("Pulse peaks")}};
    for (const auto &v : views) {
        v.view->setObjectName(
            QString::fromLatin1(v.name).toLower().replace(QLatin1Char(' '), QLatin1Char('-')));
        v.view->setAccessibleName(tr(v.name));
        ViewExporter::attach(v.view, tr(v.name));
    }
    m_limitCycle->setSimulation(m_simulation);
    m_phaseCircle->setSimulation(m_simulation);
    m_pulses->setSimulation(m_simulation);
    m_phaseSpeed->setSimulation(m_simulation);
    m_hexapod->setSimulation(m_simulation);
    m_gaitDiagram->setSimulation(m_simulation);
    m_pulsePeaks->setSimulation(m_simulation);

    m_top = new QSplitter(Qt::Horizontal);
    m_top->addWidget(m_limitCycle);
    m_top->addWidget(m_phaseCircle);
    m_top->addWidget(m_hexapod);
    m_top->setStretchFactor(0, 5);
    m_top->setStretchFactor(1, 4);
    m_top->setStretchFactor(2, 4);
    m_bottomRight = new QSplitter(Qt::Vertical);
    m_bottomRight->addWidget(m_gaitDiagram);
    // a(t) is the PLM's; the pulse peaks (thesis Figs. 26, 27) tell both methods' progress.
    m_slowTabs = new QTabWidget;
    m_slowTabs->setDocumentMode(true);
    m_slowTabs->setTabPosition(QTabWidget::South);
    m_slowTabs->addTab(m_phaseSpeed, tr("Phase speed a(t)"));
    m_slowTabs->addTab(m_pulsePeaks, tr("Pulse peaks"));
    m_bottomRight->addWidget(m_slowTabs);
    connect(m_simulation, &Simulation::methodChanged, this, [this](Method method) {
        m_slowTabs->setCurrentWidget(method == Method::Plm ? static_cast<QWidget *>(m_phaseSpeed)
                                                           : m_pulsePeaks);
    });
    m_bottom = new QSplitter(Qt::Horizontal);
    m_bottom->addWidget(m_pulses);
    m_bottom->addWidget(m_bottomRight);
    m_bottom->setStretchFactor(0, 3);
    m_bottom->setStretchFactor(1, 2);
    m_rows = new QSplitter(Qt::Vertical);
    m_rows->addWidget(m_top);
    m_rows->addWidget(m_bottom);
    m_rows->setStretchFactor(0, 1);
    m_rows->setStretchFactor(1, 1);
    for (QSplitter *splitter : {m_top, m_bottom, m_bottomRight, m_rows})
        splitter->setChildrenCollapsible(false);
    m_top->setSizes({440, 320, 320});
    m_bottom->setSizes({560, 440});
    m_bottomRight->setSizes({220, 240});
    m_rows->setSizes({470, 430});

    auto *live = new QWidget;
    auto *layout = new QVBoxLayout(live);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    m_banner = new MessageBanner(live);
    layout->addWidget(m_banner);
    layout->addWidget(m_rows, 1);

    m_tabs = new QTabWidget;
    m_tabs->setDocumentMode(true);
    m_tabs->addTab(live, tr("Live"));
    m_sweep = new SweepPanel;
    m_sweep->setObjectName(QStringLiteral("sweep"));
    m_tabs->addTab(m_sweep, tr("Gait sweep"));
    // A sweep starts from the method and hyperparameters of the live learner.
    connect(m_tabs, &QTabWidget::currentChanged, this, [this](int index) {
        if (m_tabs->widget(index) != m_sweep || m_sweep->isRunning())
            return;
        gaitlab::SweepSpec spec = m_sweep->spec();
        spec.method = m_simulation->method();
        spec.settings = m_simulation->settings();
        // The live body and its θ (SPEC §12); "sweep θ" maps the whole plane instead.
        spec.legs = m_simulation->legs();
        spec.thetas = {m_simulation->requestedGait().theta};
        m_sweep->setSpec(spec);
    });
    // A map of the gait plane becomes the picture behind the gait-plane picker.
    connect(m_sweep, &SweepPanel::finished, this, [this](bool cancelled) {
        if (!cancelled && m_body && m_sweep->isTwoDimensional() &&
            m_sweep->spec().legs == m_simulation->legs())
            m_body->gaitPlane()->setSweep(m_sweep->summaries());
    });
    setCentralWidget(m_tabs);
}

void MainWindow::buildDocks()
{
    m_panel = new ParameterPanel;
    m_panel->setSimulation(m_simulation);
    auto *scroll = new QScrollArea;
    scroll->setWidget(m_panel);
    scroll->setWidgetResizable(true);
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    scroll->setMinimumWidth(160);
    m_panelDock = new QDockWidget(tr("Parameters"), this);
    m_panelDock->setObjectName(QStringLiteral("parametersDock"));
    m_panelDock->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, m_panelDock);

    m_metrics = new MetricsPanel;
    m_metrics->setSimulation(m_simulation);
    auto *metricsScroll = new QScrollArea;
    metricsScroll->setWidget(m_metrics);
    metricsScroll->setWidgetResizable(true);
    metricsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAsNeeded);
    metricsScroll->setMinimumWidth(160);
    m_metricsDock = new QDockWidget(tr("Metrics"), this);
    m_metricsDock->setObjectName(QStringLiteral("metricsDock"));
    m_metricsDock->setWidget(metricsScroll);
    addDockWidget(Qt::RightDockWidgetArea, m_metricsDock);

    // SPEC §12: the body, the gait plane and lost legs, beside the metrics.
    m_body = new BodyPanel;
    m_body->setSimulation(m_simulation);
    m_bodyDock = new QDockWidget(tr("Body and gait"), this);
    m_bodyDock->setObjectName(QStringLiteral("bodyDock"));
    m_bodyDock->setWidget(m_body);
    addDockWidget(Qt::RightDockWidgetArea, m_bodyDock);
    tabifyDockWidget(m_metricsDock, m_bodyDock);
    m_metricsDock->raise();
    connect(m_body, &BodyPanel::refused, this,
            [this](const QString &message) { statusBar()->showMessage(message, 8000); });
    connect(m_hexapod, &HexapodView::legToggled, this,
            [this](int leg, bool failed, const QString &refusal) {
                statusBar()->showMessage(
                    refusal.isEmpty()
                        ? (failed ? tr("Leg %1 broken: the gait re-organises").arg(leg + 1)
                                  : tr("Leg %1 mended").arg(leg + 1))
                        : refusal,
                    8000);
            });
}

void MainWindow::buildMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->addAction(tr("&Open session…"), QKeySequence::Open, this,
                    &MainWindow::openSessionInteractively);
    file->addAction(tr("&Save session…"), QKeySequence::Save, this,
                    &MainWindow::saveSessionInteractively);
    QMenu *presets = file->addMenu(tr("&Presets"));
    const QDir presetDir(QStringLiteral(":/presets"));
    for (const QString &name :
         presetDir.entryList({QStringLiteral("*.gaitlab")}, QDir::Files, QDir::Name)) {
        const QString path = presetDir.filePath(name);
        QString title = QFileInfo(name).completeBaseName();
        QString error;
        if (const auto session = SessionFile::load(path, &error);
            session && !session->name.isEmpty())
            title = session->name;
        presets->addAction(title, this, [this, path] { loadPreset(path); });
    }
    // The user's own presets (File › Save as preset…), from the application data folder.
    const QDir userPresets(userPresetFolder());
    const QStringList own =
        userPresets.entryList({QStringLiteral("*.gaitlab")}, QDir::Files, QDir::Name);
    if (!own.isEmpty())
        presets->addSeparator();
    for (const QString &name : own) {
        const QString path = userPresets.filePath(name);
        presets->addAction(QFileInfo(name).completeBaseName(), this,
                           [this, path] { loadPreset(path); });
    }
    presets->setEnabled(!presets->isEmpty());
    m_presetMenu = presets;
    file->addAction(tr("Save as p&reset…"), this, &MainWindow::savePresetInteractively);
    m_recentMenu = file->addMenu(tr("Open &recent"));
    updateRecentMenu();
    file->addSeparator();
    QMenu *exportMenu = file->addMenu(tr("&Export"));
    const struct
    {
        QWidget *view;
        QString name;
    } views[] = {{m_limitCycle, tr("Limit cycle")},   {m_phaseCircle, tr("Phase circle")},
                 {m_hexapod, tr("Hexapod")},          {m_pulses, tr("Pulses")},
                 {m_gaitDiagram, tr("Gait diagram")}, {m_phaseSpeed, tr("Phase speed")},
                 {m_pulsePeaks, tr("Pulse peaks")}};
    for (const auto &v : views)
        ViewExporter::addActions(exportMenu->addMenu(v.name), v.view, v.name);
    ViewExporter::addActions(exportMenu->addMenu(tr("Δφ sweep")), m_sweep->chartView(),
                             tr("Δφ sweep"));
    exportMenu->addSeparator();
    exportMenu->addAction(tr("Whole window as PNG…"), this, &MainWindow::exportWindowInteractively);
    file->addAction(tr("Record &animation (GIF%1)…")
                        .arg(AnimationRecorder::ffmpeg().isEmpty() ? QString() : tr(" or MP4")),
                    QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A), this,
                    &MainWindow::recordInteractively);
    exportMenu->addAction(
        tr("Trace as CSV (the last %1 iterations)…").arg(Simulation::kTraceCapacity), this,
        &MainWindow::exportTracesInteractively);
    file->addAction(tr("Export &thesis figures…"), this,
                    &MainWindow::exportThesisFiguresInteractively);
    file->addSeparator();
    file->addAction(tr("&Quit"), QKeySequence::Quit, this, &QWidget::close);

    QMenu *run = menuBar()->addMenu(tr("&Run"));
    QAction *play = run->addAction(tr("&Play / pause"));
    play->setShortcut(Qt::Key_Space);
    connect(play, &QAction::triggered, this,
            [this] { m_simulation->setRunning(!m_simulation->isRunning()); });
    QAction *step = run->addAction(tr("&Step one iteration"));
    step->setShortcut(Qt::Key_Period);
    connect(step, &QAction::triggered, this, [this] {
        m_simulation->pause();
        m_simulation->step(1);
    });
    QAction *step100 = run->addAction(tr("Step one &period"));
    step100->setShortcut(Qt::SHIFT | Qt::Key_Period);
    connect(step100, &QAction::triggered, this, [this] {
        m_simulation->pause();
        const double period = m_simulation->cpgPeriod();
        m_simulation->step(period > 0.0 ? std::int64_t(period / m_simulation->settings().dt + 0.5)
                                        : 222);
    });
    run->addAction(tr("&Reset learner"), QKeySequence(Qt::CTRL | Qt::Key_R), this,
                   [this] { m_simulation->reset(); });
    run->addAction(tr("Reset &robot"), this, [this] { m_simulation->resetWalk(); });
    run->addAction(tr("Perturb &CPG"), QKeySequence(Qt::CTRL | Qt::Key_K), this,
                   [this] { m_simulation->perturbCpg(); });
    run->addSeparator();
    // Every decade of the speed range, on Ctrl+1 … Ctrl+6; Ctrl++ and Ctrl+- step by 10×.
    QMenu *speeds = run->addMenu(tr("S&peed"));
    int key = Qt::Key_1;
    for (double speed : {0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}) {
        QAction *action = speeds->addAction(tr("%1").arg(Simulation::formatSpeed(speed)), this,
                                            [this, speed] { m_simulation->setSpeed(speed); });
        action->setShortcut(QKeySequence(Qt::CTRL | Qt::Key(key++)));
        action->setData(speed);
    }
    speeds->addSeparator();
    speeds->addAction(tr("Faster (×10)"), QKeySequence(Qt::CTRL | Qt::Key_Plus), this,
                      [this] { m_simulation->setSpeed(m_simulation->speed() * 10.0); });
    speeds->addAction(tr("Slower (÷10)"), QKeySequence(Qt::CTRL | Qt::Key_Minus), this,
                      [this] { m_simulation->setSpeed(m_simulation->speed() / 10.0); });
    m_speedMenu = speeds;

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_panelDock->toggleViewAction());
    view->addAction(m_metricsDock->toggleViewAction());
    view->addAction(m_bodyDock->toggleViewAction());
    QMenu *projection = view->addMenu(tr("Limit-cycle &projection"));
    for (int p = 0; p < LimitCycleView::ProjectionCount; ++p)
        projection->addAction(
            LimitCycleView::projectionName(LimitCycleView::Projection(p)), this,
            [this, p] { m_limitCycle->setProjection(LimitCycleView::Projection(p)); });

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("GaitLab &manual"), QKeySequence::HelpContents, this,
                    [this] { showHelpText(tr("GaitLab manual"), manualHtml()); });
    help->addAction(tr("&Keyboard shortcuts"), this,
                    [this] { showHelpText(tr("Keyboard shortcuts"), shortcutsHtml()); });
    help->addSeparator();
    help->addAction(tr("&About GaitLab"), this,
                    [this] { QMessageBox::about(this, tr("About GaitLab"), aboutHtml()); });
}

void MainWindow::exportThesisFiguresInteractively()
{
    const QString directory =
        QFileDialog::getExistingDirectory(this, tr("Export thesis figures into"), QDir::homePath());
    if (directory.isEmpty())
        return;
    QString error;
    if (exportThesisFigures(directory, {}, &error))
        statusBar()->showMessage(
            tr("Thesis figures written to %1").arg(QDir(directory).filePath("index.html")), 8000);
    else if (error != QLatin1String("cancelled"))
        QMessageBox::warning(this, tr("Export thesis figures"),
                             tr("The figures could not be written: %1").arg(error));
}

bool MainWindow::exportThesisFigures(const QString &directory, const QStringList &ids,
                                     QString *error)
{
    const bool wasRunning = m_simulation->isRunning();
    m_simulation->pause();
    QProgressDialog dialog(tr("Regenerating the thesis figures…"), tr("Cancel"), 0,
                           int(ids.isEmpty() ? ThesisFigures::ids().size() : ids.size()), this);
    dialog.setWindowTitle(tr("Export thesis figures"));
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(0);
    ThesisFigures figures(m_simulation->seed());
    const bool ok = figures.generate(
        directory, ids,
        [&dialog](int done, int total, const QString &step) {
            dialog.setMaximum(total);
            dialog.setValue(done);
            dialog.setLabelText(tr("Regenerating the thesis figures: %1").arg(step));
            QApplication::processEvents();
            return !dialog.wasCanceled();
        },
        error);
    dialog.reset();
    m_simulation->setRunning(wasRunning);
    return ok;
}

void MainWindow::updateStatus()
{
    const LearnerState &s = m_simulation->state();
    m_statusLabel->setText(
        tr("%1 · %2 · Δφ %3 · iteration %4 · t %5 s · %6")
            .arg(QString::fromLatin1(methodName(m_simulation->method())).toUpper())
            .arg(m_sessionName.isEmpty() ? tr("seed %1").arg(m_simulation->seed()) : m_sessionName)
            .arg(m_simulation->dphi(), 0, 'f', 4)
            .arg(s.iteration)
            .arg(s.time, 0, 'f', 2)
            .arg(m_simulation->isRunning()
                     ? tr("running %1").arg(Simulation::formatSpeed(m_simulation->speed()))
                     : tr("paused (%1)").arg(Simulation::formatSpeed(m_simulation->speed()))));
    m_statusClock.start();
}

void MainWindow::refreshViews()
{
    m_limitCycle->refresh();
    m_pulses->refresh();
    m_phaseSpeed->refresh();
    m_pulsePeaks->refresh();
    m_metrics->refresh();
    m_phaseCircle->update();
    m_hexapod->update();
    m_gaitDiagram->update();
    updateStatus();
}

void MainWindow::showStatus(const QString &message, int timeoutMs)
{
    m_statusText = message;
    m_messageLabel->setToolTip(message);
    m_messageLabel->setText(m_messageLabel->fontMetrics().elidedText(
        message, Qt::ElideRight, std::max(40, m_messageLabel->width())));
    if (timeoutMs > 0)
        m_messageTimer.start(timeoutMs);
    else
        m_messageTimer.stop();
}

void MainWindow::clearStatus()
{
    m_messageTimer.stop();
    m_statusText.clear();
    m_messageLabel->clear();
    m_messageLabel->setToolTip(QString());
}

void MainWindow::arrangeForSize(const QSize &size)
{
    // Below 1400 pixels the metrics share the left dock with the parameters (as tabs), so
    // that the views keep the width; above, each panel has its side.
    const bool narrow = size.width() < 1400;
    if (narrow) {
        if (dockWidgetArea(m_metricsDock) != Qt::LeftDockWidgetArea ||
            tabifiedDockWidgets(m_panelDock).isEmpty()) {
            addDockWidget(Qt::LeftDockWidgetArea, m_metricsDock);
            tabifyDockWidget(m_panelDock, m_metricsDock);
            addDockWidget(Qt::LeftDockWidgetArea, m_bodyDock);
            tabifyDockWidget(m_metricsDock, m_bodyDock);
            m_panelDock->raise();
        }
    } else if (!tabifiedDockWidgets(m_panelDock).isEmpty()) {
        addDockWidget(Qt::RightDockWidgetArea, m_metricsDock);
        addDockWidget(Qt::RightDockWidgetArea, m_bodyDock);
        tabifyDockWidget(m_metricsDock, m_bodyDock);
        m_metricsDock->raise();
    }
    const int side = std::clamp(int(size.width() * 0.26), 200, 320);
    resizeDocks({m_panelDock}, {side}, Qt::Horizontal);
    if (!narrow)
        resizeDocks({m_metricsDock}, {side}, Qt::Horizontal);
}

void MainWindow::showProblem(const QString &message)
{
    m_banner->showMessage(message.toHtmlEscaped(), QString());
    showStatus(message, 10000);
}

Session MainWindow::currentSession() const
{
    Session session;
    session.method = m_simulation->method();
    // The gait asked for: while legs are lost the learner may follow an adapted one.
    session.dphi = m_simulation->requestedGait().dphi;
    session.theta = m_simulation->requestedGait().theta;
    session.legs = m_simulation->legs();
    session.failedLegs = m_simulation->failedLegs();
    session.adapt = m_simulation->adapts();
    session.seed = m_simulation->seed();
    session.settings = m_simulation->settings();
    session.state = m_simulation->state();
    session.name = m_sessionName;
    return session;
}

bool MainWindow::applySession(const Session &session, QString *error)
{
    const QString problem = m_simulation->configure(
        session.method, session.legs, {session.dphi, session.theta}, session.seed, session.settings,
        session.state, session.failedLegs, session.adapt);
    if (!problem.isEmpty()) {
        if (error)
            *error = problem;
        return false;
    }
    m_sessionName = session.name;
    m_banner->hide();
    clearStatus();
    refreshViews();
    m_modified = false;
    return true;
}

bool MainWindow::openSession(const QString &path, QString *error)
{
    QString problem;
    const auto session = SessionFile::load(path, &problem);
    if (session && applySession(*session, &problem)) {
        if (!path.startsWith(QLatin1Char(':')))
            addRecentFile(path);
        return true;
    }
    const QString message = tr("%1 was not loaded: %2. The current state is kept.")
                                .arg(QFileInfo(path).fileName(), problem);
    showProblem(message);
    if (error)
        *error = message;
    return false;
}

bool MainWindow::saveSession(const QString &path, QString *error)
{
    QString problem;
    if (SessionFile::save(path, currentSession(), &problem)) {
        showStatus(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
        m_modified = false;
        addRecentFile(path);
        return true;
    }
    const QString message = tr("The session was not saved: %1").arg(problem);
    showProblem(message);
    if (error)
        *error = message;
    return false;
}

bool MainWindow::exportTraces(const QString &path, QString *error)
{
    AtomicFile file(path);
    bool ok = file.open() && file.write(QByteArray::fromStdString(TraceCsv::header(
                                            m_simulation->method(), m_simulation->legs().count())) +
                                        '\n');
    const auto &trace = m_simulation->trace();
    const double dt = m_simulation->settings().dt;
    for (std::size_t i = 0; ok && i < trace.size(); ++i)
        ok = file.write(QByteArray::fromStdString(TraceCsv::row(trace.at(i), dt)) + '\n');
    if (ok && file.commit())
        return true;
    if (error)
        *error = file.errorString();
    return false;
}

void MainWindow::openSessionInteractively()
{
    QSettings settings;
    const QString path = QFileDialog::getOpenFileName(
        this, tr("Open session"),
        settings.value(QStringLiteral("files/sessions"), QDir::homePath()).toString(),
        tr("GaitLab sessions (*.gaitlab);;All files (*)"));
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/sessions"), QFileInfo(path).absolutePath());
    QString error;
    if (openSession(path, &error))
        showStatus(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
}

void MainWindow::saveSessionInteractively()
{
    QSettings settings;
    const QString dir =
        settings.value(QStringLiteral("files/sessions"), QDir::homePath()).toString();
    QString path = QFileDialog::getSaveFileName(
        this, tr("Save session"), QDir(dir).filePath(QStringLiteral("session.gaitlab")),
        tr("GaitLab sessions (*.gaitlab)"));
    if (path.isEmpty())
        return;
    if (!path.endsWith(QStringLiteral(".gaitlab")))
        path += QStringLiteral(".gaitlab");
    settings.setValue(QStringLiteral("files/sessions"), QFileInfo(path).absolutePath());
    saveSession(path);
}

void MainWindow::exportTracesInteractively()
{
    const QString path = QFileDialog::getSaveFileName(
        this, tr("Export traces as CSV"),
        QDir::home().filePath(QStringLiteral("gaitlab-trace.csv")), tr("CSV files (*.csv)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!exportTraces(path, &error))
        showProblem(tr("The traces were not exported: %1").arg(error));
    else
        showStatus(tr("Wrote the last %1 iterations (the trace keeps %2) to %3")
                       .arg(m_simulation->trace().size())
                       .arg(Simulation::kTraceCapacity)
                       .arg(QDir::toNativeSeparators(path)),
                   8000);
}

void MainWindow::exportWindowInteractively()
{
    ViewExporter::exportPngInteractively(this, tr("GaitLab window"), this);
}

void MainWindow::loadPreset(const QString &resource)
{
    QString error;
    if (openSession(resource, &error))
        showStatus(tr("Preset: %1").arg(m_sessionName), 5000);
}

void MainWindow::restorePersistentState()
{
    QSettings settings;
    restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray());
    restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    m_rows->restoreState(settings.value(QStringLiteral("window/rows")).toByteArray());
    m_top->restoreState(settings.value(QStringLiteral("window/top")).toByteArray());
    m_bottom->restoreState(settings.value(QStringLiteral("window/bottom")).toByteArray());
    m_bottomRight->restoreState(settings.value(QStringLiteral("window/bottomRight")).toByteArray());
    // Every stored value is checked: the file is outside input (edited by hand, written by
    // another version); a value that does not read back or lies outside its range is dropped.
    const auto storedNumber = [&settings](const QString &key, double fallback, double min,
                                          double max) {
        const QVariant stored = settings.value(key);
        bool ok = false;
        const double value = stored.toDouble(&ok);
        return stored.isValid() && ok && std::isfinite(value) && value >= min && value <= max
                   ? value
                   : fallback;
    };
    m_limitCycle->setProjection(LimitCycleView::Projection(int(storedNumber(
        QStringLiteral("view/projection"), 0, 0, int(LimitCycleView::ProjectionCount) - 1))));

    // The last learner set-up (not its state: that is what sessions and autosave are for).
    Session session = currentSession();
    session.state.reset();
    const auto method =
        parseMethod(settings.value(QStringLiteral("learner/method"), QStringLiteral("plm"))
                        .toString()
                        .toStdString());
    if (method)
        session.method = *method;
    const double dphi = storedNumber(QStringLiteral("learner/dphi"), session.dphi, 0.0, kPi);
    if (!validateDphi(dphi))
        session.dphi = dphi;
    bool seedOk = false;
    const qulonglong seed = settings.value(QStringLiteral("learner/seed")).toULongLong(&seedOk);
    if (seedOk)
        session.seed = seed;
    for (const ParameterInfo &info : parameterTable())
        session.settings.*info.field =
            storedNumber(QStringLiteral("learner/settings/%1").arg(QString::fromUtf8(info.key)),
                         session.settings.*info.field, info.min, info.max);
    QString error;
    if (!applySession(session, &error))
        showStatus(tr("The stored settings were not used: %1").arg(error), 8000);
    m_simulation->setSpeed(storedNumber(QStringLiteral("run/speed"), 1.0, Simulation::kMinSpeed,
                                        Simulation::kMaxSpeed));
}

void MainWindow::savePersistentState() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/rows"), m_rows->saveState());
    settings.setValue(QStringLiteral("window/top"), m_top->saveState());
    settings.setValue(QStringLiteral("window/bottom"), m_bottom->saveState());
    settings.setValue(QStringLiteral("window/bottomRight"), m_bottomRight->saveState());
    settings.setValue(QStringLiteral("view/projection"), int(m_limitCycle->projection()));
    settings.setValue(QStringLiteral("learner/method"),
                      QString::fromLatin1(methodName(m_simulation->method())));
    settings.setValue(QStringLiteral("learner/dphi"), m_simulation->dphi());
    settings.setValue(QStringLiteral("learner/seed"), qulonglong(m_simulation->seed()));
    for (const ParameterInfo &info : parameterTable())
        settings.setValue(QStringLiteral("learner/settings/%1").arg(QString::fromUtf8(info.key)),
                          m_simulation->settings().*info.field);
    settings.setValue(QStringLiteral("run/speed"), m_simulation->speed());
}

Autosave *MainWindow::autosave()
{
    if (!m_autosave) {
        m_autosave = new Autosave(this);
        m_autosave->setSource([this] { return currentSession(); });
        connect(m_autosave, &Autosave::saveFailed, this,
                [this](const QString &message) { showStatus(message, 10000); });
    }
    return m_autosave;
}

void MainWindow::startAutosave()
{
    autosave()->start();
}

void MainWindow::offerRecovery()
{
    // Each autosave no running window owns, newest first; the one restored becomes this
    // window's autosave (kept on disk until the next autosave replaces it), the declined ones
    // are removed, and those after a restored one wait for the next window.
    for (const QString &path : autosave()->orphans()) {
        QString error;
        const auto session = SessionFile::load(path, &error);
        if (!session) {
            showStatus(tr("An autosave was found but not usable: %1").arg(error), 10000);
            continue;
        }
        const auto answer = QMessageBox::question(
            this, tr("Restore session"),
            tr("GaitLab did not exit cleanly. Restore the autosaved session "
               "(%1, Δφ %2, iteration %3)?")
                .arg(QString::fromLatin1(methodName(session->method)).toUpper())
                .arg(session->dphi, 0, 'f', 4)
                .arg(session->state ? session->state->iteration : 0),
            QMessageBox::Yes | QMessageBox::No, QMessageBox::Yes);
        if (answer != QMessageBox::Yes) {
            Autosave::discard(path);
            continue;
        }
        QString problem;
        if (!applySession(*session, &problem)) {
            showProblem(tr("The autosave was not restored: %1").arg(problem));
            continue;
        }
        m_autosave->adopt(path);
        return;
    }
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    // The executable asks before unsaved work is lost (tests and --screenshot do not).
    if (m_persistent && m_modified) {
        const auto answer = QMessageBox::question(
            this, tr("Quit GaitLab"),
            tr("The session has changes that are not saved. Save them before quitting?"),
            QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, QMessageBox::Save);
        if (answer == QMessageBox::Cancel) {
            event->ignore();
            return;
        }
        if (answer == QMessageBox::Save) {
            saveSessionInteractively();
            if (m_modified) {
                event->ignore();
                return;
            }
        }
    }
    m_simulation->pause();
    m_sweep->cancel();
    if (m_persistent)
        savePersistentState();
    if (m_autosave)
        m_autosave->markCleanExit();
    event->accept();
}

QString MainWindow::userPresetFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation))
        .filePath(QStringLiteral("presets"));
}

bool MainWindow::savePreset(const QString &name, QString *error)
{
    const QString clean = QString(name).trimmed();
    static const QRegularExpression allowed(QStringLiteral("^[\\w .()+-]{1,60}$"));
    if (!allowed.match(clean).hasMatch()) {
        if (error)
            *error = tr("a preset name is 1 to 60 letters, digits, spaces or . ( ) + - _");
        return false;
    }
    if (!QDir().mkpath(userPresetFolder())) {
        if (error)
            *error = tr("cannot create %1").arg(userPresetFolder());
        return false;
    }
    Session session = currentSession();
    session.name = clean;
    session.state.reset(); // a preset is a set-up, not a run
    const QString path = QDir(userPresetFolder()).filePath(clean + QStringLiteral(".gaitlab"));
    QString problem;
    if (!SessionFile::save(path, session, &problem)) {
        if (error)
            *error = problem;
        return false;
    }
    if (m_presetMenu) {
        const auto actions = m_presetMenu->actions();
        bool listed = false;
        for (QAction *action : actions)
            listed = listed || action->text() == clean;
        if (!listed)
            m_presetMenu->addAction(clean, this, [this, path] { loadPreset(path); });
        m_presetMenu->setEnabled(true);
    }
    return true;
}

void MainWindow::savePresetInteractively()
{
    bool ok = false;
    const QString name = QInputDialog::getText(
        this, tr("Save as preset"), tr("Name of the preset (method, Δφ, seed and settings):"),
        QLineEdit::Normal, m_sessionName, &ok);
    if (!ok)
        return;
    QString error;
    if (savePreset(name, &error))
        showStatus(tr("Saved the preset %1").arg(name.trimmed()), 5000);
    else
        showProblem(tr("The preset was not saved: %1").arg(error));
}

QStringList MainWindow::recentFiles() const
{
    return QSettings().value(QStringLiteral("files/recent")).toStringList();
}

void MainWindow::addRecentFile(const QString &path)
{
    if (!m_persistent)
        return;
    QStringList recent = recentFiles();
    const QString absolute = QFileInfo(path).absoluteFilePath();
    recent.removeAll(absolute);
    recent.prepend(absolute);
    while (recent.size() > 8)
        recent.removeLast();
    QSettings().setValue(QStringLiteral("files/recent"), recent);
    updateRecentMenu();
}

void MainWindow::updateRecentMenu()
{
    if (!m_recentMenu)
        return;
    m_recentMenu->clear();
    const QStringList recent = recentFiles();
    for (const QString &path : recent) {
        QAction *action = m_recentMenu->addAction(QFileInfo(path).fileName(), this, [this, path] {
            QString error;
            if (openSession(path, &error))
                showStatus(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
        });
        action->setToolTip(QDir::toNativeSeparators(path));
    }
    if (!recent.isEmpty()) {
        m_recentMenu->addSeparator();
        m_recentMenu->addAction(tr("Clear the list"), this, [this] {
            QSettings().remove(QStringLiteral("files/recent"));
            updateRecentMenu();
        });
    }
    m_recentMenu->setEnabled(!recent.isEmpty());
}

QString MainWindow::aboutHtml() const
{
    const QString version = QCoreApplication::applicationVersion().isEmpty()
                                ? QStringLiteral(GAITLAB_WINDOW_VERSION)
                                : QCoreApplication::applicationVersion();
    return tr("<h3>GaitLab %1</h3><p>Self-organizing gait generation for multi-legged robots: a "
              "Matsuoka CPG with the special-norm (SNM) and phase-learning (PLM) learners, and a "
              "Box2D robot walking with the learned pulses.</p><p>The learners are those of "
              "%4.</p><p>1× real time is %2 iterations per second. Qt %3.</p>")
        .arg(version.toHtmlEscaped())
        .arg(Simulation::kIterationsPerSecond)
        .arg(QString::fromLatin1(qVersion()))
        .arg(ThesisFigures::citation().toHtmlEscaped());
}

QString MainWindow::manualHtml() const
{
    return tr("<h3>What the views show</h3>"
              "<p><b>Limit cycle</b> — the CPG trajectory y(t) projected onto two of (u1, u2, v1, "
              "v2) "
              "or its principal plane, the weights w_i (one marker per leg: colour, shape and "
              "label "
              "L1…R4) with short trails, w_sig (hollow square) and the state y (thesis Figs. 8, 9, "
              "20).</p>"
              "<p><b>Phase circle</b> — PLM: the phases m_i and the Table 5 targets (hollow rings) "
              "aligned to leg 4, the estimated phase φ̂; SNM: the measured leg phases (Figs. 21, "
              "25).</p>"
              "<p><b>Pulses</b> — the output pulses p_i(t), the training signal ŝ(t) and the phase "
              "p(t) (Figs. 15, 22, 24). <b>Phase speed</b> — a(t) against −1/T (Fig. 23). "
              "<b>Pulse peaks</b> — each leg's highest pulse per cycle (Figs. 26, 27).</p>"
              "<p><b>Robot</b> — the Box2D body from above: stance feet filled, swing feet hollow, "
              "the "
              "support polygon, the centre of mass and its trail, a scale bar. <b>Gait diagram</b> "
              "— "
              "swing bars per leg over the last cycles (Fig. 3).</p>"
              "<p><b>Δφ sweep</b> — success, mirrored rate and convergence against Δφ over many "
              "seeds "
              "(Fig. 28), with the named gaits marked.</p>"
              "<h3>Time and speed</h3><p>t = iteration · dt in seconds: one CPG time unit is one "
              "second of robot time. 1× runs %1 iterations per second; the robot stands above "
              "%2.</p>"
              "<h3>Charts</h3><p>Wheel: zoom around the cursor; drag: pan; double-click: back to "
              "following the data. Right-click: export PNG or SVG. File › Record animation… "
              "records "
              "any view as a GIF (or MP4 with ffmpeg).</p>"
              "<h3>Input</h3><p>A value outside its range is refused at the top of the Parameters "
              "panel, with the range; the learner keeps its state. If a run diverges it pauses on "
              "the "
              "last finite state; change the named setting and press Play to resume from "
              "there.</p>")
        .arg(Simulation::kIterationsPerSecond)
        .arg(Simulation::formatSpeed(Simulation::kMaxWalkingSpeed));
}

QString MainWindow::shortcutsHtml() const
{
    QString rows;
    std::function<void(const QList<QAction *> &, const QString &)> collect =
        [&](const QList<QAction *> &actions, const QString &path) {
            for (QAction *action : actions) {
                const QString text = QString(action->text()).remove(QLatin1Char('&'));
                if (action->menu())
                    collect(action->menu()->actions(), path + text + QStringLiteral(" › "));
                else if (!action->shortcut().isEmpty())
                    rows += QStringLiteral("<tr><td><b>%1</b></td><td>%2</td></tr>")
                                .arg(action->shortcut()
                                         .toString(QKeySequence::NativeText)
                                         .toHtmlEscaped(),
                                     (path + text).toHtmlEscaped());
            }
        };
    collect(menuBar()->actions(), QString());
    return tr("<table cellspacing=6>%1</table><p>In a chart: wheel zooms, drag pans, "
              "double-click resets.</p>")
        .arg(rows);
}

void MainWindow::showHelpText(const QString &title, const QString &html)
{
    auto *dialog = new QDialog(this);
    dialog->setAttribute(Qt::WA_DeleteOnClose);
    dialog->setWindowTitle(title);
    auto *layout = new QVBoxLayout(dialog);
    auto *text = new QTextBrowser(dialog);
    text->setObjectName(QStringLiteral("helpText"));
    text->setHtml(html);
    layout->addWidget(text);
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Close, dialog);
    connect(buttons, &QDialogButtonBox::rejected, dialog, &QDialog::close);
    layout->addWidget(buttons);
    dialog->resize(560, 520);
    dialog->show();
}

QStringList MainWindow::viewNames()
{
    return {QStringLiteral("window"),      QStringLiteral("hexapod"),
            QStringLiteral("limit-cycle"), QStringLiteral("phase-circle"),
            QStringLiteral("pulses"),      QStringLiteral("gait-diagram"),
            QStringLiteral("phase-speed"), QStringLiteral("pulse-peaks")};
}

QWidget *MainWindow::viewByName(const QString &name)
{
    if (name == QLatin1String("window"))
        return this;
    for (QWidget *view :
         std::initializer_list<QWidget *>{m_limitCycle, m_phaseCircle, m_hexapod, m_pulses,
                                          m_gaitDiagram, m_phaseSpeed, m_pulsePeaks})
        if (view->objectName() == name)
            return view;
    return nullptr;
}

bool MainWindow::recordAnimation(const QString &viewName, const QString &path, double seconds,
                                 QString *error, const std::function<void(int, int)> &onProgress)
{
    QWidget *view = viewByName(viewName);
    if (!view) {
        if (error)
            *error = tr("no view named '%1'; one of %2")
                         .arg(viewName, viewNames().join(QStringLiteral(", ")));
        return false;
    }
    if (m_recorder) {
        if (error)
            *error = tr("a recording is already running");
        return false;
    }
    // A view in a tab that is not shown (a(t) behind the pulse peaks) is brought forward.
    if (view == m_phaseSpeed || view == m_pulsePeaks)
        m_slowTabs->setCurrentWidget(view);
    m_tabs->setCurrentIndex(0);
    AnimationRecorder recorder;
    m_recorder = &recorder;
    m_recordProgress->setValue(0);
    m_recordProgress->show();
    connect(&recorder, &AnimationRecorder::progress, this,
            [this, onProgress](int frame, int frames) {
                m_recordProgress->setMaximum(frames);
                m_recordProgress->setValue(frame);
                if (onProgress)
                    onProgress(frame, frames);
            });
    const bool ok = recorder.record(
        view, m_simulation, path, seconds, [this] { refreshViews(); }, error);
    m_recorder = nullptr;
    m_recordProgress->hide();
    return ok;
}

void MainWindow::recordInteractively()
{
    QDialog dialog(this);
    dialog.setWindowTitle(tr("Record animation"));
    auto *form = new QFormLayout(&dialog);
    auto *views = new QComboBox(&dialog);
    const QStringList titles{tr("Whole window"), tr("Robot"),      tr("Limit cycle"),
                             tr("Phase circle"), tr("Pulses"),     tr("Gait diagram"),
                             tr("Phase speed"),  tr("Pulse peaks")};
    for (int i = 0; i < viewNames().size(); ++i)
        views->addItem(titles[i], viewNames()[i]);
    views->setCurrentIndex(1);
    form->addRow(tr("View"), views);
    auto *seconds = new QDoubleSpinBox(&dialog);
    seconds->setRange(0.5, AnimationRecorder::kMaxSeconds);
    seconds->setValue(10.0);
    seconds->setSuffix(tr(" s"));
    form->addRow(tr("Length"), seconds);
    form->addRow(new QLabel(tr("%1 frames a second at the current speed (%2); GIF%3.")
                                .arg(AnimationRecorder::kFramesPerSecond)
                                .arg(Simulation::formatSpeed(m_simulation->speed()))
                                .arg(AnimationRecorder::ffmpeg().isEmpty()
                                         ? tr(" (MP4 needs ffmpeg, which is not installed)")
                                         : tr(" or MP4")),
                            &dialog));
    auto *buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, &dialog);
    connect(buttons, &QDialogButtonBox::accepted, &dialog, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, &dialog, &QDialog::reject);
    form->addRow(buttons);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QString filter = AnimationRecorder::ffmpeg().isEmpty()
                               ? tr("Animated GIF (*.gif)")
                               : tr("Animated GIF (*.gif);;MP4 video (*.mp4)");
    QString path = QFileDialog::getSaveFileName(
        this, tr("Record animation"),
        QDir::home().filePath(views->currentData().toString() + QStringLiteral(".gif")), filter);
    if (path.isEmpty())
        return;
    if (AnimationRecorder::formatForPath(path).isEmpty())
        path += QStringLiteral(".gif");
    QProgressDialog progress(tr("Recording…"), tr("Cancel"), 0, 100, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(300);
    QString error;
    const bool ok = recordAnimation(views->currentData().toString(), path, seconds->value(), &error,
                                    [this, &progress](int frame, int frames) {
                                        progress.setMaximum(frames);
                                        progress.setValue(frame);
                                        if (progress.wasCanceled() && m_recorder)
                                            m_recorder->cancel();
                                    });
    progress.close();
    if (ok)
        showStatus(tr("Recorded %1").arg(QDir::toNativeSeparators(path)), 8000);
    else
        showProblem(tr("The animation was not recorded: %1").arg(error));
}
