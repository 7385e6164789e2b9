#include "thesisfigures.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

#include <QApplication>
#include <QDir>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include "atomicfile.h"
#include "chartstyle.h"
#include "circular.h"
#include "figurechart.h"
#include "framesnapshot.h"
#include "gaitspec.h"
#include "hexapodview.h"
#include "learner.h"
#include "legpalette.h"
#include "limitcycleview.h"
#include "matsuoka.h"
#include "perioddetector.h"
#include "phasespeedchart.h"
#include "planeprojection.h"
#include "pulsechart.h"
#include "pulsepeakchart.h"
#include "seededrandom.h"
#include "signalphaseestimator.h"
#include "simulation.h"
#include "thesistable.h"
#include "viewexporter.h"

using namespace gaitlab;

namespace {

constexpr std::int64_t kIterations = 20000; // thesis §4.1
constexpr int kLegs = 6;
constexpr double kA0s[4] = {-0.1, -0.4, -0.7, -1.0};

struct Gait
{
    const char *name;
    const char *offset;
    double dphi;
};
// Thesis order of panels (a), (b), (c).
const Gait kGaits[3] = {
    {"transition", "2π/3", 2.0 * kPi / 3.0}, {"tripod", "π", kPi}, {"wave", "π/3", kPi / 3.0}};

QString letter(int i)
{
    return QStringLiteral("(%1)").arg(QChar('a' + i));
}

QString num(double value, int precision = 3)
{
    return QString::number(value, 'f', precision);
}

QString methodLabel(Method method)
{
    return method == Method::Plm ? QStringLiteral("PLM") : QStringLiteral("SNM");
}

std::unique_ptr<Simulation> makeSimulation(Method method, double dphi, std::uint64_t seed,
                                           const Settings &settings, bool walking,
                                           const std::optional<LearnerState> &state = {})
{
    auto simulation = std::make_unique<Simulation>();
    simulation->setWalking(walking);
    simulation->configure(method, dphi, seed, settings, state);
    return simulation;
}

// Hides a series and its legend entry.
void hideSeries(QChartView *view, QAbstractSeries *series)
{
    series->setVisible(false);
    for (QLegendMarker *marker : view->chart()->legend()->markers(series))
        marker->setVisible(false);
}

// m_i - m_4 against its target: the largest error over the legs (SPEC §9).
double phaseWeightError(const std::array<double, kMaxLegs> &m,
                        const std::array<double, kMaxLegs> &target)
{
    double worst = 0.0;
    for (int leg = 0; leg < kLegs; ++leg) {
        const double relative = wrapTwoPi(m[leg] - m[3]);
        const double wanted = wrapTwoPi(target[leg] - target[3]);
        worst = std::max(worst, std::abs(circularDifference(wrapTwoPi(relative - wanted))));
    }
    return worst;
}

// The iteration (x 100 time) after which every leg's per-cycle pulse peak stays within
// `tolerance` of its final value.
double peaksSettled(const Simulation &simulation, double tolerance = 0.05)
{
    const auto &history = simulation.peakHistory();
    if (history.isEmpty())
        return 0.0;
    const PeakSample &last = history.back();
    double settled = history.at(0).time;
    for (std::size_t i = 0; i < history.size(); ++i)
        for (int leg = 0; leg < kLegs; ++leg)
            if (std::abs(history.at(i).peaks[leg] - last.peaks[leg]) > tolerance)
                settled = i + 1 < history.size() ? history.at(i + 1).time : history.at(i).time;
    return settled / simulation.settings().dt;
}

QString gaitVerdict(const GaitMeasurement &gait)
{
    const QString verdict = gait.correct    ? QStringLiteral("correct")
                            : gait.mirrored ? QStringLiteral("mirrored (reversed order)")
                                            : QStringLiteral("not yet correct");
    return QStringLiteral("%1, gait error %2 rad (mirrored %3 rad), pulse amplitudes %4–%5")
        .arg(verdict, num(gait.gaitError), num(gait.mirroredError), num(gait.minimumAmplitude()),
             num(*std::max_element(gait.amplitude.begin(), gait.amplitude.begin() + kLegs)));
}

// A "+" of two short lines.
void addCross(FigureChart *chart, QPointF at, double size, const QColor &color)
{
    chart->addLine(QString(), color, {at - QPointF(size, 0), at + QPointF(size, 0)}, 2.0);
    chart->addLine(QString(), color, {at - QPointF(0, size), at + QPointF(0, size)}, 2.0);
}

// m_i(t) split at its wraps through 2 pi, so that a wrap draws no vertical line.
void addWrappedLine(FigureChart *chart, const QString &name, const QColor &color,
                    const std::vector<double> &values, std::int64_t count)
{
    QList<QPointF> segment;
    bool named = false;
    for (std::int64_t i = 0; i < count; ++i) {
        if (!segment.isEmpty() && std::abs(values[i] - segment.last().y()) > kPi) {
            chart->addLine(named ? QString() : name, color, segment, 1.6);
            named = true;
            segment.clear();
        }
        segment.append(QPointF(double(i), values[i]));
    }
    if (!segment.isEmpty())
        chart->addLine(named ? QString() : name, color, segment, 1.6);
}

} // namespace

// One learning run of 20000 iterations of a gait (thesis §4.1), shared by the figures that
// show it: the simulation at its end and the paths of y and the weights every 20 iterations.
struct ThesisFigures::LearnRun
{
    std::unique_ptr<Simulation> simulation;
    std::vector<Vec4> y;
    std::vector<std::array<Vec4, kMaxLegs>> w;
    GaitMeasurement gait;
};

ThesisFigures::ThesisFigures(std::uint64_t seed) : m_seed(seed) {}

ThesisFigures::~ThesisFigures() = default;

QStringList ThesisFigures::ids()
{
    return {QStringLiteral("fig01"),  QStringLiteral("fig11"), QStringLiteral("fig12"),
            QStringLiteral("fig13"),  QStringLiteral("fig14"), QStringLiteral("fig15"),
            QStringLiteral("fig16"),  QStringLiteral("fig17"), QStringLiteral("fig18"),
            QStringLiteral("fig19"),  QStringLiteral("fig20"), QStringLiteral("fig21"),
            QStringLiteral("fig22"),  QStringLiteral("fig23"), QStringLiteral("fig24"),
            QStringLiteral("fig25"),  QStringLiteral("fig26"), QStringLiteral("fig27"),
            QStringLiteral("table06")};
}

QString ThesisFigures::citation()
{
    return QStringLiteral("J. Feber, Self-Organizing Neural Gait Generator for Multi-Legged "
                          "Walking Robot, bachelor's thesis, Czech Technical University in "
                          "Prague, 2021 (supervisor Ing. Rudolf Jakub Szadkowski)");
}

ThesisFigures::LearnRun &ThesisFigures::learnRun(Method method, int gait)
{
    const int key = int(method) * 3 + gait;
    auto &slot = m_runs[key];
    if (!slot) {
        slot = std::make_unique<LearnRun>();
        slot->simulation = makeSimulation(method, kGaits[gait].dphi, m_seed, m_settings, false);
        constexpr int kEvery = 20;
        for (std::int64_t i = 0; i < kIterations; i += kEvery) {
            const LearnerState &state = slot->simulation->state();
            slot->y.push_back(state.y);
            slot->w.push_back(state.w);
            slot->simulation->step(kEvery);
        }
        slot->y.push_back(slot->simulation->state().y);
        slot->w.push_back(slot->simulation->state().w);
        slot->gait = slot->simulation->learner().measureGait();
    }
    return *slot;
}

