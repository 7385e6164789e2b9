// The window's model and the gait plane for any body (SPEC §12): a body other than six legs,
// a gait of the plane, a leg that fails while the robot walks.

#include <QSignalSpy>
#include <QTest>

#include <QCheckBox>
#include <QTableWidget>

#include "bodypanel.h"
#include "gaitplanepicker.h"
#include "hexapodview.h"
#include "metricspanel.h"
#include "sessionfile.h"
#include "simulation.h"
#include "sweepheatmap.h"
#include "sweeppanel.h"
#include "widgettesting.h"

using namespace gaitlab;

class TestBodies : public QObject
{
    Q_OBJECT

private slots:
    void bodyChangeStartsAFreshLearnerAndRobot_data();
    void bodyChangeStartsAFreshLearnerAndRobot();
    void aBrokenLegLiftsAndTheGaitAdapts();
    void withoutAdaptationTheGaitStays();
    void restoringTheLegRestoresTheGait();
    void refusesLosingEveryLeg();
    void methodChangeKeepsTheBody();
    void pickerEmitsTheNamedGaitUnderTheClick();
    void pickerDrawsTheCurrentGaitWhereItIs();
    void pickerDragGivesTheGaitUnderTheRelease();
    void pickerPaintsTheSweepBehind();
    void clickingAFootBreaksAndMendsItsLeg_data();
    void clickingAFootBreaksAndMendsItsLeg();
    void versionOneSessionsAreTheHexapod();
    void versionTwoSessionsKeepBodyThetaAndFailedLegs();
    void panelFollowsTheBodyAndBreaksLegs();
    void heatMapPaintsEachGaitsCell_data();
    void heatMapPaintsEachGaitsCell();
    void sweepPanelMapsTheGaitPlane();
    void metricsSayWhichLegFailed();
};

void TestBodies::bodyChangeStartsAFreshLearnerAndRobot_data()
{
    QTest::addColumn<int>("pairs");
    QTest::newRow("quadruped") << 2;
    QTest::newRow("hexapod") << 3;
    QTest::newRow("octopod") << 4;
}

void TestBodies::bodyChangeStartsAFreshLearnerAndRobot()
{
    QFETCH(int, pairs);
    Simulation sim;
    sim.step(500);
    QSignalSpy body(&sim, &Simulation::bodyChanged);
    QVERIFY(sim.setBody(LegLayout::symmetric(pairs)).isEmpty());
    QCOMPARE(body.count(), pairs == 3 ? 0 : 1); // the hexapod is already the body
    QCOMPARE(sim.legs().count(), 2 * pairs);
    QCOMPARE(sim.world().legCount(), 2 * pairs);
    if (pairs != 3)
        QCOMPARE(sim.iteration(), std::int64_t(0));
    sim.step(300);
    QCOMPARE(sim.state().legCount, 2 * pairs);
    // Every leg of the body has a pulse, none past it.
    for (int leg = 2 * pairs; leg < kMaxLegs; ++leg)
        QCOMPARE(sim.state().pulses[leg], 0.0);
}

void TestBodies::aBrokenLegLiftsAndTheGaitAdapts()
{
    Simulation sim;
    QVERIFY(sim.setGait({kPi, kPi}).isEmpty()); // the tripod
    sim.step(3000);
    QSignalSpy body(&sim, &Simulation::bodyChanged);
    QVERIFY(sim.setLegFailed(4, true).isEmpty()); // middle left
    QCOMPARE(body.count(), 1);
    QVERIFY(sim.failedLegs()[4]);
    QVERIFY(!sim.world().legEnabled(4));
    QVERIFY(!sim.world().inStance(4));
    QVERIFY(sim.legLoss().has_value());
    QVERIFY(sim.legLoss()->choice.has_value());
    QVERIFY(sim.legLoss()->choice->stable);
    QVERIFY(sim.gaitSpec().dphi < kPi);               // re-targeted, slower
    QCOMPARE(sim.requestedGait().dphi, kPi);          // what was asked is kept
    QCOMPARE(sim.iteration(), std::int64_t(3000));    // no reset
    QVERIFY(sim.world().config().footShift[0] < 0.0); // the front foot moves into the gap
    QVERIFY(sim.world().config().footShift[2] > 0.0); // and so does the hind one
    sim.step(12000);
    QCOMPARE(sim.state().pulses[4], 0.0); // a silent neuron
    // The window walks while it learns, so the re-organisation itself is in this share.
    QVERIFY2(sim.unstableSinceLoss() < 0.1, qPrintable(QString::number(sim.unstableSinceLoss())));
}

