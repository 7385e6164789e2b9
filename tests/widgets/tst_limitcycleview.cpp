#include <cmath>

#include <QLineSeries>
#include <QScatterSeries>
#include <QTest>

#include "legpalette.h"
#include "limitcycleview.h"
#include "simulation.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();
using widgettesting::colourAround;

// The limit-cycle view draws each w_i in its leg colour where the projection puts it, and the
// principal-component projection spans the trajectory's largest variance.
class TestLimitCycleView : public QObject
{
    Q_OBJECT

private slots:
    void weightsAreDrawnInLegColours_data();
    void weightsAreDrawnInLegColours();
    void seriesHoldTheState();
    void principalPlaneHasTheLargestVariance();
};

void TestLimitCycleView::weightsAreDrawnInLegColours_data()
{
    QTest::addColumn<int>("projection");
    for (int p = 0; p < LimitCycleView::ProjectionCount; ++p)
        QTest::newRow(qPrintable(LimitCycleView::projectionName(LimitCycleView::Projection(p))))
            << p;
}

void TestLimitCycleView::weightsAreDrawnInLegColours()
{
    QFETCH(int, projection);
    Simulation sim;
    LearnerState state = sim.state();
    // Six weights spread over every coordinate pair, the CPG state and w_sig away from them.
    for (int leg = 0; leg < kSixLegs; ++leg)
        state.w[leg] =
            Vec4{-0.45 + 0.18 * leg, 0.45 - 0.18 * leg, 0.05 + 0.09 * leg, 0.5 - 0.09 * leg};
    state.y = Vec4{0.45, 0.45, 0.55, 0.55};
    state.wSig = Vec4{-0.45, -0.45, 0.6, 0.0};
    QVERIFY(sim.configure(sim.method(), sim.dphi(), sim.seed(), sim.settings(), state).isEmpty());

    LimitCycleView view;
    view.resize(640, 480);
    view.setSimulation(&sim);
    view.setProjection(LimitCycleView::Projection(projection));
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.refresh();
    QCoreApplication::processEvents();
    const QImage image = view.grab().toImage();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const QPointF at = view.viewPosition(state.w[leg]);
        QVERIFY2(colourAround(image, at, LegPalette::color(leg), 1),
                 qPrintable(QStringLiteral("leg %1 at (%2, %3): %4")
                                .arg(leg + 1)
                                .arg(at.x())
                                .arg(at.y())
                                .arg(widgettesting::pixel(image, at).name())));
    }
}

void TestLimitCycleView::seriesHoldTheState()
{
    Simulation sim;
    sim.setWalking(false);
    sim.step(1500);
    LimitCycleView view;
    view.resize(600, 420);
    view.setSimulation(&sim);
    QCOMPARE(view.projection(), LimitCycleView::Principal);
    view.setProjection(LimitCycleView::U1U2);
    const LearnerState &state = sim.state();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        QCOMPARE(view.weightSeries(leg)->count(), 1);
        QCOMPARE(view.weightSeries(leg)->at(0), QPointF(state.w[leg][0], state.w[leg][1]));
    }
    // The last cycles, ending at the current state.
    const QList<QPointF> line = view.trajectorySeries()->points();
    QVERIFY(line.size() > 300);
    QCOMPARE(line.last(), QPointF(state.y[0], state.y[1]));
    view.setProjection(LimitCycleView::V1V2);
    QCOMPARE(view.trajectorySeries()->points().last(), QPointF(state.y[2], state.y[3]));
}

void TestLimitCycleView::principalPlaneHasTheLargestVariance()
{
    Simulation sim;
    sim.setWalking(false);
    sim.step(3000);
    LimitCycleView view;
    view.setSimulation(&sim);
    view.setProjection(LimitCycleView::Principal);
    const auto &trace = sim.trace();
    double meanX = 0, meanY = 0;
    std::array<double, kCpgDim> mean{};
    const std::size_t n = trace.size();
    for (std::size_t i = 0; i < n; ++i) {
        const QPointF p = view.project(trace.at(i).y);
        meanX += p.x() / n;
        meanY += p.y() / n;
        for (int k = 0; k < kCpgDim; ++k)
            mean[k] += trace.at(i).y[k] / n;
    }
    double varPc1 = 0, varPc2 = 0;
    std::array<double, kCpgDim> var{};
    for (std::size_t i = 0; i < n; ++i) {
        const QPointF p = view.project(trace.at(i).y);
        varPc1 += (p.x() - meanX) * (p.x() - meanX);
        varPc2 += (p.y() - meanY) * (p.y() - meanY);
        for (int k = 0; k < kCpgDim; ++k)
            var[k] += (trace.at(i).y[k] - mean[k]) * (trace.at(i).y[k] - mean[k]);
    }
    QVERIFY(varPc1 >= varPc2);
    for (int k = 0; k < kCpgDim; ++k)
        QVERIFY(varPc1 >= var[k] * (1.0 - 1e-9));
}

QTEST_MAIN(TestLimitCycleView)
#include "tst_limitcycleview.moc"
