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
    CliCannotWrite = 2, // a trace or stdout could not be written: nothing usable was produced
    CliDiverged = 3
};

// {quantity, iteration}: how every command reports a diverged run (SPEC §11).
QJsonObject divergenceJson(const gaitlab::Divergence &divergence);
// A seed exactly: a JSON integer up to 2^63 - 1, above that its decimal string (as in a
// session file), since JSON readers turn larger integers into doubles or refuse them.
QJsonValue seedJson(std::uint64_t seed);

int runLearn(const CliArguments &args, QTextStream &out, QTextStream &err);
int runWalk(const CliArguments &args, QTextStream &out, QTextStream &err);
int runBench(const CliArguments &args, QTextStream &out, QTextStream &err);
int runSweep(const CliArguments &args, QTextStream &out, QTextStream &err);
