#include "clicommands.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <chrono>
#include <limits>
#include <numeric>

#include "batchrunner.h"
#include "cliprogress.h"
#include "csvtrace.h"
#include "learner.h"
#include "statecsv.h"

using namespace gaitlab;

namespace {

QJsonObject learnReport(const CliArguments &args, const Learner &learner,
                        const FailureState &failure)
{
    const GaitMeasurement gait = learner.measureGait();
    const LearnerState &state = learner.state();
    QJsonObject report{{"method", methodName(args.method)},
                       {"dphi", args.dphi},
                       {"seed", seedJson(args.seed)},
                       {"iterations", static_cast<qint64>(learner.iteration())},
                       {"period", gait.period},
                       {"gait_error", gait.gaitError},
                       {"gait_error_mirrored", gait.mirroredError},
                       {"correct", gait.correct},
                       {"mirrored", gait.mirrored}};
    if (args.method == Method::Plm) {
        report["a"] = state.a;
        report["started"] = state.started;
    }
    QJsonArray legs;
    for (int leg = 0; leg < learner.legs().count(); ++leg) {
        QJsonObject row{{"leg", leg + 1},
                        {"phase", gait.phase[leg]},
                        {"target", gait.target[leg]},
                        {"amplitude", gait.amplitude[leg]}};
        if (args.method == Method::Plm)
            row["m"] = state.m[leg];
        if (gait.failed[leg])
            row["failed"] = true;
        legs.append(row);
    }
    report["legs"] = legs;
    addBodyJson(report, args, learner, failure);
    if (const auto &divergence = learner.divergence())
        report["diverged"] = divergenceJson(*divergence);
    return report;
}

} // namespace

void stepWithFailure(Learner &learner, HexapodConfig &robot, const CliArguments &args,
                     std::int64_t until, FailureState &failure, QTextStream &err)
{
    if (!failure.applied && args.failedLegs.any() && learner.iteration() < args.failAt)
        learner.step(std::min(until, args.failAt) - learner.iteration());
    if (!failure.applied && args.failedLegs.any() && learner.iteration() >= args.failAt &&
        !learner.divergence()) {
        failure.applied = true;
        failure.choice = failLegs(learner, robot, args.failedLegs, args.adapt);
        if (failure.choice) {
            const std::string choice = describeChoice(learner.legs(), *failure.choice);
            if (failure.choice->stable)
                err << "adapted: " << QString::fromStdString(choice) << "\n";
            else
                err << "warning: no statically stable gait exists for the legs that are left; "
                       "kept the best found: "
                    << QString::fromStdString(choice) << "\n";
            err.flush();
        }
    }
    if (learner.iteration() < until)
        learner.step(until - learner.iteration());
}

void addBodyJson(QJsonObject &report, const CliArguments &args, const Learner &learner,
                 const FailureState &failure)
{
    report["leg_count"] = learner.legs().count();
    report["theta"] = args.theta;
    const std::string name = gaitName(learner.legs(), gaitOf(args));
    if (!name.empty())
        report["gait_name"] = QString::fromStdString(name);
    QJsonArray failed;
    for (int leg = 0; leg < learner.legs().count(); ++leg)
        if (learner.failedLegs()[leg])
            failed.append(leg + 1);
    report["failed_legs"] = failed;
    if (args.failedLegs.any())
        report["fail_at"] = static_cast<qint64>(args.failAt);
    if (failure.choice) {
        const GaitChoice &choice = *failure.choice;
        QJsonArray shifts;
        for (int leg = 0; leg < learner.legs().count(); ++leg)
            shifts.append(choice.footShift[leg]);
        QJsonObject adapted{{"dphi", choice.gait.dphi},
                            {"theta", choice.gait.theta},
                            {"statically_stable", choice.stable},
                            {"nominal_margin", choice.margin},
                            {"relative_speed", choice.relativeSpeed},
                            {"foot_shift", shifts},
                            {"candidates", choice.candidates}};
        const std::string adaptedName = gaitName(learner.legs(), choice.gait);
        if (!adaptedName.empty())
            adapted["gait"] = QString::fromStdString(adaptedName);
        report["adapted"] = adapted;
        report["stable_gait_exists"] = choice.stable;
    }
}

