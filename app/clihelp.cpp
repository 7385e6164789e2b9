#include "clihelp.h"

#include <string>

#include <QStringList>

#include <algorithm>
#include <utility>

#include "cliarguments.h"
#include "hexapodworld.h"
#include "settings.h"

#ifndef GAITLAB_VERSION
#define GAITLAB_VERSION "unknown"
#endif

namespace {

constexpr int kWidth = 100;

QString number(double value)
{
    return QString::number(value, 'g', 6);
}

// Words filled into lines of at most kWidth characters; every line after the first starts
// with indent spaces (the first is placed by the caller at column indent).
QString fillWords(const QStringList &words, int indent)
{
    QString out;
    int column = indent;
    for (const QString &word : words) {
        if (column > indent && column + 1 + word.size() > kWidth) {
            out += '\n' + QString(indent, ' ');
            column = indent;
        } else if (column > indent) {
            out += ' ';
            ++column;
        }
        out += word;
        column += static_cast<int>(word.size());
    }
    return out + '\n';
}

QString fill(const QString &text, int indent)
{
    return fillWords(text.split(' ', Qt::SkipEmptyParts), indent);
}

// "  term    text" rows with the texts aligned in one column and wrapped under it.
QString itemList(const std::vector<std::pair<QString, QString>> &items)
{
    int termWidth = 0;
    for (const auto &item : items)
        termWidth = std::max(termWidth, static_cast<int>(item.first.size()));
    termWidth = std::min(termWidth, 24);
    const int column = 2 + termWidth + 2;
    QString out;
    for (const auto &[term, text] : items) {
        QString line = QStringLiteral("  ") + term;
        line += QString(std::max(2, column - static_cast<int>(line.size())), ' ');
        out += line + fill(text, std::max(column, static_cast<int>(line.size())));
    }
    return out;
}

QString optionTerm(const CliOptionHelp &option)
{
    QString term = QString::fromUtf8(option.names);
    if (*option.value)
        term += ' ' + QString::fromUtf8(option.value);
    return term;
}

// The parser's defaults, so the help cannot state others.
const CliArguments &defaults()
{
    static const CliArguments arguments;
    return arguments;
}

CliOptionHelp methodOption()
{
    return {"--method", "plm|snm",
            QStringLiteral("Learner: plm, the phase-learning method, or snm, the special-norm "
                           "method. Default: %1.")
                .arg(QString::fromUtf8(gaitlab::methodName(defaults().method)))};
}

CliOptionHelp dphiOption()
{
    return {"--dphi", "VALUE",
            QStringLiteral("Phase offset between neighbouring legs, in (0, pi]: radians (1.047), "
                           "a fraction of pi (pi/3, 2pi/3, 2*pi/3) or the name of a gait of the "
                           "body, wave|alternating|tripod|transition|ripple|trot|walk|bound "
                           "(its dphi). Default: 2pi/3 (transition).")};
}

CliOptionHelp seedOption(const char *what)
{
    return {"--seed", "N",
            QStringLiteral("%1, a whole number in [0, 2^63). Default: %2.")
                .arg(QString::fromUtf8(what))
                .arg(defaults().seed)};
}

CliOptionHelp iterationsOption()
{
    return {"--iterations", "N",
            QStringLiteral("Learning iterations, a whole number in [0, 1e10]. Default: %1.")
                .arg(defaults().iterations)};
}

CliOptionHelp setOption()
{
    return {"--set", "KEY=VALUE",
            QStringLiteral("Set a hyperparameter (repeatable). The keys with their ranges and "
                           "defaults are listed below; a value outside its range is refused.")};
}

CliOptionHelp threadsOption()
{
    return {"--threads", "T",
            QStringLiteral("Worker threads, a whole number in [1, 256]; the results do not depend "
                           "on it. Default: %1.")
                .arg(defaults().threads)};
}

// SPEC §12: the body, the gait family and failed legs (learn, walk, sweep).
std::vector<CliOptionHelp> bodyOptions(bool sweep)
{
    std::vector<CliOptionHelp> options{
        {"--legs", "4|6|8",
         QStringLiteral("Legs of the body: a quadruped, hexapod or octopod. Default: 6.")}};
    if (sweep) {
        options.push_back({"--theta", "FROM:TO:STEP",
                           QStringLiteral("Contralateral offsets from FROM to TO, each in [0, "
                                          "2pi), in steps of STEP > 0; rows gain a theta "
                                          "column. Default: pi only.")});
    } else {
        options.push_back({"--gait", "NAME",
                           QStringLiteral("Sets dphi and theta from a gait of the body, "
                                          "wave|alternating|tripod|transition|ripple|trot|walk|"
                                          "bound (tripod, transition, ripple: 6 legs; trot, "
                                          "walk, bound: 4 legs). Not with --dphi or --theta.")});
        options.push_back({"--theta", "VALUE",
                           QStringLiteral("Contralateral offset: each left leg is its right twin "
                                          "+ theta, in [0, 2pi), written as --dphi. Default: pi "
                                          "(the thesis).")});
    }
    options.push_back({"--fail-leg", "N",
                       QStringLiteral("A leg (1 to the leg count) that fails at --fail-at "
                                      "(repeatable; at least one leg must stay). Default: none.")});
    options.push_back({"--fail-at", "N",
                       QStringLiteral("Iteration at which the legs fail, in [0, 1e10]; for walk "
                                      "it may fall in the walk. Default: 0.")});
    if (!sweep)
        options.push_back({"--no-adapt", "",
                           QStringLiteral("Only drop the failed legs; keep the gait instead of "
                                          "re-targeting the fastest statically stable one.")});
    return options;
}

CliOptionHelp helpOption()
{
    return {"-h, --help", "", QStringLiteral("Show this help and exit.")};
}

std::vector<CliCommandHelp> makeTable()
{
    std::vector<CliCommandHelp> table;
    table.push_back(
        {"learn",
         "Learn a gait and print the result as one JSON object.",
         "Learns a gait with one learner from the given seed and prints one JSON object: the "
         "measured period, the phase learner's a and whether it started (PLM), the forward and "
         "mirrored gait errors, correct and mirrored, and per leg its phase relative to leg 4, "
         "its target and its pulse amplitude (and m_i for PLM). A run that diverges prints its "
         "JSON with diverged: {quantity, iteration} and exits 3.",
         {methodOption(),
          dphiOption(),
          seedOption("Seed of the initial weights"),
          iterationsOption(),
          setOption(),
          {"--trace", "FILE.csv",
           QStringLiteral("Write every K-th state (see --every) as CSV, one column per quantity. "
                          "Default: no trace.")},
          {"--every", "K",
           QStringLiteral("Trace every K-th iteration, a whole number >= 1. Default: %1.")
               .arg(defaults().every)},
          helpOption()},
         true});
    table.push_back(
        {"walk",
         "Learn a gait, walk the hexapod with it and print how it walked.",
         "Learns a gait as learn does, then walks the Box2D hexapod S seconds of robot time with "
         "the learned gait (or with the target phases, --ideal) and prints one JSON object: "
         "distance, speed, heading drift, minimum stability margin, unstable fraction and steps "
         "per leg.",
         {methodOption(),
          dphiOption(),
          seedOption("Seed of the initial weights"),
          iterationsOption(),
          {"--seconds", "S",
           QStringLiteral("Seconds of robot time to walk after learning, a number in [0, 1e6]. "
                          "Default: %1.")
               .arg(number(defaults().seconds))},
          {"--step-length", "M",
           QStringLiteral("Foot travel per step in metres, a number in [0.005, 0.1]. Default: "
                          "%1.")
               .arg(number(gaitlab::HexapodConfig{}.stepLength))},
          {"--disable-leg", "N",
           QStringLiteral("Leg (1 to the leg count) that never touches down (repeatable). "
                          "Default: none.")},
          {"--ideal", "", QStringLiteral("Walk with the target phases, not the learned ones.")},
          setOption(),
          {"--trace", "FILE.csv",
           QStringLiteral("Write the trunk pose and every foot per K-th step (see --every) as "
                          "CSV. Default: no trace.")},
          {"--every", "K",
           QStringLiteral("Trace every K-th walking step, a whole number >= 1. Default: %1.")
               .arg(defaults().every)},
          helpOption()},
         true});
    table.push_back(
        {"bench",
         "Time N independent learners (thesis Table 6).",
         "Runs --cpgs independent learners, seeded S, S + 1, ... from --seed S, for the given "
         "iterations and prints one JSON object: seconds, nanoseconds per instance-step, "
         "instances, iterations and threads.",
         {methodOption(),
          dphiOption(),
          seedOption("Seed of the first instance"),
          iterationsOption(),
          {"--cpgs", "N",
           QStringLiteral("Independent instances, a whole number in [1, 1000000]. Default: %1.")
               .arg(defaults().cpgs)},
          threadsOption(),
          setOption(),
          helpOption()},
         true});
    table.push_back(
        {"sweep",
         "Learn a grid of phase offsets and seeds and print one CSV row per run.",
         "Learns every phase offset with every seed and prints CSV rows dphi, seed, correct, "
         "mirrored, gait_error, converged_iteration, amplitude, gait_error_mirrored, diverged "
         "(converged_iteration is the first checkpoint after which the gait stays correct, -1 if "
         "never), then # lines with the success rate and the median convergence per phase "
         "offset.",
         {methodOption(),
          {"--dphi", "FROM:TO:STEP",
           QStringLiteral("Phase offsets from FROM to TO, each in (0, pi] and written as for "
                          "learn, in steps of STEP > 0, at most 10000 values. Required.")},
          {"--seeds", "A:B",
           QStringLiteral("Seeds A to B inclusive, whole numbers with 0 <= A <= B < A + 100000. "
                          "Default: %1:%2.")
               .arg(defaults().seedFrom)
               .arg(defaults().seedTo)},
          iterationsOption(),
          {"--every", "K",
           QStringLiteral("Check the gait every K iterations, a whole number >= 1. Default: "
                          "100.")},
          threadsOption(),
          setOption(),
          helpOption()},
         true});
    for (CliCommandHelp &command : table) {
        if (std::string(command.name) == "bench") { // a body to time, nothing that fails
            const auto body = bodyOptions(false);
            command.options.insert(command.options.end() - 1, body.begin(), body.begin() + 1);
            command.options.insert(command.options.end() - 1, body.begin() + 2, body.begin() + 3);
            continue;
        }
        const auto body = bodyOptions(std::string(command.name) == "sweep");
        command.options.insert(command.options.end() - 1, body.begin(), body.end()); // before -h
    }
    return table;
}

QString hyperparameterList()
{
    const gaitlab::Settings settings;
    std::vector<std::pair<QString, QString>> items;
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable())
        items.emplace_back(QString::fromUtf8(info.key),
                           QStringLiteral("%1, default %2: %3 (%4).")
                               .arg(QString::fromStdString(gaitlab::formatRange(info)),
                                    number(settings.*(info.field)),
                                    QString::fromUtf8(info.description),
                                    QString::fromUtf8(info.equation)));
    return itemList(items);
}

} // namespace