ThesisFigure ThesisFigures::build(const QString &id)
{
    if (id == QLatin1String("fig01"))
        return figure01();
    if (id == QLatin1String("fig11") || id == QLatin1String("fig12") ||
        id == QLatin1String("fig13"))
        return phaseLearning(id);
    if (id == QLatin1String("fig14"))
        return limitCycles(Method::Snm, id);
    if (id == QLatin1String("fig23"))
        return limitCycles(Method::Plm, id);
    if (id == QLatin1String("fig15"))
        return pulses(Method::Snm, id);
    if (id == QLatin1String("fig24"))
        return pulses(Method::Plm, id);
    if (id == QLatin1String("fig16"))
        return filmstrip(Method::Snm, id);
    if (id == QLatin1String("fig25"))
        return filmstrip(Method::Plm, id);
    if (id == QLatin1String("fig17") || id == QLatin1String("fig18") ||
        id == QLatin1String("fig19"))
        return phaseWeights(id.right(2).toInt() - 17, id);
    if (id == QLatin1String("fig20") || id == QLatin1String("fig21"))
        return trainingWeights(id);
    if (id == QLatin1String("fig22"))
        return figure22();
    if (id == QLatin1String("fig26"))
        return figure26();
    if (id == QLatin1String("fig27"))
        return figure27();
    return {};
}

// Fig. 1: the Matsuoka limit cycle, (a) one period a dot per Euler step, (b) 20 random starts.
ThesisFigure ThesisFigures::figure01()
{
    ThesisFigure figure;
    figure.id = QStringLiteral("fig01");
    figure.title = QStringLiteral("Matsuoka's oscillator in 2-D projection");
    const MatsuokaParameters cpg = MatsuokaParameters::from(m_settings);
    const double dt = m_settings.dt;
    Vec4 y = kMatsuokaInitialState;
    PeriodDetector period;
    // Settle, then stop at an upward crossing of u1 - u2: the period drawn starts there.
    for (std::int64_t n = 1;; ++n) {
        y = matsuokaStep(y, cpg, dt);
        if (period.feed(y[0] - y[1], double(n) * dt) && n > 3000)
            break;
    }
    const double T = period.period();
    const int perPeriod = int(std::lround(T / dt));
    std::vector<Vec4> cycle;
    double uMin = 1e9, uMax = -1e9, vMin = 1e9, vMax = -1e9;
    for (int k = 0; k < perPeriod; ++k) {
        cycle.push_back(y);
        uMin = std::min({uMin, y[0], y[1]});
        uMax = std::max({uMax, y[0], y[1]});
        vMin = std::min({vMin, y[2], y[3]});
        vMax = std::max({vMax, y[2], y[3]});
        y = matsuokaStep(y, cpg, dt);
    }
    const PlaneProjection plane(cycle);
    auto *a = new FigureChart(QStringLiteral("one period, a dot per Euler step (dt = 0.01)"),
                              QStringLiteral("PC1"), QStringLiteral("PC2"));
    QList<QPointF> dots;
    for (const Vec4 &p : cycle)
        dots.append(plane.project(p));
    a->addScatter(QStringLiteral("y(t), %1 steps").arg(perPeriod), QColor(0x1f, 0x77, 0xb4), dots,
                  5.0);
    auto *b = new FigureChart(QStringLiteral("20 random initialisations end on the limit cycle"),
                              QStringLiteral("PC1"), QStringLiteral("PC2"));
    QList<QPointF> loop = dots;
    loop.append(dots.first());
    SeededRandom random(m_seed);
    int slowest = 0;
    QList<QPointF> starts, paths;
    for (int start = 0; start < 20; ++start) {
        Vec4 x{random.uniform(-0.6, 0.8), random.uniform(-0.6, 0.8), random.uniform(0.0, 0.6),
               random.uniform(0.0, 0.6)};
        starts.append(plane.project(x));
        int reached = -1;
        for (int k = 0; k < 3000; ++k) {
            if (k < 400)
                paths.append(plane.project(x));
            double nearest = 1e9;
            for (const Vec4 &c : cycle) {
                double d2 = 0.0;
                for (int j = 0; j < kCpgDim; ++j)
                    d2 += (x[j] - c[j]) * (x[j] - c[j]);
                nearest = std::min(nearest, d2);
            }
            if (std::sqrt(nearest) < 0.02) {
                if (reached < 0)
                    reached = k;
            } else {
                reached = -1;
            }
            x = matsuokaStep(x, cpg, dt);
        }
        slowest = std::max(slowest, reached);
    }
    b->addScatter(QStringLiteral("trajectories, a dot per step"), QColor(0x60, 0x60, 0x60), paths,
                  2.5);
    b->addLine(QStringLiteral("limit cycle"), QColor(0xff, 0x7f, 0x0e), loop, 2.5);
    b->addScatter(QStringLiteral("initialisations"), QColor(0x1f, 0x77, 0xb4), starts, 11.0,
                  QScatterSeries::MarkerShapeStar);
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. 1 — Matsuoka's neural oscillator in 2-D projection (principal plane)"),
        QSize(1400, 640));
    figure.page->addPanel(a, 0, 0, QStringLiteral("(a)"));
    figure.page->addPanel(b, 0, 1, QStringLiteral("(b)"));
    figure.caption =
        QStringLiteral(
            "Plotted: the state y = (u1, u2, v1, v2) of the Matsuoka oscillator (Eq. 1-6; tau = "
            "0.5, gamma = 0.25, alpha = beta = 2.5, explicit Euler dt = 0.01) projected onto the "
            "plane of its two largest principal components. (a) one period after the CPG "
            "settled, one dot per Euler step: the density shows where the state is slow. (b) 20 "
            "random initial states (stars, seed %1) with the first 400 steps of each as dots, "
            "ending on the limit cycle (orange).\n"
            "Measured: period T = %2 (%3 steps per period); u in [%4, %5], v in [%6, %7]; every "
            "start stays within 0.02 of the cycle from step %8 on.\n"
            "Thesis (Fig. 1): one dot per Euler step of size 0.01; 20 random starts each end on "
            "the limit cycle after a few iterations. SPEC §2: T ≈ 2.216, u in [−0.417, 0.488], v "
            "in [0.043, 0.314].")
            .arg(m_seed)
            .arg(num(T, 4))
            .arg(perPeriod)
            .arg(num(uMin), num(uMax), num(vMin), num(vMax))
            .arg(slowest);
    return figure;
}

