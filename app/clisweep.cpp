// gaitlab-cli sweep: a CSV row per (dphi, theta, seed) on stdout, then a summary per gait as
// trailing '#' comment lines (so the whole output still loads as CSV with comment='#');
// progress on stderr.

#include <QLocale>
#include <QString>
#include <QStringList>

#include <chrono>
#include <mutex>
#include <vector>

#include "clicommands.h"
#include "gaitsweep.h"

using namespace gaitlab;

namespace {

// The shortest text that reads back as the same double: 2.9, not 2.8999999999999999.
QString number(double value)
{
    return QString::number(value, 'g', QLocale::FloatingPointShortest);
}

// "2+5", or "none".
QString failedList(const LegMask &failed, const LegLayout &legs)
{
    QStringList numbers;
    for (int leg = 0; leg < legs.count(); ++leg)
        if (failed[leg])
            numbers << QString::number(leg + 1);
    return numbers.isEmpty() ? QStringLiteral("none") : numbers.join('+');
}

} // namespace

int runSweep(const CliArguments &args, QTextStream &out, QTextStream &err)
{
    SweepSpec spec;
    spec.method = args.method;
    spec.settings = args.settings;
    spec.legs = args.legs;
    spec.dphis = GaitSweep::dphiValues(args.dphiFrom, args.dphiTo, args.dphiStep);
    spec.thetas = GaitSweep::dphiValues(args.thetaFrom, args.thetaTo, args.thetaStep);
    spec.failed = args.failedLegs;
    spec.failAt = args.failAt;
    spec.seedFrom = args.seedFrom;
    spec.seedTo = args.seedTo;
    spec.iterations = args.iterations;
    spec.checkEvery = args.checkEvery;
    spec.threads = args.threads;
    for (double dphi : spec.dphis)
        if (const auto error = validateDphi(dphi)) {
            err << "error: " << QString::fromStdString(*error) << "\n";
            return CliBadArguments;
        }
    for (double theta : spec.thetas)
        if (const auto error = validateTheta(theta)) {
            err << "error: " << QString::fromStdString(*error) << "\n";
            return CliBadArguments;
        }

    GaitSweep sweep(spec);
    std::int64_t lastTenth = 0;
    const bool showProgress =
        static_cast<double>(sweep.instanceCount()) * static_cast<double>(spec.iterations) >= 1e7;
    std::mutex progressMutex;
    const auto start = std::chrono::steady_clock::now();
    const std::vector<SweepRow> rows = sweep.run([&](std::int64_t done, std::int64_t total) {
        if (!showProgress || total <= 0)
            return;
        const std::lock_guard<std::mutex> lock(progressMutex);
        const std::int64_t tenth = done * 10 / total;
        if (tenth > lastTenth) {
            lastTenth = tenth;
            err << "progress: " << tenth * 10 << "%\n";
            err.flush();
        }
    });
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

    out << "dphi,theta,seed,correct,mirrored,gait_error,converged_iteration,amplitude,"
           "gait_error_mirrored,diverged\n";
    for (const SweepRow &row : rows)
        out << number(row.dphi) << "," << number(row.theta) << "," << row.seed << ","
            << (row.correct ? 1 : 0) << "," << (row.mirrored ? 1 : 0) << ","
            << number(row.gaitError) << "," << row.convergedIteration << ","
            << number(row.amplitude) << "," << number(row.mirroredError) << ","
            << (row.diverged ? 1 : 0) << "\n";

    out << "# method=" << methodName(spec.method) << " legs=" << spec.legs.count()
        << " failed_legs=" << failedList(spec.failed, spec.legs)
        << " iterations=" << spec.iterations << " checkpoint_every=" << spec.checkEvery
        << " threads=" << spec.threads << " instances=" << rows.size() << " seconds=" << seconds
        << "\n";
    out << "# dphi,theta,seeds,correct,mirrored,success_rate,median_converged_iteration\n";
    for (const SweepSummary &summary : GaitSweep::summarize(rows))
        out << "# " << number(summary.dphi) << "," << number(summary.theta) << "," << summary.seeds
            << "," << summary.correct << "," << summary.mirrored << ","
            << number(summary.successRate) << "," << summary.medianConvergedIteration << "\n";
    return CliOk;
}