QJsonValue seedJson(std::uint64_t seed)
{
    if (seed <= static_cast<std::uint64_t>(std::numeric_limits<qint64>::max()))
        return static_cast<qint64>(seed);
    return QString::number(seed);
}

QJsonObject divergenceJson(const Divergence &divergence)
{
    return QJsonObject{{"quantity", QString::fromStdString(divergence.quantity)},
                       {"iteration", static_cast<qint64>(divergence.iteration)}};
}

int runLearn(const CliArguments &args, QTextStream &out, QTextStream &err)
{
    Learner learner(args.method, args.settings, args.legs, gaitOf(args), args.seed);
    HexapodConfig robot = HexapodConfig::forLegs(args.legs);
    FailureState failure;
    CsvTrace trace(args.tracePath);
    if (!trace.open(QString::fromStdString(stateCsvHeader(args.legs.count())), err))
        return CliBadArguments;
    trace.write(QString::fromStdString(stateCsvRow(learner.state())));
    CliProgress progress(err, args.iterations);
    const std::int64_t chunk = args.tracePath.isEmpty() ? 10000 : args.every;
    std::int64_t traced = 0;
    while (learner.iteration() < args.iterations && !learner.divergence()) {
        const std::int64_t n = std::min(chunk, args.iterations - learner.iteration());
        stepWithFailure(learner, robot, args, learner.iteration() + n, failure, err);
        // Every K-th state, and the last one (also when a divergence stopped the run early).
        const bool last = learner.iteration() == args.iterations || learner.divergence();
        if (trace.enabled() && learner.iteration() != traced &&
            (learner.iteration() % args.every == 0 || last)) {
            traced = learner.iteration();
            if (!trace.write(QString::fromStdString(stateCsvRow(learner.state()))))
                break; // commit() reports why
        }
        progress.update(learner.iteration());
    }
    if (!trace.commit(err))
        return CliCannotWrite;
    // Legs that fail at the very end (or at 0 with no iterations) still fail.
    stepWithFailure(learner, robot, args, learner.iteration(), failure, err);
    out << QJsonDocument(learnReport(args, learner, failure)).toJson(QJsonDocument::Indented);
    if (const auto &divergence = learner.divergence()) {
        err << "error: " << QString::fromStdString(divergence->quantity)
            << " became non-finite at iteration " << divergence->iteration
            << "; the last finite state was kept (try a smaller dt)\n";
        return CliDiverged;
    }
    return CliOk;
}

int runBench(const CliArguments &args, QTextStream &out, QTextStream &err)
{
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(args.cpgs));
    std::iota(seeds.begin(), seeds.end(), args.seed);
    BatchRunner runner(args.method, args.settings, args.legs, gaitOf(args), seeds, args.threads);
    const auto start = std::chrono::steady_clock::now();
    runner.run(args.iterations);
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const double steps = static_cast<double>(args.cpgs) * static_cast<double>(args.iterations);
    const QJsonObject report{{"method", methodName(args.method)},
                             {"seconds", seconds},
                             {"ns_per_cpg_step", steps > 0 ? seconds * 1e9 / steps : 0.0},
                             {"cpgs", static_cast<qint64>(args.cpgs)},
                             {"leg_count", args.legs.count()},
                             {"iterations", static_cast<qint64>(args.iterations)},
                             {"threads", runner.threads()}};
    // A bench whose instances diverged timed something else than learning: say so (SPEC §11).
    std::int64_t diverged = 0;
    std::optional<Divergence> first;
    for (std::size_t i = 0; i < runner.size(); ++i)
        if (const auto &divergence = runner.divergence(i)) {
            ++diverged;
            if (!first)
                first = *divergence;
        }
    if (first) {
        QJsonObject withDivergence = report;
        QJsonObject divergence = divergenceJson(*first);
        divergence["instances"] = static_cast<qint64>(diverged);
        withDivergence["diverged"] = divergence;
        out << QJsonDocument(withDivergence).toJson(QJsonDocument::Indented);
        err << "error: " << diverged << " of " << args.cpgs << " instances diverged ("
            << QString::fromStdString(first->quantity) << " became non-finite at iteration "
            << first->iteration << "; try a smaller dt)\n";
        return CliDiverged;
    }
    out << QJsonDocument(report).toJson(QJsonDocument::Indented);
    return CliOk;
}
