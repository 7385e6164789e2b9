// Issue 11, "the window as a researcher expects it": one test (or a few) per numbered defect
// and per missing feature, each with a fresh window or widget.
#include <cmath>

#include <QAction>
#include <QApplication>
#include <QCategoryAxis>
#include <QDir>
#include <QDockWidget>
#include <QDoubleSpinBox>
#include <QFile>
#include <QImageReader>
#include <QLabel>
#include <QLegend>
#include <QLineSeries>
#include <QMenu>
#include <QRegularExpression>
#include <QScreen>
#include <QSettings>
#include <QSignalSpy>
#include <QSlider>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTextDocument>
#include <QValueAxis>
#include <QWheelEvent>

#include "animationrecorder.h"
#include "chartview.h"
#include "gifwriter.h"
#include "hexapodview.h"
#include "legpalette.h"
#include "limitcycleview.h"
#include "mainwindow.h"
#include "messagebanner.h"
#include "metricspanel.h"
#include "parameterpanel.h"
#include "phasespeedchart.h"
#include "pulsechart.h"
#include "sessionfile.h"
#include "simulation.h"
#include "sweeppanel.h"
#include "tracecsv.h"
#include "viewexporter.h"

using namespace gaitlab;

namespace {

// Runs the simulation's own timer until the learner diverges (dt = 0.5, mu = 50).
bool diverge(Simulation &sim)
{
    Settings settings = sim.settings();
    settings.dt = 0.5;
    settings.mu = 50.0;
    if (!sim.setSettings(settings).isEmpty())
        return false;
    for (int i = 0; i < 2000 && !sim.divergence(); ++i)
        sim.step(50);
    return sim.divergence().has_value();
}

// Machado, Oliveira & Fernandes (2009) full-severity matrices on linear RGB.
using Matrix = std::array<std::array<double, 3>, 3>;
const Matrix kProtan{{{0.152286, 1.052583, -0.204868},
                      {0.114503, 0.786281, 0.099216},
                      {-0.003882, -0.048116, 1.051998}}};
const Matrix kDeutan{{{0.367322, 0.860646, -0.227968},
                      {0.280085, 0.672501, 0.047413},
                      {-0.011820, 0.042940, 0.968881}}};
const Matrix kTritan{{{1.255528, -0.076749, -0.178779},
                      {-0.078411, 0.930809, 0.147602},
                      {0.004733, 0.691367, 0.303900}}};
const Matrix kNormal{{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};

std::array<double, 3> simulatedLab(const QColor &color, const Matrix &m)
{
    const auto linear = [](double c) {
        return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
    };
    const double in[3] = {linear(color.redF()), linear(color.greenF()), linear(color.blueF())};
    double rgb[3];
    for (int r = 0; r < 3; ++r)
        rgb[r] = std::clamp(m[r][0] * in[0] + m[r][1] * in[1] + m[r][2] * in[2], 0.0, 1.0);
    const double x = (0.4124 * rgb[0] + 0.3576 * rgb[1] + 0.1805 * rgb[2]) / 0.95047;
    const double y = 0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2];
    const double z = (0.0193 * rgb[0] + 0.1192 * rgb[1] + 0.9505 * rgb[2]) / 1.08883;
    const auto f = [](double t) { return t > 0.008856 ? std::cbrt(t) : 7.787 * t + 16.0 / 116.0; };
    return {116.0 * f(y) - 16.0, 500.0 * (f(x) - f(y)), 200.0 * (f(y) - f(z))};
}

} // namespace

class TestWindow : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    // Defects.
    void usableAt1024x700();
    void firstWindowFitsTheScreen();
    void currentAndAverageWalkingSpeed();
    void redrawsAtMostAtDisplayRate();
    void outOfRangeInputIsRefusedInOnePlace_data();
    void outOfRangeInputIsRefusedInOnePlace();
    void userTextIsNeverMarkup();
    void oneTimeConventionLabelled();
    void axesStayOnFiniteDataAfterADivergence();
    void statusMessagesDoNotGoStale();
    void resumesAfterAFixedDivergence();
    void speedIsFormattedWithoutExponent_data();
    void speedIsFormattedWithoutExponent();
    void restoredSpeedShowsEverywhere();
    void imageFormatFromTheSuffix_data();
    void imageFormatFromTheSuffix();
    void bannerDoesNotSqueezeTheCharts();
    void periodIsKnownRightAfterLoading();
    void csvHasTheMethodsColumnsAndShortTimes();
    void divergenceNamesStateNotHyperparameter();
    // Missing features.
    void chartsZoomPanAndReset();
    void paletteKeepsLegsApartUnderColourBlindness();
    void legsCarryLabelsNotOnlyColour();
    void helpManualShortcutsAndVersion();
    void runMenuCoversEverySpeed();
    void recentFilesAndPresets();
    void asksBeforeLosingChanges();
    void scaleBarAndRoundTicks_data();
    void scaleBarAndRoundTicks();
    void sweepEstimatesAndMarksTheGaits();
    void recordsAnAnimatedGif_data();
    void recordsAnAnimatedGif();

