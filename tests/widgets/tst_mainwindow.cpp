#include <cmath>

#include <sys/stat.h>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QIcon>
#include <QImage>
#include <QImageReader>
#include <QLineSeries>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>

#include "autosave.h"
#include "learner.h"
#include "limitcycleview.h"
#include "mainwindow.h"
#include "messagebanner.h"
#include "parameterpanel.h"
#include "pulsechart.h"
#include "sessionfile.h"
#include "simulation.h"
#include "statecsv.h"
#include "tracecsv.h"
#include "viewexporter.h"

using namespace gaitlab;

namespace {

QStringList g_warnings;
QtMessageHandler g_previous = nullptr;

// Every warning fails the test that caused it; the one message the offscreen platform plugin
// prints for every top-level window is not the program's.
void failOnWarnings(QtMsgType type, const QMessageLogContext &context, const QString &message)
{
    if (type != QtDebugMsg && type != QtInfoMsg &&
        !message.contains(QLatin1String("does not support propagateSizeHints")))
        g_warnings.append(message);
    if (g_previous)
        g_previous(type, context, message);
}

std::string row(const Simulation &sim)
{
    return stateCsvRow(sim.state());
}

} // namespace

// The main window: the timer path, sessions, presets, export and the divergence pause, with
// a message handler that fails on any warning.
class TestMainWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void cleanup();
    void runsThousandIterationsThroughItsTimerAndCloses();
    void sessionSaveLoadGivesTheSameState();
    void badSessionFileKeepsTheState_data();
    void badSessionFileKeepsTheState();
    void presetsLoad_data();
    void presetsLoad();
    void divergencePausesWithABanner();
    void exportsTracesAndTheWindow();
    void usesTheApplicationIcon();
    void exportNeverReplacesADevice();
    void storedSettingsAreValidated_data();
    void storedSettingsAreValidated();
    void recoveryAdoptsTheOrphanAndWindowsKeepTheirOwn();
    void extremeSessionCanBeSavedAfterRunning();

private:
    QTemporaryDir m_dir;
};

void TestMainWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QVERIFY(m_dir.isValid());
    g_previous = qInstallMessageHandler(failOnWarnings);
}

void TestMainWindow::cleanup()
{
    const QStringList warnings = g_warnings;
    g_warnings.clear();
    if (!warnings.isEmpty())
        QFAIL(qPrintable(QStringLiteral("warnings: ") + warnings.join(QStringLiteral(" | "))));
}

void TestMainWindow::runsThousandIterationsThroughItsTimerAndCloses()
{
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    Simulation *sim = window.simulation();
    QSignalSpy frames(sim, &Simulation::stateAdvanced);
    sim->setSpeed(100.0);
    QTest::mouseClick(window.parameterPanel()->playButton(), Qt::LeftButton);
    QVERIFY(sim->isRunning());
    QTRY_VERIFY_WITH_TIMEOUT(sim->iteration() >= 1000, 60000);
    QTest::mouseClick(window.parameterPanel()->playButton(), Qt::LeftButton);
    QVERIFY(!sim->isRunning());
    QVERIFY(frames.count() >= 2);
    // The views followed: the pulse chart ends at the learner's current time.
    QCOMPARE(window.pulseChart()->pulseSeries(0)->points().last().x(), sim->state().time);
    QVERIFY(window.close());
    QVERIFY(!window.isVisible());
}

void TestMainWindow::sessionSaveLoadGivesTheSameState()
{
    const QString path = m_dir.filePath(QStringLiteral("roundtrip.gaitlab"));
    std::string continued;
    Session saved;
    {
        MainWindow window;
        Simulation *sim = window.simulation();
        QVERIFY(sim->setDphi(kPi / 3.0).isEmpty());
        Settings settings = sim->settings();
        settings.mu = 4.25;
        QVERIFY(sim->setSettings(settings).isEmpty());
        sim->step(1234);
        QString error;
        QVERIFY2(window.saveSession(path, &error), qPrintable(error));
        saved = window.currentSession();
        sim->step(500);
        continued = row(*sim);
    }
    MainWindow window;
    Simulation *sim = window.simulation();
    QString error;
    QVERIFY2(window.openSession(path, &error), qPrintable(error));
    QCOMPARE(sim->method(), saved.method);
    QCOMPARE(sim->dphi(), saved.dphi);
    QCOMPARE(sim->seed(), saved.seed);
    QCOMPARE(sim->settings().mu, 4.25);
    QCOMPARE(row(*sim), stateCsvRow(*saved.state));
    // And it carries on exactly as the original did.
    sim->step(500);
    QCOMPARE(row(*sim), continued);
}

