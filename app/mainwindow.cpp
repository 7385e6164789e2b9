#include "mainwindow.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDir>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QIcon>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QProgressDialog>
#include <QScrollArea>
#include <QSettings>
#include <QSplitter>
#include <QStatusBar>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>

#include "atomicfile.h"
#include "autosave.h"
#include "bodypanel.h"
#include "gaitdiagram.h"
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
#include "statecsv.h"
#include "sweeppanel.h"
#include "thesisfigures.h"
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

    m_statusLabel = new QLabel(this);
    statusBar()->addPermanentWidget(m_statusLabel);
    connect(m_simulation, &Simulation::stateAdvanced, this, &MainWindow::updateStatus);
    connect(m_simulation, &Simulation::runningChanged, this, &MainWindow::updateStatus);
    connect(m_simulation, &Simulation::diverged, this, [this](const QString &message) {
        m_banner->showMessage(tr("<b>The run diverged.</b> %1").arg(message.toHtmlEscaped()),
                              tr("Reset"));
        statusBar()->showMessage(message);
    });
    connect(m_simulation, &Simulation::wasReset, this, [this] {
        if (!m_simulation->divergence())
            m_banner->hide();
    });
    connect(m_banner, &MessageBanner::actionTriggered, this, [this] {
        if (m_simulation->divergence())
            m_simulation->reset();
        m_banner->hide();
    });
    connect(m_panel, &ParameterPanel::refused, this, [this](const QString &message) {
        statusBar()->showMessage(tr("Refused: %1").arg(message), 8000);
    });
    resize(1500, 940);
    updateStatus();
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
    m_tabs->addTab(m_sweep, tr("Δφ sweep"));
    // A sweep starts from the method and hyperparameters of the live learner.
    connect(m_tabs, &QTabWidget::currentChanged, this, [this](int index) {
        if (m_tabs->widget(index) != m_sweep || m_sweep->isRunning())
            return;
        gaitlab::SweepSpec spec = m_sweep->spec();
        spec.method = m_simulation->method();
        spec.settings = m_simulation->settings();
        m_sweep->setSpec(spec);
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
    scroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    scroll->setMinimumWidth(m_panel->sizeHint().width() + 20);
    m_panelDock = new QDockWidget(tr("Parameters"), this);
    m_panelDock->setObjectName(QStringLiteral("parametersDock"));
    m_panelDock->setWidget(scroll);
    addDockWidget(Qt::LeftDockWidgetArea, m_panelDock);

    m_metrics = new MetricsPanel;
    m_metrics->setSimulation(m_simulation);
    auto *metricsScroll = new QScrollArea;
    metricsScroll->setWidget(m_metrics);
    metricsScroll->setWidgetResizable(true);
    metricsScroll->setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    metricsScroll->setMinimumWidth(m_metrics->sizeHint().width() + 16);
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
    presets->setEnabled(!presets->isEmpty());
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
    exportMenu->addAction(tr("Traces as CSV…"), this, &MainWindow::exportTracesInteractively);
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
        const double period = m_simulation->learner().cpgPeriod();
        m_simulation->step(period > 0.0 ? std::int64_t(period / m_simulation->settings().dt + 0.5)
                                        : 222);
    });
    run->addAction(tr("&Reset learner"), QKeySequence(Qt::CTRL | Qt::Key_R), this,
                   [this] { m_simulation->reset(); });
    run->addAction(tr("Reset &robot"), this, [this] { m_simulation->resetWalk(); });
    run->addAction(tr("Perturb &CPG"), QKeySequence(Qt::CTRL | Qt::Key_K), this,
                   [this] { m_simulation->perturbCpg(); });
    run->addSeparator();
    for (double speed : {1.0, 10.0, 100.0, 1000.0})
        run->addAction(tr("Speed %1×").arg(speed), this,
                       [this, speed] { m_simulation->setSpeed(speed); });

    QMenu *view = menuBar()->addMenu(tr("&View"));
    view->addAction(m_panelDock->toggleViewAction());
    view->addAction(m_metricsDock->toggleViewAction());
    QMenu *projection = view->addMenu(tr("Limit-cycle &projection"));
    for (int p = 0; p < LimitCycleView::ProjectionCount; ++p)
        projection->addAction(
            LimitCycleView::projectionName(LimitCycleView::Projection(p)), this,
            [this, p] { m_limitCycle->setProjection(LimitCycleView::Projection(p)); });

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->addAction(tr("&About GaitLab"), this, [this] {
        QMessageBox::about(this, tr("About GaitLab"),
                           tr("<h3>GaitLab</h3><p>Self-organizing gait generation for hexapods: "
                              "a Matsuoka CPG with the special-norm (SNM) and phase-learning "
                              "(PLM) learners, and a Box2D hexapod walking with the learned "
                              "pulses.</p><p>The learners are those of %2.</p><p>1× real time "
                              "is %1 iterations per second.</p>")
                               .arg(Simulation::kIterationsPerSecond)
                               .arg(ThesisFigures::citation().toHtmlEscaped()));
    });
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
        tr("%1 · %2 · Δφ %3 · iteration %4 · t %5 · %6")
            .arg(QString::fromLatin1(methodName(m_simulation->method())).toUpper())
            .arg(m_sessionName.isEmpty() ? tr("seed %1").arg(m_simulation->seed()) : m_sessionName)
            .arg(m_simulation->dphi(), 0, 'f', 4)
            .arg(s.iteration)
            .arg(s.time, 0, 'f', 2)
            .arg(m_simulation->isRunning() ? tr("running %1×").arg(m_simulation->speed())
                                           : tr("paused")));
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

void MainWindow::showProblem(const QString &message)
{
    m_banner->showMessage(message.toHtmlEscaped(), QString());
    statusBar()->showMessage(message, 10000);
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
    refreshViews();
    return true;
}

bool MainWindow::openSession(const QString &path, QString *error)
{
    QString problem;
    const auto session = SessionFile::load(path, &problem);
    if (session && applySession(*session, &problem))
        return true;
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
        statusBar()->showMessage(tr("Saved %1").arg(QDir::toNativeSeparators(path)), 5000);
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
    bool ok =
        file.open() &&
        file.write(QByteArray::fromStdString(stateCsvHeader(m_simulation->legs().count())) + '\n');
    const auto &trace = m_simulation->trace();
    for (std::size_t i = 0; ok && i < trace.size(); ++i)
        ok = file.write(QByteArray::fromStdString(stateCsvRow(trace.at(i))) + '\n');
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
        statusBar()->showMessage(tr("Opened %1").arg(QDir::toNativeSeparators(path)), 5000);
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
        statusBar()->showMessage(tr("Wrote the last %1 iterations to %2")
                                     .arg(m_simulation->trace().size())
                                     .arg(QDir::toNativeSeparators(path)),
                                 5000);
}

void MainWindow::exportWindowInteractively()
{
    ViewExporter::exportPngInteractively(this, tr("GaitLab window"), this);
}

void MainWindow::loadPreset(const QString &resource)
{
    QString error;
    if (openSession(resource, &error))
        statusBar()->showMessage(tr("Preset: %1").arg(m_sessionName), 5000);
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
        statusBar()->showMessage(tr("The stored settings were not used: %1").arg(error), 8000);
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
                [this](const QString &message) { statusBar()->showMessage(message, 10000); });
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
            statusBar()->showMessage(tr("An autosave was found but not usable: %1").arg(error),
                                     10000);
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
    m_simulation->pause();
    m_sweep->cancel();
    if (m_persistent)
        savePersistentState();
    if (m_autosave)
        m_autosave->markCleanExit();
    event->accept();
}