private:
    QTemporaryDir m_dir;
};

void TestWindow::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    QSettings().clear();
    QVERIFY(m_dir.isValid());
}

// Item 1: at 1024x700 the window is 1024x700, the metrics share the left dock and the
// cramped charts drop their legends instead of eliding their labels.
void TestWindow::usableAt1024x700()
{
    MainWindow window;
    const QSize size(1024, 700);
    window.arrangeForSize(size);
    window.resize(size);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QApplication::processEvents();
    QCOMPARE(window.size(), size);
    QCOMPARE(window.grab().toImage().size(), size);
    QVERIFY(window.minimumSizeHint().width() <= size.width());
    // The views keep most of the width.
    QVERIFY2(window.centralWidget()->width() >= 0.7 * size.width(),
             qPrintable(QString::number(window.centralWidget()->width())));
    for (ChartView *chart : window.findChildren<ChartView *>()) {
        if (!chart->isVisible())
            continue;
        if (chart->width() < 430 || chart->height() < 250)
            QVERIFY2(chart->isCompact() && !chart->chart()->legend()->isVisible(),
                     qPrintable(chart->objectName()));
    }
    // Wide again: each panel has its side.
    window.arrangeForSize(QSize(1920, 1080));
    window.resize(1920, 1080);
    QApplication::processEvents();
    QVERIFY(
        window
            .tabifiedDockWidgets(window.findChild<QDockWidget *>(QStringLiteral("parametersDock")))
            .isEmpty());
}

// Item 2.
void TestWindow::firstWindowFitsTheScreen()
{
    MainWindow window;
    const QSize available = window.screen()->availableGeometry().size();
    QVERIFY(window.width() <= available.width());
    QVERIFY(window.height() <= available.height());
}

// Item 3: the speed now (over the last cycles) and the average, each labelled.
void TestWindow::currentAndAverageWalkingSpeed()
{
    MainWindow window;
    Simulation *sim = window.simulation();
    QCOMPARE(sim->recentWalkingSpeed(), 0.0);
    sim->step(6000);
    window.refreshViews();
    QVERIFY(sim->recentWalkingSpeed() > 0.0);
    const QString now = window.metricsPanel()->value(QStringLiteral("Walking speed"));
    const QString average = window.metricsPanel()->value(QStringLiteral("Average speed"));
    QVERIFY2(now.contains(QStringLiteral("cm/s")), qPrintable(now));
    QVERIFY2(average.contains(QStringLiteral("since reset")), qPrintable(average));
    // A robot reset clears the recent speed with the rest.
    sim->resetWalk();
    QCOMPARE(sim->recentWalkingSpeed(), 0.0);
}

// Item 4: at 1x the views hear of a new state at most 25 times a second; at 0.1x the timer
// wakes ten times a second, and a paused window never redraws.
void TestWindow::redrawsAtMostAtDisplayRate()
{
    Simulation sim;
    QSignalSpy frames(&sim, &Simulation::stateAdvanced);
    sim.setSpeed(1.0);
    sim.play();
    QTest::qWait(1000);
    sim.pause();
    QVERIFY2(frames.count() <= 1000 / Simulation::kRedrawIntervalMs + 3,
             qPrintable(QString::number(frames.count())));
    QVERIFY(frames.count() >= 5);
    frames.clear();
    QTest::qWait(200);
    QCOMPARE(frames.count(), 0);
    sim.setSpeed(0.1);
    sim.play();
    QTest::qWait(1100);
    sim.pause();
    QVERIFY2(frames.count() <= 12, qPrintable(QString::number(frames.count())));
}

void TestWindow::outOfRangeInputIsRefusedInOnePlace_data()
{
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("typed");
    QTest::addColumn<QString>("range");
    QTest::newRow("dt=5") << "dt"
                          << "5"
                          << "0.5]";
    QTest::newRow("sigma=-1") << "sigma"
                              << "-1"
                              << "sigma";
    QTest::newRow("dphi=4") << "dphi"
                            << "4"
                            << "(0, pi]";
}

