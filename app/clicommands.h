#pragma once

#include <QJsonObject>
#include <QTextStream>

#include "cliarguments.h"
#include "learnerstate.h"

// Exit codes of gaitlab-cli.
enum CliExit
{
    CliOk = 0,
    CliInternalError = 1,
    CliBadArguments = 2,
    CliDiverged = 3
};

// {quantity, iteration}: how every command reports a diverged run (SPEC §11).
QJsonObject divergenceJson(const gaitlab::Divergence &divergence);

int runLearn(const CliArguments &args, QTextStream &out, QTextStream &err);
int runWalk(const CliArguments &args, QTextStream &out, QTextStream &err);
int runBench(const CliArguments &args, QTextStream &out, QTextStream &err);
int runSweep(const CliArguments &args, QTextStream &out, QTextStream &err);
