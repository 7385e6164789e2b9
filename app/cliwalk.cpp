// gaitlab-cli walk (SPEC §11): learn, then walk the Box2D hexapod S seconds of robot time.

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>

#include "clicommands.h"
#include "cliprogress.h"
#include "csvtrace.h"
#include "hexapodwalk.h"
#include "learner.h"

using namespace gaitlab;

namespace {

QString traceHeader(int legCount)
{
    QString header = QStringLiteral("iteration,time,x,y,heading,vx,vy,omega,margin,stable");
    for (int leg = 1; leg <= legCount; ++leg)
        header += QStringLiteral(",foot%1_x,foot%1_y,foot%1_stance").arg(leg);
    return header;
}

QString traceRow(const HexapodWorld &world)
{
    const auto number = [](double value) { return QString::number(value, 'g', 17); };
    const Point2 p = world.trunkPosition();
    const Point2 v = world.trunkVelocity();
    QStringList row{QString::number(world.iteration()),
                    number(world.time()),
                    number(p.x),
                    number(p.y),
                    number(world.trunkHeading()),
                    number(v.x),
                    number(v.y),
                    number(world.trunkAngularVelocity()),
                    number(world.stabilityMargin()),
                    world.staticallyStable() ? QStringLiteral("1") : QStringLiteral("0")};
    for (int leg = 0; leg < world.legCount(); ++leg) {
        const Point2 foot = world.footPosition(leg);
        row << number(foot.x) << number(foot.y)
            << (world.inStance(leg) ? QStringLiteral("1") : QStringLiteral("0"));
    }
    return row.join(',');
}

QJsonObject walkReport(const CliArguments &args, const Learner &learner, const HexapodWalk &walk,
                       const FailureState &failure)
{
    const HexapodReport &r = walk.report();
    const HexapodConfig &config = walk.world().config();
    QJsonArray steps, stance, disabled, neverDown;
    for (int leg = 0; leg < walk.world().legCount(); ++leg) {
        steps.append(static_cast<qint64>(r.steps[leg]));
        stance.append(r.stanceFraction[leg]);
        if (config.disabled[leg])
            disabled.append(leg + 1);
        if (r.iterations > 0 && r.stanceFraction[leg] == 0.0)
            neverDown.append(leg + 1);
    }
    QJsonObject report{{"method", methodName(args.method)},
                       {"dphi", args.dphi},
                       {"seed", seedJson(args.seed)},
                       {"iterations", static_cast<qint64>(args.iterations)},
                       {"gait", args.idealPhases ? "ideal" : "learned"},
                       {"period", learner.learnedPeriod()},
                       {"step_length", config.stepLength},
                       {"seconds", r.time},
                       {"walk_iterations", static_cast<qint64>(r.iterations)},
                       {"distance", r.distance},
                       {"forward_distance", r.forwardDistance},
                       {"path_length", r.pathLength},
                       {"speed", r.speed},
                       {"heading_drift_deg", r.headingDriftDeg},
                       {"travel_direction_deg", r.travelDirectionDeg},
                       {"min_stability_margin", r.minStabilityMargin},
                       {"unstable_fraction", r.unstableFraction},
                       {"max_legs_in_swing", r.maxSwinging},
                       {"steps", steps},
                       {"stance_fraction", stance},
                       {"disabled_legs", disabled},
                       {"legs_never_down", neverDown}};
    addBodyJson(report, args, learner, failure);
    const GaitMeasurement gait = learner.measureGait();
    report["gait_error"] = gait.gaitError;
    report["correct"] = gait.correct;
    if (const auto &divergence = learner.divergence())
        report["diverged"] = divergenceJson(*divergence);
    return report;
}

} // namespace

int runWalk(const CliArguments &args, QTextStream &out, QTextStream &err)
{
    HexapodConfig config = HexapodConfig::forLegs(args.legs);
    if (args.stepLength != 0.0)
        config.stepLength = args.stepLength;
    for (const QString &text : args.disabledLegs) {
        bool ok = false;
        const int leg = text.toInt(&ok);
        if (!ok || leg < 1 || leg > args.legs.count()) {
            err << "error: --disable-leg '" << text << "' must be a leg number 1-"
                << args.legs.count() << "\n";
            return CliBadArguments;
        }
        config.disabled[leg - 1] = true;
    }
    if (const auto error = HexapodWorld::validate(config)) {
        err << "error: " << QString::fromStdString(*error) << "\n";
        return CliBadArguments;
    }
    const double dt = args.settings.dt;
    const double walkIterations = std::round(args.seconds / dt);
    if (!std::isfinite(walkIterations) || walkIterations < 0.0 || walkIterations > 1e9) {
        err << "error: --seconds " << args.seconds << " at dt " << dt
            << " is more than 1e9 iterations\n";
        return CliBadArguments;
    }

    Learner learner(args.method, args.settings, args.legs, gaitOf(args), args.seed);
    FailureState failure;
    // Legs that fail while learning are lifted from the start of the walk, the feet already
    // where the adaptation put them.
    const auto total = static_cast<std::int64_t>(walkIterations);
    // Learning and walking both count: a long walk (--seconds 1e6) says how far it is.
    CliProgress progress(err, args.iterations + total);
    while (learner.iteration() < args.iterations && !learner.divergence()) {
        const std::int64_t until =
            learner.iteration() +
            std::min<std::int64_t>(10000, args.iterations - learner.iteration());
        stepWithFailure(learner, config, args, until, failure, err);
        progress.update(learner.iteration());
    }
    HexapodWalk walk(config, args.idealPhases);
    CsvTrace trace(args.tracePath);
    if (!trace.open(traceHeader(walk.world().legCount()), err))
        return CliBadArguments;
    trace.write(traceRow(walk.world()));

    std::int64_t walked = 0;
    for (; walked < total && !learner.divergence(); ++walked) {
        // A leg that fails during the walk lifts at once; its neighbours move over on their
        // next swing.
        if (!failure.applied && args.failedLegs.any() && learner.iteration() >= args.failAt) {
            HexapodConfig adapted = walk.world().config();
            stepWithFailure(learner, adapted, args, learner.iteration(), failure, err);
            for (int leg = 0; leg < walk.world().legCount(); ++leg) {
                if (adapted.disabled[leg])
                    walk.world().setLegEnabled(leg, false);
                walk.world().setFootShift(leg, adapted.footShift[leg]);
            }
        }
        if (!walk.step(learner))
            break;
        if (walked % 1024 == 0)
            progress.update(args.iterations + walked);
        if (trace.enabled() && walk.world().iteration() % args.every == 0 &&
            !trace.write(traceRow(walk.world())))
            break; // commit() reports why
    }
    progress.update(args.iterations + walked);
    if (!trace.commit(err))
        return CliCannotWrite;
    out << QJsonDocument(walkReport(args, learner, walk, failure)).toJson(QJsonDocument::Indented);
    if (const auto &divergence = learner.divergence()) {
        err << "error: " << QString::fromStdString(divergence->quantity)
            << " became non-finite at iteration " << divergence->iteration
            << "; the walk stopped there (try a smaller dt)\n";
        return CliDiverged;
    }
    return CliOk;
}