// Item 5: whatever the field, the refusal is at the top of the panel, names the range, and the
// field is marked; nothing goes to the status bar.
void TestWindow::outOfRangeInputIsRefusedInOnePlace()
{
    QFETCH(QString, key);
    QFETCH(QString, typed);
    QFETCH(QString, range);
    MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    ParameterPanel *panel = window.parameterPanel();
    QDoubleSpinBox *box =
        key == QLatin1String("dphi") ? panel->dphiBox() : panel->parameterBox(key.toStdString());
    QVERIFY(box);
    const Settings before = window.simulation()->settings();
    const double dphi = window.simulation()->dphi();
    QSignalSpy refused(panel, &ParameterPanel::refused);
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, typed);
    QTest::keyClick(box, Qt::Key_Return);
    QCOMPARE(refused.count(), 1);
    QVERIFY2(panel->lastMessage().contains(range), qPrintable(panel->lastMessage()));
    QVERIFY2(panel->lastMessage().contains(QStringLiteral("outside the allowed range")),
             qPrintable(panel->lastMessage()));
    QVERIFY(!box->styleSheet().isEmpty());
    QVERIFY(window.statusMessage().isEmpty());
    QCOMPARE(window.simulation()->dphi(), dphi);
    QCOMPARE(window.simulation()->settings().dt, before.dt);
    QCOMPARE(window.simulation()->settings().sigma, before.sigma);
}

// Item 7.
void TestWindow::userTextIsNeverMarkup()
{
    MainWindow window;
    Session session = window.currentSession();
    session.name = QStringLiteral("<b>bold</b> &amp; \"quoted\"");
    QVERIFY(window.applySession(session));
    auto *status = window.findChild<QLabel *>(QStringLiteral("runStatus"));
    QVERIFY(status);
    QCOMPARE(status->textFormat(), Qt::PlainText);
    QVERIFY(status->text().contains(session.name));
    auto *message = window.findChild<QLabel *>(QStringLiteral("statusMessage"));
    QCOMPARE(message->textFormat(), Qt::PlainText);
    // A file's reason with quotes shows as quotes, not as &quot;.
    QString error;
    const QString path = m_dir.filePath(QStringLiteral("quoted.gaitlab"));
    QFile file(path);
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": 3}");
    file.close();
    QVERIFY(!window.openSession(path, &error));
    const auto labels = window.banner()->findChildren<QLabel *>();
    QVERIFY(!labels.isEmpty());
    QCOMPARE(labels.first()->textFormat(), Qt::RichText);
    QTextDocument shown;
    shown.setHtml(labels.first()->text());
    QVERIFY2(!shown.toPlainText().contains(QStringLiteral("&quot;")),
             qPrintable(shown.toPlainText()));
}

// Item 8: t = iteration · dt seconds everywhere, and the axes say so.
void TestWindow::oneTimeConventionLabelled()
{
    MainWindow window;
    Simulation *sim = window.simulation();
    Settings settings = sim->settings();
    settings.dt = 0.02;
    QVERIFY(sim->setSettings(settings).isEmpty());
    sim->step(500);
    window.refreshViews();
    QCOMPARE(sim->state().time, 500 * 0.02);
    QVERIFY(window.pulseChart()->horizontalAxis()->titleText().startsWith(QStringLiteral("t (s)")));
    QVERIFY(window.phaseSpeedChart()->horizontalAxis()->titleText().startsWith(
        QStringLiteral("t (s)")));
    QCOMPARE(window.metricsPanel()->value(QStringLiteral("Time t")), QStringLiteral("10.00 s"));
    QCOMPARE(sim->world().time(), sim->state().time); // the robot walked all along
}

// Item 9.
void TestWindow::axesStayOnFiniteDataAfterADivergence()
{
    MainWindow window;
    window.resize(1400, 900);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(diverge(*window.simulation()));
    window.refreshViews();
    for (ChartView *chart : {static_cast<ChartView *>(window.limitCycleView()),
                             static_cast<ChartView *>(window.phaseSpeedChart())}) {
        const QValueAxis *y = chart->verticalAxis();
        QVERIFY2(std::isfinite(y->min()) && std::isfinite(y->max()) && y->max() - y->min() < 250.0,
                 qPrintable(QStringLiteral("%1: %2 .. %3")
                                .arg(chart->objectName())
                                .arg(y->min())
                                .arg(y->max())));
    }
}

