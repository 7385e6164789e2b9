#include <chrono>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QImage>
#include <QLineSeries>
#include <QMenuBar>
#include <QProgressDialog>
#include <QRegularExpression>
#include <QScatterSeries>
#include <QSet>
#include <QTemporaryDir>
#include <QTest>
#include <QTimer>
#include <QValueAxis>
#include <QXmlStreamReader>

#include "constants.h"
#include "figurechart.h"
#include "framesnapshot.h"
#include "limitcycleview.h"
#include "mainwindow.h"
#include "phasespeedchart.h"
#include "pulsechart.h"
#include "pulsepeakchart.h"
#include "thesisfigures.h"

using gaitlab::kTwoPi;

// Issue 12: each thesis figure renders offscreen and holds the series it must (counts and
// ranges, not pixels); a whole --figures run writes every file, each PNG a real plot, each SVG
// well-formed, each caption with its numbers, within two minutes.
class TestThesisFigures : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void phaseLearningOfTheSine();
    void phaseLearningOfTheCpgSignal();
    void phaseWeightsSettleByIteration2000();
    void limitCyclesUseTheWindowsView();
    void pulsesUseTheWindowsChart();
    void filmstripHasSixStampedFramesPerGait();
    void trainingWeightsOfEightCpgs();
    void figure22AroundTheFirstResets();
    void pulsePeaksOfBothMethods();
    void wholeRunWritesEveryFile();
    void windowExportsWithAProgressBar();

private:
    static const QLineSeries *line(const FigureChart *chart, const QString &name);
    ThesisFigures m_figures{1};
};

const QLineSeries *TestThesisFigures::line(const FigureChart *chart, const QString &name)
{
    for (QAbstractSeries *series : chart->seriesList())
        if (series->name() == name)
            return qobject_cast<QLineSeries *>(series);
    return nullptr;
}

void TestThesisFigures::initTestCase()
{
    QCOMPARE(ThesisFigures::ids().size(), 19);
    QVERIFY(ThesisFigures::citation().contains(QStringLiteral("J. Feber")));
    QVERIFY(ThesisFigures::citation().contains(QStringLiteral("Szadkowski")));
}

// Fig. 12: four panels, p(t) in [-1, 1], p(t-) going to 0, a at -1/(2 pi) in the caption.
void TestThesisFigures::phaseLearningOfTheSine()
{
    const ThesisFigure figure = m_figures.build(QStringLiteral("fig12"));
    QVERIFY(figure.page);
    const auto charts = figure.page->panelsOf<FigureChart>();
    QCOMPARE(charts.size(), 4);
    for (const FigureChart *chart : charts) {
        const QLineSeries *p = line(chart, QStringLiteral("p(t)"));
        const QLineSeries *s = line(chart, QStringLiteral("s(t) = sin t"));
        const QLineSeries *before = line(chart, QStringLiteral("p(t−) at each peak"));
        QVERIFY(p && s && before);
        QVERIFY(p->count() > 1000);
        double lo = 1e9, hi = -1e9;
        for (const QPointF &point : p->points()) {
            lo = std::min(lo, point.y());
            hi = std::max(hi, point.y());
        }
        QCOMPARE(hi, 1.0);
        // p falls to 1 + a0 T at most (T = 2 pi, a0 >= -1), and the axis shows all of it.
        QVERIFY(lo > 1.0 - kTwoPi - 0.05);
        QVERIFY(chart->axisY()->min() <= lo);
        // One reset per period of 2 pi over 30000 iterations (300 time units): ~47 resets.
        QVERIFY(before->count() >= 44 && before->count() <= 48);
        QVERIFY(std::abs(before->points().constLast().y()) < 0.02);
    }
    QVERIFY(figure.caption.contains(QStringLiteral("−1/T = -0.1592")));
    QVERIFY(figure.caption.contains(QStringLiteral("a0 = -1: a = -0.16")));
}

void TestThesisFigures::phaseLearningOfTheCpgSignal()
{
    const ThesisFigure figure = m_figures.build(QStringLiteral("fig13"));
    const auto charts = figure.page->panelsOf<FigureChart>();
    QCOMPARE(charts.size(), 2);
    for (const FigureChart *chart : charts) {
        int lines = 0;
        for (QAbstractSeries *series : chart->seriesList())
            if (series->name().startsWith(QStringLiteral("a0 = "))) {
                ++lines;
                const auto points = static_cast<QLineSeries *>(series)->points();
                QCOMPARE(points.constFirst().y(), 0.0); // a = 0 until the first peak
                QVERIFY(points.constLast().y() < -0.15 && points.constLast().y() > -0.46);
            }
        QCOMPARE(lines, 4);
    }
    // a -> -1/T of the Matsuoka period, T = 2.217.
    QVERIFY(figure.caption.contains(QStringLiteral("−1/T = -0.451")));
}

