#pragma once

#include <cstdint>
#include <optional>

#include <QByteArray>
#include <QString>

#include "gaitspec.h"
#include "learnerstate.h"
#include "leglayout.h"
#include "settings.h"

// Everything needed to resume a piece of work: the learner's set-up and, optionally, its full
// state (presets carry none and start from the seed).
struct Session
{
    gaitlab::Method method = gaitlab::Method::Plm;
    double dphi = 2.0 * gaitlab::kPi / 3.0;
    std::uint64_t seed = 1;
    gaitlab::Settings settings;
    std::optional<gaitlab::LearnerState> state;
    QString name;
    // Format version 2 (SPEC §12); a version-1 file is the hexapod at theta = pi, all legs.
    gaitlab::LegLayout legs = gaitlab::LegLayout::hexapod();
    double theta = gaitlab::kPi;
    gaitlab::LegMask failedLegs;
    bool adapt = true; // the gait generator re-targets the gait when legs fail
};

// The .gaitlab session/preset file (JSON). Reading validates everything and refuses anything
// it does not fully understand, naming the field and its allowed range; writing is atomic.
//
// {"format": "gaitlab-session", "version": 2, "method": "plm"|"snm", "dphi": number,
//  "seed": "decimal string" (exact over the whole uint64 range), "name": string,
//  "legs": 4|6|8, "theta": number, "failed_legs": [leg numbers], "adapt": bool,
//  "settings": {every parameterTable() key: number}, "state": {every LearnerState field}}
// Required: format, version, method, dphi, seed. "name" defaults to empty, "state" to none,
// legs to 6, theta to pi, failed_legs to none, adapt to true. Version 1 (written before
// SPEC §12) has none of the body keys and reads as the thesis's hexapod; per-leg arrays of the
// state hold one entry per leg of the body.
// A settings key that is missing takes its default (files stay readable when a hyperparameter
// is added); unknown keys anywhere are refused. A present "state" must be complete.
class SessionFile
{
public:
    static constexpr qint64 kMaxBytes = 16 * 1024 * 1024;

    static QByteArray toJson(const Session &session);
    // Validates everything; on refusal returns nullopt and sets *error (if given).
    static std::optional<Session> fromJson(const QByteArray &data, QString *error);
    // AtomicFile: the old file stays intact unless the whole new one was written.
    static bool save(const QString &path, const Session &session, QString *error);
    // Refuses files over kMaxBytes before reading them.
    static std::optional<Session> load(const QString &path, QString *error);
};
