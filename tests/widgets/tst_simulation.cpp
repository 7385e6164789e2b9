#include <cmath>

#include <QSignalSpy>
#include <QTest>

#include "simulation.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

bool finite(const LearnerState &s)
{
    for (double v : s.y)
        if (!std::isfinite(v))
            return false;
    for (const Vec4 &w : s.w)
        for (double v : w)
            if (!std::isfinite(v))
                return false;
    for (double v : s.m)
        if (!std::isfinite(v))
            return false;
    return std::isfinite(s.epsSig) && std::isfinite(s.a) && std::isfinite(s.p);
}

} // namespace

// The model behind the views: re-targeting without a reset, bounded histories, the timer path,
// the divergence pause.
class TestSimulation : public QObject
{
    Q_OBJECT

private slots:
    void dphiRetargetsWithoutReset();
    void refusedSettingsChangeNothing();
    void historiesStayBounded();
    void timerPathAdvancesAtTheSpeedFactor();
    void divergencePausesAndReports_data();
    void divergencePausesAndReports();
    void perturbKicksTheCpgOnly();
};

void TestSimulation::dphiRetargetsWithoutReset()
{
    Simulation sim;
    sim.step(500);
    const LearnerState before = sim.state();
    QSignalSpy spy(&sim, &Simulation::dphiChanged);
    QVERIFY(sim.setDphi(kPi).isEmpty());
    QCOMPARE(spy.count(), 1);
    QCOMPARE(sim.dphi(), kPi);
    QCOMPARE(sim.iteration(), before.iteration);
    QCOMPARE(sim.state().m, before.m);
    QCOMPARE(sim.trace().size(), std::size_t(501));
}

void TestSimulation::refusedSettingsChangeNothing()
{
    Simulation sim;
    sim.step(10);
    Settings bad = sim.settings();
    bad.dt = 2.0;
    QSignalSpy spy(&sim, &Simulation::settingsChanged);
    const QString error = sim.setSettings(bad);
    QVERIFY(error.contains(QStringLiteral("dt")));
    QCOMPARE(spy.count(), 0);
    QCOMPARE(sim.settings().dt, 0.01);
    QVERIFY(!sim.setDphi(0.0).isEmpty());
    QVERIFY(!sim.setDphi(4.0).isEmpty());
    QCOMPARE(sim.dphi(), 2.0 * kPi / 3.0);
    QCOMPARE(sim.iteration(), 10);
}

void TestSimulation::historiesStayBounded()
{
    Simulation sim;
    sim.setWalking(false);
    sim.step(3 * std::int64_t(Simulation::kTraceCapacity) + 17);
    QCOMPARE(sim.trace().size(), Simulation::kTraceCapacity);
    QCOMPARE(sim.trace().back().iteration, sim.iteration());
    QCOMPARE(sim.trails().size(), Simulation::kTrailCapacity);
    QVERIFY(sim.slowHistory().size() <= sim.slowHistory().capacity());
    sim.setWalking(true);
    sim.step(20000);
    for (int leg = 0; leg < kSixLegs; ++leg) {
        QVERIFY(sim.swings(leg).size() <= Simulation::kSwingCapacity);
        QVERIFY(sim.swings(leg).size() > 0);
    }
    QCOMPARE(sim.centreTrail().size(), Simulation::kCentreTrailCapacity);
}

void TestSimulation::timerPathAdvancesAtTheSpeedFactor()
{
    Simulation sim;
    sim.setSpeed(100.0);
    QSignalSpy advanced(&sim, &Simulation::stateAdvanced);
    QSignalSpy running(&sim, &Simulation::runningChanged);
    sim.play();
    QCOMPARE(running.count(), 1);
    QTRY_VERIFY_WITH_TIMEOUT(sim.iteration() >= 1000, 60000);
    sim.pause();
    QVERIFY(!sim.isRunning());
    // Many frames, each advancing by a bounded amount.
    QVERIFY(advanced.count() >= 2);
    const std::int64_t stopped = sim.iteration();
    QTest::qWait(50);
    QCOMPARE(sim.iteration(), stopped);
    sim.setSpeed(1e9);
    QCOMPARE(sim.speed(), Simulation::kMaxSpeed);
    sim.setSpeed(0.0);
    QCOMPARE(sim.speed(), Simulation::kMinSpeed);
}

void TestSimulation::divergencePausesAndReports_data()
{
    QTest::addColumn<int>("method");
    QTest::addColumn<double>("dt");
    QTest::addColumn<double>("mu");
    QTest::newRow("plm dt 0.5 mu 50") << int(Method::Plm) << 0.5 << 50.0;
    QTest::newRow("snm dt 0.5") << int(Method::Snm) << 0.5 << 5.0;
}

void TestSimulation::divergencePausesAndReports()
{
    QFETCH(int, method);
    QFETCH(double, dt);
    QFETCH(double, mu);
    Simulation sim;
    sim.setMethod(Method(method));
    Settings settings = sim.settings();
    settings.dt = dt;
    settings.mu = mu;
    QVERIFY(sim.setSettings(settings).isEmpty());
    QSignalSpy diverged(&sim, &Simulation::diverged);
    sim.setSpeed(Simulation::kMaxSpeed);
    sim.play();
    QTRY_COMPARE_WITH_TIMEOUT(diverged.count(), 1, 60000);
    QVERIFY(!sim.isRunning());
    QVERIFY(sim.divergence().has_value());
    const QString message = diverged.first().first().toString();
    QVERIFY2(message.contains(QString::fromStdString(sim.divergence()->quantity)),
             qPrintable(message));
    QVERIFY2(message.contains(QString::number(sim.divergence()->iteration)), qPrintable(message));
    QVERIFY2(message.contains(QStringLiteral("dt")), qPrintable(message));
    // The views keep the last finite state.
    QVERIFY(finite(sim.state()));
    QVERIFY(finite(sim.trace().back()));
    // It will not run again until reset.
    sim.play();
    QVERIFY(!sim.isRunning());
    QCOMPARE(sim.step(10), 0);
    sim.reset();
    QVERIFY(!sim.divergence());
    QCOMPARE(sim.iteration(), 0);
    settings.dt = 0.01;
    QVERIFY(sim.setSettings(settings).isEmpty());
    QCOMPARE(sim.step(100), 100);
    QVERIFY(finite(sim.state()));
}

void TestSimulation::perturbKicksTheCpgOnly()
{
    Simulation sim;
    sim.step(300);
    const LearnerState before = sim.state();
    sim.perturbCpg();
    const LearnerState after = sim.state();
    double moved = 0.0;
    for (int k = 0; k < kCpgDim; ++k)
        moved += (after.y[k] - before.y[k]) * (after.y[k] - before.y[k]);
    QVERIFY(std::abs(std::sqrt(moved) - 0.3) < 1e-9);
    QCOMPARE(after.w, before.w);
    QCOMPARE(after.m, before.m);
    QCOMPARE(after.iteration, before.iteration);
}

QTEST_MAIN(TestSimulation)
#include "tst_simulation.moc"