void TestBodies::withoutAdaptationTheGaitStays()
{
    Simulation sim;
    QVERIFY(sim.setGait({kPi, kPi}).isEmpty());
    sim.setAdapting(false);
    sim.step(3000);
    QVERIFY(sim.setLegFailed(4, true).isEmpty());
    QCOMPARE(sim.gaitSpec().dphi, kPi);
    QVERIFY(!sim.legLoss()->choice);
    sim.step(12000);
    QVERIFY2(sim.unstableSinceLoss() > 0.3, qPrintable(QString::number(sim.unstableSinceLoss())));
}

void TestBodies::restoringTheLegRestoresTheGait()
{
    Simulation sim;
    QVERIFY(sim.setGait({kPi, kPi}).isEmpty());
    QVERIFY(sim.setLegFailed(1, true).isEmpty());
    QVERIFY(sim.gaitSpec().dphi < kPi);
    QVERIFY(sim.setLegFailed(1, false).isEmpty());
    QCOMPARE(sim.gaitSpec().dphi, kPi);
    QVERIFY(sim.world().legEnabled(1));
    for (int leg = 0; leg < sim.legs().count(); ++leg)
        QCOMPARE(sim.world().config().footShift[leg], 0.0);
}

void TestBodies::refusesLosingEveryLeg()
{
    Simulation sim;
    QVERIFY(sim.setBody(LegLayout::symmetric(2)).isEmpty());
    for (int leg = 0; leg < 3; ++leg)
        QVERIFY(sim.setLegFailed(leg, true).isEmpty());
    const QString refusal = sim.setLegFailed(3, true);
    QVERIFY(refusal.contains(QStringLiteral("at least one leg")));
    QVERIFY(!sim.failedLegs()[3]);
    QVERIFY(!sim.setLegFailed(7, true).isEmpty()); // not a leg of a quadruped
    // A quadruped on three legs has no statically stable gait: said, and the best is kept.
    QVERIFY(sim.legLoss()->choice.has_value());
    QVERIFY(!sim.legLoss()->choice->stable);
}

void TestBodies::methodChangeKeepsTheBody()
{
    Simulation sim;
    QVERIFY(sim.setBody(LegLayout::symmetric(4)).isEmpty());
    QVERIFY(sim.setGait({kPi / 4.0, kPi}).isEmpty());
    QVERIFY(sim.setLegFailed(6, true).isEmpty());
    sim.setMethod(Method::Snm);
    QCOMPARE(sim.legs().count(), 8);
    QVERIFY(sim.failedLegs()[6]);
    sim.step(100);
    QCOMPARE(sim.state().legCount, 8);
}

void TestBodies::pickerEmitsTheNamedGaitUnderTheClick()
{
    Simulation sim;
    GaitPlanePicker picker;
    picker.resize(320, 280);
    picker.setSimulation(&sim);
    QSignalSpy picked(&picker, &GaitPlanePicker::gaitPicked);
    const GaitSpec ripple = *findGait(sim.legs(), "ripple");
    QTest::mouseClick(&picker, Qt::LeftButton, {}, picker.pointFor(ripple).toPoint());
    QCOMPARE(picked.count(), 1);
    const auto gait = picked.first().first().value<GaitSpec>();
    QCOMPARE(gait.dphi, ripple.dphi);
    QCOMPARE(gait.theta, ripple.theta);
}

void TestBodies::pickerDrawsTheCurrentGaitWhereItIs()
{
    Simulation sim;
    QVERIFY(sim.setGait({2.5, 2.0}).isEmpty());
    GaitPlanePicker picker;
    picker.resize(320, 280);
    picker.setSimulation(&sim);
    const QImage image = picker.grab().toImage();
    const QColor seen = widgettesting::pixel(image, picker.pointFor({2.5, 2.0}));
    QVERIFY2(widgettesting::near(seen, QColor(0xd6, 0x27, 0x28)), qPrintable(seen.name()));
    // Not everywhere: a point far from it is the background.
    const QColor elsewhere = widgettesting::pixel(image, picker.pointFor({0.5, 5.5}));
    QVERIFY(!widgettesting::near(elsewhere, QColor(0xd6, 0x27, 0x28)));
}

