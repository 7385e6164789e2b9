#pragma once

#include <QJsonObject>
#include <QTextStream>

#include <optional>

#include "cliarguments.h"
#include "gaitadaptation.h"
#include "learnerstate.h"

namespace gaitlab {
class Learner;
}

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

// The leg failure of --fail-leg/--fail-at as learn and walk meet it: steps the learner up to
// `until` iterations, failing the legs (and adapting the gait, and the robot's feet) when the
// learner reaches args.failAt. Returns the steps taken; *adapted receives the choice.
struct FailureState
{
    bool applied = false;
    std::optional<gaitlab::GaitChoice> choice;
};
void stepWithFailure(gaitlab::Learner &learner, gaitlab::HexapodConfig &robot,
                     const CliArguments &args, std::int64_t until, FailureState &failure,
                     QTextStream &err);
// leg_count, theta, failed_legs, adapted {...}: the SPEC §12 part of learn's and walk's JSON.
void addBodyJson(QJsonObject &report, const CliArguments &args, const gaitlab::Learner &learner,
                 const FailureState &failure);

int runLearn(const CliArguments &args, QTextStream &out, QTextStream &err);
int runWalk(const CliArguments &args, QTextStream &out, QTextStream &err);
int runBench(const CliArguments &args, QTextStream &out, QTextStream &err);
int runSweep(const CliArguments &args, QTextStream &out, QTextStream &err);
