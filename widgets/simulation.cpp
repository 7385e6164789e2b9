#include "simulation.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>

#include <QRegularExpression>

using namespace gaitlab;

namespace {

constexpr std::uint64_t kDefaultSeed = 1;

// The settings most likely to blame when a quantity stops being finite.
QString divergenceAdvice(const std::string &quantity, const Settings &s)
{
    const QString dt = QStringLiteral("dt (now %1)").arg(s.dt);
    if (quantity == "m_i")
        return QStringLiteral("lower %1 or mu (now %2)").arg(dt).arg(s.mu);
    if (quantity == "w_i" || quantity == "eps_i")
        return QStringLiteral("lower %1, eta0 (now %2) or rho (now %3)")
            .arg(dt)
            .arg(s.eta0)
            .arg(s.rho);
    if (quantity == "w_sig" || quantity == "eps_sig")
        return QStringLiteral("lower %1 or eta0 (now %2)").arg(dt).arg(s.eta0);
    if (quantity == "p" || quantity == "a" || quantity == "s" || quantity == "phase learner")
        return QStringLiteral("lower %1 or kappa (now %2)").arg(dt).arg(s.kappa);
    return QStringLiteral("lower %1, or raise tau (now %2) and gamma (now %3)")
        .arg(dt)
        .arg(s.tau)
        .arg(s.gamma);
}

} // namespace

void Simulation::bindView(QWidget *view, Simulation *previous, Simulation *next,
                          const std::function<void()> &redraw, int minIntervalMs)
{
    if (previous)
        disconnect(previous, nullptr, view, nullptr);
    if (next) {
        auto since = std::make_shared<QElapsedTimer>();
        connect(next, &Simulation::stateAdvanced, view, [view, redraw, next, since, minIntervalMs] {
            if (!view->isVisible())
                return;
            if (minIntervalMs > 0 && next->isRunning() && since->isValid() &&
                since->elapsed() < minIntervalMs)
                return;
            since->start();
            redraw();
        });
        connect(next, &Simulation::runningChanged, view, [view, redraw](bool running) {
            if (!running && view->isVisible())
                redraw();
        });
        connect(next, &Simulation::configurationChanged, view, redraw);
    }
    redraw();
}

Simulation::Simulation(QObject *parent)
    : QObject(parent),
      m_learner(std::make_unique<Learner>(Method::Plm, Settings{}, 2.0 * kPi / 3.0, kDefaultSeed))
{
    m_timer.setInterval(kFrameIntervalMs);
    m_timer.setTimerType(Qt::PreciseTimer);
    connect(&m_timer, &QTimer::timeout, this, &Simulation::frame);
    m_wasStance.fill(true);
    record();
}

Simulation::~Simulation() = default;

QString Simulation::setDphi(double dphi)
{
    if (const auto error = validateDphi(dphi))
        return QString::fromStdString(*error);
    m_requestedGait.dphi = dphi;
    if (m_learner->failedLegs().any() && m_adapt) {
        emit dphiChanged(dphi); // kept for when the legs are back; the adapted gait runs
        return {};
    }
    if (const auto error = m_learner->setDphi(dphi))
        return QString::fromStdString(*error);
    m_gaitIteration = -1;
    emit dphiChanged(dphi);
    emit configurationChanged();
    return {};
}

QString Simulation::setSettings(const Settings &settings)
{
    if (const auto error = m_learner->setSettings(settings))
        return QString::fromStdString(*error);
    m_gaitIteration = -1;
    emit settingsChanged();
    emit configurationChanged();
    return {};
}

QString Simulation::setParameter(const ParameterInfo &info, double value)
{
    Settings settings = m_learner->settings();
    settings.*info.field = value;
    return setSettings(settings);
}

void Simulation::setMethod(Method method)
{
    if (method == m_learner->method())
        return;
    const LegMask failed = m_learner->failedLegs();
    m_learner = std::make_unique<Learner>(method, m_learner->settings(), m_learner->legs(),
                                          m_learner->gait(), m_learner->seed());
    m_learner->setFailedLegs(failed);
    stateReplaced();
    emit methodChanged(method);
    emit configurationChanged();
}

