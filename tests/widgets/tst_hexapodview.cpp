#include <QTest>

#include "hexapodview.h"
#include "legpalette.h"
#include "simulation.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();
using widgettesting::near;
using widgettesting::pixel;

// The hexapod view draws a stance foot filled and a swing foot hollow, in the leg's colour,
// exactly where the world puts it; the camera follows the trunk.
class TestHexapodView : public QObject
{
    Q_OBJECT

private slots:
    void stanceFeetFilledSwingFeetHollow_data();
    void stanceFeetFilledSwingFeetHollow();
    void cameraFollowsTheTrunk();
};

void TestHexapodView::stanceFeetFilledSwingFeetHollow_data()
{
    QTest::addColumn<double>("dphi");
    QTest::addColumn<int>("method");
    QTest::newRow("plm tripod") << kPi << int(Method::Plm);
    QTest::newRow("plm wave") << kPi / 3.0 << int(Method::Plm);
    QTest::newRow("snm tripod") << kPi << int(Method::Snm);
}

void TestHexapodView::stanceFeetFilledSwingFeetHollow()
{
    QFETCH(double, dphi);
    QFETCH(int, method);
    Simulation sim;
    sim.setMethod(Method(method));
    QVERIFY(sim.setDphi(dphi).isEmpty());
    sim.step(4000);
    // Walk on to a moment with feet both up and down.
    for (int i = 0;
         i < 2000 && (sim.world().swingingCount() == 0 || sim.world().swingingCount() == kSixLegs);
         ++i)
        sim.step(1);
    const int swinging = sim.world().swingingCount();
    QVERIFY(swinging > 0 && swinging < kSixLegs);

    HexapodView view;
    view.resize(520, 520);
    view.setSimulation(&sim);
    const QImage image = view.grab().toImage();
    int stance = 0, swing = 0, probed = 0;
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const QPointF at = view.toView(sim.world().footPosition(leg));
        if (sim.world().inStance(leg))
            ++stance;
        else
            ++swing;
        // A foot another foot covers (a later leg is drawn on top) cannot be probed.
        bool covered = false;
        for (int other = leg + 1; other < kSixLegs; ++other) {
            const QPointF d = view.toView(sim.world().footPosition(other)) - at;
            covered = covered || std::hypot(d.x(), d.y()) < 2.0 * view.footRadius() + 4.0;
        }
        if (covered)
            continue;
        ++probed;
        const QColor centre = pixel(image, at);
        const QColor rim = pixel(image, at + QPointF(view.footRadius(), 0.0));
        QVERIFY2(near(rim, LegPalette::color(leg), 48),
                 qPrintable(QStringLiteral("leg %1 rim %2").arg(leg + 1).arg(rim.name())));
        if (sim.world().inStance(leg)) {
            QVERIFY2(
                near(centre, LegPalette::color(leg)),
                qPrintable(
                    QStringLiteral("stance leg %1 centre %2").arg(leg + 1).arg(centre.name())));
        } else {
            QVERIFY2(near(centre, Qt::white, 8),
                     qPrintable(
                         QStringLiteral("swing leg %1 centre %2").arg(leg + 1).arg(centre.name())));
        }
    }
    QVERIFY(probed >= 4);
    QCOMPARE(swing, swinging);
    QCOMPARE(stance + swing, kSixLegs);
}

void TestHexapodView::cameraFollowsTheTrunk()
{
    Simulation sim;
    QVERIFY(sim.setDphi(kPi).isEmpty());
    sim.step(6000);
    HexapodView view;
    view.resize(400, 420);
    view.setSimulation(&sim);
    QVERIFY(sim.world().report().forwardDistance > 0.05);
    const QPointF centre = view.toView(sim.world().trunkPosition());
    QVERIFY(std::abs(centre.x() - 200.0) < 1e-9);
    // Forwards is up: a point ahead of the trunk is drawn above it.
    const double heading = sim.world().trunkHeading();
    const Point2 ahead{sim.world().trunkPosition().x + 0.1 * std::cos(heading),
                       sim.world().trunkPosition().y + 0.1 * std::sin(heading)};
    const QPointF above = view.toView(ahead);
    QVERIFY(std::abs(above.x() - centre.x()) < 1e-6);
    QVERIFY(above.y() < centre.y() - 10.0);
}

QTEST_MAIN(TestHexapodView)
#include "tst_hexapodview.moc"