// Figs. 11-13: the phase estimator on the CPG's RBF signal (w_sig fixed on the limit cycle)
// and on a sine, from four initial a.
ThesisFigure ThesisFigures::phaseLearning(const QString &id)
{
    constexpr std::int64_t kLearn = 30000;
    const double dt = m_settings.dt;
    const MatsuokaParameters cpg = MatsuokaParameters::from(m_settings);
    // The CPG's training signal: a weight on the settled cycle, s = exp(-eps_sig |y - w_sig|^2).
    Vec4 y = kMatsuokaInitialState;
    PeriodDetector period;
    for (int i = 0; i < 3000; ++i) {
        y = matsuokaStep(y, cpg, dt);
        period.feed(y[0] - y[1], double(i + 1) * dt);
    }
    const Vec4 wSig = y;
    std::vector<double> cpgSignal(kLearn), sineSignal(kLearn), x(kLearn);
    for (std::int64_t i = 0; i < kLearn; ++i) {
        double d2 = 0.0;
        for (int k = 0; k < kCpgDim; ++k)
            d2 += (y[k] - wSig[k]) * (y[k] - wSig[k]);
        cpgSignal[i] = std::exp(-m_settings.epsSig * d2);
        sineSignal[i] = SignalPhaseEstimator::sineSignal(i, dt);
        x[i] = double(i);
        y = matsuokaStep(y, cpg, dt);
        period.feed(y[0] - y[1], double(3001 + i) * dt);
    }
    const double cpgPeriod = period.period();
    struct Learned
    {
        std::vector<double> p, sHat, a;
        QList<QPointF> pBefore;
        double finalA = 0.0, lastPBefore = 0.0;
        std::int64_t firstReset = -1, within1 = -1;
    };
    const auto learn = [&](const std::vector<double> &signal, PhaseEstimatorParameters parameters,
                           double T) {
        Learned out;
        SignalPhaseEstimator estimator(parameters);
        out.p.resize(signal.size());
        out.sHat.resize(signal.size());
        out.a.resize(signal.size());
        for (std::size_t i = 0; i < signal.size(); ++i) {
            if (estimator.push(signal[i])) {
                if (out.firstReset < 0)
                    out.firstReset = std::int64_t(i);
                else
                    out.pBefore.append(QPointF(double(i), estimator.pBeforeLastReset()));
            }
            out.p[i] = estimator.p();
            out.sHat[i] = estimator.gatedSignal();
            out.a[i] = estimator.a();
            if (estimator.started() && std::abs(estimator.a() + 1.0 / T) > 0.01 / T)
                out.within1 = -1;
            else if (estimator.started() && out.within1 < 0)
                out.within1 = std::int64_t(i);
        }
        out.finalA = estimator.a();
        out.lastPBefore = estimator.pBeforeLastReset();
        return out;
    };
    const Settings &s = m_settings;
    std::vector<Learned> onCpg, onSine;
    for (double a0 : kA0s) {
        onCpg.push_back(learn(cpgSignal, {dt, s.kappa, a0, s.sigThreshold, s.sigGain}, cpgPeriod));
        onSine.push_back(learn(sineSignal, SignalPhaseEstimator::sineParameters(a0), kTwoPi));
    }
    const QColor blue(0x1f, 0x77, 0xb4), orange(0xff, 0x7f, 0x0e), grey(0x9a, 0x9a, 0x9a),
        green(0x2c, 0xa0, 0x2c);
    const auto summary = [&](const std::vector<Learned> &runs, double T) {
        QStringList parts;
        for (int k = 0; k < 4; ++k)
            parts << QStringLiteral("a0 = %1: a = %2 (%3% off), p(t−) at the last reset %4, within "
                                    "1% of −1/T from iteration %5")
                         .arg(kA0s[k])
                         .arg(num(runs[k].finalA, 4))
                         .arg(num(100.0 * std::abs(runs[k].finalA * T + 1.0), 2))
                         .arg(num(runs[k].lastPBefore, 4))
                         .arg(runs[k].within1);
        return parts.join(QStringLiteral("; "));
    };
    ThesisFigure figure;
    figure.id = id;
    if (id == QLatin1String("fig13")) {
        figure.title = QStringLiteral("Progression of the phase speed a");
        figure.page = std::make_unique<FigurePage>(
            QStringLiteral("Fig. 13 — progression of a for the CPG signal (left) and the sine "
                           "(right), four initialisations"),
            QSize(1500, 620));
        for (int side = 0; side < 2; ++side) {
            const auto &runs = side == 0 ? onCpg : onSine;
            const double T = side == 0 ? cpgPeriod : kTwoPi;
            auto *chart = new FigureChart(
                side == 0 ? QStringLiteral("CPG training signal (Fig. 11)")
                          : QStringLiteral("sin t (Fig. 12)"),
                QStringLiteral("iteration (t = iteration / 100)"), QStringLiteral("a"));
            const QColor colors[4] = {blue, orange, green, QColor(0xd6, 0x27, 0x28)};
            for (int k = 0; k < 4; ++k)
                chart->addLine(QStringLiteral("a0 = %1").arg(kA0s[k]), colors[k],
                               FigureChart::envelope(x, runs[k].a, 800), 1.8);
            chart->addLine(QStringLiteral("−1/T = %1").arg(num(-1.0 / T, 4)), Qt::black,
                           {QPointF(0, -1.0 / T), QPointF(double(kLearn), -1.0 / T)}, 1.2,
                           Qt::DashLine);
            chart->setXRange(0, double(kLearn));
            figure.page->addPanel(chart, 0, side, letter(side));
        }
        figure.caption =
            QStringLiteral("Plotted: the phase speed a(t) of the phase estimator (Eq. 46-47, "
                           "kappa = 0.02) over %1 iterations from a0 = −0.1, −0.4, −0.7, −1; left "
                           "the CPG's RBF training signal of Fig. 11, right the sine of Fig. 12; "
                           "dashed: −1/T of each signal.\n"
                           "Measured, CPG (T = %2, −1/T = %3): %4.\nMeasured, sine (T = 2π, "
                           "−1/T = %5): %6.\n"
                           "Thesis (Fig. 13, §4.3.2): in all cases a converges to the same value, "
                           "the optimal slope of p(t); a stays 0 until the first peak.")
                .arg(kLearn)
                .arg(num(cpgPeriod, 4), num(-1.0 / cpgPeriod, 4), summary(onCpg, cpgPeriod),
                     num(-1.0 / kTwoPi, 4), summary(onSine, kTwoPi));
        return figure;
    }
    const bool sine = id == QLatin1String("fig12");
    const auto &runs = sine ? onSine : onCpg;
    const std::vector<double> &raw = sine ? sineSignal : cpgSignal;
    const double T = sine ? kTwoPi : cpgPeriod;
    figure.title = sine ? QStringLiteral("Phase learning of a sine")
                        : QStringLiteral("Phase learning of the CPG's training signal");
    figure.page = std::make_unique<FigurePage>(
        sine ? QStringLiteral(
                   "Fig. 12 — phase learning of sin t, ŝ = clip((sin t − 0.98)·50, 0, 1), "
                   "four initialisations of a")
             : QStringLiteral("Fig. 11 — phase learning of the CPG's training signal ŝ(t), four "
                              "initialisations of a"),
        QSize(1500, 900));
    for (int k = 0; k < 4; ++k) {
        auto *chart =
            new FigureChart(QStringLiteral("a0 = %1").arg(kA0s[k]),
                            QStringLiteral("iteration (t = iteration / 100)"),
                            sine ? QStringLiteral("p(t), s(t)") : QStringLiteral("p(t), ŝ(t)"));
        chart->addLine(sine ? QStringLiteral("s(t) = sin t") : QStringLiteral("ŝ(t)"), grey,
                       FigureChart::envelope(x, sine ? raw : runs[k].sHat, 1500), 1.0);
        chart->addLine(QStringLiteral("p(t)"), blue, FigureChart::envelope(x, runs[k].p, 1500),
                       1.2);
        chart->addLine(QStringLiteral("p(t−) at each peak"), orange, runs[k].pBefore, 2.0);
        chart->setXRange(0, double(kLearn));
        // p falls to 1 + a0 T before the first learning reset (-5.3 for the sine from a0 = -1).
        const double lowest = *std::min_element(runs[k].p.begin(), runs[k].p.end());
        chart->setYRange(std::min(-1.2, std::floor(lowest * 2.0 - 0.2) / 2.0), 1.1);
        chart->setYTicks(lowest < -2.5 ? 1.0 : 0.5, QStringLiteral("%.1f"));
        figure.page->addPanel(chart, k / 2, k % 2, letter(k));
    }
    figure.caption =
        QStringLiteral(
            "Plotted: the phase estimator (Eq. 45-48 with erratum E2; core SignalPhaseEstimator) "
            "learning the phase course p(t) (blue) of %1 over %2 iterations, from a0 = −0.1, "
            "−0.4, −0.7 and −1 in (a)-(d); orange: p(t−), the value of p just before each reset, "
            "which a learns from and which goes to 0; grey: %3.\n"
            "Measured (T = %4, −1/T = %5): %6.\n"
            "Thesis (Fig. %7): p(t) converges in all four cases; the orange line converges; p(t) "
            "stays zero until the modified input signal approaches one.")
            .arg(sine ? QStringLiteral("the sine s(t) = sin t with ŝ(t) = clip((s(t) − 0.98)·50, "
                                       "0, 1)")
                      : QStringLiteral("the CPG's training signal ŝ(t) = clip((s(t) − 0.9)·10, 0, "
                                       "1), s(t) = exp(−8‖y − w_sig‖²) with w_sig fixed on the "
                                       "settled limit cycle"))
            .arg(kLearn)
            .arg(sine ? QStringLiteral("the unmodified sin t") : QStringLiteral("ŝ(t)"))
            .arg(num(T, 4), num(-1.0 / T, 4), summary(runs, T))
            .arg(sine ? 12 : 11);
    return figure;
}