QString Simulation::configure(Method method, double dphi, std::uint64_t seed,
                              const Settings &settings, const std::optional<LearnerState> &state)
{
    const LegMask failed = state ? state->failed : LegMask();
    return configure(method, legs(), {dphi, m_requestedGait.theta}, seed, settings, state, failed,
                     m_adapt);
}

QString Simulation::configure(Method method, const LegLayout &legs, const GaitSpec &gait,
                              std::uint64_t seed, const Settings &settings,
                              const std::optional<LearnerState> &state, const LegMask &failed,
                              bool adapt)
{
    if (const auto error = validate(settings))
        return QString::fromStdString(*error);
    if (const auto error = validateDphi(gait.dphi))
        return QString::fromStdString(*error);
    if (const auto error = validateTheta(gait.theta))
        return QString::fromStdString(*error);
    if (state && !LegLayout::validLegCount(state->legCount))
        return QStringLiteral("the state has %1 legs; a body has 4, 6 or 8").arg(state->legCount);
    const LegLayout body = state ? LegLayout::symmetric(state->legCount / 2) : legs;
    if ((failed & ~body.all()).any() || (failed.any() && failed == body.all()))
        return QStringLiteral("the failed legs do not fit the %1")
            .arg(QString::fromStdString(body.bodyName()));
    if (state && state->failed != failed)
        return QStringLiteral("the state's failed legs are not the session's");
    auto learner = std::make_unique<Learner>(method, settings, body, gait, seed);
    if (state) {
        if (const auto error = learner->restore(*state))
            return QString::fromStdString(*error);
    } else if (const auto error = learner->setFailedLegs(failed)) {
        return QString::fromStdString(*error);
    }
    const bool methodChange = method != m_learner->method();
    m_learner = std::move(learner);
    m_requestedGait = gait;
    m_adapt = adapt;
    m_legLoss.reset();
    HexapodConfig robot = HexapodConfig::forLegs(body);
    for (int leg = 0; leg < body.count(); ++leg)
        robot.disabled[leg] = failed[leg];
    m_walk.reset(robot);
    if (failed.any()) {
        m_legLoss = LegLoss{};
        applyLegs(); // the adapted gait and the feet for the legs that are left
    }
    stateReplaced();
    if (state)
        probePeriod();
    if (methodChange)
        emit methodChanged(method);
    emit dphiChanged(gait.dphi);
    emit settingsChanged();
    emit bodyChanged();
    emit configurationChanged();
    return {};
}

void Simulation::reset()
{
    reset(m_learner->seed());
}

void Simulation::reset(std::uint64_t seed)
{
    m_learner->reset(seed);
    m_kicks = 0;
    stateReplaced();
    emit configurationChanged();
}

void Simulation::stateReplaced()
{
    m_divergenceMessage.clear();
    m_divergedSettings.reset();
    m_probedPeriod = 0.0;
    m_gaitIteration = -1;
    clearHistories();
    record();
    emit wasReset();
    emit stateAdvanced();
}

void Simulation::setRunning(bool running)
{
    if (running && m_learner->divergence()) {
        const QString refusal = resumeAfterDivergence();
        if (!refusal.isEmpty()) {
            emit runRefused(refusal);
            running = false;
        }
    }
    if (running == m_running)
        return;
    m_running = running;
    m_due = 0.0;
    m_speedWindowSeconds = 0.0;
    m_speedWindowDone = 0;
    if (running) {
        m_clock.start();
        updateTimerInterval();
        m_timer.start();
        m_achievedSpeed = m_speed;
    } else {
        m_timer.stop();
        m_achievedSpeed = 0.0;
        if (m_redrawPending) {
            m_redrawPending = false;
            emit stateAdvanced();
        }
    }
    emit runningChanged(running);
}

void Simulation::setSpeed(double factor)
{
    if (std::isnan(factor))
        return; // clamp() would keep a NaN, and a NaN speed never runs a step
    factor = std::clamp(factor, kMinSpeed, kMaxSpeed);
    if (factor == m_speed)
        return;
    m_speed = factor;
    updateTimerInterval();
    emit speedChanged(factor);
}

