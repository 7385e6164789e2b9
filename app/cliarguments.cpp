#include "cliarguments.h"
#include "bodyoptions.h"
#include "clihelp.h"

#include <QCommandLineParser>

#include <cmath>
#include <functional>
#include <limits>

namespace {

const QStringList kCommands{"learn", "walk", "bench", "sweep"};

// A whole number in [0, 2^64 - 1], digits only: the seed range of the window and the
// session files too.
std::optional<std::uint64_t> parseSeed(const QString &text)
{
    if (text.isEmpty() || text.size() > 20)
        return std::nullopt;
    for (QChar c : text)
        if (c < QLatin1Char('0') || c > QLatin1Char('9'))
            return std::nullopt;
    bool ok = false;
    const qulonglong value = text.toULongLong(&ok);
    if (!ok)
        return std::nullopt;
    return value;
}

// Which options each command reads; any other is refused rather than silently ignored.
const QStringList &optionsOf(const QString &command)
{
    // SPEC §12: the body and the gait family, and legs that fail.
    static const QStringList failing{"fail-leg", "fail-at"};
    static const QStringList learn =
        QStringList{"method", "dphi", "seed", "iterations", "set",     "trace",
                    "every",  "legs", "gait", "theta",      "no-adapt"} +
        failing;
    static const QStringList walk =
        QStringList{"method",  "dphi",        "seed",        "iterations", "set",
                    "seconds", "step-length", "disable-leg", "ideal",      "trace",
                    "every",   "legs",        "gait",        "theta",      "no-adapt"} +
        failing;
    static const QStringList bench{"method", "dphi",    "seed", "iterations", "set",
                                   "cpgs",   "threads", "legs", "theta"};
    static const QStringList sweep = QStringList{"method", "dphi",    "seeds", "iterations", "set",
                                                 "every",  "threads", "legs",  "theta"} +
                                     failing;
    return command == "learn"   ? learn
           : command == "walk"  ? walk
           : command == "bench" ? bench
                                : sweep;
}

// instances * iterations within kMaxCliWork, in checked arithmetic; else the refusal.
QString checkWork(const QString &what, std::int64_t instances, std::int64_t iterations)
{
    std::int64_t work = 0;
    if (!__builtin_mul_overflow(instances, iterations, &work) && work <= kMaxCliWork)
        return QString();
    const double estimate = static_cast<double>(instances) * static_cast<double>(iterations);
    return QStringLiteral("%1: %2 instances x %3 iterations = %4 instance-iterations is more "
                          "than the limit of %5 (about %6 hours at 25 ns each)")
        .arg(what)
        .arg(instances)
        .arg(iterations)
        .arg(estimate, 0, 'g', 3)
        .arg(static_cast<double>(kMaxCliWork), 0, 'g', 3)
        .arg(estimate * 25e-9 / 3600.0, 0, 'g', 3);
}

std::optional<double> parseDphiText(const QString &text, QString *error,
                                    const gaitlab::LegLayout &legs = gaitlab::LegLayout::hexapod())
{
    if (gaitlab::isGaitName(text.toStdString())) {
        const auto gait = gaitlab::findGait(legs, text.toStdString());
        if (!gait) {
            *error = QStringLiteral("'%1' is not a gait of the %2; its gaits: %3")
                         .arg(text, QString::fromStdString(legs.bodyName()),
                              QString::fromStdString(gaitlab::gaitNames(legs)));
            return std::nullopt;
        }
        return gait->dphi;
    }
    const auto value = gaitlab::parseDphi(text.toStdString());
    if (!value) {
        *error =
            QStringLiteral("--dphi '%1' is not a number, a pi fraction or a gait name").arg(text);
        return std::nullopt;
    }
    if (const auto problem = gaitlab::validateDphi(*value)) {
        *error = QString::fromStdString(*problem);
        return std::nullopt;
    }
    return value;
}

// FROM:TO:STEP of angles, each end checked by parse; fills from, to, step.
bool parseAngleRange(const QString &option, const QString &text,
                     const std::function<std::optional<double>(const QString &, QString *)> &parse,
                     double *from, double *to, double *step, QString *error)
{
    const QStringList parts = text.split(':');
    if (parts.size() != 3) {
        *error = QStringLiteral("%1 for sweep is FROM:TO:STEP, got '%2'").arg(option, text);
        return false;
    }
    const auto first = parse(parts[0], error);
    const auto last = first ? parse(parts[1], error) : std::nullopt;
    const auto increment = last ? gaitlab::parseDphi(parts[2].toStdString()) : std::nullopt;
    if (!first || !last)
        return false;
    if (!increment || !std::isfinite(*increment) || *increment <= 0.0) {
        *error = QStringLiteral("%1 STEP '%2' must be a positive number").arg(option, parts[2]);
        return false;
    }
    // Sweep values are rounded to 12 decimals (GaitSweep::dphiValues).
    if (*increment < 1e-12 || (option == "--dphi" && *first < 1e-12)) {
        *error = QStringLiteral("%1 %2 must be at least 1e-12, the resolution of a sweep; got '%3'")
                     .arg(option, option == "--dphi" ? "FROM and STEP" : "STEP", text);
        return false;
    }
    if (*last < *first) {
        *error = QStringLiteral("%1 TO must not be below FROM").arg(option);
        return false;
    }
    if ((*last - *first) / *increment > 10000.0) {
        *error = QStringLiteral("%1 gives more than 10000 values").arg(option);
        return false;
    }
    *from = *first;
    *to = *last;
    *step = *increment;
    return true;
}

} // namespace