// Figs. 14 and 23: the CPG and the weights w_i, (a) their progression, (b) the final state.
ThesisFigure ThesisFigures::limitCycles(Method method, const QString &id)
{
    ThesisFigure figure;
    figure.id = id;
    figure.title = QStringLiteral("%1 weights and CPG").arg(methodLabel(method));
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. %1 — CPG and weights w_i of the %2: (a) progression over %3 "
                       "iterations, (b) final state")
            .arg(id.right(2).toInt())
            .arg(methodLabel(method))
            .arg(kIterations),
        QSize(1650, 1000));
    QStringList measured;
    for (int g = 0; g < 3; ++g) {
        LearnRun &run = learnRun(method, g);
        auto *final = new LimitCycleView;
        final->setSimulation(run.simulation.get());
        final->refresh();
        final->setSimulation(nullptr);
        final->chart()->setTitle(
            QStringLiteral("%1, Δφ = %2: final").arg(kGaits[g].name, kGaits[g].offset));
        auto *progress = new FigureChart(
            QStringLiteral("%1, Δφ = %2: progression").arg(kGaits[g].name, kGaits[g].offset),
            QStringLiteral("PC1"), QStringLiteral("PC2"));
        const auto &trace = run.simulation->trace();
        QList<QPointF> cycle;
        for (std::size_t i = trace.size() > 700 ? trace.size() - 700 : 0; i < trace.size(); ++i)
            cycle.append(final->project(trace.at(i).y));
        progress->addLine(QStringLiteral("CPG"), Qt::black, cycle, 1.5);
        for (int leg = 0; leg < kLegs; ++leg) {
            QList<QPointF> path;
            for (const auto &w : run.w)
                path.append(final->project(w[leg]));
            progress->addLine(QStringLiteral("w%1").arg(leg + 1), LegPalette::color(leg), path,
                              1.0);
        }
        for (int leg = 0; leg < kLegs; ++leg)
            addCross(progress, final->project(run.w.back()[leg]), 0.02, Qt::red);
        figure.page->addPanel(progress, 0, g, letter(0));
        figure.page->addPanel(final, 1, g, letter(1));
        measured << QStringLiteral("%1: %2").arg(kGaits[g].name, gaitVerdict(run.gait));
    }
    const bool plm = method == Method::Plm;
    figure.caption =
        QStringLiteral(
            "Plotted: the %1 (seed %2) learning the transition, tripod and wave gaits (Δφ = 2π/3, "
            "π, π/3, left to right) for %3 iterations; the CPG state y and the six weights w_i in "
            "their leg colours (SPEC §1) projected onto the limit cycle's principal plane. Row "
            "(a): the paths of the weights every 20 iterations, red crosses at their end states, "
            "the settled cycle in black. Row (b): the window's limit-cycle view at the end%4.\n"
            "Measured: %5.\n"
            "Thesis (Fig. %6): %7")
            .arg(plm ? QStringLiteral("phase-learning method (PLM)")
                     : QStringLiteral("special-norm method (SNM)"))
            .arg(m_seed)
            .arg(kIterations)
            .arg(plm ? QStringLiteral(" (with w_sig, the training weight)") : QString())
            .arg(measured.join(QStringLiteral("; ")))
            .arg(id.right(2).toInt())
            .arg(plm ? QStringLiteral("the weights are attracted to one segment of the cycle each, "
                                      "close to it, so every peak approaches 1 (§4.3.3).")
                     : QStringLiteral("the weights end near the cycle in a valid order; the "
                                      "transition gait came out in reversed order; weights off "
                                      "the cycle give peaks of various amplitudes (§4.2, §5.2)."));
    return figure;
}

// Figs. 15 and 24: the output pulses early in learning and at the end, for the three gaits.
ThesisFigure ThesisFigures::pulses(Method method, const QString &id)
{
    constexpr std::int64_t kEarly = 1000;
    ThesisFigure figure;
    figure.id = id;
    figure.title = QStringLiteral("%1 pulse signals").arg(methodLabel(method));
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. %1 — %2 output pulses p_i(t): first %3 iterations (left) and the last "
                       "1000 of %4 (right)")
            .arg(id.right(2).toInt())
            .arg(methodLabel(method))
            .arg(kEarly)
            .arg(kIterations),
        QSize(1650, 1100));
    QStringList measured;
    for (int g = 0; g < 3; ++g) {
        auto early = makeSimulation(method, kGaits[g].dphi, m_seed, m_settings, false);
        early->step(kEarly);
        LearnRun &run = learnRun(method, g);
        for (int side = 0; side < 2; ++side) {
            auto *chart = new PulseChart;
            chart->setSimulation(side == 0 ? early.get() : run.simulation.get());
            chart->setWindow(10.0);
            chart->setSimulation(nullptr);
            if (method == Method::Plm) {
                hideSeries(chart, chart->signalSeries());
                hideSeries(chart, chart->phaseSeries());
            }
            chart->chart()->setTitle(QStringLiteral("%1, Δφ = %2: %3")
                                         .arg(kGaits[g].name, kGaits[g].offset,
                                              side == 0 ? QStringLiteral("initially")
                                                        : QStringLiteral("end of learning")));
            figure.page->addPanel(chart, g, side, side == 0 ? letter(g) : QString());
        }
        QStringList amplitudes;
        for (int leg = 0; leg < kLegs; ++leg)
            amplitudes << num(run.gait.amplitude[leg], 2);
        measured << QStringLiteral("%1: %2; amplitudes p1-p6 %3")
                        .arg(kGaits[g].name, gaitVerdict(run.gait),
                             amplitudes.join(QStringLiteral(", ")));
    }
    const bool plm = method == Method::Plm;
    figure.caption =
        QStringLiteral(
            "Plotted: the output pulses p_i(t) = exp(−8‖y − w_i‖²) of the six legs (leg colours) "
            "of "
            "the %1 (seed %2) for the transition (a), tripod (b) and wave (c) gaits, over the "
            "window's 10 time units: left after %3 iterations, right at iteration %4 (the "
            "window's pulse chart).\n"
            "Measured: %5.\n"
            "Thesis (Fig. %6): %7")
            .arg(methodLabel(method))
            .arg(m_seed)
            .arg(kEarly)
            .arg(kIterations)
            .arg(measured.join(QStringLiteral("; ")))
            .arg(id.right(2).toInt())
            .arg(plm ? QStringLiteral("unorganised at first, then the correct rhythm; pulses of "
                                      "different widths but all amplitudes approach 1 (§4.3.3, "
                                      "§5.3).")
                     : QStringLiteral("the peaks differ in amplitude and width for the "
                                      "transition and wave gaits; in the tripod the pulses of "
                                      "simultaneous legs overlap (§4.2)."));
    return figure;
}

