#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>

#include <QElapsedTimer>
#include <QObject>
#include <QString>
#include <QTimer>
#include <QWidget>

#include "decimatedhistory.h"
#include "gaitadaptation.h"
#include "gaitreadout.h"
#include "hexapodwalk.h"
#include "learner.h"
#include "learnerstate.h"
#include "ringbuffer.h"
#include "settings.h"

// A sample of the slow quantities, kept for the whole run (decimated).
struct SlowSample
{
    double time = 0.0;
    double a = 0.0;
    double cpgPeriod = 0.0;
};

// The highest output pulse of each leg during one CPG cycle (thesis Figs. 26, 27).
struct PeakSample
{
    double time = 0.0;
    std::array<double, gaitlab::kMaxLegs> peaks{};
};

// The weights' recent positions, sampled every few iterations, for the short trails.
struct WeightSample
{
    std::array<gaitlab::Vec4, gaitlab::kMaxLegs> w{};
    gaitlab::Vec4 wSig{};
};

// One swing of one leg in robot seconds; end is negative while the foot is still in the air.
struct SwingInterval
{
    double start = 0.0;
    double end = -1.0;
};

// The model every view reads: one Learner at a fixed simulation step, a speed factor, and a
// time budget per frame so the window never freezes (MuJoCo's simulate). Histories are ring
// buffers of fixed capacity; stateAdvanced() is emitted at display rate, at most once a frame.
class Simulation : public QObject
{
    Q_OBJECT

public:
    static constexpr int kIterationsPerSecond = 100; // 1x real time (SPEC §8)

    // Moves a view from the simulation it showed to another (either may be null): redraw runs
    // after each frame the simulation advanced while the view is visible, so hidden views cost
    // nothing, and at once when the configuration changes.
    // A view of slow quantities (the whole run's a(t), the peaks per cycle) passes a
    // minimum interval: while running it redraws at most that often, and once when paused.
    static void bindView(QWidget *view, Simulation *previous, Simulation *next,
                         const std::function<void()> &redraw, int minIntervalMs = 0);
    static constexpr double kMinSpeed = 0.1;
    static constexpr double kMaxSpeed = 10000.0;
    static constexpr int kFrameIntervalMs = 16; // display rate, ~60 Hz
    // Views redraw at most this often while running (25 Hz), and only after a frame that
    // advanced; at low speeds the timer wakes only when an iteration is due.
    static constexpr int kRedrawIntervalMs = 40;
    static constexpr int kFrameBudgetMs = 12; // learning time per frame
    static constexpr std::size_t kTraceCapacity = 8192;
    static constexpr std::size_t kTrailCapacity = 120;
    static constexpr int kTrailEvery = 10;
    static constexpr std::size_t kSwingCapacity = 48;
    static constexpr std::size_t kCentreTrailCapacity = 600;
    static constexpr int kCentreTrailEvery = 5;
    // Box2D costs ~10 us per iteration: above this speed a running simulation learns only and
    // the robot stands (it would cross the screen in a blink anyway).
    static constexpr double kMaxWalkingSpeed = 100.0;

    explicit Simulation(QObject *parent = nullptr);
    ~Simulation() override;

    const gaitlab::Learner &learner() const { return *m_learner; }
    const gaitlab::LearnerState &state() const { return m_learner->state(); }
    gaitlab::Method method() const { return m_learner->method(); }
    double dphi() const { return m_learner->dphi(); }
    const gaitlab::LegLayout &legs() const { return m_learner->legs(); }
    const gaitlab::GaitSpec &gaitSpec() const { return m_learner->gait(); }
    std::uint64_t seed() const { return m_learner->seed(); }
    const gaitlab::Settings &settings() const { return m_learner->settings(); }
    std::int64_t iteration() const { return m_learner->iteration(); }