void TestBodies::pickerDragGivesTheGaitUnderTheRelease()
{
    Simulation sim;
    GaitPlanePicker picker;
    picker.resize(320, 280);
    picker.setSimulation(&sim);
    QSignalSpy picked(&picker, &GaitPlanePicker::gaitPicked);
    const QPoint from = picker.pointFor({1.0, 1.0}).toPoint();
    const QPoint to = picker.pointFor({2.0, 4.5}).toPoint();
    QTest::mousePress(&picker, Qt::LeftButton, {}, from);
    QTest::mouseMove(&picker, to);
    QTest::mouseRelease(&picker, Qt::LeftButton, {}, to);
    QCOMPARE(picked.count(), 1);
    const auto gait = picked.first().first().value<GaitSpec>();
    QVERIFY(std::abs(gait.dphi - 2.0) < 0.03);
    QVERIFY(std::abs(gait.theta - 4.5) < 0.06);
    QVERIFY(!validateTheta(gait.theta) && !validateDphi(gait.dphi));
}

void TestBodies::pickerPaintsTheSweepBehind()
{
    GaitPlanePicker picker;
    picker.resize(320, 280);
    std::vector<SweepSummary> sweep;
    for (double dphi : {1.0, 2.0})
        for (double theta : {1.0, 5.0}) {
            SweepSummary s;
            s.dphi = dphi;
            s.theta = theta;
            s.seeds = 4;
            s.correct = dphi > 1.5 ? 4 : 0;
            s.successRate = s.correct / 4.0;
            sweep.push_back(s);
        }
    picker.setSweep(sweep);
    const QImage image = picker.grab().toImage();
    const QColor good = widgettesting::pixel(image, picker.pointFor({2.0, 5.0}) + QPointF(8, 8));
    const QColor bad = widgettesting::pixel(image, picker.pointFor({1.0, 5.0}) + QPointF(8, 8));
    QVERIFY2(good.green() > good.red() + 60, qPrintable(good.name())); // every seed: green
    QVERIFY2(bad.lightness() > 240, qPrintable(bad.name()));           // none: white
}

void TestBodies::clickingAFootBreaksAndMendsItsLeg_data()
{
    QTest::addColumn<int>("pairs");
    QTest::addColumn<int>("leg");
    QTest::newRow("hexapod, middle left") << 3 << 4;
    QTest::newRow("octopod, hind right") << 4 << 3;
    QTest::newRow("quadruped, front right") << 2 << 1;
}

void TestBodies::clickingAFootBreaksAndMendsItsLeg()
{
    QFETCH(int, pairs);
    QFETCH(int, leg);
    Simulation sim;
    QVERIFY(sim.setBody(LegLayout::symmetric(pairs)).isEmpty());
    sim.step(200);
    HexapodView view;
    view.resize(420, 420);
    view.setSimulation(&sim);
    const QPointF foot = view.toView(sim.world().footPosition(leg));
    QCOMPARE(view.legAt(foot), leg);
    QSignalSpy toggled(&view, &HexapodView::legToggled);
    QTest::mouseClick(&view, Qt::LeftButton, {}, foot.toPoint());
    QCOMPARE(toggled.count(), 1);
    QCOMPARE(toggled.first().at(0).toInt(), leg);
    QVERIFY(toggled.first().at(1).toBool());
    QVERIFY(toggled.first().at(2).toString().isEmpty());
    QVERIFY(sim.failedLegs()[leg]);
    QVERIFY(!sim.world().legEnabled(leg));
    // Drawn grey now, not in the leg's colour.
    const QImage image = view.grab().toImage();
    QVERIFY(widgettesting::colourAround(image, view.toView(sim.world().footPosition(leg)),
                                        QColor(0xb0, 0xb0, 0xb0), int(view.footRadius()) + 2));
    QTest::mouseClick(&view, Qt::LeftButton, {},
                      view.toView(sim.world().footPosition(leg)).toPoint());
    QVERIFY(!sim.failedLegs()[leg]);
    QVERIFY(sim.world().legEnabled(leg));
}

void TestBodies::versionOneSessionsAreTheHexapod()
{
    QString error;
    const auto session = SessionFile::fromJson(
        R"({"format": "gaitlab-session", "version": 1, "method": "plm", "dphi": 1, "seed": 3})",
        &error);
    QVERIFY2(session, qPrintable(error));
    QCOMPARE(session->legs.count(), 6);
    QCOMPARE(session->theta, kPi);
    QVERIFY(session->failedLegs.none());
    QVERIFY(session->adapt);
}

