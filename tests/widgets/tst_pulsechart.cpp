#include <QLineSeries>
#include <QTest>
#include <QValueAxis>

#include "legpalette.h"
#include "phasespeedchart.h"
#include "pulsechart.h"
#include "pulsepeakchart.h"
#include "simulation.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();
using widgettesting::colourAround;

// The pulse chart's series hold the learner's pulses over the window; their peaks are drawn in
// the leg colours; the a(t) chart ends at the learner's a with the -1/T line.
class TestPulseChart : public QObject
{
    Q_OBJECT

private slots:
    void seriesHoldTheLearnersValues_data();
    void seriesHoldTheLearnersValues();
    void peaksAreDrawnInLegColours();
    void phaseSpeedChartShowsAAgainstMinusOneOverT();
    void pulsePeakChartHoldsOnePeakPerCycle();
};

void TestPulseChart::seriesHoldTheLearnersValues_data()
{
    QTest::addColumn<int>("method");
    QTest::newRow("plm") << int(Method::Plm);
    QTest::newRow("snm") << int(Method::Snm);
}

void TestPulseChart::seriesHoldTheLearnersValues()
{
    QFETCH(int, method);
    Simulation sim;
    sim.setMethod(Method(method));
    sim.setWalking(false);
    sim.step(1200);
    PulseChart chart;
    chart.resize(900, 400);
    chart.setWindow(5.0);
    chart.setSimulation(&sim);
    chart.refresh();
    const auto &trace = sim.trace();
    const LearnerState &state = sim.state();
    // 5 time units = 500 samples, fewer than the decimation limit: every sample is there.
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const QList<QPointF> points = chart.pulseSeries(leg)->points();
        QCOMPARE(points.size(), 501);
        QCOMPARE(points.last(), QPointF(state.time, state.pulses[leg]));
        for (int i = 0; i < points.size(); ++i) {
            const LearnerState &sample = trace.at(trace.size() - points.size() + i);
            QCOMPARE(points[i], QPointF(sample.time, sample.pulses[leg]));
        }
    }
    const bool plm = Method(method) == Method::Plm;
    QCOMPARE(chart.signalSeries()->isVisible(), plm);
    QCOMPARE(chart.phaseSeries()->isVisible(), plm);
    if (plm) {
        QCOMPARE(chart.signalSeries()->points().last(), QPointF(state.time, state.sHat));
        QCOMPARE(chart.phaseSeries()->points().last(), QPointF(state.time, state.p));
    }
    QCOMPARE(chart.timeAxis()->max(), state.time);
    QCOMPARE(chart.timeAxis()->min(), state.time - 5.0);
}

void TestPulseChart::peaksAreDrawnInLegColours()
{
    Simulation sim;
    QVERIFY(sim.setDphi(kPi / 3.0).isEmpty()); // wave: the six peaks are apart
    sim.setWalking(false);
    sim.step(6000);
    PulseChart chart;
    chart.resize(1000, 420);
    chart.setWindow(2.5);
    chart.setSimulation(&sim);
    chart.show();
    QVERIFY(QTest::qWaitForWindowExposed(&chart));
    chart.refresh();
    QCoreApplication::processEvents();
    const QImage image = chart.grab().toImage();
    const auto &trace = sim.trace();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        // The highest sample of this leg's pulse in the window, where it tops all others.
        std::size_t best = trace.size() - 250;
        for (std::size_t i = trace.size() - 240; i < trace.size() - 10; ++i)
            if (trace.at(i).pulses[leg] > trace.at(best).pulses[leg])
                best = i;
        const LearnerState &peak = trace.at(best);
        QVERIFY(peak.pulses[leg] > 0.5);
        const QPointF scene = chart.chart()->mapToScene(chart.chart()->mapToPosition(
            QPointF(peak.time, peak.pulses[leg]), chart.pulseSeries(leg)));
        const QPointF at = chart.mapFromScene(scene);
        QVERIFY2(colourAround(image, at, LegPalette::color(leg), 1, 40),
                 qPrintable(QStringLiteral("leg %1 peak at %2").arg(leg + 1).arg(peak.time)));
    }
}

void TestPulseChart::phaseSpeedChartShowsAAgainstMinusOneOverT()
{
    Simulation sim;
    sim.setWalking(false);
    sim.step(5000);
    PhaseSpeedChart chart;
    chart.resize(600, 300);
    chart.setSimulation(&sim);
    chart.refresh();
    const LearnerState &state = sim.state();
    QVERIFY(state.started);
    const QList<QPointF> a = chart.speedSeries()->points();
    QCOMPARE(a.last(), QPointF(state.time, state.a));
    QVERIFY(a.size() <= int(sim.slowHistory().capacity()) + 1);
    const QList<QPointF> line = chart.targetSeries()->points();
    QCOMPARE(line.size(), 2);
    QCOMPARE(line[0].y(), -1.0 / sim.learner().cpgPeriod());
    QCOMPARE(line[1].y(), -1.0 / sim.learner().cpgPeriod());
}

void TestPulseChart::pulsePeakChartHoldsOnePeakPerCycle()
{
    Simulation sim;
    sim.setMethod(Method::Snm);
    sim.setWalking(false);
    sim.step(4000);
    PulsePeakChart chart;
    chart.resize(600, 300);
    chart.setSimulation(&sim);
    const auto &history = sim.peakHistory();
    // About one sample per CPG period.
    const double cycles = sim.state().time / sim.learner().cpgPeriod();
    QVERIFY(std::abs(double(history.size()) - cycles) <= 2.0);
    // The last complete cycle's peak is the highest pulse between the last two crossings.
    const double from = history.at(history.size() - 2).time, to = history.back().time;
    const auto &trace = sim.trace();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        double highest = 0.0;
        for (std::size_t i = 0; i < trace.size(); ++i)
            if (trace.at(i).time > from && trace.at(i).time <= to)
                highest = std::max(highest, trace.at(i).pulses[leg]);
        const QList<QPointF> points = chart.peakSeries(leg)->points();
        QCOMPARE(points.size(), int(history.size()));
        QCOMPARE(points.last(), QPointF(to, highest));
    }
}

QTEST_MAIN(TestPulseChart)
#include "tst_pulsechart.moc"