    // Re-targets the running learner; on refusal returns the reason and changes nothing.
    QString setDphi(double dphi);
    QString setSettings(const gaitlab::Settings &settings);
    QString setParameter(const gaitlab::ParameterInfo &info, double value);
    // A new method means a new learner: starts over from the seed.
    void setMethod(gaitlab::Method method);
    // The body and the gait (SPEC §12). A new body means a new learner and a new robot: it
    // starts over from the seed with no failed legs. A new gait re-targets the running learner;
    // with failed legs and adaptation on it is the gait asked for once the legs are back.
    QString setBody(const gaitlab::LegLayout &legs);
    QString setGait(const gaitlab::GaitSpec &gait);
    // The gait asked for; gaitSpec() is the one the learner follows (the adapted one while
    // legs are lost and adaptation is on).
    const gaitlab::GaitSpec &requestedGait() const { return m_requestedGait; }
    // Fails or restores a leg while everything runs: the learner drops it without a reset,
    // the robot lifts it, and with adaptation the gait generator re-targets the fastest
    // statically stable gait for the legs that are left (gaitadaptation.h).
    QString setLegFailed(int leg, bool failed);
    const gaitlab::LegMask &failedLegs() const { return m_learner->failedLegs(); }
    // Fails these legs when the learner reaches the iteration (at once if it has): the
    // window's --fail-leg/--fail-at.
    void scheduleLegFailure(const gaitlab::LegMask &legs, std::int64_t iteration);
    bool adapts() const { return m_adapt; }
    void setAdapting(bool adapt);
    // The last adaptation, with the robot's stability and heading when the legs changed.
    struct LegLoss
    {
        std::optional<gaitlab::GaitChoice> choice;
        double unstableBefore = 0.0; // share of robot time unstable up to the change
        double headingAtLoss = 0.0;  // trunk heading then, radians
        double timeAtLoss = 0.0;     // robot time then, seconds
        double unstableTimeAtLoss = 0.0;
    };
    const std::optional<LegLoss> &legLoss() const { return m_legLoss; }
    // Share of robot time unstable since the legs last changed, and the heading change.
    double unstableSinceLoss() const;
    double headingChangeSinceLoss() const;

    // Replaces everything at once (a session); refused input keeps the current state.
    QString configure(gaitlab::Method method, double dphi, std::uint64_t seed,
                      const gaitlab::Settings &settings,
                      const std::optional<gaitlab::LearnerState> &state);
    // The same with the body (taken from the state when there is one), the gait asked for,
    // the failed legs and whether the gait adapts to them (a session of format version 2).
    QString configure(gaitlab::Method method, const gaitlab::LegLayout &legs,
                      const gaitlab::GaitSpec &gait, std::uint64_t seed,
                      const gaitlab::Settings &settings,
                      const std::optional<gaitlab::LearnerState> &state,
                      const gaitlab::LegMask &failed, bool adapt);

    void reset();
    void reset(std::uint64_t seed);

    bool isRunning() const { return m_running; }
    void setRunning(bool running);
    void play() { setRunning(true); }
    void pause() { setRunning(false); }
    double speed() const { return m_speed; }
    void setSpeed(double factor);
    // The speed the last second reached, in units of real time (lower than speed() when the
    // frame budget is the limit); averaged over a second so that 0.1× does not flicker.
    double achievedSpeed() const { return m_achievedSpeed; }
    // "0.1×", "2.5×", "250×", "10000×": never an exponent.
    static QString formatSpeed(double factor);

    // The CPG period: measured on the running oscillator, or right after a session or a
    // resume, measured on a copy run ahead from the restored state (0 while unknown).
    double cpgPeriod() const;
    // PLM: -1/a once phase learning started; otherwise cpgPeriod().
    double learnedPeriod() const;

    // The robot's speed over the last two CPG cycles (or 4 s), in m/s; 0 until it walked.
    double recentWalkingSpeed() const;

    // A run stopped by a divergence resumes from its last finite state once a setting changed;
    // with the same settings it would diverge again, so this refuses and says why (empty:
    // resumed or nothing to resume).
    QString resumeAfterDivergence();
    // Which state quantity a divergence names, told apart from a hyperparameter of the same
    // name ("the state quantity eps_sig (the training pulse's vicinity), not the
    // hyperparameter eps_sig").
    static QString describeQuantity(const QString &quantity);

    // Steps n iterations now (single step, the screenshot mode, tests); returns those done.
    std::int64_t step(std::int64_t n = 1);
    // Kicks the CPG state off its limit cycle.
    void perturbCpg();

    // Histories, oldest first.
    const RingBuffer<gaitlab::LearnerState> &trace() const { return m_trace; }
    const RingBuffer<WeightSample> &trails() const { return m_trails; }
    const DecimatedHistory<SlowSample> &slowHistory() const { return m_slow; }
    const RingBuffer<SwingInterval> &swings(int leg) const { return m_swings[leg]; }
    const RingBuffer<gaitlab::Point2> &centreTrail() const { return m_centreTrail; }
    // One sample per CPG cycle (an upward crossing of u1 - u2), for the whole run.
    const DecimatedHistory<PeakSample> &peakHistory() const { return m_peaks; }