void Simulation::updateTimerInterval()
{
    // One wake-up per due iteration below 0.6x (10 Hz at 0.1x), the display rate above.
    const double perIteration = 1000.0 / (m_speed * kIterationsPerSecond);
    m_timer.setInterval(std::clamp(int(perIteration), kFrameIntervalMs, 100));
}

std::int64_t Simulation::step(std::int64_t n)
{
    std::int64_t done = 0;
    for (; done < n; ++done)
        if (!advanceOne())
            break;
    checkDivergence();
    if (done > 0)
        emit stateAdvanced();
    return done;
}

void Simulation::frame()
{
    // Iterations due since the last frame at the chosen speed; a long stall (a modal dialog,
    // a suspended laptop) does not build up a backlog.
    const double elapsed = std::min(m_clock.restart() / 1000.0, 0.25);
    m_due += elapsed * m_speed * kIterationsPerSecond;
    const auto wanted = static_cast<std::int64_t>(m_due);
    m_due -= static_cast<double>(wanted);

    QElapsedTimer budget;
    budget.start();
    std::int64_t done = 0;
    constexpr std::int64_t chunk = 32;
    while (done < wanted && !m_learner->divergence()) {
        const std::int64_t n = std::min(chunk, wanted - done);
        std::int64_t k = 0;
        for (; k < n; ++k)
            if (!advanceOne())
                break;
        done += k;
        if (k < n || budget.elapsed() >= kFrameBudgetMs)
            break;
    }
    if (done < wanted)
        m_due = 0.0; // behind: drop the rest instead of spiralling
    // Over whole seconds: at 0.1× a frame does 0 or 1 iterations, so a per-frame rate
    // would flicker between 0× and 6×.
    m_speedWindowSeconds += elapsed;
    m_speedWindowDone += done;
    if (m_speedWindowSeconds >= 1.0) {
        m_achievedSpeed = m_speedWindowDone / (m_speedWindowSeconds * kIterationsPerSecond);
        m_speedWindowSeconds = 0.0;
        m_speedWindowDone = 0;
    }
    checkDivergence();
    if (done > 0)
        m_redrawPending = true;
    if (m_redrawPending && (!m_sinceRedraw.isValid() ||
                            m_sinceRedraw.elapsed() >= kRedrawIntervalMs - 2 || !m_running)) {
        m_redrawPending = false;
        m_sinceRedraw.start();
        emit stateAdvanced();
    }
}

bool Simulation::advanceOne()
{
    if (walksNow()) {
        if (!m_walk.step(*m_learner))
            return false;
        recordWalk();
    } else if (m_learner->step(1) == 0) {
        return false;
    }
    record();
    if (m_scheduledFailure.any() && m_learner->iteration() >= m_failAt)
        failScheduledLegs();
    return true;
}

void Simulation::recordWalk()
{
    const HexapodWorld &world = m_walk.world();
    const double now = world.time();
    for (int leg = 0; leg < legs().count(); ++leg) {
        const bool stance = world.inStance(leg);
        if (stance == m_wasStance[leg])
            continue;
        m_wasStance[leg] = stance;
        if (!stance)
            m_swings[leg].push(SwingInterval{now, -1.0});
        else if (!m_swings[leg].isEmpty() && m_swings[leg].back().end < 0.0)
            m_swings[leg].back().end = now;
    }
    if (world.iteration() % kCentreTrailEvery == 0) {
        m_centreTrail.push(world.trunkPosition());
        m_centreTimes.push(now);
    }
}

void Simulation::setWalking(bool walking)
{
    if (walking == m_walking)
        return;
    m_walking = walking;
    emit walkingChanged(walking);
}

void Simulation::resetWalk()
{
    m_walk.reset();
    if (m_legLoss) { // the robot's totals start again, and so does "since the loss"
        m_legLoss->timeAtLoss = 0.0;
        m_legLoss->unstableTimeAtLoss = 0.0;
        m_legLoss->headingAtLoss = 0.0;
    }
    for (auto &swings : m_swings)
        swings.clear();
    m_wasStance.fill(true);
    m_centreTrail.clear();
    m_centreTimes.clear();
    emit stateAdvanced();
}