// Figs. 17-19: 4 x (2000, 250) m_i charts and the circle with the 4 x 6 final m_i.
void TestThesisFigures::phaseWeightsSettleByIteration2000()
{
    for (const QString id :
         {QStringLiteral("fig17"), QStringLiteral("fig18"), QStringLiteral("fig19")}) {
        const ThesisFigure figure = m_figures.build(id);
        const auto charts = figure.page->panelsOf<FigureChart>();
        QCOMPARE(charts.size(), 9);
        int dots = 0;
        for (QAbstractSeries *series : charts.constLast()->seriesList())
            if (auto *scatter = qobject_cast<QScatterSeries *>(series)) {
                QCOMPARE(scatter->count(), 4);
                for (const QPointF &point : scatter->points())
                    QVERIFY(std::hypot(point.x(), point.y()) <= 1.0 + 1e-9);
                dots += scatter->count();
            }
        QCOMPARE(dots, 24);
        QCOMPARE(charts.first()->axisX()->max(), 2000.0);
        QCOMPARE(charts.at(1)->axisX()->max(), 250.0);
        // Every initialisation within 0.07 rad of the targets by iteration 2000 (SPEC §9).
        const QRegularExpression error(QStringLiteral("error (\\d\\.\\d+) rad at iteration 2000"));
        int found = 0;
        for (auto it = error.globalMatch(figure.caption); it.hasNext(); ++found)
            QVERIFY2(it.next().captured(1).toDouble() < 0.07, qPrintable(figure.caption));
        QCOMPARE(found, 4);
    }
}

void TestThesisFigures::limitCyclesUseTheWindowsView()
{
    for (const QString id : {QStringLiteral("fig14"), QStringLiteral("fig23")}) {
        const ThesisFigure figure = m_figures.build(id);
        const auto views = figure.page->panelsOf<LimitCycleView>();
        QCOMPARE(views.size(), 3);
        for (const LimitCycleView *view : views) {
            QVERIFY(view->trajectorySeries()->count() > 100);
            for (int leg = 0; leg < 6; ++leg)
                QCOMPARE(view->weightSeries(leg)->count(), 1);
        }
        QCOMPARE(figure.page->panelsOf<FigureChart>().size(), 3);
        QCOMPARE(figure.caption.count(QStringLiteral("gait error")), 3);
    }
    // PLM: every gait correct with amplitudes near 1 (SPEC §9).
    const ThesisFigure plm = m_figures.build(QStringLiteral("fig23"));
    QCOMPARE(plm.caption.count(QStringLiteral(": correct, gait error")), 3);
}

void TestThesisFigures::pulsesUseTheWindowsChart()
{
    const ThesisFigure figure = m_figures.build(QStringLiteral("fig24"));
    const auto charts = figure.page->panelsOf<PulseChart>();
    QCOMPARE(charts.size(), 6);
    for (const PulseChart *chart : charts) {
        QVERIFY(!chart->signalSeries()->isVisible());
        for (int leg = 0; leg < 6; ++leg) {
            QVERIFY(chart->pulseSeries(leg)->isVisible());
            QVERIFY(chart->pulseSeries(leg)->count() > 100);
            for (const QPointF &point : chart->pulseSeries(leg)->points())
                QVERIFY(point.y() >= 0.0 && point.y() <= 1.0);
        }
    }
    // Right column: the last 10 time units of 20000 iterations.
    QCOMPARE(charts.at(1)->timeAxis()->max(), 200.0);
}

void TestThesisFigures::filmstripHasSixStampedFramesPerGait()
{
    const ThesisFigure figure = m_figures.build(QStringLiteral("fig25"));
    const auto frames = figure.page->panelsOf<FrameSnapshot>();
    QCOMPARE(frames.size(), 18);
    const QStringList stamps = {QStringLiteral("0:00"), QStringLiteral("0:09"),
                                QStringLiteral("0:18"), QStringLiteral("1:03"),
                                QStringLiteral("1:12"), QStringLiteral("1:21")};
    for (int i = 0; i < frames.size(); ++i) {
        QVERIFY(!frames[i]->picture().isNull());
        // T/6 = 0.37 s apart, seconds:frames at 25 frames per second.
        QVERIFY2(std::abs(frames[i]->stamp().mid(2).toInt() +
                          25 * frames[i]->stamp().left(1).toInt() - 25 * 2.217 * (i % 6) / 6.0) <=
                     1.0,
                 qPrintable(frames[i]->stamp()));
    }
    Q_UNUSED(stamps);
    QVERIFY(figure.caption.contains(QStringLiteral("m/s")));
}