const std::vector<CliCommandHelp> &cliCommandTable()
{
    static const std::vector<CliCommandHelp> table = makeTable();
    return table;
}

const CliCommandHelp *findCliCommand(const QString &name)
{
    for (const CliCommandHelp &command : cliCommandTable())
        if (name == QLatin1String(command.name))
            return &command;
    return nullptr;
}

QString cliUsageText()
{
    QString out = QStringLiteral("usage: gaitlab-cli COMMAND [options]\n"
                                 "       gaitlab-cli COMMAND --help\n"
                                 "       gaitlab-cli --help | --version\n\n");
    out += fill(QStringLiteral("Runs the GaitLab gait learners headless: the Matsuoka CPG with "
                               "the phase-learning method (PLM) or the special-norm method (SNM) "
                               "for a hexapod. Results go to standard output as JSON or CSV, "
                               "progress and messages to standard error. gaitlab-cli COMMAND "
                               "--help lists a command's options with their ranges and "
                               "defaults."),
                0);
    out += QStringLiteral("\nCommands:\n");
    std::vector<std::pair<QString, QString>> commands;
    for (const CliCommandHelp &command : cliCommandTable())
        commands.emplace_back(QString::fromUtf8(command.name), QString::fromUtf8(command.summary));
    out += itemList(commands);
    out += QStringLiteral("\nOptions:\n");
    out += itemList(
        {{QStringLiteral("-h, --help"),
          QStringLiteral("Show this help, or after a COMMAND that command's options.")},
         {QStringLiteral("-V, --version"), QStringLiteral("Print the version and exit.")}});
    out += QStringLiteral("\nExit status:\n");
    out += itemList({{QStringLiteral("0"), QStringLiteral("Success.")},
                     {QStringLiteral("1"), QStringLiteral("A file could not be written.")},
                     {QStringLiteral("2"),
                      QStringLiteral("Invalid input, with one \"error: ...\" line on standard "
                                     "error naming the option and its range.")},
                     {QStringLiteral("3"),
                      QStringLiteral("The run diverged: its JSON is printed with diverged: "
                                     "{quantity, iteration}.")}});
    return out;
}

QString cliCommandHelpText(const QString &name)
{
    const CliCommandHelp *command = findCliCommand(name);
    if (!command)
        return {};
    const QString prefix = QStringLiteral("usage: gaitlab-cli %1 ").arg(name);
    QStringList synopsis;
    for (const CliOptionHelp &option : command->options)
        if (QLatin1String(option.names) != QLatin1String("-h, --help"))
            synopsis << QStringLiteral("[%1]").arg(optionTerm(option));
    QString out = prefix + fillWords(synopsis, static_cast<int>(prefix.size()));
    out += '\n' + fill(QString::fromUtf8(command->description), 0);
    out += QStringLiteral("\nOptions:\n");
    std::vector<std::pair<QString, QString>> options;
    for (const CliOptionHelp &option : command->options)
        options.emplace_back(optionTerm(option), option.text);
    out += itemList(options);
    if (command->listsHyperparameters) {
        out += QStringLiteral("\nHyperparameters for --set KEY=VALUE:\n");
        out += hyperparameterList();
    }
    return out;
}

QString cliVersionText()
{
    return QStringLiteral("gaitlab-cli " GAITLAB_VERSION "\n");
}