// Figs. 16 and 25: six frames of one cycle of the Box2D robot walking each gait.
ThesisFigure ThesisFigures::filmstrip(Method method, const QString &id)
{
    constexpr std::int64_t kWalk = 2000; // 20 s of robot time before the cycle shown
    ThesisFigure figure;
    figure.id = id;
    figure.title = QStringLiteral("%1 walking: one cycle in six frames").arg(methodLabel(method));
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. %1 — the Box2D hexapod walking with the %2's gaits: six frames of one "
                       "cycle (time since the cycle began, seconds:frames at 25 frames/s)")
            .arg(id.right(2).toInt())
            .arg(methodLabel(method)),
        QSize(1650, 900));
    QStringList measured;
    for (int g = 0; g < 3; ++g) {
        // Learn first, then walk the learned gait from the origin (as gaitlab-cli walk).
        auto simulation = makeSimulation(method, kGaits[g].dphi, m_seed, m_settings, false);
        simulation->step(kIterations);
        simulation->setWalking(true);
        simulation->resetWalk();
        simulation->step(kWalk);
        const HexapodReport before = simulation->world().report();
        const double T = simulation->learner().cpgPeriod();
        const double dt = simulation->settings().dt;
        HexapodView view;
        view.setSimulation(simulation.get());
        const double startTime = simulation->state().time;
        for (int frame = 0; frame < 6; ++frame) {
            const double since = simulation->state().time - startTime;
            const int seconds = int(since);
            const int frames = int(std::lround((since - seconds) * 25.0));
            auto *snapshot = new FrameSnapshot(
                &view, QSize(300, 300),
                QStringLiteral("%1:%2").arg(seconds).arg(frames, 2, 10, QLatin1Char('0')));
            figure.page->addPanel(
                snapshot, g, frame,
                QStringLiteral("%1 %2, frame %3").arg(letter(g), kGaits[g].name).arg(frame + 1));
            if (frame < 5)
                simulation->step(std::max<std::int64_t>(1, std::lround(T / 6.0 / dt)));
        }
        view.setSimulation(nullptr);
        const HexapodReport &report = simulation->world().report();
        measured << QStringLiteral("%1: %2 m/s over %3 s (%4 m), minimum stability margin %5 cm, "
                                   "unstable %6% of the time, heading drift %7°, %8")
                        .arg(kGaits[g].name, num(before.speed, 4), num(before.time, 1),
                             num(before.distance, 3), num(100.0 * report.minStabilityMargin, 2),
                             num(100.0 * report.unstableFraction, 1),
                             num(report.headingDriftDeg, 2),
                             gaitVerdict(simulation->learner().measureGait()));
    }
    figure.caption =
        QStringLiteral(
            "Plotted: the window's hexapod view (top-down Box2D robot; stance feet filled, swing "
            "feet hollow, support polygon, centre of mass and its trail) at six moments T/6 "
            "apart of one CPG cycle: the %2 (seed %3) learned %1 iterations, then the robot walked "
            "the learned gait for 20 s from the origin (as gaitlab-cli walk); transition (a), "
            "tripod (b) and wave (c) gaits; stamps are seconds:frames at 25 frames per second, as "
            "in the thesis.\n"
            "Measured over the walk: %4.\n"
            "Thesis (Fig. %5): six frames of one cycle of each gait of a PhantomX hexapod in "
            "CoppeliaSim, stamped seconds:frames at 25 frames per second; here the Box2D robot "
            "of SPEC §8 replaces the simulator.")
            .arg(kIterations)
            .arg(methodLabel(method))
            .arg(m_seed)
            .arg(measured.join(QStringLiteral("; ")))
            .arg(id.right(2).toInt());
    return figure;
}

// Figs. 17-19: m_i of four random initialisations over 2000 iterations, the first 250, and
// their final states on the circle.
ThesisFigure ThesisFigures::phaseWeights(int gait, const QString &id)
{
    constexpr std::int64_t kShown = 2000, kCloseUp = 250, kSettle = 6000;
    constexpr double kTolerance = 0.07; // SPEC §9: within 0.07 rad by iteration 2000
    const auto target = targetPhases(LegLayout::hexapod(), GaitSpec{kGaits[gait].dphi, kPi});
    ThesisFigure figure;
    figure.id = id;
    figure.title = QStringLiteral("Weights m_i, %1 gait").arg(kGaits[gait].name);
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. %1 — weights within the phase m_i for the %2 gait (Δφ = %3), four "
                       "random initialisations")
            .arg(id.right(2).toInt())
            .arg(kGaits[gait].name, kGaits[gait].offset),
        QSize(1650, 1150));
    auto *circle = new FigureChart(QStringLiteral("final m_i on the cycle"),
                                   QStringLiteral("cos m_i"), QStringLiteral("sin m_i"));
    QList<QPointF> unit;
    for (int k = 0; k <= 180; ++k)
        unit.append(QPointF(std::cos(kTwoPi * k / 180), std::sin(kTwoPi * k / 180)));
    circle->addLine(QString(), Qt::black, unit, 1.5);
    std::array<QList<QPointF>, kLegs> finals;
    QStringList measured;
    for (int init = 0; init < 4; ++init) {
        Learner learner(Method::Plm, m_settings, kGaits[gait].dphi, m_seed + init);
        std::array<std::vector<double>, kLegs> m;
        std::int64_t settled = 0;
        double errorAtShown = 0.0;
        for (std::int64_t i = 0; i <= kSettle; ++i) {
            const LearnerState &state = learner.state();
            if (i <= kShown)
                for (int leg = 0; leg < kLegs; ++leg)
                    m[leg].push_back(state.m[leg]);
            const double error = phaseWeightError(state.m, target);
            if (error > kTolerance)
                settled = i + 1;
            if (i == kShown)
                errorAtShown = error;
            learner.step(1);
        }
        const double finalError = phaseWeightError(learner.state().m, target);
        auto *full = new FigureChart(QStringLiteral("initialisation %1 (seed %2): %3 iterations")
                                         .arg(init + 1)
                                         .arg(m_seed + init)
                                         .arg(kShown),
                                     QStringLiteral("iteration"), QStringLiteral("m_i"));
        full->addBand(QColor(0xe4, 0xe4, 0xe4), 0, double(kCloseUp), 0, kTwoPi);
        auto *close = new FigureChart(QStringLiteral("close-up: first %1").arg(kCloseUp),
                                      QStringLiteral("iteration"), QStringLiteral("m_i"));
        for (int leg = 0; leg < kLegs; ++leg) {
            const QString name = QStringLiteral("m%1").arg(leg + 1);
            addWrappedLine(full, init == 0 ? name : QString(), LegPalette::color(leg), m[leg],
                           kShown + 1);
            addWrappedLine(close, QString(), LegPalette::color(leg), m[leg], kCloseUp + 1);
            const double radius = 1.0 - 0.12 * init;
            finals[leg].append(
                QPointF(radius * std::cos(m[leg][kShown]), radius * std::sin(m[leg][kShown])));
        }
        full->setRanges(0, double(kShown), 0, kTwoPi);
        close->setRanges(0, double(kCloseUp), 0, kTwoPi);
        full->setYTicks(kPi / 2.0, QStringLiteral("%.2f"));
        close->setYTicks(kPi / 2.0, QStringLiteral("%.2f"));
        close->hideLegend();
        if (init > 0)
            full->hideLegend();
        figure.page->addPanel(full, init, 0, init == 0 ? QStringLiteral("(a)") : QString());
        figure.page->addPanel(close, init, 1, init == 0 ? QStringLiteral("(b)") : QString());
        measured << QStringLiteral("seed %1: error %2 rad at iteration %3, within %4 rad from "
                                   "iteration %5, %6 rad at %7")
                        .arg(m_seed + init)
                        .arg(num(errorAtShown, 4))
                        .arg(kShown)
                        .arg(kTolerance)
                        .arg(settled)
                        .arg(num(finalError, 4))
                        .arg(kSettle);
    }
    for (int leg = 0; leg < kLegs; ++leg)
        circle->addScatter(QStringLiteral("m%1").arg(leg + 1), LegPalette::color(leg), finals[leg],
                           11.0);
    circle->setSquare(-1.15, 1.15, -1.15, 1.15);
    figure.page->addPanel(circle, 0, 2, QStringLiteral("(c)"), 4, 1);
    figure.page->setColumnStretch(0, 3);
    figure.page->setColumnStretch(1, 2);
    figure.page->setColumnStretch(2, 3);
    figure.caption =
        QStringLiteral(
            "Plotted: the PLM's weights within the phase m_i (Eq. 30-38, leg colours) for the %1 "
            "gait (Δφ = %2) from four random initialisations (seeds %3-%4). (a) the first %5 "
            "iterations (grey: the close-up area), (b) the first %6, (c) the m_i at iteration %5 "
            "on the unit circle (cos m_i, sin m_i), initialisation k at radius 1 − 0.12(k − 1) so "
            "that the four do not hide each other. The error is the largest |g((m_i − m_4) − "
            "(φ_i − φ_4))| over the legs.\n"
            "Measured: %7.\n"
            "Thesis (Fig. %8, §5.4): every initialisation gives the gait; organising the m_i "
            "stabilises around iteration 2000. SPEC §9: within 0.07 rad of the targets by "
            "iteration 2000.")
            .arg(kGaits[gait].name, kGaits[gait].offset)
            .arg(m_seed)
            .arg(m_seed + 3)
            .arg(kShown)
            .arg(kCloseUp)
            .arg(measured.join(QStringLiteral("; ")))
            .arg(id.right(2).toInt());
    return figure;
}

