#include <cmath>

#include <QTest>

#include "circular.h"
#include "legpalette.h"
#include "phasecircleview.h"
#include "simulation.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();
using widgettesting::near;
using widgettesting::pixel;

using Phases = std::array<double, kMaxLegs>;
Q_DECLARE_METATYPE(Phases)

// The phase circle puts leg i's dot at the angle of m_i (PLM) or of its measured phase (SNM),
// in leg i's colour, and hollow target rings at the SPEC §1 targets aligned to leg 4.
class TestPhaseCircleView : public QObject
{
    Q_OBJECT

private slots:
    void dotsSitAtTheAnglesOfM_data();
    void dotsSitAtTheAnglesOfM();
    void targetsAreHollowRingsAlignedToLegFour();
    void snmShowsMeasuredPhases();
};

namespace {

QPointF onCircle(const PhaseCircleView &view, double angle, double radius)
{
    return view.circleCentre() + QPointF(radius * std::cos(angle), -radius * std::sin(angle));
}

} // namespace

void TestPhaseCircleView::dotsSitAtTheAnglesOfM_data()
{
    QTest::addColumn<Phases>("m");
    QTest::addColumn<QSize>("size");
    QTest::newRow("spread") << Phases{0.2, 1.2, 2.2, 3.2, 4.2, 5.2} << QSize(520, 360);
    QTest::newRow("reversed") << Phases{5.9, 4.8, 3.7, 2.6, 1.5, 0.4} << QSize(520, 360);
    QTest::newRow("narrow, legend below")
        << Phases{0.5, 1.5, 2.5, 3.5, 4.5, 5.5} << QSize(300, 460);
}

void TestPhaseCircleView::dotsSitAtTheAnglesOfM()
{
    QFETCH(Phases, m);
    QFETCH(QSize, size);
    Simulation sim;
    sim.step(50);
    QVERIFY(widgettesting::placePhases(sim, m).isEmpty());
    QCOMPARE(sim.state().m, m);
    PhaseCircleView view;
    view.resize(size);
    view.setSimulation(&sim);
    const QImage image = view.grab().toImage();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const QColor seen = pixel(image, onCircle(view, m[leg], view.circleRadius()));
        QVERIFY2(near(seen, LegPalette::color(leg)),
                 qPrintable(QStringLiteral("leg %1: %2 instead of %3")
                                .arg(leg + 1)
                                .arg(seen.name(), LegPalette::color(leg).name())));
    }
}

void TestPhaseCircleView::targetsAreHollowRingsAlignedToLegFour()
{
    Simulation sim;
    QVERIFY(sim.setDphi(kPi / 3.0).isEmpty()); // wave: six distinct targets
    // Dots far from every target: targets are m_4 + (phi_i - phi_4); put m_i half-way between.
    const double m4 = 1.0;
    const auto phi = targetPhases(LegLayout::hexapod(), {kPi / 3.0, kPi});
    Phases m{};
    for (int leg = 0; leg < kSixLegs; ++leg)
        m[leg] = wrapTwoPi(m4 + phi[leg] - phi[LegLayout::hexapod().reference()] +
                           (leg == LegLayout::hexapod().reference() ? 0.0 : 0.5));
    QVERIFY(widgettesting::placePhases(sim, m).isEmpty());
    PhaseCircleView view;
    view.resize(520, 380);
    view.setSimulation(&sim);
    const QImage image = view.grab().toImage();
    const double ring = PhaseCircleView::kDotRadius + 3.0;
    for (int leg = 0; leg < kSixLegs; ++leg) {
        if (leg == LegLayout::hexapod().reference())
            continue;
        const double target = wrapTwoPi(m4 + phi[leg] - phi[LegLayout::hexapod().reference()]);
        // The ring's outer edge carries the leg's colour, its centre does not (hollow).
        bool edgeSeen = false;
        for (double r = ring - 1.0; r <= ring + 1.0; r += 0.5)
            edgeSeen =
                edgeSeen || near(pixel(image, onCircle(view, target, view.circleRadius() + r)),
                                 LegPalette::color(leg), 30);
        const QColor centre = pixel(image, onCircle(view, target, view.circleRadius()));
        QVERIFY2(edgeSeen, qPrintable(QStringLiteral("leg %1 ring edge not found").arg(leg + 1)));
        QVERIFY2(
            !near(centre, LegPalette::color(leg), 12),
            qPrintable(QStringLiteral("leg %1 ring centre %2").arg(leg + 1).arg(centre.name())));
    }
}

void TestPhaseCircleView::snmShowsMeasuredPhases()
{
    Simulation sim;
    sim.setMethod(Method::Snm);
    QVERIFY(sim.setDphi(kPi).isEmpty());
    sim.setWalking(false);
    sim.step(8000);
    const GaitMeasurement &gait = sim.gait();
    QVERIFY(gait.valid);
    PhaseCircleView view;
    view.resize(520, 380);
    view.setSimulation(&sim);
    const QImage image = view.grab().toImage();
    // Leg 4 defines phase 0; a leg whose phase no earlier leg shares sits on the circle itself.
    for (int leg = 0; leg < kSixLegs; ++leg) {
        bool stacked = false;
        for (int other = 0; other < leg; ++other)
            stacked = stacked || std::abs(circularDifference(gait.phase[leg] - gait.phase[other])) *
                                         view.circleRadius() <
                                     2.0 * PhaseCircleView::kDotRadius + 2.0;
        if (stacked)
            continue;
        const QColor seen = pixel(image, onCircle(view, gait.phase[leg], view.circleRadius()));
        QVERIFY2(near(seen, LegPalette::color(leg)),
                 qPrintable(QStringLiteral("leg %1: %2").arg(leg + 1).arg(seen.name())));
    }
    QCOMPARE(gait.phase[LegLayout::hexapod().reference()], 0.0);
}

QTEST_MAIN(TestPhaseCircleView)
#include "tst_phasecircleview.moc"
