// gaitlab-cli: the GaitLab core headless (SPEC §11). JSON on stdout, messages on stderr,
// exit 2 with one "error: ..." line for invalid input.

#include <QCoreApplication>
#include <QFile>
#include <QTextStream>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <unistd.h>

#include "cliarguments.h"
#include "clicommands.h"

namespace {

int runCommand(const CliArguments &args, QTextStream &out, QTextStream &err)
{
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

} // namespace

int main(int argc, char *argv[])
{
    QCoreApplication app(argc, argv);
    // Unbuffered below the stream's own buffer, so that a failed write (a full disk,
    // /dev/full, a closed pipe) reaches this program as an error instead of vanishing.
    QFile stdoutFile;
    stdoutFile.open(STDOUT_FILENO, QIODevice::WriteOnly | QIODevice::Unbuffered);
    QTextStream out(&stdoutFile);
    QTextStream err(stderr);
    const CliParseResult parsed = parseCliArguments(app.arguments().mid(1));
    int code = CliOk;
    if (!parsed.helpText.isEmpty()) {
        out << parsed.helpText;
    } else if (!parsed.arguments) {
        err << "error: " << parsed.error << "\n";
        return CliBadArguments;
    } else {
        code = runCommand(*parsed.arguments, out, err);
    }
    errno = 0;
    out.flush();
    if (out.status() != QTextStream::Ok || stdoutFile.error() != QFileDevice::NoError) {
        const int why = errno;
        QString reason = stdoutFile.errorString();
        if (why != 0 && (reason.isEmpty() || reason == QLatin1String("Unknown error")))
            reason = QString::fromLocal8Bit(std::strerror(why));
        err << "error: cannot write to standard output: " << reason << "\n";
        return CliCannotWrite;
    }
    return code;
}
