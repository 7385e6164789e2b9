// gaitlab-cli: the GaitLab core headless (SPEC §11). JSON on stdout, messages on stderr,
// exit 2 with one "error: ..." line for invalid input.

#include <QCoreApplication>
#include <QTextStream>

#include <cstdio>

#include "cliarguments.h"
#include "clicommands.h"

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    QTextStream out(stdout);
    QTextStream err(stderr);
    const CliParseResult parsed = parseCliArguments(app.arguments().mid(1));
    if (!parsed.helpText.isEmpty()) {
        out << parsed.helpText;
        return CliOk;
    }
    if (!parsed.arguments) {
        err << "error: " << parsed.error << "\n";
        return CliBadArguments;
    }
    const CliArguments &args = *parsed.arguments;
    if (args.command == "learn")
        return runLearn(args, out, err);
    if (args.command == "walk")
        return runWalk(args, out, err);
    if (args.command == "bench")
        return runBench(args, out, err);
    if (args.command == "sweep")
        return runSweep(args, out, err);
    err << "error: command '" << args.command << "' is not built into this gaitlab-cli\n";
    return CliBadArguments;
}
