#include <QTest>

#include "gaitdiagram.h"
#include "legpalette.h"
#include "simulation.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();
using widgettesting::near;
using widgettesting::pixel;

// The footfall chart paints each recorded swing as a bar in its leg's row and colour and
// leaves stance blank.
class TestGaitDiagram : public QObject
{
    Q_OBJECT

private slots:
    void swingsAreBarsStanceIsBlank_data();
    void swingsAreBarsStanceIsBlank();
};

void TestGaitDiagram::swingsAreBarsStanceIsBlank_data()
{
    QTest::addColumn<double>("dphi");
    QTest::newRow("wave") << kPi / 3.0;
    QTest::newRow("transition") << 2.0 * kPi / 3.0;
    QTest::newRow("tripod") << kPi;
}

void TestGaitDiagram::swingsAreBarsStanceIsBlank()
{
    QFETCH(double, dphi);
    Simulation sim;
    QVERIFY(sim.setDphi(dphi).isEmpty());
    sim.step(6000);
    GaitDiagram diagram;
    diagram.resize(700, 260);
    diagram.setSimulation(&sim);
    const QImage image = diagram.grab().toImage();
    const double start = diagram.windowStart(), end = diagram.windowEnd();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const auto &swings = sim.swings(leg);
        int probed = 0;
        for (std::size_t i = 0; i < swings.size(); ++i) {
            const SwingInterval &swing = swings.at(i);
            if (swing.end < 0.0 || swing.start < start || swing.end > end ||
                swing.end - swing.start < 0.05)
                continue;
            const double middle = 0.5 * (swing.start + swing.end);
            const QPointF at(diagram.xForTime(middle), diagram.rowRect(leg).center().y());
            QVERIFY2(near(pixel(image, at), LegPalette::color(leg)),
                     qPrintable(QStringLiteral("leg %1 swing at %2 s").arg(leg + 1).arg(middle)));
            ++probed;
            // Just after the swing the foot is in stance: no bar, until the next swing.
            const double after = swing.end + 0.05;
            const bool nextSwing = i + 1 < swings.size() && swings.at(i + 1).start <= after;
            if (!nextSwing && after < end) {
                const QPointF blank(diagram.xForTime(after),
                                    diagram.rowRect(leg).top() +
                                        0.3 * diagram.rowRect(leg).height());
                QVERIFY2(
                    !near(pixel(image, blank), LegPalette::color(leg), 40),
                    qPrintable(QStringLiteral("leg %1 stance at %2 s").arg(leg + 1).arg(after)));
            }
        }
        QVERIFY2(
            probed >= 2,
            qPrintable(QStringLiteral("leg %1 has %2 swings in view").arg(leg + 1).arg(probed)));
    }
}

QTEST_MAIN(TestGaitDiagram)
#include "tst_gaitdiagram.moc"