void Simulation::record()
{
    const LearnerState &s = m_learner->state();
    m_trace.push(s);
    if (s.iteration % kTrailEvery == 0) {
        WeightSample sample;
        sample.w = s.w;
        sample.wSig = s.wSig;
        m_trails.push(sample);
    }
    m_slow.offer(SlowSample{s.time, s.a, m_learner->cpgPeriod()});
    for (int leg = 0; leg < legs().count(); ++leg)
        m_cyclePeaks[leg] = std::max(m_cyclePeaks[leg], s.pulses[leg]);
    const double signal = s.y[0] - s.y[1];
    if (m_previousCrossingSignal < 0.0 && signal >= 0.0) {
        m_peaks.offer(PeakSample{s.time, m_cyclePeaks});
        m_cyclePeaks.fill(0.0);
    }
    m_previousCrossingSignal = signal;
}

void Simulation::clearHistories()
{
    m_walk.reset();
    for (auto &swings : m_swings)
        swings.clear();
    m_wasStance.fill(true);
    m_centreTrail.clear();
    m_centreTimes.clear();
    m_trace.clear();
    m_trails.clear();
    m_slow.clear();
    m_peaks.clear();
    m_cyclePeaks.fill(0.0);
    m_previousCrossingSignal = 0.0;
}

void Simulation::checkDivergence()
{
    const auto &divergence = m_learner->divergence();
    if (!divergence || !m_divergenceMessage.isEmpty())
        return;
    m_divergenceMessage =
        QStringLiteral("%1 became non-finite at iteration %2; the run is paused at the last "
                       "finite state. To continue, %3 and press Play (it resumes from the "
                       "last finite state), or reset.")
            .arg(describeQuantity(QString::fromStdString(divergence->quantity)))
            .arg(divergence->iteration)
            .arg(divergenceAdvice(divergence->quantity, m_learner->settings()));
    m_divergedSettings = m_learner->settings();
    setRunning(false);
    emit diverged(m_divergenceMessage);
}

void Simulation::perturbCpg()
{
    std::mt19937_64 random(m_learner->seed() * 0x9e3779b97f4a7c15ULL + ++m_kicks);
    std::normal_distribution<double> normal;
    Vec4 kick{};
    double norm = 0.0;
    for (double &k : kick) {
        k = normal(random);
        norm += k * k;
    }
    norm = std::sqrt(norm);
    for (double &k : kick)
        k *= 0.3 / (norm > 0.0 ? norm : 1.0);
    m_learner->perturbCpg(kick);
    m_gaitIteration = -1;
    record();
    emit stateAdvanced();
}

const GaitMeasurement &Simulation::gait() const
{
    if (m_gaitIteration != m_learner->iteration()) {
        m_gait = m_learner->measureGait();
        m_gaitIteration = m_learner->iteration();
    }
    return m_gait;
}

QString Simulation::setBody(const LegLayout &legs)
{
    if (legs == this->legs())
        return {};
    auto learner = std::make_unique<Learner>(m_learner->method(), m_learner->settings(), legs,
                                             m_requestedGait, m_learner->seed());
    m_learner = std::move(learner);
    m_legLoss.reset();
    m_walk.reset(HexapodConfig::forLegs(legs));
    stateReplaced();
    emit bodyChanged();
    emit configurationChanged();
    return {};
}

QString Simulation::setGait(const GaitSpec &gait)
{
    if (const auto error = validateDphi(gait.dphi))
        return QString::fromStdString(*error);
    if (const auto error = validateTheta(gait.theta))
        return QString::fromStdString(*error);
    m_requestedGait = gait;
    if (!(m_learner->failedLegs().any() && m_adapt))
        m_learner->setGait(gait);
    m_gaitIteration = -1;
    emit dphiChanged(gait.dphi);
    emit bodyChanged();
    emit configurationChanged();
    return {};
}