    // The hexapod walking with the learned pulses, stepped with every iteration.
    const gaitlab::HexapodWalk &walk() const { return m_walk; }
    const gaitlab::HexapodWorld &world() const { return m_walk.world(); }
    bool isWalking() const { return m_walking; }
    // Walking enabled and not suspended by the speed factor.
    bool walksNow() const { return m_walking && (!m_running || m_speed <= kMaxWalkingSpeed); }
    void setWalking(bool walking);
    // Puts the robot back at the origin; the learner carries on.
    void resetWalk();

    // The gait the weights produce now (SPEC §7), measured at most a few times a second.
    const gaitlab::GaitMeasurement &gait() const;

    const std::optional<gaitlab::Divergence> &divergence() const { return m_learner->divergence(); }
    QString divergenceMessage() const { return m_divergenceMessage; }

signals:
    void stateAdvanced();
    void configurationChanged();
    void dphiChanged(double dphi);
    void settingsChanged();
    void methodChanged(gaitlab::Method method);
    void runningChanged(bool running);
    void speedChanged(double factor);
    void wasReset();
    void walkingChanged(bool walking);
    void diverged(const QString &message);
    // The body, the gait or the failed legs changed.
    void bodyChanged();
    // Play was refused (a divergence not yet fixed), with the reason.
    void runRefused(const QString &reason);
    // A diverged run resumed, from which iteration.
    void resumed(const QString &message);

private:
    void frame();
    void updateTimerInterval();
    void record();
    void clearHistories();
    void checkDivergence();
    void stateReplaced();
    bool advanceOne();
    void recordWalk();
    // Re-targets the learner and the robot's feet for the failed legs (or back to the
    // requested gait when none is failed).
    void applyLegs();
    void failScheduledLegs();
    void probePeriod();

    std::unique_ptr<gaitlab::Learner> m_learner;
    RingBuffer<gaitlab::LearnerState> m_trace{kTraceCapacity};
    RingBuffer<WeightSample> m_trails{kTrailCapacity};
    DecimatedHistory<SlowSample> m_slow{2048};
    DecimatedHistory<PeakSample> m_peaks{2048};
    std::array<double, gaitlab::kMaxLegs> m_cyclePeaks{};
    double m_previousCrossingSignal = 0.0;
    gaitlab::HexapodWalk m_walk;
    std::array<RingBuffer<SwingInterval>, gaitlab::kMaxLegs> m_swings{
        RingBuffer<SwingInterval>(kSwingCapacity), RingBuffer<SwingInterval>(kSwingCapacity),
        RingBuffer<SwingInterval>(kSwingCapacity), RingBuffer<SwingInterval>(kSwingCapacity),
        RingBuffer<SwingInterval>(kSwingCapacity), RingBuffer<SwingInterval>(kSwingCapacity),
        RingBuffer<SwingInterval>(kSwingCapacity), RingBuffer<SwingInterval>(kSwingCapacity)};
    gaitlab::GaitSpec m_requestedGait;
    bool m_adapt = true;
    std::optional<LegLoss> m_legLoss;
    gaitlab::LegMask m_scheduledFailure;
    std::int64_t m_failAt = 0;
    std::array<bool, gaitlab::kMaxLegs> m_wasStance{};
    RingBuffer<gaitlab::Point2> m_centreTrail{kCentreTrailCapacity};
    RingBuffer<double> m_centreTimes{kCentreTrailCapacity};
    double m_probedPeriod = 0.0;
    std::optional<gaitlab::Settings> m_divergedSettings;
    double m_speedWindowSeconds = 0.0;
    std::int64_t m_speedWindowDone = 0;
    bool m_walking = true;
    mutable gaitlab::GaitMeasurement m_gait;
    mutable std::int64_t m_gaitIteration = -1;
    QString m_divergenceMessage;
    QTimer m_timer;
    QElapsedTimer m_clock;
    double m_speed = 1.0;
    double m_due = 0.0;
    double m_achievedSpeed = 0.0;
    bool m_running = false;
    bool m_redrawPending = false;
    QElapsedTimer m_sinceRedraw;
    std::uint64_t m_kicks = 0;
};
