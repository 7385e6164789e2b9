#pragma once

#include <QString>
#include <QStringList>

#include <cstdint>
#include <optional>

#include "gaitspec.h"
#include "leglayout.h"
#include "settings.h"

// What a gaitlab-cli command line asks for, parsed and validated. Parsing never exits or
// prints, so the parser can be tested and fuzzed on its own.
struct CliArguments
{
    QString command; // learn, walk, bench, sweep
    gaitlab::Method method = gaitlab::Method::Plm;
    double dphi = 2.0 * gaitlab::kPi / 3.0;
    // SPEC §12: the body, the contralateral offset, legs that fail at an iteration and
    // whether the gait generator adapts the gait to the legs that are left.
    gaitlab::LegLayout legs = gaitlab::LegLayout::hexapod();
    double theta = gaitlab::kPi;
    gaitlab::LegMask failedLegs;
    std::int64_t failAt = 0;
    bool adapt = true;
    std::uint64_t seed = 1;
    std::int64_t iterations = 20000;
    gaitlab::Settings settings;
    QString tracePath;
    std::int64_t every = 1;
    std::int64_t checkEvery = 100; // sweep: --every K, the gait checkpoint spacing
    double seconds = 30.0;
    std::int64_t cpgs = 64;
    int threads = 1;
    // sweep
    double dphiFrom = 0.0, dphiTo = 0.0, dphiStep = 0.0;
    double thetaFrom = gaitlab::kPi, thetaTo = gaitlab::kPi, thetaStep = 1.0; // one theta
    std::uint64_t seedFrom = 1, seedTo = 1;
    // walk
    double stepLength = 0.0; // 0: the world's default
    QStringList disabledLegs;
    bool idealPhases = false;
};

inline gaitlab::GaitSpec gaitOf(const CliArguments &args)
{
    return {args.dphi, args.theta};
}

struct CliParseResult
{
    std::optional<CliArguments> arguments;
    QString error;    // set when arguments is empty and the input was bad
    QString helpText; // set for --help and --version: print it and exit 0
};

// The most instance-iterations a bench or a sweep may ask for: about 40 minutes on one
// thread at 25 ns each. More is refused with the estimate rather than left to run for hours.
constexpr std::int64_t kMaxCliWork = 100'000'000'000LL;

// arguments excludes the program name.
CliParseResult parseCliArguments(const QStringList &arguments);
