#pragma once

#include <QTextStream>

#include "cliarguments.h"

// Exit codes of gaitlab-cli.
enum CliExit
{
    CliOk = 0,
    CliInternalError = 1,
    CliBadArguments = 2,
    CliDiverged = 3
};

int runLearn(const CliArguments &args, QTextStream &out, QTextStream &err);
int runWalk(const CliArguments &args, QTextStream &out, QTextStream &err);
int runBench(const CliArguments &args, QTextStream &out, QTextStream &err);
int runSweep(const CliArguments &args, QTextStream &out, QTextStream &err);