// Item 10: a reset or a new method clears the old message; long ones are elided.
void TestWindow::statusMessagesDoNotGoStale()
{
    MainWindow window;
    window.resize(1024, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QVERIFY(diverge(*window.simulation()));
    QVERIFY(!window.statusMessage().isEmpty());
    window.simulation()->reset();
    QVERIFY(window.statusMessage().isEmpty());
    window.showStatus(QStringLiteral("x").repeated(2000));
    auto *label = window.findChild<QLabel *>(QStringLiteral("statusMessage"));
    QVERIFY(label->text().size() < 2000);
    QVERIFY(label->text().endsWith(QChar(0x2026)));
    window.simulation()->setMethod(Method::Snm);
    QVERIFY(window.statusMessage().isEmpty());
}

// Item 11: Play with the same settings says why not; once a setting changed it resumes from
// the last finite state.
void TestWindow::resumesAfterAFixedDivergence()
{
    MainWindow window;
    Simulation *sim = window.simulation();
    QVERIFY(diverge(*sim));
    const std::int64_t stoppedAt = sim->iteration();
    QSignalSpy refused(sim, &Simulation::runRefused);
    sim->play();
    QVERIFY(!sim->isRunning());
    QCOMPARE(refused.count(), 1);
    QVERIFY(refused.first().first().toString().contains(QStringLiteral("dt")));
    QVERIFY(window.banner()->isVisible() || !window.banner()->text().isEmpty());
    Settings settings = sim->settings();
    settings.dt = 0.01;
    settings.mu = Settings{}.mu;
    QVERIFY(sim->setSettings(settings).isEmpty());
    QSignalSpy resumed(sim, &Simulation::resumed);
    sim->play();
    QVERIFY(sim->isRunning());
    QVERIFY(!sim->divergence());
    sim->pause();
    QCOMPARE(resumed.count(), 1);
    // From the newest state the new settings can carry on (the last finite one had run away).
    QVERIFY(sim->iteration() <= stoppedAt);
    QVERIFY(sim->iteration() > 0);
    QVERIFY(resumed.first().first().toString().contains(QString::number(sim->iteration())));
    QVERIFY(window.statusMessage().contains(QStringLiteral("Resumed")));
    QCOMPARE(sim->step(1000), 1000);
    QVERIFY(!sim->divergence());
}

void TestWindow::speedIsFormattedWithoutExponent_data()
{
    QTest::addColumn<double>("speed");
    QTest::addColumn<QString>("text");
    QTest::newRow("0.1") << 0.1 << "0.1×";
    QTest::newRow("1") << 1.0 << "1×";
    QTest::newRow("2.5") << 2.5 << "2.5×";
    QTest::newRow("250") << 250.0 << "250×";
    QTest::newRow("10000") << 10000.0 << "10000×";
}

// Item 12.
void TestWindow::speedIsFormattedWithoutExponent()
{
    QFETCH(double, speed);
    QFETCH(QString, text);
    QCOMPARE(Simulation::formatSpeed(speed), text);
    MainWindow window;
    window.simulation()->setSpeed(speed);
    QCOMPARE(window.metricsPanel()->value(QStringLiteral("Speed")),
             QStringLiteral("paused (%1)").arg(text));
}

// Item 12: a stored speed reaches the slider, the label and the metrics alike; at 0.1x the
// achieved speed is measured over a second, so it reads 0.1x.
void TestWindow::restoredSpeedShowsEverywhere()
{
    QSettings().setValue(QStringLiteral("run/speed"), 100.0);
    {
        MainWindow window;
        window.restorePersistentState();
        QCOMPARE(window.simulation()->speed(), 100.0);
        QCOMPARE(window.parameterPanel()->speedSlider()->value(),
                 ParameterPanel::sliderForSpeed(100.0));
        QCOMPARE(window.metricsPanel()->value(QStringLiteral("Speed")),
                 QStringLiteral("paused (100×)"));
    }
    QSettings().remove(QStringLiteral("run/speed"));
    Simulation sim;
    sim.setSpeed(0.1);
    sim.play();
    QTest::qWait(2300);
    QVERIFY2(std::abs(sim.achievedSpeed() - 0.1) < 0.051,
             qPrintable(QString::number(sim.achievedSpeed())));
    sim.pause();
}

void TestWindow::imageFormatFromTheSuffix_data()
{
    QTest::addColumn<QString>("name");
    QTest::addColumn<QByteArray>("format");
    QTest::newRow("png") << "v.png" << QByteArray("png");
    QTest::newRow("jpg") << "v.jpg" << QByteArray("jpeg");
    QTest::newRow("JPEG") << "v.JPEG" << QByteArray("jpeg");
    QTest::newRow("svg") << "v.svg" << QByteArray("svg");
    QTest::newRow("bmp refused") << "v.bmp" << QByteArray();
}

// Item 13.
void TestWindow::imageFormatFromTheSuffix()
{
    QFETCH(QString, name);
    QFETCH(QByteArray, format);
    HexapodView view;
    view.resize(300, 200);
    const QString path = m_dir.filePath(name);
    QString error;
    const bool ok = ViewExporter::saveImage(&view, path, 1.0, &error);
    QCOMPARE(ok, !format.isEmpty());
    if (!ok) {
        QVERIFY(error.contains(QStringLiteral(".png")));
        QVERIFY(!QFile::exists(path));
        return;
    }
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QByteArray head = file.read(64);
    if (format == "svg")
        QVERIFY(head.contains("<?xml") || head.contains("<svg"));
    else
        QCOMPARE(QImageReader::imageFormat(path), format);
}

// Item 14: a two-line banner at 1024x700 leaves the a(t) chart compact, not clipped.
void TestWindow::bannerDoesNotSqueezeTheCharts()
{
    MainWindow window;
    window.arrangeForSize(QSize(1024, 700));
    window.resize(1024, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.banner()->showMessage(QStringLiteral("a long message ").repeated(20),
                                 QStringLiteral("Reset"));
    QApplication::processEvents();
    PhaseSpeedChart *chart = window.phaseSpeedChart();
    QVERIFY(chart->height() >= 100);
    QVERIFY(chart->isCompact());
    QVERIFY(window.banner()->height() <= 90);
}

// Item 15.
void TestWindow::periodIsKnownRightAfterLoading()
{
    const QString path = m_dir.filePath(QStringLiteral("period.gaitlab"));
    {
        MainWindow window;
        window.simulation()->step(3000);
        QVERIFY(window.simulation()->cpgPeriod() > 0.0);
        QVERIFY(window.saveSession(path));
    }
    MainWindow window;
    QVERIFY(window.openSession(path));
    QVERIFY(window.simulation()->cpgPeriod() > 2.0);
    QVERIFY(window.simulation()->cpgPeriod() < 2.5);
    const QString period = window.metricsPanel()->value(QStringLiteral("CPG period T"));
    QVERIFY2(!period.contains(QStringLiteral("not yet")), qPrintable(period));
    const QString a = window.metricsPanel()->value(QStringLiteral("a vs −1/T"));
    QVERIFY2(a.contains(QStringLiteral(" vs ")), qPrintable(a));
}

// Item 16.
void TestWindow::csvHasTheMethodsColumnsAndShortTimes()
{
    const std::string snm = TraceCsv::header(Method::Snm, 6);
    QVERIFY(snm.find(",m1") == std::string::npos);
    QVERIFY(snm.find("s_hat") == std::string::npos);
    QVERIFY(snm.find(",eps1") != std::string::npos);
    const std::string plm = TraceCsv::header(Method::Plm, 6);
    QVERIFY(plm.find(",eps1") == std::string::npos);
    QVERIFY(plm.find(",m6") != std::string::npos);
    QCOMPARE(TraceCsv::time(87298 * 0.01, 0.01), std::string("872.98"));
    QCOMPARE(TraceCsv::time(3 * 5e-5, 5e-5), std::string("0.00015"));
    MainWindow window;
    window.simulation()->setMethod(Method::Snm);
    window.simulation()->step(300);
    const QString path = m_dir.filePath(QStringLiteral("snm.csv"));
    QVERIFY(window.exportTraces(path));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    const QList<QByteArray> lines = file.readAll().split('\n');
    QCOMPARE(lines.first(), QByteArray::fromStdString(snm));
    QCOMPARE(lines[1].count(','), lines[0].count(','));
    QVERIFY(lines[300].startsWith("299,2.99,"));
    // The menu says how much of the run the trace keeps.
    bool said = false;
    for (QAction *action : window.findChildren<QAction *>())
        said = said || action->text().contains(QString::number(Simulation::kTraceCapacity));
    QVERIFY(said);
}

// Item 17.
void TestWindow::divergenceNamesStateNotHyperparameter()
{
    QVERIFY(Simulation::describeQuantity(QStringLiteral("eps_sig"))
                .contains(QStringLiteral("not the hyperparameter eps_sig")));
    QVERIFY(!Simulation::describeQuantity(QStringLiteral("m_i")).contains(QStringLiteral("hyper")));
    MainWindow window;
    QVERIFY(diverge(*window.simulation()));
    QVERIFY(
        window.simulation()->divergenceMessage().startsWith(QStringLiteral("The state quantity")));
}

// Wheel zooms around the cursor, a drag pans, a double-click follows the data again.
void TestWindow::chartsZoomPanAndReset()
{
    Simulation sim;
    sim.step(2000);
    PulseChart chart;
    chart.setSimulation(&sim);
    chart.resize(600, 400);
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    chart.refresh();
    const double span = chart.horizontalAxis()->max() - chart.horizontalAxis()->min();
    QSignalSpy zoomed(&chart, &ChartView::zoomChanged);
    const QPointF centre = chart.chart()->plotArea().center();
    QWheelEvent wheel(centre, chart.mapToGlobal(centre.toPoint()), QPoint(), QPoint(0, 240),
                      Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
    QApplication::sendEvent(chart.viewport(), &wheel);
    QVERIFY(chart.isZoomed());
    QCOMPARE(zoomed.count(), 1);
    const double zoomedSpan = chart.horizontalAxis()->max() - chart.horizontalAxis()->min();
    QVERIFY(zoomedSpan < 0.7 * span);
    // New data does not undo the zoom.
    sim.step(100);
    chart.refresh();
    QCOMPARE(chart.horizontalAxis()->max() - chart.horizontalAxis()->min(), zoomedSpan);
    const double before = chart.horizontalAxis()->min();
    QTest::mousePress(chart.viewport(), Qt::LeftButton, {}, centre.toPoint());
    QMouseEvent move(QEvent::MouseMove, centre + QPointF(-100, 0),
                     chart.viewport()->mapToGlobal(centre + QPointF(-100, 0)), Qt::NoButton,
                     Qt::LeftButton, Qt::NoModifier);
    QApplication::sendEvent(chart.viewport(), &move);
    QTest::mouseRelease(chart.viewport(), Qt::LeftButton, {},
                        (centre + QPointF(-100, 0)).toPoint());
    QVERIFY(chart.horizontalAxis()->min() > before);
    QTest::mouseDClick(chart.viewport(), Qt::LeftButton, {}, centre.toPoint());
    QVERIFY(!chart.isZoomed());
    QCOMPARE(zoomed.count(), 2);
    QCOMPARE(chart.horizontalAxis()->max(), sim.state().time);
}

// One palette for up to eight legs that stays apart under the three dichromacies.
void TestWindow::paletteKeepsLegsApartUnderColourBlindness()
{
    for (const Matrix *m : {&kNormal, &kProtan, &kDeutan, &kTritan}) {
        double closest = 1e9;
        for (int a = 0; a < kMaxLegs; ++a)
            for (int b = a + 1; b < kMaxLegs; ++b) {
                const auto la = simulatedLab(LegPalette::color(a), *m);
                const auto lb = simulatedLab(LegPalette::color(b), *m);
                closest =
                    std::min(closest, std::hypot(la[0] - lb[0], la[1] - lb[1], la[2] - lb[2]));
            }
        QVERIFY2(closest >= 15.0, qPrintable(QString::number(closest)));
    }
    // Left and right legs differ in shape as well.
    QVERIFY(LegPalette::markerShape(0) != LegPalette::markerShape(1));
}

// The weights carry their leg's label (L1 … R4 from the layout), for every body size.
void TestWindow::legsCarryLabelsNotOnlyColour()
{
    Simulation sim;
    LimitCycleView view;
    view.setSimulation(&sim);
    view.resize(500, 400);
    view.refresh();
    for (int leg = 0; leg < sim.legs().count(); ++leg) {
        QVERIFY(view.weightSeries(leg)->pointLabelsVisible());
        QCOMPARE(view.weightSeries(leg)->pointLabelsFormat(),
                 LegPalette::shortLabel(sim.legs(), leg));
        QCOMPARE(view.weightSeries(leg)->markerShape(), LegPalette::markerShape(leg));
    }
    const LegLayout octopod = LegLayout::symmetric(4);
    for (int leg = 0; leg < octopod.count(); ++leg)
        QVERIFY(!LegPalette::shortLabel(octopod, leg).isEmpty());
}

void TestWindow::helpManualShortcutsAndVersion()
{
    MainWindow window;
    QVERIFY(window.aboutHtml().contains(QCoreApplication::applicationVersion().isEmpty()
                                            ? QStringLiteral(".")
                                            : QCoreApplication::applicationVersion()));
    QVERIFY(window.aboutHtml().contains(QRegularExpression(QStringLiteral("GaitLab \\d+\\.\\d+"))));
    QVERIFY(window.manualHtml().contains(QStringLiteral("Fig")));
    QVERIFY(window.manualHtml().contains(QStringLiteral("t = iteration · dt")));
    const QString shortcuts = window.shortcutsHtml();
    QVERIFY2(
        shortcuts.contains(QKeySequence(Qt::CTRL | Qt::Key_1).toString(QKeySequence::NativeText)),
        qPrintable(shortcuts));
    QVERIFY(shortcuts.contains(QStringLiteral("Play")));
}

// Run › Speed: every decade from 0.1x to 10000x, each on a shortcut.
void TestWindow::runMenuCoversEverySpeed()
{
    MainWindow window;
    QList<double> speeds;
    for (QAction *action : window.speedMenu()->actions()) {
        if (!action->data().isValid())
            continue;
        QVERIFY(!action->shortcut().isEmpty());
        speeds.append(action->data().toDouble());
        action->trigger();
        QCOMPARE(window.simulation()->speed(), action->data().toDouble());
    }
    QCOMPARE(speeds, (QList<double>{0.1, 1.0, 10.0, 100.0, 1000.0, 10000.0}));
}

void TestWindow::recentFilesAndPresets()
{
    MainWindow window;
    window.setPersistent(true);
    const QString path = m_dir.filePath(QStringLiteral("recent.gaitlab"));
    QVERIFY(window.saveSession(path));
    QCOMPARE(window.recentFiles().value(0), QFileInfo(path).absoluteFilePath());
    QVERIFY(window.simulation()->setDphi(1.234).isEmpty());
    QString error;
    QVERIFY2(window.savePreset(QStringLiteral("My gait"), &error), qPrintable(error));
    QVERIFY(!window.savePreset(QStringLiteral("../escape"), &error));
    const QString preset =
        QDir(MainWindow::userPresetFolder()).filePath(QStringLiteral("My gait.gaitlab"));
    QVERIFY(QFile::exists(preset));
    const auto loaded = SessionFile::load(preset, &error);
    QVERIFY(loaded);
    QCOMPARE(loaded->dphi, 1.234);
    QVERIFY(!loaded->state);
    window.setPersistent(false);
    QSettings().remove(QStringLiteral("files/recent"));
    QFile::remove(preset);
}

void TestWindow::asksBeforeLosingChanges()
{
    MainWindow window;
    QVERIFY(!window.hasUnsavedChanges());
    window.simulation()->step(10);
    QVERIFY(window.hasUnsavedChanges());
    QVERIFY(window.saveSession(m_dir.filePath(QStringLiteral("saved.gaitlab"))));
    QVERIFY(!window.hasUnsavedChanges());
}

void TestWindow::scaleBarAndRoundTicks_data()
{
    QTest::addColumn<double>("about");
    QTest::addColumn<double>("bar");
    QTest::addColumn<double>("span");
    QTest::addColumn<double>("step");
    QTest::newRow("13 cm") << 0.13 << 0.1 << 10.0 << 2.5;
    QTest::newRow("30 cm") << 0.3 << 0.2 << 0.65 << 0.2;
    QTest::newRow("7 cm") << 0.07 << 0.05 << 7.3 << 2.0;
    QTest::newRow("2.5 m") << 2.5 << 2.0 << 20000.0 << 5000.0;
}

void TestWindow::scaleBarAndRoundTicks()
{
    QFETCH(double, about);
    QFETCH(double, bar);
    QFETCH(double, span);
    QFETCH(double, step);
    QCOMPARE(HexapodView::scaleBarMetres(about), bar);
    QCOMPARE(ChartView::niceStep(span, 4), step);
    // The robot view draws the bar: dark pixels on a row below the title, right.
    Simulation sim;
    HexapodView view;
    view.setSimulation(&sim);
    view.resize(400, 300);
    const QImage image = view.grab().toImage();
    int dark = 0;
    for (int x = 250; x < 395; ++x)
        dark += qGray(image.pixel(x, 34)) < 90;
    QVERIFY2(dark >= 20, qPrintable(QString::number(dark)));
    // A chart's ticks are round: the interval is 1, 2, 2.5 or 5 times a power of ten.
    sim.step(1234);
    PulseChart chart;
    chart.setSimulation(&sim);
    chart.resize(500, 300);
    chart.refresh();
    const double interval = chart.horizontalAxis()->tickInterval();
    const double mantissa = interval / std::pow(10.0, std::floor(std::log10(interval)));
    QVERIFY2(std::abs(mantissa - 1) < 1e-9 || std::abs(mantissa - 2) < 1e-9 ||
                 std::abs(mantissa - 2.5) < 1e-9 || std::abs(mantissa - 5) < 1e-9,
             qPrintable(QString::number(interval)));
}

// The sweep says how long it will take before it starts, ticks Δφ at fractions of π and
// marks the named gaits; its chart zooms like the others.
void TestWindow::sweepEstimatesAndMarksTheGaits()
{
    SweepPanel panel;
    QVERIFY2(panel.statusText().contains(QStringLiteral("iterations on")),
             qPrintable(panel.statusText()));
    SweepSpec spec = panel.spec();
    spec.threads = 1;
    const double one = SweepPanel::estimateSeconds(spec);
    spec.threads = 4;
    QVERIFY(SweepPanel::estimateSeconds(spec) < one);
    QCOMPARE(SweepPanel::formatDuration(0.2), QStringLiteral("under a second"));
    QCOMPARE(SweepPanel::formatDuration(600.0), QStringLiteral("about 10 min"));
    auto *axis = qobject_cast<QCategoryAxis *>(panel.dphiAxis());
    QVERIFY(axis);
    QVERIFY(axis->categoriesLabels().contains(QStringLiteral("π/3 wave")));
    QVERIFY(axis->categoriesLabels().contains(QStringLiteral("2π/3 transition")));
    QVERIFY(axis->categoriesLabels().contains(QStringLiteral("π tripod")));
    QVERIFY(qobject_cast<ChartView *>(panel.chartView()));
    // GAITLAB_TEST_SHOTS=DIR keeps a picture of the panel for a person to look at.
    if (const QString dir = qEnvironmentVariable("GAITLAB_TEST_SHOTS"); !dir.isEmpty()) {
        panel.resize(1000, 600);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        panel.grab().save(QDir(dir).filePath(QStringLiteral("sweep.png")));
    }
}

void TestWindow::recordsAnAnimatedGif_data()
{
    QTest::addColumn<QString>("view");
    QTest::newRow("robot") << "hexapod";
    QTest::newRow("a chart") << "pulses";
    QTest::newRow("whole window") << "window";
}

// File › Record animation and --record: frames of the view at the chosen speed, GIF with
// giflib, a progress report per frame.
void TestWindow::recordsAnAnimatedGif()
{
    QFETCH(QString, view);
    MainWindow window;
    window.resize(1024, 700);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.simulation()->setSpeed(10.0);
    const QString path = m_dir.filePath(view + QStringLiteral(".gif"));
    QList<int> progress;
    QString error;
    QVERIFY2(window.recordAnimation(view, path, 1.5, &error,
                                    [&progress](int frame, int) { progress.append(frame); }),
             qPrintable(error));
    QCOMPARE(progress.size(), 15);
    QCOMPARE(progress.last(), 15);
    // 14 frames after the first, 100 iterations each at 10x (1000 iterations a second).
    QCOMPARE(window.simulation()->iteration(), 1400);
    QImageReader reader(path);
    QCOMPARE(reader.format(), QByteArray("gif"));
    QCOMPARE(reader.imageCount(), 15);
    QCOMPARE(reader.size(), window.viewByName(view)->size() / 2 * 2);
    const QImage first = reader.read();
    QVERIFY(!first.isNull());
    if (view == QLatin1String("hexapod")) {
        // The robot's background colour survives the palette.
        const QColor corner = first.pixelColor(3, first.height() / 2);
        QVERIFY2(qGray(corner.rgb()) > 200, qPrintable(corner.name()));
    }
    // MP4 without ffmpeg, an unknown suffix or length are refused before any work.
    if (AnimationRecorder::ffmpeg().isEmpty())
        QVERIFY(!AnimationRecorder::check(m_dir.filePath(QStringLiteral("v.mp4")), 1.0).isEmpty());
    QVERIFY(!AnimationRecorder::check(m_dir.filePath(QStringLiteral("v.avi")), 1.0).isEmpty());
    QVERIFY(!AnimationRecorder::check(path, 0.0).isEmpty());
    QVERIFY(!window.recordAnimation(QStringLiteral("nope"), path, 1.0, &error));
}

QTEST_MAIN(TestWindow)
#include "tst_window.moc"
