#pragma once

#include <atomic>
#include <memory>
#include <thread>
#include <vector>

#include <QElapsedTimer>
#include <QList>
#include <QWidget>

#include "gaitsweep.h"

class QChartView;
class QCheckBox;
class QComboBox;
class QStackedWidget;
class SweepHeatMap;
class QDoubleSpinBox;
class QLabel;
class QLineSeries;
class QProgressBar;
class QPushButton;
class QScatterSeries;
class QSpinBox;
class QValueAxis;

// Δφ sweep: learns every (Δφ, seed) of a range off the GUI thread (GaitSweep on a
// std::thread, cancellable) and plots the success rate and the median convergence iteration
// against Δφ. With θ swept too it maps the whole gait plane (SPEC §12) as a heat map of the
// success rate, the mirrored rate or the convergence. The chart exports as PNG or SVG like the
// other views.
class SweepPanel : public QWidget
{
    Q_OBJECT

public:
    explicit SweepPanel(QWidget *parent = nullptr);
    ~SweepPanel() override;

    // The spec the controls describe; setSpec() fills the controls from one.
    gaitlab::SweepSpec spec() const;
    void setSpec(const gaitlab::SweepSpec &spec);

    bool isRunning() const { return m_worker != nullptr; }
    const std::vector<gaitlab::SweepRow> &rows() const { return m_rows; }
    const std::vector<gaitlab::SweepSummary> &summaries() const { return m_summaries; }

    QChartView *chartView() const { return m_chartView; }
    SweepHeatMap *heatMap() const { return m_heatMap; }
    QCheckBox *thetaSweepBox() const { return m_sweepTheta; }
    // Whether the last result covers more than one θ (then the heat map shows it).
    bool isTwoDimensional() const;
    // The body the sweep learns with, and the θ of a 1-D sweep (the window's).
    void setBody(const gaitlab::LegLayout &legs, double theta);
    QLineSeries *successSeries() const { return m_success; }
    QLineSeries *mirroredSeries() const { return m_mirrored; }
    QLineSeries *convergenceSeries() const { return m_convergence; }
    QProgressBar *progressBar() const { return m_progress; }
    QPushButton *runButton() const { return m_run; }
    QPushButton *cancelButton() const { return m_cancel; }

    // The time a sweep takes, from the measured cost of an instance-iteration (about 24 ns
    // on one thread, the batch kernels) over the threads it can use.
    static constexpr double kSecondsPerInstanceIteration = 2.4e-8;
    static double estimateSeconds(const gaitlab::SweepSpec &spec);
    static QString formatDuration(double seconds);
    // "5 Δφ values × 8 seeds × 20000 iterations on 4 threads: about 2 s."
    QString estimate() const;
    QString statusText() const;
    QValueAxis *dphiAxis() const { return m_axisDphi; }

    bool savePng(const QString &path, double scale, QString *error) const;
    bool saveSvg(const QString &path, QString *error) const;

public slots:
    // Starts a sweep of spec() unless one is running.
    void start();
    // Asks the running sweep to stop; finished(true) follows.
    void cancel();

signals:
    void started();
    void progressChanged(int percent);
    void finished(bool cancelled);

private:
    void onProgress(int percent);
    void onFinished(std::vector<gaitlab::SweepRow> rows, bool cancelled, double seconds);
    void plot();
    void stopWorker();
    void showEstimate();

    QComboBox *m_method = nullptr;
    QDoubleSpinBox *m_dphiFrom = nullptr;
    QDoubleSpinBox *m_dphiTo = nullptr;
    QDoubleSpinBox *m_dphiStep = nullptr;
    QSpinBox *m_seedFrom = nullptr;
    QSpinBox *m_seedTo = nullptr;
    QSpinBox *m_iterations = nullptr;
    QSpinBox *m_checkEvery = nullptr;
    QSpinBox *m_threads = nullptr;
    QCheckBox *m_sweepTheta = nullptr;
    QDoubleSpinBox *m_thetaFrom = nullptr;
    QDoubleSpinBox *m_thetaTo = nullptr;
    QDoubleSpinBox *m_thetaStep = nullptr;
    QComboBox *m_quantity = nullptr;
    QStackedWidget *m_pages = nullptr;
    SweepHeatMap *m_heatMap = nullptr;
    QPushButton *m_run = nullptr;
    QPushButton *m_cancel = nullptr;
    QProgressBar *m_progress = nullptr;
    QLabel *m_status = nullptr;
    QChartView *m_chartView = nullptr;
    QValueAxis *m_axisDphi = nullptr;
    QValueAxis *m_axisRate = nullptr;
    QValueAxis *m_axisIteration = nullptr;
    QLineSeries *m_success = nullptr;
    QLineSeries *m_mirrored = nullptr;
    QLineSeries *m_convergence = nullptr;
    QList<QLineSeries *> m_gaitMarks;
    QElapsedTimer m_clock;

    gaitlab::SweepSpec m_base; // settings and anything the controls do not show
    std::vector<double> m_specDphis;
    std::unique_ptr<std::thread> m_worker;
    std::shared_ptr<std::atomic<bool>> m_cancelFlag;
    std::vector<gaitlab::SweepRow> m_rows;
    std::vector<gaitlab::SweepSummary> m_summaries;
};
