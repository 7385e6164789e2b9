#include <QChartView>
#include <QFileInfo>
#include <QLineSeries>
#include <QProgressBar>
#include <QPushButton>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QTest>

#include "gaitsweep.h"
#include "leglayout.h"
#include "sweeppanel.h"

using namespace gaitlab;

class TestSweepPanel : public QObject
{
    Q_OBJECT

private:
    static SweepSpec smallSpec()
    {
        SweepSpec spec;
        spec.method = Method::Plm;
        spec.dphis = {kPi / 3.0, 2.0 * kPi / 3.0, kPi};
        spec.seedFrom = 1;
        spec.seedTo = 4;
        spec.iterations = 8000;
        spec.checkEvery = 250;
        spec.threads = 2;
        return spec;
    }

private slots:
    void runsOffTheGuiThreadAndPlotsTheSummary()
    {
        SweepPanel panel;
        panel.setSpec(smallSpec());
        QSignalSpy finished(&panel, &SweepPanel::finished);
        panel.start();
        QVERIFY(panel.isRunning());
        QVERIFY(!panel.runButton()->isEnabled());
        QVERIFY(panel.cancelButton()->isEnabled());
        QVERIFY(finished.wait(120000));
        QCOMPARE(finished.first().first().toBool(), false);
        QVERIFY(!panel.isRunning());
        QCOMPARE(panel.progressBar()->value(), 100);

        // The rows are the core sweep's rows for the spec the controls describe.
        const std::vector<SweepRow> expected = GaitSweep(panel.spec()).run();
        QCOMPARE(panel.rows().size(), expected.size());
        for (std::size_t i = 0; i < expected.size(); ++i) {
            QCOMPARE(panel.rows()[i].correct, expected[i].correct);
            QCOMPARE(panel.rows()[i].convergedIteration, expected[i].convergedIteration);
            QCOMPARE(panel.rows()[i].gaitError, expected[i].gaitError);
        }
        const std::vector<SweepSummary> summaries = GaitSweep::summarize(expected);
        QCOMPARE(panel.successSeries()->count(), 3);
        for (int i = 0; i < 3; ++i) {
            QCOMPARE(panel.successSeries()->at(i).x(), summaries[i].dphi);
            QCOMPARE(panel.successSeries()->at(i).y(), summaries[i].successRate);
            QCOMPARE(panel.mirroredSeries()->at(i).y(),
                     double(summaries[i].mirrored) / summaries[i].seeds);
        }
        int converged = 0;
        for (const SweepSummary &s : summaries)
            converged += s.medianConvergedIteration >= 0 ? 1 : 0;
        QCOMPARE(panel.convergenceSeries()->count(), converged);
    }

    void cancelStopsTheSweepAndKeepsThePreviousResult()
    {
        SweepPanel panel;
        SweepSpec spec = smallSpec();
        spec.seedTo = 200;
        spec.iterations = 200000;
        panel.setSpec(spec);
        QSignalSpy finished(&panel, &SweepPanel::finished);
        panel.start();
        panel.cancelButton()->click();
        QVERIFY(finished.wait(60000));
        QCOMPARE(finished.first().first().toBool(), true);
        QVERIFY(panel.rows().empty());
        QVERIFY(panel.runButton()->isEnabled());
        QVERIFY(!panel.cancelButton()->isEnabled());
    }

    void destroyingARunningPanelIsSafe()
    {
        auto *panel = new SweepPanel;
        SweepSpec spec = smallSpec();
        spec.iterations = 1'000'000;
        panel->setSpec(spec);
        panel->start();
        delete panel; // cancels and joins the worker
        QCoreApplication::processEvents();
    }

    void exportsPngAndSvg()
    {
        SweepPanel panel;
        SweepSpec spec = smallSpec();
        spec.iterations = 1000;
        panel.setSpec(spec);
        panel.resize(640, 480);
        QSignalSpy finished(&panel, &SweepPanel::finished);
        panel.start();
        QVERIFY(finished.wait(60000));
        QTemporaryDir dir;
        QString error;
        QVERIFY2(panel.savePng(dir.filePath("sweep.png"), 1.0, &error), qPrintable(error));
        QVERIFY2(panel.saveSvg(dir.filePath("sweep.svg"), &error), qPrintable(error));
        QVERIFY(QFileInfo(dir.filePath("sweep.png")).size() > 0);
        QVERIFY(QFileInfo(dir.filePath("sweep.svg")).size() > 0);
    }
};

QTEST_MAIN(TestSweepPanel)
#include "tst_sweeppanel.moc"