void TestMainWindow::badSessionFileKeepsTheState_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::newRow("garbage") << QByteArray("\x89PNG\r\n\x1a\n not json at all");
    QTest::newRow("truncated") << QByteArray(
        "{\"format\": \"gaitlab-session\", \"version\": 1, \"meth");
    QTest::newRow("foreign json") << QByteArray("{\"format\": \"something-else\", \"version\": 1}");
    QTest::newRow("empty") << QByteArray();
    QTest::newRow("dt out of range")
        << QByteArray("{\"format\": \"gaitlab-session\", \"version\": 1, \"method\": \"plm\", "
                      "\"dphi\": 1.0, \"seed\": \"3\", \"settings\": {\"dt\": 7}}");
    QTest::newRow("dphi out of range")
        << QByteArray("{\"format\": \"gaitlab-session\", \"version\": 1, \"method\": \"plm\", "
                      "\"dphi\": 9.0, \"seed\": \"3\"}");
}

void TestMainWindow::badSessionFileKeepsTheState()
{
    QFETCH(QByteArray, content);
    const QString path = m_dir.filePath(QStringLiteral("bad.gaitlab"));
    {
        QFile file(path);
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(content);
    }
    MainWindow window;
    Simulation *sim = window.simulation();
    sim->step(321);
    const std::string before = row(*sim);
    const double dphi = sim->dphi();
    const Settings settings = sim->settings();
    QSignalSpy changed(sim, &Simulation::configurationChanged);
    QString error;
    QVERIFY(!window.openSession(path, &error));
    QVERIFY(error.contains(QStringLiteral("bad.gaitlab")));
    QVERIFY(error.contains(QStringLiteral("kept")));
    QCOMPARE(changed.count(), 0);
    QCOMPARE(row(*sim), before);
    QCOMPARE(sim->dphi(), dphi);
    QCOMPARE(sim->settings().dt, settings.dt);
    QVERIFY(!window.banner()->isHidden());
    QVERIFY(window.banner()->text().contains(QStringLiteral("bad.gaitlab")));
    // A file that does not exist is refused the same way.
    QVERIFY(!window.openSession(m_dir.filePath(QStringLiteral("missing.gaitlab")), &error));
    QCOMPARE(row(*sim), before);
}

void TestMainWindow::presetsLoad_data()
{
    QTest::addColumn<QString>("path");
    const QDir presets(QStringLiteral(":/presets"));
    const QStringList names = presets.entryList({QStringLiteral("*.gaitlab")}, QDir::Files);
    QVERIFY(names.size() >= 6);
    for (const QString &name : names)
        QTest::newRow(qPrintable(name)) << presets.filePath(name);
}

void TestMainWindow::presetsLoad()
{
    QFETCH(QString, path);
    MainWindow window;
    QString error;
    QVERIFY2(window.openSession(path, &error), qPrintable(error));
    const auto session = SessionFile::load(path, &error);
    QVERIFY2(session, qPrintable(error));
    const Simulation *sim = window.simulation();
    const QString name = QFileInfo(path).completeBaseName();
    QCOMPARE(QString::fromLatin1(methodName(sim->method())), name.section(QLatin1Char('-'), 0, 0));
    QCOMPARE(sim->method(), session->method);
    QCOMPARE(sim->legs().count(), session->legs.count());
    QCOMPARE(sim->requestedGait().dphi, session->dphi);
    QCOMPARE(sim->requestedGait().theta, session->theta);
    QCOMPARE(sim->failedLegs(), session->failedLegs);
    // The names say the gait: the thesis's three by their dphi, the others by theirs.
    const std::optional<GaitSpec> named =
        findGait(sim->legs(), name.section(QLatin1Char('-'), -1).toStdString());
    if (named && session->failedLegs.none()) {
        QCOMPARE(sim->gaitSpec().dphi, named->dphi);
        QCOMPARE(sim->gaitSpec().theta, named->theta);
    }
    if (session->failedLegs.any()) // a lost leg: the learner follows the adapted gait
        QVERIFY(sim->gaitSpec().dphi < session->dphi);
}