void TestBodies::versionTwoSessionsKeepBodyThetaAndFailedLegs()
{
    Simulation sim;
    QVERIFY(sim.setBody(LegLayout::symmetric(4)).isEmpty());
    QVERIFY(sim.setGait({1.2, 0.5}).isEmpty());
    QVERIFY(sim.setLegFailed(2, true).isEmpty());
    sim.step(600);
    Session session;
    session.method = sim.method();
    session.legs = sim.legs();
    session.dphi = sim.requestedGait().dphi;
    session.theta = sim.requestedGait().theta;
    session.failedLegs = sim.failedLegs();
    session.adapt = sim.adapts();
    session.seed = sim.seed();
    session.settings = sim.settings();
    session.state = sim.state();
    QString error;
    const auto loaded = SessionFile::fromJson(SessionFile::toJson(session), &error);
    QVERIFY2(loaded, qPrintable(error));
    QCOMPARE(loaded->legs.count(), 8);
    QCOMPARE(loaded->theta, 0.5);
    QVERIFY(loaded->failedLegs[2]);
    QCOMPARE(loaded->state->legCount, 8);

    Simulation resumed;
    QVERIFY2(resumed
                 .configure(loaded->method, loaded->legs, {loaded->dphi, loaded->theta},
                            loaded->seed, loaded->settings, loaded->state, loaded->failedLegs,
                            loaded->adapt)
                 .isEmpty(),
             "configure refused the session");
    QCOMPARE(resumed.legs().count(), 8);
    QCOMPARE(resumed.iteration(), sim.iteration());
    QVERIFY(resumed.failedLegs()[2]);
    QVERIFY(!resumed.world().legEnabled(2));
    QCOMPARE(resumed.gaitSpec().dphi, sim.gaitSpec().dphi); // the same adapted gait
    QCOMPARE(resumed.gaitSpec().theta, sim.gaitSpec().theta);
    for (int leg = 0; leg < 8; ++leg)
        QCOMPARE(resumed.state().m[leg], sim.state().m[leg]);
    // Both go on with the same numbers.
    sim.step(200);
    resumed.step(200);
    for (int leg = 0; leg < 8; ++leg)
        QCOMPARE(resumed.state().w[leg], sim.state().w[leg]);
}

void TestBodies::panelFollowsTheBodyAndBreaksLegs()
{
    Simulation sim;
    BodyPanel panel;
    panel.setSimulation(&sim);
    panel.show();
    QVERIFY(QTest::qWaitForWindowExposed(&panel));
    QVERIFY(panel.legBox(5)->isVisible());
    QVERIFY(!panel.legBox(6)->isVisible());
    QVERIFY(sim.setBody(LegLayout::symmetric(4)).isEmpty());
    QVERIFY(panel.legBox(7)->isVisible());
    QCOMPARE(panel.legBox(7)->text(),
             QStringLiteral("8 R3")); // the pair behind the front middle one
    // Unticking a leg breaks it, and the adaptation is said.
    panel.legBox(4)->setChecked(false);
    QVERIFY(sim.failedLegs()[4]);
    QVERIFY(panel.adaptationText().startsWith(QStringLiteral("Adapted")));
    // A click on the robot's foot shows in the box.
    QVERIFY(sim.setLegFailed(4, false).isEmpty());
    QVERIFY(panel.legBox(4)->isChecked());
    // Without adaptation the gait stays.
    panel.adaptBox()->setChecked(false);
    QVERIFY(!sim.adapts());
    panel.legBox(1)->setChecked(false);
    QCOMPARE(sim.gaitSpec(), sim.requestedGait());
    QVERIFY(panel.adaptationText().startsWith(QStringLiteral("Legs dropped")));
    // The last leg cannot go: refused, said, and the box ticks again.
    QVERIFY(sim.setBody(LegLayout::symmetric(2)).isEmpty());
    QSignalSpy refused(&panel, &BodyPanel::refused);
    for (int leg = 0; leg < 4; ++leg)
        panel.legBox(leg)->setChecked(false);
    QCOMPARE(refused.count(), 1);
    QVERIFY(panel.legBox(3)->isChecked());
    QVERIFY(!sim.failedLegs()[3]);
}

void TestBodies::heatMapPaintsEachGaitsCell_data()
{
    QTest::addColumn<int>("quantity");
    QTest::newRow("success") << int(SweepHeatMap::Quantity::Success);
    QTest::newRow("mirrored") << int(SweepHeatMap::Quantity::Mirrored);
    QTest::newRow("convergence") << int(SweepHeatMap::Quantity::Convergence);
}

