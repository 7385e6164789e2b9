#include <sys/stat.h>

#include <QBuffer>
#include <QFile>
#include <QFileInfo>
#include <QImageReader>
#include <QSvgRenderer>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include "gaitdiagram.h"
#include "hexapodview.h"
#include "legpalette.h"
#include "limitcycleview.h"
#include "phasecircleview.h"
#include "phasespeedchart.h"
#include "pulsechart.h"
#include "simulation.h"
#include "viewexporter.h"
#include "widgettesting.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

QWidget *makeView(const QString &kind, Simulation *sim)
{
    if (kind == QLatin1String("limit cycle")) {
        auto *v = new LimitCycleView;
        v->setSimulation(sim);
        return v;
    }
    if (kind == QLatin1String("phase circle")) {
        auto *v = new PhaseCircleView;
        v->setSimulation(sim);
        return v;
    }
    if (kind == QLatin1String("pulses")) {
        auto *v = new PulseChart;
        v->setSimulation(sim);
        return v;
    }
    if (kind == QLatin1String("phase speed")) {
        auto *v = new PhaseSpeedChart;
        v->setSimulation(sim);
        return v;
    }
    if (kind == QLatin1String("hexapod")) {
        auto *v = new HexapodView;
        v->setSimulation(sim);
        return v;
    }
    auto *v = new GaitDiagram;
    v->setSimulation(sim);
    return v;
}

} // namespace

// Every view exports a PNG of the requested size and a valid SVG, atomically.
class TestViewExporter : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase();
    void pngHasTheRequestedSize_data();
    void pngHasTheRequestedSize();
    void svgIsValid_data();
    void svgIsValid();
    void badPathOrScaleIsReported();
    void devicesAreNeverReplaced();

private:
    Simulation m_sim;
    QTemporaryDir m_dir;
};

void TestViewExporter::initTestCase()
{
    QVERIFY(m_dir.isValid());
    m_sim.step(3000);
}

void TestViewExporter::pngHasTheRequestedSize_data()
{
    QTest::addColumn<QString>("kind");
    QTest::addColumn<double>("scale");
    for (const char *kind :
         {"limit cycle", "phase circle", "pulses", "phase speed", "hexapod", "gait diagram"})
        for (double scale : {1.0, 2.0, 3.0})
            QTest::newRow(qPrintable(QStringLiteral("%1 %2x").arg(QLatin1String(kind)).arg(scale)))
                << QString::fromLatin1(kind) << scale;
}

void TestViewExporter::pngHasTheRequestedSize()
{
    QFETCH(QString, kind);
    QFETCH(double, scale);
    std::unique_ptr<QWidget> view(makeView(kind, &m_sim));
    view->resize(431, 297);
    const QString path = m_dir.filePath(kind + QString::number(scale) + QStringLiteral(".png"));
    QString error;
    QVERIFY2(ViewExporter::savePng(view.get(), path, scale, &error), qPrintable(error));
    QImageReader reader(path);
    QCOMPARE(reader.format(), QByteArray("png"));
    const QImage image = reader.read();
    QVERIFY(!image.isNull());
    QCOMPARE(image.size(), QSize(qRound(431 * scale), qRound(297 * scale)));
    // Not a blank picture: some pixel carries a leg colour (a(t)'s colour for that chart).
    QList<QColor> colours{PhaseSpeedChart::kSpeedColor};
    for (int leg = 0; leg < kSixLegs; ++leg)
        colours.append(LegPalette::color(leg));
    bool coloured = false;
    for (int y = 0; y < image.height() && !coloured; y += 2)
        for (int x = 0; x < image.width() && !coloured; x += 2)
            for (const QColor &colour : colours)
                coloured = coloured || widgettesting::near(image.pixelColor(x, y), colour, 6);
    QVERIFY(coloured);
}

void TestViewExporter::svgIsValid_data()
{
    QTest::addColumn<QString>("kind");
    for (const char *kind :
         {"limit cycle", "phase circle", "pulses", "phase speed", "hexapod", "gait diagram"})
        QTest::newRow(kind) << QString::fromLatin1(kind);
}

void TestViewExporter::svgIsValid()
{
    QFETCH(QString, kind);
    std::unique_ptr<QWidget> view(makeView(kind, &m_sim));
    view->resize(500, 320);
    const QString path = m_dir.filePath(kind + QStringLiteral(".svg"));
    QString error;
    QVERIFY2(ViewExporter::saveSvg(view.get(), path, &error), qPrintable(error));
    QSvgRenderer renderer(path);
    QVERIFY(renderer.isValid());
    QCOMPARE(renderer.viewBox(), QRect(0, 0, 500, 320));
    QFile file(path);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&file);
    QVERIFY(xml.readNextStartElement());
    QCOMPARE(xml.name().toString(), QStringLiteral("svg"));
    while (!xml.atEnd())
        xml.readNext();
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    // The view's colours are in the vector drawing.
    file.seek(0);
    const QByteArray svg = file.readAll();
    const QColor expected =
        kind == QLatin1String("phase speed") ? PhaseSpeedChart::kSpeedColor : LegPalette::color(0);
    QVERIFY(svg.contains(expected.name().toLatin1()));
}

void TestViewExporter::badPathOrScaleIsReported()
{
    PhaseCircleView view;
    view.setSimulation(&m_sim);
    view.resize(200, 200);
    QString error;
    QVERIFY(!ViewExporter::savePng(&view, m_dir.filePath(QStringLiteral("no/such/dir/x.png")), 1.0,
                                   &error));
    QVERIFY(!error.isEmpty());
    error.clear();
    QVERIFY(!ViewExporter::savePng(&view, m_dir.filePath(QStringLiteral("x.png")), 0.0, &error));
    QVERIFY(!error.isEmpty());
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("x.png"))));
    error.clear();
    QVERIFY(
        !ViewExporter::saveSvg(&view, m_dir.filePath(QStringLiteral("no/such/dir/x.svg")), &error));
    QVERIFY(!error.isEmpty());
}

// Issue 10: an atomic save renames over its target, which would turn a FIFO or a device into
// a regular file; such a target is refused and stays what it was.
void TestViewExporter::devicesAreNeverReplaced()
{
    PhaseCircleView view;
    view.setSimulation(&m_sim);
    view.resize(200, 200);
    const QString fifo = m_dir.filePath(QStringLiteral("fifo"));
    QCOMPARE(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QString error;
    QVERIFY(!ViewExporter::savePng(&view, fifo, 1.0, &error));
    QCOMPARE(error, fifo + QStringLiteral(" is not a regular file"));
    QVERIFY(!ViewExporter::saveSvg(&view, fifo, &error));
    QCOMPARE(error, fifo + QStringLiteral(" is not a regular file"));
    struct stat info;
    QCOMPARE(stat(QFile::encodeName(fifo).constData(), &info), 0);
    QVERIFY(S_ISFIFO(info.st_mode));
    QVERIFY(!ViewExporter::savePng(&view, m_dir.path(), 1.0, &error));
    QVERIFY(QFileInfo(m_dir.path()).isDir());
}

QTEST_MAIN(TestViewExporter)
#include "tst_viewexporter.moc"
