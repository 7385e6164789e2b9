#include "cliarguments.h"
#include "clihelp.h"

#include <QCommandLineParser>

#include <cmath>
#include <limits>

namespace {

const QStringList kCommands{"learn", "walk", "bench", "sweep"};

std::optional<std::int64_t> parseCount(const QString &text, std::int64_t min, std::int64_t max)
{
    bool ok = false;
    const qlonglong value = text.toLongLong(&ok);
    if (!ok || value < min || value > max)
        return std::nullopt;
    return value;
}

std::optional<double> parseDphiText(const QString &text, QString *error)
{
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
    const QCommandLineOption help({"h", "help"}, "help");
    parser.addOptions({method, dphi, seed, seeds, iterations, set, trace, every, seconds, cpgs,
                       threads, stepLength, disableLeg, ideal, help});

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

    if (parser.isSet(method)) {
        const auto parsed = gaitlab::parseMethod(parser.value(method).toStdString());
        if (!parsed)
            return fail(
                QStringLiteral("unknown method '%1'; plm or snm").arg(parser.value(method)));
        args.method = *parsed;
    }
    if (parser.isSet(dphi)) {
        if (args.command == "sweep") {
            const QStringList parts = parser.value(dphi).split(':');
            if (parts.size() != 3)
                return fail(QStringLiteral("--dphi for sweep is FROM:TO:STEP, got '%1'")
                                .arg(parser.value(dphi)));
            QString error;
            const auto from = parseDphiText(parts[0], &error);
            const auto to = from ? parseDphiText(parts[1], &error) : std::nullopt;
            const auto step = to ? gaitlab::parseDphi(parts[2].toStdString()) : std::nullopt;
            if (!from || !to)
                return fail(error);
            if (!step || !std::isfinite(*step) || *step <= 0.0)
                return fail(
                    QStringLiteral("--dphi STEP '%1' must be a positive number").arg(parts[2]));
            if (*to < *from)
                return fail(QStringLiteral("--dphi TO must not be below FROM"));
            if ((*to - *from) / *step > 10000.0)
                return fail(QStringLiteral("--dphi gives more than 10000 values"));
            args.dphiFrom = *from;
            args.dphiTo = *to;
            args.dphiStep = *step;
        } else {
            QString error;
            const auto parsed = parseDphiText(parser.value(dphi), &error);
            if (!parsed)
                return fail(error);
            args.dphi = *parsed;
        }
    } else if (args.command == "sweep") {
        return fail(QStringLiteral("sweep needs --dphi FROM:TO:STEP"));
    }
    constexpr std::int64_t maxCount = std::numeric_limits<std::int64_t>::max() / 4;
    if (parser.isSet(seed)) {
        const auto parsed =
            parseCount(parser.value(seed), 0, std::numeric_limits<std::int64_t>::max());
        if (!parsed)
            return fail(QStringLiteral("--seed '%1' must be a whole number in [0, 2^63)")
                            .arg(parser.value(seed)));
        args.seed = static_cast<std::uint64_t>(*parsed);
    }
    if (parser.isSet(seeds)) {
        const QStringList parts = parser.value(seeds).split(':');
        const auto from = parts.size() == 2 ? parseCount(parts[0], 0, maxCount) : std::nullopt;
        const auto to = parts.size() == 2 ? parseCount(parts[1], 0, maxCount) : std::nullopt;
        if (!from || !to || *to < *from || *to - *from >= 100000)
            return fail(QStringLiteral("--seeds '%1' must be A:B with 0 <= A <= B < A + 100000")
                            .arg(parser.value(seeds)));
        args.seedFrom = static_cast<std::uint64_t>(*from);
        args.seedTo = static_cast<std::uint64_t>(*to);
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
        if (!parseCount(leg, 1, 6))
            return fail(QStringLiteral("--disable-leg '%1' must be a leg number 1-6").arg(leg));
        args.disabledLegs.append(leg);
    }
    args.idealPhases = parser.isSet(ideal);
    for (const QString &assignment : parser.values(set)) {
        const int equals = assignment.indexOf('=');
        if (equals <= 0)
            return fail(QStringLiteral("--set '%1' must be KEY=VALUE").arg(assignment));
        const QString key = assignment.left(equals);
        const gaitlab::ParameterInfo *info = gaitlab::findParameter(key.toStdString());
        if (!info) {
            QStringList keys;
            for (const auto &row : gaitlab::parameterTable())
                keys << row.key;
            return fail(QStringLiteral("--set: unknown key '%1'; known keys: %2")
                            .arg(key, keys.join(", ")));
        }
        const auto value = gaitlab::parseNumber(assignment.mid(equals + 1).toStdString());
        if (!value)
            return fail(QStringLiteral("--set %1: '%2' is not a number")
                            .arg(key, assignment.mid(equals + 1)));
        args.settings.*(info->field) = *value;
    }
    if (const auto problem = gaitlab::validate(args.settings))
        return fail(QStringLiteral("--set ") + QString::fromStdString(*problem));
    if (parser.isSet(trace)) {
        if (parser.value(trace).isEmpty())
            return fail(QStringLiteral("--trace needs a file name"));
        args.tracePath = parser.value(trace);
    }
    result.arguments = args;
    return result;
}