QString Simulation::setLegFailed(int leg, bool failed)
{
    if (leg < 0 || leg >= legs().count())
        return QStringLiteral("leg %1 is not a leg of the %2")
            .arg(leg + 1)
            .arg(QString::fromStdString(legs().bodyName()));
    LegMask mask = m_learner->failedLegs();
    if (mask[leg] == failed)
        return {};
    mask[leg] = failed;
    if (mask == legs().all())
        return QStringLiteral("at least one leg must keep working");
    LegLoss loss;
    const HexapodReport &report = m_walk.report();
    loss.unstableBefore = report.unstableFraction;
    loss.headingAtLoss = m_walk.world().trunkHeading();
    loss.timeAtLoss = report.time;
    loss.unstableTimeAtLoss = report.unstableTime;
    if (const auto error = m_learner->setFailedLegs(mask))
        return QString::fromStdString(*error);
    m_walk.world().setLegEnabled(leg, !failed);
    m_legLoss = loss;
    applyLegs();
    return {};
}

void Simulation::setAdapting(bool adapt)
{
    if (adapt == m_adapt)
        return;
    m_adapt = adapt;
    applyLegs();
}

void Simulation::applyLegs()
{
    const LegMask failed = m_learner->failedLegs();
    HexapodConfig robot = m_walk.world().config();
    std::optional<GaitChoice> choice;
    if (failed.any() && m_adapt) {
        choice = chooseStableGait(robot, failed, m_requestedGait);
        m_learner->setGait(choice->gait);
    } else {
        m_learner->setGait(m_requestedGait);
    }
    for (int leg = 0; leg < legs().count(); ++leg)
        m_walk.world().setFootShift(leg, choice ? choice->footShift[leg] : 0.0);
    if (m_legLoss)
        m_legLoss->choice = choice;
    m_gaitIteration = -1;
    emit bodyChanged();
    emit configurationChanged();
}

double Simulation::unstableSinceLoss() const
{
    if (!m_legLoss)
        return m_walk.report().unstableFraction;
    const HexapodReport &report = m_walk.report();
    const double span = report.time - m_legLoss->timeAtLoss;
    return span > 0.0 ? (report.unstableTime - m_legLoss->unstableTimeAtLoss) / span : 0.0;
}

void Simulation::scheduleLegFailure(const LegMask &legs, std::int64_t iteration)
{
    m_scheduledFailure = legs;
    m_failAt = iteration;
    if (iteration <= m_learner->iteration())
        failScheduledLegs();
}

void Simulation::failScheduledLegs()
{
    const LegMask legs = m_scheduledFailure;
    m_scheduledFailure.reset();
    for (int leg = 0; leg < this->legs().count(); ++leg)
        if (legs[std::size_t(leg)])
            setLegFailed(leg, true);
}

double Simulation::headingChangeSinceLoss() const
{
    return m_legLoss ? m_walk.world().trunkHeading() - m_legLoss->headingAtLoss : 0.0;
}

QString Simulation::formatSpeed(double factor)
{
    if (!std::isfinite(factor))
        return QStringLiteral("–");
    if (factor < 10.0)
        return QStringLiteral("%1×").arg(
            QString::number(factor, 'f', 1).remove(QRegularExpression(QStringLiteral("\\.0$"))));
    return QStringLiteral("%1×").arg(std::llround(factor));
}

double Simulation::cpgPeriod() const
{
    const double measured = m_learner->cpgPeriod();
    return measured > 0.0 ? measured : m_probedPeriod;
}

double Simulation::learnedPeriod() const
{
    const LearnerState &s = m_learner->state();
    if (method() == Method::Plm && s.started && s.a < 0.0)
        return -1.0 / s.a;
    return cpgPeriod();
}

double Simulation::recentWalkingSpeed() const
{
    if (m_centreTimes.size() < 2)
        return 0.0;
    const double period = cpgPeriod();
    const double window = period > 0.0 ? 2.0 * period : 4.0;
    const double now = m_centreTimes.back();
    std::size_t first = m_centreTimes.size() - 1;
    while (first > 0 && now - m_centreTimes.at(first - 1) <= window)
        --first;
    const double span = now - m_centreTimes.at(first);
    if (span <= 0.0)
        return 0.0;
    const Point2 a = m_centreTrail.at(first), b = m_centreTrail.back();
    return std::hypot(b.x - a.x, b.y - a.y) / span;
}