// Figs. 20-21: eight CPGs each with its randomly initialised w_sig, and w_sig's radius.
ThesisFigure ThesisFigures::trainingWeights(const QString &id)
{
    constexpr std::int64_t kRun = 5000;
    const bool radius = id == QLatin1String("fig21");
    ThesisFigure figure;
    figure.id = id;
    figure.title = radius ? QStringLiteral("Vicinity radius ε of w_sig")
                          : QStringLiteral("Eight CPGs with their w_sig");
    figure.page = std::make_unique<FigurePage>(
        radius ? QStringLiteral("Fig. 21 — the vicinity radius ε of each w_sig of Fig. 20 over %1 "
                                "iterations")
                     .arg(kRun)
               : QStringLiteral("Fig. 20 — eight CPGs (black) and the progression of their "
                                "randomly initialised w_sig (red; green cross: the start), %1 "
                                "iterations")
                     .arg(kRun),
        QSize(1650, 820));
    std::vector<Vec4> reference;
    QStringList measured;
    std::unique_ptr<PlaneProjection> plane;
    for (int cpg = 0; cpg < 8; ++cpg) {
        Learner learner(Method::Plm, m_settings, kGaits[0].dphi, m_seed + cpg);
        std::vector<Vec4> y, wSig;
        std::vector<double> eps, x;
        std::int64_t started = -1;
        const Vec4 start = learner.state().wSig;
        for (std::int64_t i = 0; i <= kRun; ++i) {
            const LearnerState &state = learner.state();
            if (i % 2 == 0) {
                y.push_back(state.y);
                wSig.push_back(state.wSig);
            }
            eps.push_back(state.epsSig);
            x.push_back(double(i));
            if (started < 0 && state.started)
                started = i;
            learner.step(1);
        }
        if (!plane) {
            std::vector<Vec4> cycle(y.end() - 150, y.end());
            plane = std::make_unique<PlaneProjection>(cycle);
        }
        double nearest = 1e9;
        for (auto it = y.end() - 150; it != y.end(); ++it) {
            double d2 = 0.0;
            for (int k = 0; k < kCpgDim; ++k)
                d2 += ((*it)[k] - wSig.back()[k]) * ((*it)[k] - wSig.back()[k]);
            nearest = std::min(nearest, std::sqrt(d2));
        }
        const QString title = QStringLiteral("CPG %1 (seed %2)").arg(cpg + 1).arg(m_seed + cpg);
        if (radius) {
            auto *chart = new FigureChart(title, QStringLiteral("iteration"), QStringLiteral("ε"));
            chart->addLine(QStringLiteral("ε of w_sig"), QColor(0xd6, 0x27, 0x28),
                           FigureChart::envelope(x, eps, 800), 1.6);
            chart->setXRange(0, double(kRun));
            // A radius is never negative: the axis starts at 0.
            chart->setYRange(
                0.0, std::ceil(*std::max_element(eps.begin(), eps.end()) * 5.0 + 0.25) / 5.0);
            chart->hideLegend();
            figure.page->addPanel(chart, cpg / 4, cpg % 4, letter(cpg));
        } else {
            auto *chart = new FigureChart(title, QStringLiteral("PC1"), QStringLiteral("PC2"));
            QList<QPointF> cpgPath, sigPath;
            for (const Vec4 &p : y)
                cpgPath.append(plane->project(p));
            for (const Vec4 &p : wSig)
                sigPath.append(plane->project(p));
            chart->addLine(QStringLiteral("CPG"), Qt::black, cpgPath, 0.8);
            chart->addLine(QStringLiteral("w_sig"), Qt::red, sigPath, 2.0);
            addCross(chart, plane->project(start), 0.04, QColor(0x2c, 0xa0, 0x2c));
            chart->hideLegend();
            figure.page->addPanel(chart, cpg / 4, cpg % 4, letter(cpg));
        }
        measured << QStringLiteral("CPG %1: first reset (phase learning starts) at iteration %2, "
                                   "final ε %3, w_sig %4 from the cycle")
                        .arg(cpg + 1)
                        .arg(started)
                        .arg(num(eps.back(), 4))
                        .arg(num(nearest, 4));
    }
    figure.caption =
        QStringLiteral(
            "Plotted: eight PLM learners (seeds %1-%2; the CPG starts at (0.1, 0, 0, 0)) for %3 "
            "iterations. %4\n"
            "Measured: %5.\n"
            "Thesis (Figs. 20-21, §4.3.2): y attracts w_sig through its dynamic vicinity of radius "
            "ε (Eq. 39-43); once w_sig is close to the cycle its RBF produces s(t) and phase "
            "learning starts. SPEC E4: ε0 = 0.5.")
            .arg(m_seed)
            .arg(m_seed + 7)
            .arg(kRun)
            .arg(radius ? QStringLiteral("Each panel: the radius ε of w_sig's dynamic vicinity "
                                         "(Eq. 39-42) against the iteration.")
                        : QStringLiteral("Each panel: the CPG's trajectory (black) and w_sig's "
                                         "path (red) from its random start (green cross) in the "
                                         "limit cycle's principal plane."))
            .arg(measured.join(QStringLiteral("; ")));
    return figure;
}