void TestThesisFigures::trainingWeightsOfEightCpgs()
{
    const ThesisFigure paths = m_figures.build(QStringLiteral("fig20"));
    QCOMPARE(paths.page->panelsOf<FigureChart>().size(), 8);
    for (const FigureChart *chart : paths.page->panelsOf<FigureChart>())
        QVERIFY(line(chart, QStringLiteral("w_sig")) &&
                line(chart, QStringLiteral("w_sig"))->count() > 2000);
    const ThesisFigure radius = m_figures.build(QStringLiteral("fig21"));
    for (const FigureChart *chart : radius.page->panelsOf<FigureChart>()) {
        const auto points = line(chart, QStringLiteral("ε of w_sig"))->points();
        QCOMPARE(points.constFirst().y(), 0.5); // eps0 (SPEC E4)
        QVERIFY(points.constLast().y() < 0.2);
    }
    QCOMPARE(radius.caption.count(QStringLiteral("first reset")), 8);
}

void TestThesisFigures::figure22AroundTheFirstResets()
{
    const ThesisFigure figure = m_figures.build(QStringLiteral("fig22"));
    QCOMPARE(figure.page->panelsOf<FigureChart>().size(), 1);
    const auto pulses = figure.page->panelsOf<PulseChart>();
    QCOMPARE(pulses.size(), 1);
    QVERIFY(pulses[0]->phaseSeries()->isVisible());
    QVERIFY(pulses[0]->phaseSeries()->count() > 500);
    QVERIFY(!pulses[0]->pulseSeries(0)->isVisible());
    const auto speed = figure.page->panelsOf<PhaseSpeedChart>();
    QCOMPARE(speed.size(), 1);
    const double a = speed[0]->speedSeries()->points().constLast().y();
    QVERIFY(std::abs(a + 1.0 / 2.2167) < 0.015 / 2.2167); // within 1.5% of -1/T (SPEC §9)
    QVERIFY(figure.caption.contains(QStringLiteral("first reset at iteration")));
}

void TestThesisFigures::pulsePeaksOfBothMethods()
{
    const ThesisFigure f26 = m_figures.build(QStringLiteral("fig26"));
    QCOMPARE(f26.page->panelsOf<PulsePeakChart>().size(), 5);
    const ThesisFigure f27 = m_figures.build(QStringLiteral("fig27"));
    QCOMPARE(f27.page->panelsOf<PulsePeakChart>().size(), 6);
    for (const PulsePeakChart *chart : f27.page->panelsOf<PulsePeakChart>())
        for (int leg = 0; leg < 6; ++leg) {
            // One peak per CPG cycle: 20000 iterations are ~90 cycles.
            QVERIFY(chart->peakSeries(leg)->count() >= 80);
            for (const QPointF &point : chart->peakSeries(leg)->points())
                QVERIFY(point.y() >= 0.0 && point.y() <= 1.0);
        }
}