void TestMainWindow::divergencePausesWithABanner()
{
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    Simulation *sim = window.simulation();
    Settings settings = sim->settings();
    settings.dt = 0.5;
    settings.mu = 50.0;
    QVERIFY(sim->setSettings(settings).isEmpty());
    QSignalSpy diverged(sim, &Simulation::diverged);
    sim->setSpeed(Simulation::kMaxSpeed);
    sim->play();
    QTRY_COMPARE_WITH_TIMEOUT(diverged.count(), 1, 60000);
    QVERIFY(!sim->isRunning());
    QVERIFY(!window.parameterPanel()->playButton()->isChecked());
    const auto divergence = *sim->divergence();
    const QString banner = window.banner()->text();
    QVERIFY(window.banner()->isVisible());
    QVERIFY2(banner.contains(QString::fromStdString(divergence.quantity)), qPrintable(banner));
    QVERIFY2(banner.contains(QString::number(divergence.iteration)), qPrintable(banner));
    QVERIFY2(banner.contains(QStringLiteral("dt")), qPrintable(banner));
    QVERIFY(window.statusMessage().contains(QString::number(divergence.iteration)));
    // The views hold the last finite state.
    for (const QPointF &p : window.pulseChart()->pulseSeries(0)->points())
        QVERIFY(std::isfinite(p.y()));
    QCOMPARE(window.pulseChart()->pulseSeries(0)->points().last().x(), sim->state().time);
    // Reset from the banner works; with a sane dt the run goes on.
    QTest::mouseClick(window.banner()->actionButton(), Qt::LeftButton);
    QVERIFY(!sim->divergence());
    QCOMPARE(sim->iteration(), 0);
    QVERIFY(window.banner()->isHidden());
    settings.dt = 0.01;
    QVERIFY(sim->setSettings(settings).isEmpty());
    sim->setSpeed(100.0);
    sim->play();
    QTRY_VERIFY_WITH_TIMEOUT(sim->iteration() >= 200, 60000);
    sim->pause();
    QVERIFY(!sim->divergence());
}