// Fig. 22: s(t), s-hat(t) and p(t) around the first resets, and a over the run.
ThesisFigure ThesisFigures::figure22()
{
    auto simulation = makeSimulation(Method::Plm, kGaits[0].dphi, m_seed, m_settings, false);
    while (!simulation->state().started && simulation->iteration() < kIterations)
        simulation->step(1);
    const std::int64_t firstReset = simulation->iteration();
    const double window = 20.0;
    simulation->step(1200);
    const double now = simulation->state().time;
    auto *raw = new FigureChart(QStringLiteral("s(t) from the RBF of w_sig"), QStringLiteral("t"),
                                QStringLiteral("s(t)"));
    QList<QPointF> s;
    const auto &trace = simulation->trace();
    for (std::size_t i = 0; i < trace.size(); ++i)
        if (trace.at(i).time >= now - window)
            s.append(QPointF(trace.at(i).time, trace.at(i).s));
    raw->addLine(QStringLiteral("s(t)"), QColor(0x1f, 0x77, 0xb4), s, 1.5);
    const double lo = m_settings.sigThreshold,
                 hi = m_settings.sigThreshold + 1.0 / m_settings.sigGain;
    for (double level : {lo, hi})
        raw->addLine(QString(), Qt::red, {QPointF(now - window, level), QPointF(now, level)}, 1.2,
                     Qt::DashLine);
    raw->setRanges(std::max(0.0, now - window), now, 0.0, 1.05);
    raw->setYTicks(0.25, QStringLiteral("%.2f"));
    auto *learning = new PulseChart;
    learning->setSimulation(simulation.get());
    learning->setWindow(window);
    learning->setSimulation(nullptr);
    for (int leg = 0; leg < kMaxLegs; ++leg)
        hideSeries(learning, learning->pulseSeries(leg));
    learning->chart()->setTitle(QStringLiteral("phase learning: ŝ(t) and p(t)"));
    simulation->step(kIterations - simulation->iteration());
    auto *speed = new PhaseSpeedChart;
    speed->setSimulation(simulation.get());
    speed->refresh();
    speed->setSimulation(nullptr);
    const LearnerState &end = simulation->state();
    const double T = simulation->learner().cpgPeriod();
    ThesisFigure figure;
    figure.id = QStringLiteral("fig22");
    figure.title = QStringLiteral("Training signal and phase learning");
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. 22 — PLM phase estimation (transition gait, a0 = −0.4): (a) s(t), (b) "
                       "ŝ(t) and p(t) around the first resets, (c) a over %1 iterations")
            .arg(kIterations),
        QSize(1400, 1100));
    figure.page->addPanel(raw, 0, 0, QStringLiteral("(a)"));
    figure.page->addPanel(learning, 1, 0, QStringLiteral("(b)"));
    figure.page->addPanel(speed, 2, 0, QStringLiteral("(c)"));
    figure.caption =
        QStringLiteral(
            "Plotted: the PLM (seed %1, transition gait). (a) the unmodified training signal s(t) "
            "= exp(−8‖y − w_sig‖²) (Eq. 44) over t in [%2, %3]; between the red dashed lines (s "
            "= %4 and %5) lies the part that becomes ŝ(t) = clip((s − 0.9)·10, 0, 1) (Eq. 45). "
            "(b) the window's pulse chart over the same span: ŝ(t) and the learned phase course "
            "p(t). (c) the window's phase-speed chart: a(t) over %6 iterations against −1/T.\n"
            "Measured: first reset at iteration %7 (t = %8), where a := a0 = −0.4; at iteration %6 "
            "a = %9, −1/T = %10 (T = %11), %12% apart; %13 resets.\n"
            "Thesis (Fig. 22, §4.3.2): p(t) stays 0 and a = 0 until ŝ first reaches one, then a "
            "starts at a0 and converges to the optimal slope. SPEC §9: a within 1.5% of −1/T.")
            .arg(m_seed)
            .arg(num(std::max(0.0, now - window), 2), num(now, 2), num(lo, 2), num(hi, 2))
            .arg(kIterations)
            .arg(firstReset)
            .arg(num(firstReset * m_settings.dt, 2), num(end.a, 4), num(-1.0 / T, 4), num(T, 4),
                 num(100.0 * std::abs(end.a * T + 1.0), 2))
            .arg(end.resets);
    return figure;
}

// Fig. 26: pulse peaks per cycle, SNM and PLM with four a0, one shared initialisation.
ThesisFigure ThesisFigures::figure26()
{
    const double dphi = kGaits[0].dphi;
    std::vector<std::unique_ptr<Simulation>> runs;
    // SNM starts from the PLM's initial w_i (the PLM draws w_sig first, so the seeds alone
    // would not give the same weights).
    const Learner plm(Method::Plm, m_settings, dphi, m_seed);
    LearnerState snmStart = Learner(Method::Snm, m_settings, dphi, m_seed).state();
    snmStart.w = plm.state().w;
    runs.push_back(makeSimulation(Method::Snm, dphi, m_seed, m_settings, false, snmStart));
    for (double a0 : kA0s) {
        Settings settings = m_settings;
        settings.a0 = a0;
        runs.push_back(makeSimulation(Method::Plm, dphi, m_seed, settings, false));
    }
    ThesisFigure figure;
    figure.id = QStringLiteral("fig26");
    figure.title = QStringLiteral("Pulse peaks per cycle: SNM against PLM, transition gait");
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral(
            "Fig. 26 — peak of each leg's pulse per cycle, transition gait, one shared "
            "initialisation of w_i: (a) SNM, (b)-(e) PLM with a0 = −0.1, −0.4, −0.7, −1"),
        QSize(1400, 1500));
    QStringList measured;
    for (std::size_t k = 0; k < runs.size(); ++k) {
        runs[k]->step(kIterations);
        auto *chart = new PulsePeakChart;
        chart->setSimulation(runs[k].get());
        chart->refresh();
        chart->setSimulation(nullptr);
        const QString name =
            k == 0 ? QStringLiteral("SNM") : QStringLiteral("PLM, a0 = %1").arg(kA0s[k - 1]);
        chart->chart()->setTitle(name);
        figure.page->addPanel(chart, int(k), 0, letter(int(k)));
        const GaitMeasurement gait = runs[k]->learner().measureGait();
        measured << QStringLiteral("%1: peaks settle (within 0.05 of their final values) by "
                                   "iteration %2, %3")
                        .arg(name)
                        .arg(std::lround(peaksSettled(*runs[k])))
                        .arg(gaitVerdict(gait));
    }
    figure.caption =
        QStringLiteral(
            "Plotted: the window's pulse-peak chart: the highest output pulse p_i of each leg in "
            "each CPG cycle over %1 iterations of the transition gait; (a) SNM, (b)-(e) PLM with "
            "a0 = −0.1, −0.4, −0.7, −1; all five start from the same w_i (seed %2), the four PLM "
            "runs also from the same m_i and w_sig.\n"
            "Measured: %3.\n"
            "Thesis (Fig. 26, §5.4): learning has finished when no line changes any more; with a "
            "shared initialisation the gait became stable at about the same iterations for both "
            "methods (SNM ≈ 4000-10000, PLM ≈ 4000-10000 with a0 = −0.4); the learning speed "
            "depends on the initialisation.")
            .arg(kIterations)
            .arg(m_seed)
            .arg(measured.join(QStringLiteral("; ")));
    return figure;
}

// Fig. 27: pulse peaks per cycle for both methods and every gait.
ThesisFigure ThesisFigures::figure27()
{
    ThesisFigure figure;
    figure.id = QStringLiteral("fig27");
    figure.title = QStringLiteral("Pulse peaks per cycle: both methods, every gait");
    figure.page = std::make_unique<FigurePage>(
        QStringLiteral("Fig. 27 — peak of each leg's pulse per cycle: SNM (left) and PLM (right), "
                       "transition, tripod, wave (top to bottom)"),
        QSize(1650, 1150));
    QStringList measured;
    for (int g = 0; g < 3; ++g)
        for (int side = 0; side < 2; ++side) {
            const Method method = side == 0 ? Method::Snm : Method::Plm;
            LearnRun &run = learnRun(method, g);
            auto *chart = new PulsePeakChart;
            chart->setSimulation(run.simulation.get());
            chart->refresh();
            chart->setSimulation(nullptr);
            chart->chart()->setTitle(
                QStringLiteral("%1, %2").arg(methodLabel(method), kGaits[g].name));
            figure.page->addPanel(chart, g, side, side == 0 ? letter(g) : QString());
            measured << QStringLiteral("%1 %2: settled by iteration %3, minimum amplitude %4%5")
                            .arg(methodLabel(method), kGaits[g].name)
                            .arg(std::lround(peaksSettled(*run.simulation)))
                            .arg(num(run.gait.minimumAmplitude()))
                            .arg(run.gait.correct    ? QStringLiteral(", correct")
                                 : run.gait.mirrored ? QStringLiteral(", mirrored")
                                                     : QStringLiteral(", not correct"));
        }
    figure.caption =
        QStringLiteral(
            "Plotted: the window's pulse-peak chart for both methods (seed %1) and every gait over "
            "%2 iterations: the highest output pulse of each leg (leg colours) per CPG cycle.\n"
            "Measured (settled: every peak within 0.05 of its final value from then on): %3.\n"
            "Thesis (Fig. 27, §5.4): SNM transition relatively stable around iteration 4000, wave "
            "around 10000; SNM peaks stay below 1 for transition and wave while PLM peaks approach "
            "1; the result depends on the random initialisation.")
            .arg(m_seed)
            .arg(kIterations)
            .arg(measured.join(QStringLiteral("; ")));
    return figure;
}

