#pragma once

#include <QString>

#include <cstdint>
#include <optional>

#include "gaitspec.h"
#include "leglayout.h"

class QCommandLineParser;

// The body options of SPEC §12, parsed by the same rules for gaitlab-cli and the gaitlab
// window: --legs, --gait, --theta, --fail-leg (repeatable) and --fail-at. Each function reads
// its options by name from a parser that has them, changes its output only when the option is
// given and valid, and returns the error to print ("" when there is none). The callers parse
// the body first: gait names and leg numbers are the body's.

// A whole number in [min, max], or nothing.
std::optional<std::int64_t> parseCount(const QString &text, std::int64_t min, std::int64_t max);

// --legs N: the symmetric body of N legs.
QString parseLegsOption(const QCommandLineParser &parser, gaitlab::LegLayout *legs);

// --gait NAME: a named gait of the body, which sets both angles; refused beside --dphi or
// --theta.
QString parseGaitOption(const QCommandLineParser &parser, const gaitlab::LegLayout &legs,
                        gaitlab::GaitSpec *gait);

// A contralateral offset: a number or a pi fraction in [0, 2pi), not a gait name.
std::optional<double> parseThetaValue(const QString &text, QString *error);
// --theta VALUE, as parseThetaValue.
QString parseThetaOption(const QCommandLineParser &parser, double *theta);

// --fail-leg N ... and --fail-at ITERATION: distinct leg numbers of the body, at least one leg
// left working, and --fail-at in [0, 1e10] only with a --fail-leg.
QString parseFailureOptions(const QCommandLineParser &parser, const gaitlab::LegLayout &legs,
                            gaitlab::LegMask *failedLegs, std::int64_t *failAt);