void Simulation::probePeriod()
{
    // A copy run ahead until its period detector has two cycles (at most 40 time units).
    m_probedPeriod = 0.0;
    if (m_learner->cpgPeriod() > 0.0 || m_learner->divergence())
        return;
    try {
        Learner probe(m_learner->method(), m_learner->settings(), m_learner->legs(),
                      m_learner->gait(), m_learner->seed());
        if (probe.restore(m_learner->state()))
            return;
        const auto limit = std::int64_t(40.0 / m_learner->settings().dt) + 1;
        for (std::int64_t i = 0; i < limit && probe.cpgPeriod() <= 0.0; i += 16)
            if (probe.step(16) < 16)
                break;
        m_probedPeriod = probe.cpgPeriod();
    } catch (const std::exception &) {
        m_probedPeriod = 0.0;
    }
}

QString Simulation::resumeAfterDivergence()
{
    if (!m_learner->divergence())
        return {};
    const Settings now = m_learner->settings();
    bool changed = !m_divergedSettings;
    for (const ParameterInfo &info : parameterTable())
        if (m_divergedSettings && now.*info.field != (*m_divergedSettings).*info.field)
            changed = true;
    if (!changed)
        return QStringLiteral("The run diverged with these settings and would diverge again: "
                              "%1 first, or reset.")
            .arg(divergenceAdvice(m_learner->divergence()->quantity, now));
    // The last finite state may already hold values the new settings cannot bring back
    // (|y| near 1e300 after dt = 0.5): resume from the newest state of the trace that the
    // new settings carry on for 200 iterations without diverging.
    const auto resumable = [this, &now](const LearnerState &state) -> std::unique_ptr<Learner> {
        try {
            auto probe = std::make_unique<Learner>(m_learner->method(), now, m_learner->legs(),
                                                   m_learner->gait(), m_learner->seed());
            if (probe->restore(state) || probe->step(200) != 200 || probe->divergence())
                return nullptr;
            auto learner = std::make_unique<Learner>(m_learner->method(), now, m_learner->legs(),
                                                     m_learner->gait(), m_learner->seed());
            return learner->restore(state) ? nullptr : std::move(learner);
        } catch (const std::exception &) {
            return nullptr;
        }
    };
    std::unique_ptr<Learner> learner = resumable(m_learner->state());
    std::int64_t from = m_learner->iteration();
    for (std::size_t back = 1; !learner && back <= 64 && back * 64 <= m_trace.size(); ++back) {
        const LearnerState &state = m_trace.at(m_trace.size() - back * 64);
        learner = resumable(state);
        from = state.iteration;
    }
    if (!learner)
        return QStringLiteral("No state of the last %1 iterations can continue with these "
                              "settings (the values had run away); reset to continue.")
            .arg(m_trace.size());
    const double period = cpgPeriod();
    const bool rewound = from != m_learner->iteration();
    m_learner = std::move(learner);
    m_divergenceMessage.clear();
    m_divergedSettings.reset();
    m_gaitIteration = -1;
    if (rewound) {
        // The histories after the resumed state showed the run-away: they go.
        clearHistories();
        record();
    }
    m_probedPeriod = period;
    emit wasReset();
    emit configurationChanged();
    emit resumed(
        rewound ? QStringLiteral("Resumed from iteration %1, the last state the new "
                                 "settings can continue.")
                      .arg(from)
                : QStringLiteral("Resumed from the last finite state, iteration %1.").arg(from));
    return {};
}

QString Simulation::describeQuantity(const QString &quantity)
{
    // Quantities of the state whose names are also hyperparameters (Settings keys).
    for (const ParameterInfo &info : parameterTable())
        if (quantity == QString::fromUtf8(info.key))
            return QStringLiteral("The state quantity %1 (the learner's value, not the "
                                  "hyperparameter %1)")
                .arg(quantity);
    return QStringLiteral("The state quantity %1").arg(quantity);
}
