#include "sweeppanel.h"

#include "sweepheatmap.h"

#include <algorithm>
#include <chrono>
#include <thread>

#include <QCategoryAxis>
#include <QChart>
#include <QChartView>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QMetaObject>
#include <QPointer>
#include <QProgressBar>
#include <QPushButton>
#include <QSpinBox>
#include <QStackedWidget>
#include <QVBoxLayout>
#include <QValueAxis>

#include "chartstyle.h"
#include "chartview.h"
#include "leglayout.h"
#include "viewexporter.h"

using namespace gaitlab;

SweepPanel::SweepPanel(QWidget *parent) : QWidget(parent)
{
    m_method = new QComboBox;
    m_method->addItem(QStringLiteral("PLM"), static_cast<int>(Method::Plm));
    m_method->addItem(QStringLiteral("SNM"), static_cast<int>(Method::Snm));
    const auto makeAngle = [](double value) {
        auto *box = new QDoubleSpinBox;
        box->setDecimals(6);
        box->setRange(0.0001, kPi);
        box->setSingleStep(0.05);
        box->setSuffix(QStringLiteral(" rad"));
        box->setValue(value);
        return box;
    };
    m_dphiFrom = makeAngle(0.1);
    m_dphiTo = makeAngle(kPi);
    m_dphiStep = makeAngle(0.1);
    const auto makeCount = [](int lo, int hi, int value) {
        auto *box = new QSpinBox;
        box->setRange(lo, hi);
        box->setValue(value);
        return box;
    };
    m_seedFrom = makeCount(0, 1'000'000, 1);
    m_seedTo = makeCount(0, 1'000'000, 32);
    m_iterations = makeCount(0, 10'000'000, 20000);
    m_iterations->setSingleStep(1000);
    m_checkEvery = makeCount(1, 100'000, 100);
    m_checkEvery->setToolTip(tr("The gait is measured every K iterations: the resolution of the "
                                "convergence iteration"));
    m_threads =
        makeCount(1, 256, static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
    // θ (SPEC §12): fixed at the window's unless swept; [0, 2π) so 2π itself is not offered.
    const auto makeTheta = [](double value) {
        auto *box = new QDoubleSpinBox;
        box->setDecimals(6);
        box->setRange(0.0, 6.283185);
        box->setSingleStep(0.1);
        box->setSuffix(QStringLiteral(" rad"));
        box->setValue(value);
        return box;
    };
    m_sweepTheta = new QCheckBox(tr("sweep θ"));
    m_sweepTheta->setToolTip(tr("Map the gait plane: every Δφ with every θ (the left side's "
                                "offset from its right twin); off: θ is the window's"));
    m_thetaFrom = makeTheta(0.0);
    m_thetaTo = makeTheta(5.8);
    m_thetaStep = makeTheta(kPi / 6.0);
    m_quantity = new QComboBox;
    m_quantity->addItem(tr("success rate"), int(SweepHeatMap::Quantity::Success));
    m_quantity->addItem(tr("mirrored rate"), int(SweepHeatMap::Quantity::Mirrored));
    m_quantity->addItem(tr("median convergence"), int(SweepHeatMap::Quantity::Convergence));

    m_run = new QPushButton(tr("Run sweep"));
    m_cancel = new QPushButton(tr("Cancel"));
    m_cancel->setEnabled(false);
    m_progress = new QProgressBar;
    m_progress->setRange(0, 100);
    m_progress->setValue(0);
    m_status = new QLabel;
    m_status->setWordWrap(true);

    QChart *chart = ChartStyle::makeChart(tr("Δφ sweep: success rate and convergence"));
    // Ticks at the fractions of π, the named gaits among them.
    auto *dphiAxis = new QCategoryAxis;
    dphiAxis->setTitleText(tr("Δφ"));
    QFont tickFont = dphiAxis->labelsFont();
    tickFont.setPointSizeF(tickFont.pointSizeF() * 0.85);
    dphiAxis->setLabelsFont(tickFont);
    QFont axisTitleFont = dphiAxis->titleFont();
    axisTitleFont.setPointSizeF(axisTitleFont.pointSizeF() * 0.85);
    axisTitleFont.setBold(false);
    dphiAxis->setTitleFont(axisTitleFont);
    dphiAxis->setGridLineColor(QColor(0xe6, 0xe6, 0xe6));
    dphiAxis->setLabelsPosition(QCategoryAxis::AxisLabelsPositionOnValue);
    dphiAxis->setProperty("gaitlabFixedTicks", true);
    const struct
    {
        const char *label;
        double value;
    } ticks[] = {{"0", 0.0},
                 {"π/6", kPi / 6.0},
                 {"π/3 wave", kPi / 3.0},
                 {"π/2", kPi / 2.0},
                 {"2π/3 transition", 2.0 * kPi / 3.0},
                 {"5π/6", 5.0 * kPi / 6.0},
                 {"π tripod", kPi}};
    for (const auto &tick : ticks)
        dphiAxis->append(QString::fromUtf8(tick.label), tick.value);
    dphiAxis->setStartValue(0.0);
    m_axisDphi = dphiAxis;
    m_axisDphi->setRange(0.0, kPi);
    m_axisRate = ChartStyle::makeAxis(tr("success rate"));
    m_axisRate->setRange(0.0, 1.0);
    m_axisIteration = ChartStyle::makeAxis(tr("median convergence iteration"));
    m_axisIteration->setRange(0.0, 20000.0);
    m_axisIteration->setLabelFormat(QStringLiteral("%d"));
    m_axisIteration->setGridLineVisible(false); // one grid, the rate axis's
    chart->addAxis(m_axisDphi, Qt::AlignBottom);
    chart->addAxis(m_axisRate, Qt::AlignLeft);
    chart->addAxis(m_axisIteration, Qt::AlignRight);
    m_success = new QLineSeries;
    m_success->setName(tr("success rate (correct / seeds)"));
    m_success->setPen(ChartStyle::pen(QColor(0x1f, 0x77, 0xb4), 2.0));
    m_success->setPointsVisible(true);
    // SNM often learns the reversed order (thesis §5.2): a stable gait, but not the one asked for.
    m_mirrored = new QLineSeries;
    m_mirrored->setName(tr("mirrored rate"));
    m_mirrored->setPen(ChartStyle::pen(QColor(0x7f, 0x7f, 0x7f), 1.5, Qt::DotLine));
    m_mirrored->setPointsVisible(true);
    m_convergence = new QLineSeries;
    m_convergence->setName(tr("median convergence iteration (converged seeds)"));
    m_convergence->setPen(ChartStyle::pen(QColor(0xd6, 0x27, 0x28), 2.0, Qt::DashLine));
    m_convergence->setPointsVisible(true);
    chart->addSeries(m_success);
    chart->addSeries(m_mirrored);
    chart->addSeries(m_convergence);
    m_success->attachAxis(m_axisDphi);
    m_success->attachAxis(m_axisRate);
    m_mirrored->attachAxis(m_axisDphi);
    m_mirrored->attachAxis(m_axisRate);
    m_convergence->attachAxis(m_axisDphi);
    m_convergence->attachAxis(m_axisIteration);
    // The named gaits as thin vertical lines over the whole rate axis.
    for (double gait : {kPi / 3.0, 2.0 * kPi / 3.0, kPi}) {
        auto *line = new QLineSeries;
        line->append(gait, 0.0);
        line->append(gait, 1.0);
        line->setPen(ChartStyle::pen(QColor(0x99, 0x99, 0x99), 1.0, Qt::DashLine));
        chart->addSeries(line);
        line->attachAxis(m_axisDphi);
        line->attachAxis(m_axisRate);
        for (QLegendMarker *marker : chart->legend()->markers(line))
            marker->setVisible(false);
        m_gaitMarks.append(line);
    }
    m_chartView = new ChartView(chart);
    ChartStyle::prepareView(m_chartView);
    m_chartView->setMinimumSize(360, 240);
    ViewExporter::attach(m_chartView, QStringLiteral("sweep"));
    m_heatMap = new SweepHeatMap;
    ViewExporter::attach(m_heatMap, QStringLiteral("gait-plane-sweep"));
    m_pages = new QStackedWidget;
    m_pages->addWidget(m_chartView);
    m_pages->addWidget(m_heatMap);

    auto *form = new QFormLayout;
    form->addRow(tr("Method"), m_method);
    auto *dphiRow = new QHBoxLayout;
    dphiRow->addWidget(m_dphiFrom);
    dphiRow->addWidget(new QLabel(tr("to")));
    dphiRow->addWidget(m_dphiTo);
    dphiRow->addWidget(new QLabel(tr("step")));
    dphiRow->addWidget(m_dphiStep);
    form->addRow(tr("Δφ"), dphiRow);
    auto *thetaRow = new QHBoxLayout;
    thetaRow->addWidget(m_sweepTheta);
    thetaRow->addWidget(m_thetaFrom);
    thetaRow->addWidget(new QLabel(tr("to")));
    thetaRow->addWidget(m_thetaTo);
    thetaRow->addWidget(new QLabel(tr("step")));
    thetaRow->addWidget(m_thetaStep);
    form->addRow(tr("θ"), thetaRow);
    form->addRow(tr("Map"), m_quantity);
    auto *seedRow = new QHBoxLayout;
    seedRow->addWidget(m_seedFrom);
    seedRow->addWidget(new QLabel(tr("to")));
    seedRow->addWidget(m_seedTo);
    form->addRow(tr("Seeds"), seedRow);
    form->addRow(tr("Iterations"), m_iterations);
    form->addRow(tr("Check every"), m_checkEvery);
    form->addRow(tr("Threads"), m_threads);
    auto *buttons = new QHBoxLayout;
    buttons->addWidget(m_run);
    buttons->addWidget(m_cancel);
    buttons->addWidget(m_progress, 1);
    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(buttons);
    layout->addWidget(m_status);
    layout->addWidget(m_pages, 1);

    for (QDoubleSpinBox *box : {m_dphiFrom, m_dphiTo, m_dphiStep})
        connect(box, &QDoubleSpinBox::valueChanged, this, [this]() {
            m_specDphis.clear();
            showEstimate();
        });
    for (QSpinBox *box : {m_seedFrom, m_seedTo, m_iterations, m_threads})
        connect(box, &QSpinBox::valueChanged, this, &SweepPanel::showEstimate);
    for (QDoubleSpinBox *box : {m_thetaFrom, m_thetaTo, m_thetaStep})
        connect(box, &QDoubleSpinBox::valueChanged, this, &SweepPanel::showEstimate);
    const auto thetaEnabled = [this](bool on) {
        for (QWidget *w : {static_cast<QWidget *>(m_thetaFrom), static_cast<QWidget *>(m_thetaTo),
                           static_cast<QWidget *>(m_thetaStep)})
            w->setEnabled(on);
        showEstimate();
    };
    connect(m_sweepTheta, &QCheckBox::toggled, this, thetaEnabled);
    thetaEnabled(false);
    connect(m_quantity, &QComboBox::activated, this, [this](int index) {
        m_heatMap->setQuantity(SweepHeatMap::Quantity(m_quantity->itemData(index).toInt()));
    });
    showEstimate();
    connect(m_run, &QPushButton::clicked, this, &SweepPanel::start);
    connect(m_cancel, &QPushButton::clicked, this, &SweepPanel::cancel);
}

SweepPanel::~SweepPanel()
{
    stopWorker();
}

SweepSpec SweepPanel::spec() const
{
    SweepSpec spec = m_base;
    spec.method = static_cast<Method>(m_method->currentData().toInt());
    // The values setSpec() gave, exactly, until the user edits the range (the boxes round).
    spec.dphis =
        !m_specDphis.empty()
            ? m_specDphis
            : GaitSweep::dphiValues(m_dphiFrom->value(), m_dphiTo->value(), m_dphiStep->value());
    // The boxes round to their decimals; keep every value inside (0, pi] (SPEC §1).
    for (double &dphi : spec.dphis)
        dphi = std::min(dphi, kPi);
    spec.seedFrom = static_cast<std::uint64_t>(m_seedFrom->value());
    spec.seedTo = static_cast<std::uint64_t>(std::max(m_seedFrom->value(), m_seedTo->value()));
    spec.iterations = m_iterations->value();
    spec.checkEvery = m_checkEvery->value();
    spec.threads = m_threads->value();
    if (m_sweepTheta->isChecked()) {
        spec.thetas =
            GaitSweep::dphiValues(m_thetaFrom->value(), m_thetaTo->value(), m_thetaStep->value());
        for (double &theta : spec.thetas)
            theta = std::min(theta, std::nextafter(kTwoPi, 0.0));
    }
    return spec;
}

bool SweepPanel::isTwoDimensional() const
{
    for (const SweepSummary &s : m_summaries)
        if (s.theta != m_summaries.front().theta)
            return true;
    return false;
}

void SweepPanel::setBody(const LegLayout &legs, double theta)
{
    m_base.legs = legs;
    m_base.thetas = {theta};
    showEstimate();
}

void SweepPanel::setSpec(const SweepSpec &spec)
{
    m_base = spec;
    m_method->setCurrentIndex(m_method->findData(static_cast<int>(spec.method)));
    if (!spec.dphis.empty()) {
        m_dphiFrom->setValue(spec.dphis.front());
        m_dphiTo->setValue(spec.dphis.back());
        if (spec.dphis.size() > 1)
            m_dphiStep->setValue(spec.dphis[1] - spec.dphis[0]);
    }
    m_specDphis = spec.dphis;
    m_seedFrom->setValue(static_cast<int>(spec.seedFrom));
    m_seedTo->setValue(static_cast<int>(spec.seedTo));
    m_iterations->setValue(static_cast<int>(spec.iterations));
    m_checkEvery->setValue(static_cast<int>(spec.checkEvery));
    m_threads->setValue(spec.threads);
}

void SweepPanel::start()
{
    if (isRunning())
        return;
    const SweepSpec sweepSpec = spec();
    if (sweepSpec.dphis.empty()) {
        m_status->setText(tr("No Δφ values: TO must not be below FROM."));
        return;
    }
    if (sweepSpec.thetas.empty()) {
        m_status->setText(tr("No θ values: TO must not be below FROM."));
        return;
    }
    m_cancelFlag = std::make_shared<std::atomic<bool>>(false);
    m_progress->setValue(0);
    m_run->setEnabled(false);
    m_cancel->setEnabled(true);
    m_status->setText(tr("Sweeping %1 gaits × %2 seeds, %3…")
                          .arg(sweepSpec.dphis.size() * sweepSpec.thetas.size())
                          .arg(sweepSpec.seedTo - sweepSpec.seedFrom + 1)
                          .arg(formatDuration(estimateSeconds(sweepSpec))));
    m_clock.start();
    // The worker only reaches the panel through queued calls on a QPointer, and the panel's
    // destructor cancels and joins it, so it never touches a destroyed widget.
    QPointer<SweepPanel> self(this);
    auto cancelFlag = m_cancelFlag;
    m_worker = std::make_unique<std::thread>([self, sweepSpec, cancelFlag]() {
        GaitSweep sweep(sweepSpec);
        int lastPercent = -1;
        const auto begin = std::chrono::steady_clock::now();
        std::vector<SweepRow> rows = sweep.run(
            [&](std::int64_t done, std::int64_t total) {
                const int percent = total > 0 ? static_cast<int>(done * 100 / total) : 100;
                if (percent == lastPercent)
                    return;
                lastPercent = percent;
                QMetaObject::invokeMethod(
                    self,
                    [self, percent]() {
                        if (self)
                            self->onProgress(percent);
                    },
                    Qt::QueuedConnection);
            },
            cancelFlag.get());
        const double seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
        const bool cancelled = sweep.wasCancelled();
        QMetaObject::invokeMethod(
            self,
            [self, rows = std::move(rows), cancelled, seconds]() mutable {
                if (self)
                    self->onFinished(std::move(rows), cancelled, seconds);
            },
            Qt::QueuedConnection);
    });
    emit started();
}

void SweepPanel::cancel()
{
    if (m_cancelFlag)
        *m_cancelFlag = true;
}

void SweepPanel::stopWorker()
{
    if (!m_worker)
        return;
    cancel();
    m_worker->join();
    m_worker.reset();
}

void SweepPanel::onProgress(int percent)
{
    if (percent <= m_progress->value())
        return;
    m_progress->setValue(percent);
    if (percent > 0 && percent < 100 && m_clock.isValid()) {
        const double elapsed = m_clock.elapsed() / 1000.0;
        m_status->setText(tr("%1% done, %2 left.")
                              .arg(percent)
                              .arg(formatDuration(elapsed * (100 - percent) / percent)));
    }
    emit progressChanged(percent);
}

void SweepPanel::onFinished(std::vector<SweepRow> rows, bool cancelled, double seconds)
{
    if (m_worker) {
        m_worker->join();
        m_worker.reset();
    }
    m_run->setEnabled(true);
    m_cancel->setEnabled(false);
    if (cancelled) {
        m_status->setText(tr("Cancelled; the previous result is kept."));
    } else {
        m_rows = std::move(rows);
        m_summaries = GaitSweep::summarize(m_rows);
        m_progress->setValue(100);
        m_status->setText(tr("%1 instances in %2 s.").arg(m_rows.size()).arg(seconds, 0, 'f', 2));
        plot();
    }
    emit finished(cancelled);
}

void SweepPanel::plot()
{
    const bool plane = isTwoDimensional();
    m_pages->setCurrentWidget(plane ? static_cast<QWidget *>(m_heatMap) : m_chartView);
    m_heatMap->setSummaries(plane ? m_summaries : std::vector<SweepSummary>{}, spec().iterations);
    if (plane)
        return;
    QList<QPointF> rate, mirrored, convergence;
    double lo = kPi, hi = 0.0;
    std::int64_t latest = 0;
    for (const SweepSummary &s : m_summaries) {
        rate.append(QPointF(s.dphi, s.successRate));
        mirrored.append(QPointF(s.dphi, s.seeds > 0 ? double(s.mirrored) / s.seeds : 0.0));
        // Offsets where no seed converged have no convergence point.
        if (s.medianConvergedIteration >= 0) {
            convergence.append(QPointF(s.dphi, static_cast<double>(s.medianConvergedIteration)));
            latest = std::max(latest, s.medianConvergedIteration);
        }
        lo = std::min(lo, s.dphi);
        hi = std::max(hi, s.dphi);
    }
    m_success->replace(rate);
    m_mirrored->replace(mirrored);
    m_convergence->replace(convergence);
    const double margin = hi > lo ? 0.02 * (hi - lo) : 0.05;
    m_axisDphi->setRange(std::max(0.0, lo - margin), hi + margin);
    const SweepSpec current = spec();
    m_axisIteration->setRange(0.0, static_cast<double>(std::max<std::int64_t>(
                                       latest, std::max<std::int64_t>(current.iterations, 1))));
}

bool SweepPanel::savePng(const QString &path, double scale, QString *error) const
{
    return ViewExporter::savePng(
        isTwoDimensional() ? static_cast<QWidget *>(m_heatMap) : m_chartView, path, scale, error);
}

bool SweepPanel::saveSvg(const QString &path, QString *error) const
{
    return ViewExporter::saveSvg(
        isTwoDimensional() ? static_cast<QWidget *>(m_heatMap) : m_chartView, path, error);
}

double SweepPanel::estimateSeconds(const SweepSpec &spec)
{
    const double instances = double(spec.dphis.size()) * double(spec.thetas.size()) *
                             double(spec.seedTo - spec.seedFrom + 1);
    const double threads = std::clamp<double>(spec.threads, 1.0, std::max(1.0, instances));
    return instances * double(spec.iterations) * kSecondsPerInstanceIteration / threads;
}

QString SweepPanel::formatDuration(double seconds)
{
    if (seconds < 1.0)
        return tr("under a second");
    if (seconds < 90.0)
        return tr("about %1 s").arg(std::lround(seconds));
    if (seconds < 5400.0)
        return tr("about %1 min").arg(std::lround(seconds / 60.0));
    return tr("about %1 h").arg(seconds / 3600.0, 0, 'f', 1);
}

QString SweepPanel::estimate() const
{
    const SweepSpec current = spec();
    const QString gaits =
        current.thetas.size() > 1
            ? tr("%1 Δφ × %2 θ values").arg(current.dphis.size()).arg(current.thetas.size())
            : tr("%1 Δφ values").arg(current.dphis.size());
    return tr("%1 × %2 seeds × %3 iterations on %4 threads: %5.")
        .arg(gaits)
        .arg(current.seedTo - current.seedFrom + 1)
        .arg(current.iterations)
        .arg(current.threads)
        .arg(formatDuration(estimateSeconds(current)));
}

void SweepPanel::showEstimate()
{
    if (!isRunning())
        m_status->setText(estimate());
}

QString SweepPanel::statusText() const
{
    return m_status->text();
}