void TestBodies::heatMapPaintsEachGaitsCell()
{
    QFETCH(int, quantity);
    // Two gaits: one every seed learns (mirrored never, converged at 2000 of 4000), one none
    // does (all mirrored, never converged).
    std::vector<SweepSummary> sweep(2);
    sweep[0].dphi = 1.0;
    sweep[0].theta = 1.0;
    sweep[0].seeds = 4;
    sweep[0].correct = 4;
    sweep[0].successRate = 1.0;
    sweep[0].medianConvergedIteration = 2000;
    sweep[1].dphi = 2.5;
    sweep[1].theta = 5.0;
    sweep[1].seeds = 4;
    sweep[1].mirrored = 4;
    SweepHeatMap map;
    map.resize(420, 320);
    map.setSummaries(sweep, 4000);
    map.setQuantity(SweepHeatMap::Quantity(quantity));
    const QImage image = map.grab().toImage();
    const QColor first = widgettesting::pixel(image, map.pointFor(1.0, 1.0));
    const QColor second = widgettesting::pixel(image, map.pointFor(2.5, 5.0));
    const auto expected = [&](const SweepSummary &s) {
        return SweepHeatMap::cellColor(
            SweepHeatMap::cellValue(s, SweepHeatMap::Quantity(quantity), 4000));
    };
    QVERIFY2(widgettesting::near(first, expected(sweep[0]), 6), qPrintable(first.name()));
    QVERIFY2(widgettesting::near(second, expected(sweep[1]), 6), qPrintable(second.name()));
    if (quantity == int(SweepHeatMap::Quantity::Success))
        QVERIFY(first.lightness() < second.lightness() - 60); // all seeds dark, none light
    if (quantity == int(SweepHeatMap::Quantity::Convergence))
        QCOMPARE(SweepHeatMap::cellValue(sweep[1], SweepHeatMap::Quantity::Convergence, 4000),
                 -1.0); // never converged: the grey of "never"
}

void TestBodies::sweepPanelMapsTheGaitPlane()
{
    SweepPanel panel;
    SweepSpec spec;
    spec.dphis = {kPi / 2.0, kPi};
    spec.seedFrom = 1;
    spec.seedTo = 2;
    spec.iterations = 300;
    spec.checkEvery = 100;
    spec.threads = 2;
    panel.setSpec(spec);
    panel.setBody(LegLayout::symmetric(2), kPi);
    QCOMPARE(panel.spec().legs.count(), 4);
    QCOMPARE(panel.spec().thetas.size(), std::size_t(1)); // 1-D: the window's theta
    panel.thetaSweepBox()->setChecked(true);
    const std::size_t thetas = panel.spec().thetas.size();
    QVERIFY(thetas > 1);
    for (double theta : panel.spec().thetas)
        QVERIFY(!validateTheta(theta));
    QVERIFY(panel.estimate().contains(QStringLiteral("θ values")));
    QSignalSpy finished(&panel, &SweepPanel::finished);
    panel.start();
    QVERIFY(finished.wait(60000));
    QCOMPARE(finished.first().first().toBool(), false);
    QVERIFY(panel.isTwoDimensional());
    QCOMPARE(panel.summaries().size(), 2 * thetas);
    QCOMPARE(panel.heatMap()->summaries().size(), 2 * thetas);
    QCOMPARE(panel.rows().size(), 2 * thetas * 2);
    // Back to one theta: the chart again.
    panel.thetaSweepBox()->setChecked(false);
    panel.start();
    QVERIFY(finished.wait(60000));
    QVERIFY(!panel.isTwoDimensional());
    QVERIFY(panel.heatMap()->summaries().empty());
}

void TestBodies::metricsSayWhichLegFailed()
{
    Simulation sim;
    QVERIFY(sim.setBody(LegLayout::symmetric(4)).isEmpty());
    QVERIFY(sim.setLegFailed(4, true).isEmpty());
    sim.step(3000);
    MetricsPanel metrics;
    metrics.setSimulation(&sim);
    metrics.refresh();
    QTableWidget *table = metrics.legTable();
    QVERIFY(!table->isRowHidden(7)); // eight rows for the octopod
    QCOMPARE(table->item(4, 1)->text(), QStringLiteral("failed"));
    QVERIFY(table->item(5, 1)->text() != QStringLiteral("failed"));
}

QTEST_MAIN(TestBodies)
#include "tst_bodies.moc"