void TestMainWindow::exportsTracesAndTheWindow()
{
    MainWindow window;
    window.resize(1280, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.simulation()->step(700);
    window.refreshViews();
    const QString csv = m_dir.filePath(QStringLiteral("trace.csv"));
    QString error;
    QVERIFY2(window.exportTraces(csv, &error), qPrintable(error));
    QFile file(csv);
    QVERIFY(file.open(QIODevice::ReadOnly | QIODevice::Text));
    const QList<QByteArray> lines = file.readAll().split('\n');
    QCOMPARE(lines.first(),
             QByteArray::fromStdString(TraceCsv::header(window.simulation()->method(),
                                                        window.simulation()->legs().count())));
    QCOMPARE(lines.size(), 701 + 2); // header, 701 states, trailing newline
    QCOMPARE(lines[701], QByteArray::fromStdString(TraceCsv::row(
                             window.simulation()->state(), window.simulation()->settings().dt)));
    const QString png = m_dir.filePath(QStringLiteral("window.png"));
    QVERIFY2(ViewExporter::savePng(&window, png, 1.0, &error), qPrintable(error));
    QImageReader reader(png);
    QCOMPARE(reader.format(), QByteArray("png"));
    QCOMPARE(reader.size(), window.size());
}

// The window icon is the one installed into the hicolor theme, at every size installed there.
void TestMainWindow::usesTheApplicationIcon()
{
    MainWindow window;
    const QIcon icon = window.windowIcon();
    QVERIFY(!icon.isNull());
    for (const int size : {16, 22, 24, 32, 48, 64, 128, 256}) {
        QVERIFY2(icon.availableSizes().contains(QSize(size, size)),
                 qPrintable(QString::number(size)));
        const QImage image = icon.pixmap(QSize(size, size)).toImage();
        QCOMPARE(image.size(), QSize(size, size));
        QVERIFY(image.pixelColor(size / 2, size / 2).alpha() > 0); // the icon, not a blank
    }
}

// Issue 10: the trace export goes through the one save path, which refuses a FIFO rather
// than renaming a regular file over it.
void TestMainWindow::exportNeverReplacesADevice()
{
    MainWindow window;
    window.simulation()->step(10);
    const QString fifo = m_dir.filePath(QStringLiteral("fifo"));
    QCOMPARE(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QString error;
    QVERIFY(!window.exportTraces(fifo, &error));
    QCOMPARE(error, fifo + QStringLiteral(" is not a regular file"));
    struct stat info;
    QCOMPARE(stat(QFile::encodeName(fifo).constData(), &info), 0);
    QVERIFY(S_ISFIFO(info.st_mode));
}

void TestMainWindow::storedSettingsAreValidated_data()
{
    QTest::addColumn<QString>("key");
    QTest::addColumn<QVariant>("stored");
    QTest::newRow("speed nan") << QStringLiteral("run/speed") << QVariant(QStringLiteral("nan"));
    QTest::newRow("speed text") << QStringLiteral("run/speed") << QVariant(QStringLiteral("abc"));
    QTest::newRow("speed huge") << QStringLiteral("run/speed") << QVariant(1e300);
    QTest::newRow("dphi text") << QStringLiteral("learner/dphi") << QVariant(QStringLiteral("abc"));
    QTest::newRow("dphi nan") << QStringLiteral("learner/dphi") << QVariant(QStringLiteral("nan"));
    QTest::newRow("dt text") << QStringLiteral("learner/settings/dt")
                             << QVariant(QStringLiteral("abc"));
    QTest::newRow("dt nan") << QStringLiteral("learner/settings/dt")
                            << QVariant(QStringLiteral("nan"));
    QTest::newRow("mu huge") << QStringLiteral("learner/settings/mu") << QVariant(1e9);
    QTest::newRow("seed text") << QStringLiteral("learner/seed") << QVariant(QStringLiteral("x7"));
    QTest::newRow("projection") << QStringLiteral("view/projection")
                                << QVariant(QStringLiteral("abc"));
}

// Issue 10: a stored value that does not read back or is out of range gives the default;
// before, speed=nan froze the run and speed=abc became 0.1x.
void TestMainWindow::storedSettingsAreValidated()
{
    QFETCH(QString, key);
    QFETCH(QVariant, stored);
    QCoreApplication::setOrganizationName(QStringLiteral("GaitLabTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_mainwindow"));
    {
        QSettings settings;
        settings.clear();
        settings.setValue(key, stored);
    }
    MainWindow window;
    const Settings defaults;
    const Session before = window.currentSession();
    window.restorePersistentState();
    Simulation *sim = window.simulation();
    QCOMPARE(sim->speed(), 1.0);
    QCOMPARE(sim->dphi(), before.dphi);
    QCOMPARE(sim->seed(), before.seed);
    QCOMPARE(sim->settings().dt, defaults.dt);
    QCOMPARE(sim->settings().mu, defaults.mu);
    QCOMPARE(int(window.limitCycleView()->projection()), 0);
    QSettings().clear();
}

// Issue 10: the restored autosave stays on disk as the window's own (a crash right after
// recovery loses nothing), and a second window that quits leaves the first one's autosave.
void TestMainWindow::recoveryAdoptsTheOrphanAndWindowsKeepTheirOwn()
{
    QCoreApplication::setOrganizationName(QStringLiteral("GaitLabTest"));
    QCoreApplication::setApplicationName(QStringLiteral("tst_mainwindow_recovery"));
    QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).removeRecursively();
    Session crashed;
    crashed.seed = 77;
    crashed.dphi = kPi / 3.0;
    Learner learner(crashed.method, crashed.settings, crashed.dphi, crashed.seed);
    learner.step(300);
    crashed.state = learner.state();
    {
        Autosave before;
        before.setSource([&crashed] { return crashed; });
        before.saveNow();
    } // gone without a clean exit: an orphan
    MainWindow window;
    QTimer answer;
    connect(&answer, &QTimer::timeout, &answer, [] {
        if (auto *box = qobject_cast<QMessageBox *>(QApplication::activeModalWidget()))
            box->button(QMessageBox::Yes)->click();
    });
    answer.start(10);
    window.offerRecovery();
    answer.stop();
    QCOMPARE(window.simulation()->seed(), std::uint64_t(77));
    QCOMPARE(window.simulation()->iteration(), std::int64_t(300));
    const QString own = window.autosave()->filePath();
    QVERIFY(QFile::exists(own));
    Autosave probe;
    QVERIFY(probe.orphans().isEmpty());
    {
        MainWindow second;
        second.startAutosave();
        second.autosave()->saveNow();
        QVERIFY(second.autosave()->filePath() != own);
        QVERIFY(second.close());
    }
    QVERIFY(QFile::exists(own));
    QVERIFY(window.close());
    QVERIFY(!QFile::exists(own));
    QVERIFY(probe.orphans().isEmpty());
}

// Issue 10: a session with an extreme but finite state used to run into phiHat = NaN, after
// which it could not be saved again.
void TestMainWindow::extremeSessionCanBeSavedAfterRunning()
{
    MainWindow window;
    Session session = window.currentSession();
    window.simulation()->step(100);
    session.state = window.simulation()->state();
    session.state->p = -1e308;
    session.state->a = 1e300;
    QString error;
    QVERIFY2(window.applySession(session, &error), qPrintable(error));
    window.simulation()->step(1000);
    const QString path = m_dir.filePath(QStringLiteral("extreme.gaitlab"));
    QVERIFY2(window.saveSession(path, &error), qPrintable(error));
    QVERIFY2(SessionFile::load(path, &error), qPrintable(error));
}

QTEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