bool ThesisFigures::generate(const QString &directory, const QStringList &wanted,
                             const Progress &progress, QString *error)
{
    const auto fail = [error](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    if (!QDir().mkpath(directory))
        return fail(QStringLiteral("cannot create the folder %1").arg(directory));
    const QDir dir(directory);
    const QStringList list = wanted.isEmpty() ? ids() : wanted;
    struct Entry
    {
        QString id, title, caption;
    };
    std::vector<Entry> written;
    int done = 0;
    for (const QString &id : list) {
        if (progress && !progress(done, int(list.size()), id))
            return fail(QStringLiteral("cancelled"));
        QString reason;
        if (id == QLatin1String("table06")) {
            const auto rows = ThesisTable::measure();
            if (!AtomicFile::save(dir.filePath(QStringLiteral("table06.csv")),
                                  ThesisTable::csv(rows).toUtf8(), &reason) ||
                !AtomicFile::save(dir.filePath(QStringLiteral("table06.md")),
                                  ThesisTable::markdown(rows).toUtf8(), &reason))
                return fail(reason);
            written.push_back(
                {id, QStringLiteral("Table 6 — computational time"), ThesisTable::markdown(rows)});
        } else {
            ThesisFigure figure = build(id);
            if (!figure.page)
                return fail(QStringLiteral("unknown figure %1").arg(id));
            figure.page->prepare();
            const QString caption = QStringLiteral("Figure %1 — %2\nMirrors: Fig. %1 of %3.\n%4\n")
                                        .arg(id.right(2).toInt())
                                        .arg(figure.title, citation(), figure.caption);
            if (!ViewExporter::savePng(figure.page.get(), dir.filePath(id + ".png"), 1.0,
                                       &reason) ||
                !ViewExporter::saveSvg(figure.page.get(), dir.filePath(id + ".svg"), &reason) ||
                !AtomicFile::save(dir.filePath(id + ".txt"), caption.toUtf8(), &reason))
                return fail(reason);
            written.push_back({id, figure.title, caption});
        }
        ++done;
    }
    // The index: every item written, with its caption.
    QString html =
        QStringLiteral("<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
                       "<title>GaitLab: the thesis figures</title><style>body{font-family:sans-"
                       "serif;max-width:1200px;margin:auto}img{max-width:100%%;border:1px solid "
                       "#ccc}pre{white-space:pre-wrap}</style></head><body>\n<h1>The results "
                       "figures of the thesis, regenerated by GaitLab</h1>\n<p>%1. Seed %2; "
                       "regenerate with <code>gaitlab --figures DIR --seed %2</code>.</p>\n")
            .arg(citation().toHtmlEscaped())
            .arg(m_seed);
    QString markdown = QStringLiteral("# The results figures of the thesis, regenerated by "
                                      "GaitLab\n\n%1. Seed %2; regenerate with `gaitlab --figures "
                                      "DIR --seed %2`.\n\n")
                           .arg(citation())
                           .arg(m_seed);
    for (const Entry &entry : written) {
        if (entry.id == QLatin1String("table06")) {
            html += QStringLiteral("<h2>%1</h2>\n<p><a href=\"table06.md\">table06.md</a>, <a "
                                   "href=\"table06.csv\">table06.csv</a></p>\n<pre>%2</pre>\n")
                        .arg(entry.title.toHtmlEscaped(), entry.caption.toHtmlEscaped());
            markdown += QStringLiteral("## %1\n\n[table06.md](table06.md), "
                                       "[table06.csv](table06.csv)\n\n")
                            .arg(entry.title);
            continue;
        }
        html += QStringLiteral("<h2 id=\"%1\">%2</h2>\n<p><a href=\"%1.svg\"><img src=\"%1.png\" "
                               "alt=\"%2\"></a></p>\n<pre>%3</pre>\n")
                    .arg(entry.id, entry.title.toHtmlEscaped(), entry.caption.toHtmlEscaped());
        markdown +=
            QStringLiteral("## %1\n\n![%1](%2.png)\n\n[SVG](%2.svg) · "
                           "[caption](%2.txt)\n\n%3\n")
                .arg(entry.title, entry.id,
                     QString(entry.caption).replace(QLatin1Char('\n'), QStringLiteral("\n\n")));
    }
    html += QStringLiteral("</body></html>\n");
    QString reason;
    if (!AtomicFile::save(dir.filePath(QStringLiteral("index.html")), html.toUtf8(), &reason) ||
        !AtomicFile::save(dir.filePath(QStringLiteral("README.md")), markdown.toUtf8(), &reason))
        return fail(reason);
    if (progress)
        progress(done, int(list.size()), QStringLiteral("index"));
    return true;
}

int ThesisFigures::runCommandLine(const QString &directory, const QString &only, std::uint64_t seed)
{
    QStringList wanted;
    for (const QString &part : only.split(QLatin1Char(','), Qt::SkipEmptyParts)) {
        QString id = part.trimmed().toLower();
        if (!id.startsWith(QLatin1String("fig")) && !id.startsWith(QLatin1String("table")))
            id = QStringLiteral("fig") + id;
        if (id.size() == 4)
            id.insert(3, QLatin1Char('0'));
        if (!ids().contains(id)) {
            std::fprintf(stderr, "error: --only %s is not one of %s\n", qPrintable(part),
                         qPrintable(ids().join(QLatin1Char(','))));
            return 2;
        }
        if (!wanted.contains(id))
            wanted << id;
    }
    if (directory.isEmpty()) {
        std::fprintf(stderr, "error: --figures needs a folder\n");
        return 2;
    }
    const auto start = std::chrono::steady_clock::now();
    auto last = start;
    ThesisFigures figures(seed);
    QString error;
    const bool ok = figures.generate(
        directory, wanted,
        [&](int done, int total, const QString &step) {
            const auto now = std::chrono::steady_clock::now();
            if (done > 0)
                std::fprintf(stderr, " %.2f s\n",
                             std::chrono::duration<double>(now - last).count());
            last = now;
            if (done < total)
                std::fprintf(stderr, "figures: %d/%d %s", done + 1, total, qPrintable(step));
            return true;
        },
        &error);
    if (!ok) {
        std::fprintf(stderr, "\nerror: %s\n", qPrintable(error));
        return 2;
    }
    std::fprintf(stderr, "figures: wrote %s in %.1f s\n",
                 qPrintable(QDir(directory).filePath(QStringLiteral("index.html"))),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return 0;
}

void ThesisFigures::preferOffscreen(int argc, char **argv)
{
    bool headless = false;
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        headless = headless || arg == "--figures" || arg.startsWith("--figures=") ||
                   arg == "--screenshot" || arg.startsWith("--screenshot=") || arg == "--only" ||
                   arg.startsWith("--only=");
    }
    if (headless && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
        qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
}