CliParseResult parseCliArguments(const QStringList &arguments)
{
    CliParseResult result;
    if (arguments.isEmpty()) {
        result.error = QStringLiteral("no command given; one of learn, walk, bench, sweep");
        return result;
    }
    if (arguments.first() == "--help" || arguments.first() == "-h" || arguments.first() == "help") {
        result.helpText = arguments.size() > 1 ? cliCommandHelpText(arguments[1]) : QString();
        result.helpText = result.helpText.isEmpty() ? cliUsageText() : result.helpText;
        return result;
    }
    if (arguments.first() == "--version" || arguments.first() == "-V") {
        result.helpText = cliVersionText();
        return result;
    }
    CliArguments args;
    args.command = arguments.first();
    if (!kCommands.contains(args.command)) {
        result.error = QStringLiteral("unknown command '%1'; one of learn, walk, bench, sweep")
                           .arg(args.command);
        return result;
    }

    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsLongOptions);
    const QCommandLineOption method("method", "plm or snm", "method");
    const QCommandLineOption dphi("dphi", "phase offset", "value");
    const QCommandLineOption seed("seed", "seed", "n");
    const QCommandLineOption seeds("seeds", "seed range A:B", "range");
    const QCommandLineOption iterations("iterations", "iterations", "n");
    const QCommandLineOption set("set", "KEY=VALUE", "assignment");
    const QCommandLineOption trace("trace", "CSV trace file", "file");
    const QCommandLineOption every("every", "trace every K-th step", "k");
    const QCommandLineOption seconds("seconds", "simulated seconds", "s");
    const QCommandLineOption cpgs("cpgs", "instances", "n");
    const QCommandLineOption threads("threads", "threads", "n");
    const QCommandLineOption stepLength("step-length", "step length in metres", "m");
    const QCommandLineOption disableLeg("disable-leg", "leg 1-6 that never touches down", "leg");
    const QCommandLineOption ideal("ideal", "walk with the target phases");
    const QCommandLineOption legs("legs", "4, 6 or 8", "n");
    const QCommandLineOption gait("gait", "named gait", "name");
    const QCommandLineOption theta("theta", "contralateral offset", "value");
    const QCommandLineOption failLeg("fail-leg", "leg that fails", "leg");
    const QCommandLineOption failAt("fail-at", "iteration the legs fail at", "n");
    const QCommandLineOption noAdapt("no-adapt", "keep the gait when legs fail");
    const QCommandLineOption help({"h", "help"}, "help");
    parser.addOptions({method, dphi,    seed,  seeds,   iterations, set,        trace,
                       every,  seconds, cpgs,  threads, stepLength, disableLeg, ideal,
                       legs,   gait,    theta, failLeg, failAt,     noAdapt,    help});

    QStringList withProgram = arguments;
    withProgram[0] = QStringLiteral("gaitlab-cli");
    if (!parser.parse(withProgram)) {
        result.error = parser.errorText();
        return result;
    }
    if (parser.isSet(help)) {
        result.helpText = cliCommandHelpText(args.command);
        return result;
    }
    if (!parser.positionalArguments().isEmpty()) {
        result.error =
            QStringLiteral("unexpected argument '%1'").arg(parser.positionalArguments().first());
        return result;
    }
    const auto fail = [&result](const QString &message) {
        result.error = message;
        return result;
    };
    // The last of two values would win silently; --set, --disable-leg and --fail-leg repeat.
    for (const QString &name : parser.optionNames()) {
        if (name == "h" || name == "help")
            continue;
        if (!optionsOf(args.command).contains(name))
            return fail(QStringLiteral("--%1 does not apply to %2").arg(name, args.command));
        if (name != "set" && name != "disable-leg" && name != "fail-leg" &&
            parser.optionNames().count(name) > 1)
            return fail(QStringLiteral("--%1 is given more than once").arg(name));
    }

    if (parser.isSet(method)) {
        const auto parsed = gaitlab::parseMethod(parser.value(method).toStdString());
        if (!parsed)
            return fail(
                QStringLiteral("unknown method '%1'; plm or snm").arg(parser.value(method)));
        args.method = *parsed;
    }
    // The body first: gait names and leg numbers are the body's.
    if (const QString error = parseLegsOption(parser, &args.legs); !error.isEmpty())
        return fail(error);
    const auto bodyParse = [&args](const QString &text, QString *error) {
        return parseDphiText(text, error, args.legs);
    };
    if (parser.isSet(gait) && args.command == "sweep")
        return fail(QStringLiteral("sweep takes --dphi and --theta ranges, not --gait"));
    gaitlab::GaitSpec named = gaitOf(args);
    if (const QString error = parseGaitOption(parser, args.legs, &named); !error.isEmpty())
        return fail(error);
    args.dphi = named.dphi;
    args.theta = named.theta;
    if (parser.isSet(dphi)) {
        if (args.command == "sweep") {
            QString error;
            if (!parseAngleRange("--dphi", parser.value(dphi), bodyParse, &args.dphiFrom,
                                 &args.dphiTo, &args.dphiStep, &error))
                return fail(error);
        } else {
            QString error;
            const auto parsed = bodyParse(parser.value(dphi), &error);
            if (!parsed)
                return fail(error);
            args.dphi = *parsed;
        }
    } else if (args.command == "sweep") {
        return fail(QStringLiteral("sweep needs --dphi FROM:TO:STEP"));
    }
    if (args.command == "sweep") {
        QString error;
        if (parser.isSet(theta) &&
            !parseAngleRange("--theta", parser.value(theta), parseThetaValue, &args.thetaFrom,
                             &args.thetaTo, &args.thetaStep, &error))
            return fail(error);
    } else if (const QString error = parseThetaOption(parser, &args.theta); !error.isEmpty()) {
        return fail(error);
    }
    if (const QString error =
            parseFailureOptions(parser, args.legs, &args.failedLegs, &args.failAt);
        !error.isEmpty())
        return fail(error);
    args.adapt = !parser.isSet(noAdapt);
    constexpr std::int64_t maxCount = std::numeric_limits<std::int64_t>::max() / 4;
    if (parser.isSet(seed)) {
        const auto parsed = parseSeed(parser.value(seed));
        if (!parsed)
            return fail(
                QStringLiteral("--seed '%1' must be a whole number in [0, 18446744073709551615]")
                    .arg(parser.value(seed)));
        args.seed = *parsed;
    }
    if (parser.isSet(seeds)) {
        const QStringList parts = parser.value(seeds).split(':');
        const auto from = parts.size() == 2 ? parseSeed(parts[0]) : std::nullopt;
        const auto to = parts.size() == 2 ? parseSeed(parts[1]) : std::nullopt;
        if (!from || !to || *to < *from || *to - *from >= 100000)
            return fail(QStringLiteral("--seeds '%1' must be A:B with 0 <= A <= B < A + 100000 "
                                       "and B <= 18446744073709551615")
                            .arg(parser.value(seeds)));
        args.seedFrom = *from;
        args.seedTo = *to;
    }
    if (parser.isSet(iterations)) {
        const auto parsed = parseCount(parser.value(iterations), 0, 10'000'000'000LL);
        if (!parsed)
            return fail(QStringLiteral("--iterations '%1' must be a whole number in [0, 1e10]")
                            .arg(parser.value(iterations)));
        args.iterations = *parsed;
    }
    if (parser.isSet(every)) {
        const auto parsed = parseCount(parser.value(every), 1, maxCount);
        if (!parsed)
            return fail(QStringLiteral("--every '%1' must be a whole number >= 1")
                            .arg(parser.value(every)));
        args.every = *parsed;
        args.checkEvery = *parsed;
    }
    if (parser.isSet(cpgs)) {
        const auto parsed = parseCount(parser.value(cpgs), 1, 1'000'000);
        if (!parsed)
            return fail(QStringLiteral("--cpgs '%1' must be a whole number in [1, 1000000]")
                            .arg(parser.value(cpgs)));
        args.cpgs = *parsed;
    }
    if (parser.isSet(threads)) {
        const auto parsed = parseCount(parser.value(threads), 1, 256);
        if (!parsed)
            return fail(QStringLiteral("--threads '%1' must be a whole number in [1, 256]")
                            .arg(parser.value(threads)));
        args.threads = static_cast<int>(*parsed);
    }
    if (parser.isSet(seconds)) {
        const auto parsed = gaitlab::parseNumber(parser.value(seconds).toStdString());
        if (!parsed || !std::isfinite(*parsed) || *parsed < 0.0 || *parsed > 1e6)
            return fail(QStringLiteral("--seconds '%1' must be a number in [0, 1e6]")
                            .arg(parser.value(seconds)));
        args.seconds = *parsed;
    }
    if (parser.isSet(stepLength)) {
        const auto parsed = gaitlab::parseNumber(parser.value(stepLength).toStdString());
        if (!parsed || !std::isfinite(*parsed) || *parsed < 0.005 || *parsed > 0.1)
            return fail(QStringLiteral("--step-length '%1' must be a number in [0.005, 0.1] m")
                            .arg(parser.value(stepLength)));
        args.stepLength = *parsed;
    }
    for (const QString &leg : parser.values(disableLeg)) {
        if (!parseCount(leg, 1, args.legs.count()))
            return fail(QStringLiteral("--disable-leg '%1' must be a leg number 1-%2")
                            .arg(leg)
                            .arg(args.legs.count()));
        if (args.disabledLegs.contains(leg))
            return fail(QStringLiteral("--disable-leg %1 is given more than once").arg(leg));
        args.disabledLegs.append(leg);
    }
    args.idealPhases = parser.isSet(ideal);
    QStringList keysSet;
    for (const QString &assignment : parser.values(set)) {
        const int equals = assignment.indexOf('=');
        if (equals <= 0)
            return fail(QStringLiteral("--set '%1' must be KEY=VALUE").arg(assignment));
        const QString key = assignment.left(equals);
        if (keysSet.contains(key))
            return fail(QStringLiteral("--set %1 is given more than once").arg(key));
        keysSet << key;
        const gaitlab::ParameterInfo *info = gaitlab::findParameter(key.toStdString());
        if (!info) {
            QStringList keys;
            for (const auto &row : gaitlab::parameterTable())
                keys << row.key;
            return fail(QStringLiteral("--set: unknown key '%1'; known keys: %2")
                            .arg(key, keys.join(", ")));
        }
        const std::string text = assignment.mid(equals + 1).toStdString();
        const auto value = gaitlab::parseNumber(text);
        if (!value)
            return fail(QStringLiteral("--set %1: '%2' is not a number")
                            .arg(key, assignment.mid(equals + 1)));
        if (gaitlab::underflows(text))
            return fail(QStringLiteral("--set %1: '%2' is too small for a double (it underflows "
                                       "to 0); the range is %3")
                            .arg(key, assignment.mid(equals + 1),
                                 QString::fromStdString(gaitlab::formatRange(*info))));
        args.settings.*(info->field) = *value;
    }
    if (args.failedLegs.any() && args.command != "walk" && args.failAt > args.iterations)
        return fail(QStringLiteral("--fail-at %1 is beyond --iterations %2: the legs would never "
                                   "fail (walk lets them fail while it walks)")
                        .arg(args.failAt)
                        .arg(args.iterations));
    if (const auto problem = gaitlab::validate(args.settings))
        return fail(QStringLiteral("--set ") + QString::fromStdString(*problem));
    if (parser.isSet(trace)) {
        if (parser.value(trace).isEmpty())
            return fail(QStringLiteral("--trace needs a file name"));
        args.tracePath = parser.value(trace);
    }
    if (args.command == "bench") {
        if (args.seed >
            std::numeric_limits<std::uint64_t>::max() - static_cast<std::uint64_t>(args.cpgs - 1))
            return fail(QStringLiteral("--seed %1 + --cpgs %2 runs past the largest seed, "
                                       "18446744073709551615")
                            .arg(args.seed)
                            .arg(args.cpgs));
        if (const QString refusal = checkWork("bench", args.cpgs, args.iterations);
            !refusal.isEmpty())
            return fail(refusal);
    }
    if (args.command == "sweep") {
        const auto count = [](double from, double to, double step) {
            return static_cast<std::int64_t>(std::floor((to - from) / step + 1e-9) + 1.0);
        };
        // Both angles are at most 10000 values each, so the gait count cannot overflow.
        const std::int64_t values = count(args.dphiFrom, args.dphiTo, args.dphiStep) *
                                    count(args.thetaFrom, args.thetaTo, args.thetaStep);
        const auto seedCount = static_cast<std::int64_t>(args.seedTo - args.seedFrom + 1);
        if (const QString refusal = checkWork("sweep", values * seedCount, args.iterations);
            !refusal.isEmpty())
            return fail(refusal);
    }
    result.arguments = args;
    return result;
}