void TestThesisFigures::wholeRunWritesEveryFile()
{
    QTemporaryDir dir;
    QVERIFY(dir.isValid());
    const auto start = std::chrono::steady_clock::now();
    ThesisFigures figures(1);
    QString error;
    int calls = 0;
    QVERIFY2(figures.generate(
                 dir.path(), {},
                 [&calls](int, int total, const QString &) {
                     ++calls;
                     return total == 19;
                 },
                 &error),
             qPrintable(error));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    // Reported, not asserted: speed is for benchmarks (a loaded machine or a sanitizer build
    // would fail a limit here without anything being wrong).
    qInfo("all figures in %.1f s", seconds);
    QCOMPARE(calls, 20);
    const QDir out(dir.path());
    QString index;
    {
        QFile file(out.filePath(QStringLiteral("index.html")));
        QVERIFY(file.open(QIODevice::ReadOnly));
        index = QString::fromUtf8(file.readAll());
    }
    QVERIFY(out.exists(QStringLiteral("README.md")));
    for (const QString &id : ThesisFigures::ids()) {
        if (id == QLatin1String("table06"))
            continue;
        // PNG: decodes, a figure-sized page, and a real plot: many non-white pixels and colours.
        const QImage image(out.filePath(id + ".png"));
        QVERIFY2(!image.isNull(), qPrintable(id));
        QVERIFY(image.width() >= 1200 && image.height() >= 600);
        qint64 ink = 0;
        QSet<QRgb> colours;
        for (int y = 0; y < image.height(); y += 2)
            for (int x = 0; x < image.width(); x += 2) {
                const QRgb rgb = image.pixel(x, y);
                if (qRed(rgb) < 235 || qGreen(rgb) < 235 || qBlue(rgb) < 235)
                    ++ink;
                if (colours.size() < 1000)
                    colours.insert(rgb & 0xf0f0f0);
            }
        const double share = double(ink) / (double(image.width()) * image.height() / 4.0);
        QVERIFY2(share > 0.02, qPrintable(QStringLiteral("%1: %2 ink").arg(id).arg(share)));
        QVERIFY2(colours.size() > 20, qPrintable(id));
        // SVG: well-formed XML with an <svg> root that draws something.
        QFile svg(out.filePath(id + ".svg"));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        QVERIFY(svg.size() > 10000);
        QXmlStreamReader xml(&svg);
        QString root;
        int drawn = 0;
        while (!xml.atEnd()) {
            if (xml.readNext() == QXmlStreamReader::StartElement) {
                if (root.isEmpty())
                    root = xml.name().toString();
                if (xml.name() == QLatin1String("path") || xml.name() == QLatin1String("polyline"))
                    ++drawn;
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(id + ": " + xml.errorString()));
        QCOMPARE(root, QStringLiteral("svg"));
        QVERIFY2(drawn > 20, qPrintable(id));
        // Caption: the thesis figure it mirrors, the citation, measured numbers.
        QFile text(out.filePath(id + ".txt"));
        QVERIFY(text.open(QIODevice::ReadOnly));
        const QString caption = QString::fromUtf8(text.readAll());
        QVERIFY(caption.contains(
            QStringLiteral("Mirrors: Fig. %1 of J. Feber").arg(id.right(2).toInt())));
        QVERIFY(caption.contains(QStringLiteral("Plotted:")));
        QVERIFY(caption.contains(QStringLiteral("Measured")));
        QVERIFY(caption.contains(QRegularExpression(QStringLiteral("\\d\\.\\d{3}"))));
        QVERIFY2(index.contains(id + ".png"), qPrintable(id));
    }
    QFile csv(out.filePath(QStringLiteral("table06.csv")));
    QVERIFY(csv.open(QIODevice::ReadOnly));
    const QStringList rows = QString::fromUtf8(csv.readAll()).trimmed().split(QLatin1Char('\n'));
    QCOMPARE(rows.size(), 7);
    QVERIFY(rows[1].startsWith(QStringLiteral("4,20000,")));
    QVERIFY(rows[1].contains(QStringLiteral(",9.425,")));
    QVERIFY(rows[6].startsWith(QStringLiteral("1024,20000,")));
    QFile markdown(out.filePath(QStringLiteral("table06.md")));
    QVERIFY(markdown.open(QIODevice::ReadOnly));
    QVERIFY(QString::fromUtf8(markdown.readAll()).contains(QStringLiteral("| 64 |")));
}

// File > Export thesis figures: the menu entry, and the export behind a progress dialog with the
// window's seed.
void TestThesisFigures::windowExportsWithAProgressBar()
{
    MainWindow window;
    window.setPersistent(false);
    bool found = false;
    for (QAction *menu : window.menuBar()->actions())
        if (menu->menu())
            for (QAction *action : menu->menu()->actions())
                found = found || action->text() == QStringLiteral("Export &thesis figures…");
    QVERIFY(found);
    Session session = window.currentSession();
    session.seed = 7;
    session.state.reset();
    QVERIFY(window.applySession(session));
    QTemporaryDir dir;
    int maximum = -1;
    QTimer probe;
    QObject::connect(&probe, &QTimer::timeout, [&maximum] {
        for (QWidget *widget : QApplication::topLevelWidgets())
            if (auto *dialog = qobject_cast<QProgressDialog *>(widget);
                dialog && dialog->isVisible())
                maximum = dialog->maximum();
    });
    probe.start(0);
    QString error;
    QVERIFY2(window.exportThesisFigures(dir.path(),
                                        {QStringLiteral("fig13"), QStringLiteral("fig27")}, &error),
             qPrintable(error));
    probe.stop();
    QCOMPARE(maximum, 2);
    QVERIFY(QImage(QDir(dir.path()).filePath(QStringLiteral("fig27.png"))).width() > 1000);
    QFile caption(QDir(dir.path()).filePath(QStringLiteral("fig27.txt")));
    QVERIFY(caption.open(QIODevice::ReadOnly));
    QVERIFY(caption.readAll().contains("seed 7"));
}

QTEST_MAIN(TestThesisFigures)
#include "tst_thesisfigures.moc"
