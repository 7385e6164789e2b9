#include "sessionfile.h"

#include "atomicfile.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>
#include <vector>

#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QJsonParseError>
#include <QLocale>
#include <QStringList>

using gaitlab::LearnerState;
using gaitlab::Vec4;

namespace {

const QString kFormat = QStringLiteral("gaitlab-session");
constexpr int kVersion = 2;
constexpr int kFirstVersion = 1; // still read: the hexapod at theta = pi
constexpr int kMaxNameLength = 200;
// Integers beyond 2^53 are not exact once a JSON reader turns them into doubles.
constexpr qint64 kMaxInteger = qint64(1) << 53;

// Qt writes -0.0 as 0 and reads it back as +0; the string "-0" keeps the sign bit, so every
// double round-trips bit-exactly (Qt writes the shortest representation that reads back).
// Non-finite values become strings too (Qt would write null), so that a refusal names them.
QJsonValue numberValue(double value)
{
    if (value == 0.0 && std::signbit(value))
        return QStringLiteral("-0");
    if (std::isnan(value))
        return QStringLiteral("nan");
    if (std::isinf(value))
        return value > 0 ? QStringLiteral("inf") : QStringLiteral("-inf");
    return value;
}

template <typename Array> QJsonArray numberArray(const Array &values)
{
    QJsonArray array;
    for (double v : values)
        array.append(numberValue(v));
    return array;
}

// The shortest %g-style text that reads back exactly, with whole numbers below 1e17 in full
// ("0.0001" and "-10", where the shortest of all are "1e-04" and "-1e+01"); to_chars ignores
// the C locale that QCoreApplication sets.
QString number(double value)
{
    char buffer[40];
    const auto format = [&buffer, value](int precision) {
        return std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::general,
                             precision)
            .ptr;
    };
    int precision = 1;
    for (; precision < 17; ++precision) {
        double back = 0.0;
        std::from_chars(buffer, format(precision), back);
        if (back == value)
            break;
    }
    const double magnitude = std::fabs(value);
    if (magnitude >= 1.0 && magnitude < 1e17)
        precision = std::max(precision, int(std::floor(std::log10(magnitude))) + 1);
    return QString::fromLatin1(buffer, int(format(precision) - buffer));
}

QString typeName(const QJsonValue &value)
{
    switch (value.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("a number");
    case QJsonValue::String: {
        const QString text = value.toString();
        return QStringLiteral("the string \"%1\"")
            .arg(text.size() > 40 ? text.left(40) + QStringLiteral("…") : text);
    }
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

// Reads one JSON value into a typed field; each read names the field's path and its allowed
// range on refusal. The first error wins and later reads are skipped.
class FieldReader
{
public:
    bool failed() const { return !m_error.isEmpty(); }
    const QString &error() const { return m_error; }

    bool fail(const QString &message)
    {
        if (m_error.isEmpty())
            m_error = message;
        return false;
    }

    // Refuses keys outside the allowed set and reports the first required key missing.
    bool checkKeys(const QJsonObject &object, const QString &path, const QStringList &allowed,
                   const QStringList &required)
    {
        if (failed())
            return false;
        for (auto it = object.begin(); it != object.end(); ++it)
            if (!allowed.contains(it.key()))
                return fail(QStringLiteral("%1\"%2\" is not a known field (allowed: %3)")
                                .arg(path.isEmpty() ? QString() : path + QStringLiteral(": "),
                                     it.key(), allowed.join(QStringLiteral(", "))));
        for (const QString &key : required)
            if (!object.contains(key))
                return fail(
                    QStringLiteral("the required field %1 is missing").arg(join(path, key)));
        return true;
    }

    static QString join(const QString &path, const QString &key)
    {
        return path.isEmpty() ? key : path + QLatin1Char('.') + key;
    }

    bool readDouble(const QJsonValue &value, const QString &path, double *out)
    {
        if (failed())
            return false;
        if (value.isString() && value.toString() == QStringLiteral("-0")) {
            *out = -0.0;
            return true;
        }
        if (!value.isDouble())
            return fail(QStringLiteral("%1 must be a number, not %2").arg(path, typeName(value)));
        const double v = value.toDouble();
        if (!std::isfinite(v))
            return fail(QStringLiteral("%1 must be a finite number").arg(path));
        *out = v;
        return true;
    }

    // lo <= value <= hi, or value < hi when the upper end is open.
    bool readDouble(const QJsonValue &value, const QString &path, double lo, double hi,
                    bool openHigh, double *out)
    {
        if (!readDouble(value, path, out))
            return false;
        if (*out < lo || (openHigh ? *out >= hi : *out > hi))
            return fail(QStringLiteral("%1 = %2 is outside the allowed range [%3, %4%5")
                            .arg(path, number(*out), number(lo), number(hi),
                                 openHigh ? QStringLiteral(")") : QStringLiteral("]")));
        return true;
    }

    bool readInteger(const QJsonValue &value, const QString &path, std::int64_t *out)
    {
        if (failed())
            return false;
        const QString range = QStringLiteral("[0, 2^53]");
        if (!value.isDouble())
            return fail(QStringLiteral("%1 must be a whole number in %2, not %3")
                            .arg(path, range, typeName(value)));
        const qint64 i = value.toInteger(-1);
        if (i < 0 || i > kMaxInteger || static_cast<double>(i) != value.toDouble())
            return fail(QStringLiteral("%1 = %2 is not a whole number in the allowed range %3")
                            .arg(path, number(value.toDouble()), range));
        *out = i;
        return true;
    }

    bool readBool(const QJsonValue &value, const QString &path, bool *out)
    {
        if (failed())
            return false;
        if (!value.isBool())
            return fail(
                QStringLiteral("%1 must be true or false, not %2").arg(path, typeName(value)));
        *out = value.toBool();
        return true;
    }

    // A whole uint64: a string of decimal digits (exact), or a JSON integer up to 2^53.
    bool readSeed(const QJsonValue &value, const QString &path, std::uint64_t *out)
    {
        if (failed())
            return false;
        const QString range = QStringLiteral("[0, 18446744073709551615]");
        if (value.isDouble()) {
            std::int64_t i = 0;
            if (!readInteger(value, path, &i))
                return false;
            *out = static_cast<std::uint64_t>(i);
            return true;
        }
        const QString text = value.toString();
        bool digits = value.isString() && !text.isEmpty() && text.size() <= 20;
        for (QChar c : text)
            digits = digits && c >= QLatin1Char('0') && c <= QLatin1Char('9');
        bool ok = false;
        const qulonglong parsed = digits ? text.toULongLong(&ok) : 0;
        if (!ok)
            return fail(QStringLiteral("%1 must be a whole number in %2 written as a string of "
                                       "digits, not %3")
                            .arg(path, range, typeName(value)));
        *out = parsed;
        return true;
    }

    template <std::size_t N>
    bool readArray(const QJsonValue &value, const QString &path, std::array<double, N> *out,
                   double lo, double hi, bool openHigh)
    {
        if (!arrayOfSize(value, path, N))
            return false;
        const QJsonArray array = value.toArray();
        for (std::size_t k = 0; k < N; ++k)
            readDouble(array.at(int(k)), QStringLiteral("%1[%2]").arg(path).arg(k), lo, hi,
                       openHigh, &(*out)[k]);
        return !failed();
    }

    // The first `count` entries of a per-leg array.
    bool readLegArray(const QJsonValue &value, const QString &path,
                      std::array<double, gaitlab::kMaxLegs> *out, int count, double lo, double hi,
                      bool openHigh)
    {
        if (!arrayOfSize(value, path, std::size_t(count)))
            return false;
        const QJsonArray array = value.toArray();
        for (int k = 0; k < count; ++k)
            readDouble(array.at(k), QStringLiteral("%1[%2]").arg(path).arg(k), lo, hi, openHigh,
                       &(*out)[std::size_t(k)]);
        return !failed();
    }

    bool arrayOfSize(const QJsonValue &value, const QString &path, std::size_t n)
    {
        if (failed())
            return false;
        if (!value.isArray())
            return fail(QStringLiteral("%1 must be an array of %2 numbers, not %3")
                            .arg(path)
                            .arg(n)
                            .arg(typeName(value)));
        if (std::size_t(value.toArray().size()) != n)
            return fail(QStringLiteral("%1 must hold exactly %2 entries, not %3")
                            .arg(path)
                            .arg(n)
                            .arg(value.toArray().size()));
        return true;
    }

    bool readObject(const QJsonValue &value, const QString &path, QJsonObject *out)
    {
        if (failed())
            return false;
        if (!value.isObject())
            return fail(QStringLiteral("%1 must be an object, not %2").arg(path, typeName(value)));
        *out = value.toObject();
        return true;
    }

private:
    QString m_error;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

const QStringList &stateKeys()
{
    static const QStringList keys{
        QStringLiteral("method"),  QStringLiteral("iteration"), QStringLiteral("time"),
        QStringLiteral("eta"),     QStringLiteral("y"),         QStringLiteral("w"),
        QStringLiteral("eps"),     QStringLiteral("m"),         QStringLiteral("pulses"),
        QStringLiteral("wSig"),    QStringLiteral("epsSig"),    QStringLiteral("s"),
        QStringLiteral("sPrev"),   QStringLiteral("sPrev2"),    QStringLiteral("sHat"),
        QStringLiteral("p"),       QStringLiteral("a"),         QStringLiteral("phiHat"),
        QStringLiteral("started"), QStringLiteral("resets")};
    return keys;
}

QJsonObject stateToJson(const LearnerState &state)
{
    QJsonObject o;
    o[QStringLiteral("method")] = QString::fromLatin1(gaitlab::methodName(state.method));
    o[QStringLiteral("iteration")] = qint64(state.iteration);
    o[QStringLiteral("time")] = numberValue(state.time);
    o[QStringLiteral("eta")] = numberValue(state.eta);
    o[QStringLiteral("y")] = numberArray(state.y);
    const auto legArray = [&state](const std::array<double, gaitlab::kMaxLegs> &values) {
        QJsonArray array;
        for (int leg = 0; leg < state.legCount; ++leg)
            array.append(numberValue(values[std::size_t(leg)]));
        return array;
    };
    QJsonArray w;
    for (int leg = 0; leg < state.legCount; ++leg)
        w.append(numberArray(state.w[std::size_t(leg)]));
    o[QStringLiteral("w")] = w;
    o[QStringLiteral("eps")] = legArray(state.eps);
    o[QStringLiteral("m")] = legArray(state.m);
    o[QStringLiteral("pulses")] = legArray(state.pulses);
    o[QStringLiteral("wSig")] = numberArray(state.wSig);
    o[QStringLiteral("epsSig")] = numberValue(state.epsSig);
    o[QStringLiteral("s")] = numberValue(state.s);
    o[QStringLiteral("sPrev")] = numberValue(state.sPrev);
    o[QStringLiteral("sPrev2")] = numberValue(state.sPrev2);
    o[QStringLiteral("sHat")] = numberValue(state.sHat);
    o[QStringLiteral("p")] = numberValue(state.p);
    o[QStringLiteral("a")] = numberValue(state.a);
    o[QStringLiteral("phiHat")] = numberValue(state.phiHat);
    o[QStringLiteral("started")] = state.started;
    o[QStringLiteral("resets")] = qint64(state.resets);
    return o;
}

// Ranges are the learners' invariants (exp-based quantities in [0, 1], phases in [0, 2pi));
// unbounded quantities (a vicinity radius can even turn negative under extreme settings) only
// need to be finite, so every state a finite learner reaches can be saved and restored.
bool stateFromJson(const QJsonObject &o, gaitlab::Method method, const gaitlab::LegLayout &body,
                   const gaitlab::LegMask &failed, FieldReader &r, LearnerState *state)
{
    if (!r.checkKeys(o, QStringLiteral("state"), stateKeys(), stateKeys()))
        return false;
    const auto at = [&o](const char *key) { return o.value(QLatin1String(key)); };
    const QJsonValue methodValue = at("method");
    const auto parsed = gaitlab::parseMethod(methodValue.toString().toStdString());
    if (!methodValue.isString() || !parsed)
        return r.fail(QStringLiteral("state.method must be \"plm\" or \"snm\", not %1")
                          .arg(typeName(methodValue)));
    if (*parsed != method)
        return r.fail(QStringLiteral("state.method is %1 but the session's method is %2")
                          .arg(QLatin1String(gaitlab::methodName(*parsed)),
                               QLatin1String(gaitlab::methodName(method))));
    state->method = *parsed;
    r.readInteger(at("iteration"), QStringLiteral("state.iteration"), &state->iteration);
    r.readDouble(at("time"), QStringLiteral("state.time"), 0.0, kInf, false, &state->time);
    r.readDouble(at("eta"), QStringLiteral("state.eta"), 0.0, kInf, false, &state->eta);
    r.readArray(at("y"), QStringLiteral("state.y"), &state->y, -kInf, kInf, false);
    const int legs = body.count();
    state->legCount = legs;
    state->failed = failed;
    if (r.arrayOfSize(at("w"), QStringLiteral("state.w"), std::size_t(legs))) {
        const QJsonArray w = at("w").toArray();
        for (int leg = 0; leg < legs; ++leg)
            r.readArray(w.at(leg), QStringLiteral("state.w[%1]").arg(leg), &state->w[leg], -kInf,
                        kInf, false);
    }
    r.readLegArray(at("eps"), QStringLiteral("state.eps"), &state->eps, legs, -kInf, kInf, false);
    r.readLegArray(at("m"), QStringLiteral("state.m"), &state->m, legs, 0.0, gaitlab::kTwoPi, true);
    r.readLegArray(at("pulses"), QStringLiteral("state.pulses"), &state->pulses, legs, 0.0, 1.0,
                   false);
    r.readArray(at("wSig"), QStringLiteral("state.wSig"), &state->wSig, -kInf, kInf, false);
    r.readDouble(at("epsSig"), QStringLiteral("state.epsSig"), &state->epsSig);
    r.readDouble(at("s"), QStringLiteral("state.s"), 0.0, 1.0, false, &state->s);
    r.readDouble(at("sPrev"), QStringLiteral("state.sPrev"), 0.0, 1.0, false, &state->sPrev);
    r.readDouble(at("sPrev2"), QStringLiteral("state.sPrev2"), 0.0, 1.0, false, &state->sPrev2);
    r.readDouble(at("sHat"), QStringLiteral("state.sHat"), 0.0, 1.0, false, &state->sHat);
    r.readDouble(at("p"), QStringLiteral("state.p"), &state->p);
    r.readDouble(at("a"), QStringLiteral("state.a"), &state->a);
    r.readDouble(at("phiHat"), QStringLiteral("state.phiHat"), 0.0, gaitlab::kTwoPi, true,
                 &state->phiHat);
    r.readBool(at("started"), QStringLiteral("state.started"), &state->started);
    r.readInteger(at("resets"), QStringLiteral("state.resets"), &state->resets);
    return !r.failed();
}

bool settingsFromJson(const QJsonObject &o, FieldReader &r, gaitlab::Settings *settings)
{
    QStringList keys;
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable())
        keys.append(QLatin1String(info.key));
    // Missing keys keep their defaults, so a file stays readable when a setting is added.
    if (!r.checkKeys(o, QStringLiteral("settings"), keys, {}))
        return false;
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable()) {
        const QString key = QLatin1String(info.key);
        if (o.contains(key))
            r.readDouble(o.value(key), QStringLiteral("settings.") + key, info.min, info.max, false,
                         &(settings->*info.field));
    }
    if (r.failed())
        return false;
    if (const auto why = gaitlab::validate(*settings))
        return r.fail(QStringLiteral("settings.") + QString::fromStdString(*why));
    return true;
}

QString describeParseError(const QByteArray &data, const QJsonParseError &error)
{
    const int offset = std::min<int>(error.offset, data.size());
    int line = 1;
    int column = 1;
    for (int i = 0; i < offset; ++i) {
        if (data.at(i) == '\n') {
            ++line;
            column = 1;
        } else {
            ++column;
        }
    }
    return QStringLiteral("not a GaitLab session file: invalid JSON (%1 at line %2, column %3)")
        .arg(error.errorString())
        .arg(line)
        .arg(column);
}

// QJsonDocument keeps the last of two equal keys silently; a file that says "dt" twice is
// ambiguous and refused. data is valid JSON (already parsed). Returns the first key given
// twice in one object, with the path of that object, or an empty string.
QString findDuplicateKey(const QByteArray &data)
{
    struct Level
    {
        bool object;
        QString path;
        QStringList keys;
    };
    std::vector<Level> levels;
    QString lastKey;
    for (qsizetype i = 0; i < data.size(); ++i) {
        const char c = data.at(i);
        if (c == '{' || c == '[') {
            const QString path = levels.empty() ? QString()
                                 : levels.back().object
                                     ? (levels.back().path.isEmpty()
                                            ? lastKey
                                            : levels.back().path + QLatin1Char('.') + lastKey)
                                     : levels.back().path;
            levels.push_back({c == '{', path, {}});
        } else if (c == '}' || c == ']') {
            if (!levels.empty())
                levels.pop_back();
        } else if (c == '"') {
            qsizetype end = i + 1;
            while (end < data.size() && data.at(end) != '"')
                end += data.at(end) == '\\' ? 2 : 1;
            const QByteArray raw = data.mid(i, end - i + 1);
            i = end;
            qsizetype next = end + 1;
            while (next < data.size() && QChar::isSpace(uchar(data.at(next))))
                ++next;
            if (levels.empty() || !levels.back().object || next >= data.size() ||
                data.at(next) != ':')
                continue; // a string value, not a key
            // Decoded, so that "\u0064t" and "dt" are the same key.
            const QString key = QJsonDocument::fromJson('[' + raw + ']').array().at(0).toString();
            if (levels.back().keys.contains(key))
                return levels.back().path.isEmpty() ? key
                                                    : levels.back().path + QLatin1Char('.') + key;
            levels.back().keys << key;
            lastKey = key;
        }
    }
    return QString();
}

void setError(QString *error, const QString &message)
{
    if (error)
        *error = message;
}

} // namespace

QByteArray SessionFile::toJson(const Session &session)
{
    QJsonObject settings;
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable())
        settings[QLatin1String(info.key)] = numberValue(session.settings.*info.field);
    QJsonObject o;
    o[QStringLiteral("format")] = kFormat;
    o[QStringLiteral("version")] = kVersion;
    o[QStringLiteral("method")] = QString::fromLatin1(gaitlab::methodName(session.method));
    o[QStringLiteral("dphi")] = numberValue(session.dphi);
    o[QStringLiteral("seed")] = QString::number(qulonglong(session.seed));
    o[QStringLiteral("name")] = session.name;
    o[QStringLiteral("legs")] = session.legs.count();
    o[QStringLiteral("theta")] = numberValue(session.theta);
    QJsonArray failed;
    for (int leg = 0; leg < session.legs.count(); ++leg)
        if (session.failedLegs[std::size_t(leg)])
            failed.append(leg + 1);
    o[QStringLiteral("failed_legs")] = failed;
    o[QStringLiteral("adapt")] = session.adapt;
    o[QStringLiteral("settings")] = settings;
    if (session.state)
        o[QStringLiteral("state")] = stateToJson(*session.state);
    return QJsonDocument(o).toJson(QJsonDocument::Indented);
}

std::optional<Session> SessionFile::fromJson(const QByteArray &data, QString *error)
{
    if (data.size() > kMaxBytes) {
        setError(error, QStringLiteral("a session file is at most %1 bytes; this one has %2")
                            .arg(kMaxBytes)
                            .arg(data.size()));
        return std::nullopt;
    }
    if (data.trimmed().isEmpty()) {
        setError(error, QStringLiteral("not a GaitLab session file: it is empty"));
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument document = QJsonDocument::fromJson(data, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        setError(error, describeParseError(data, parseError));
        return std::nullopt;
    }
    if (const QString key = findDuplicateKey(data); !key.isEmpty()) {
        setError(error, QStringLiteral("\"%1\" is given more than once").arg(key));
        return std::nullopt;
    }
    if (!document.isObject()) {
        setError(error, QStringLiteral("not a GaitLab session file: the top level is not a JSON "
                                       "object"));
        return std::nullopt;
    }
    const QJsonObject o = document.object();
    if (o.value(QStringLiteral("format")) != QJsonValue(kFormat)) {
        setError(error, QStringLiteral("not a GaitLab session file: \"format\" must be "
                                       "\"gaitlab-session\", not %1")
                            .arg(typeName(o.value(QStringLiteral("format")))));
        return std::nullopt;
    }
    FieldReader r;
    // The body keys exist from version 2 on; the version is range-checked below.
    const QJsonValue versionValue = o.value(QStringLiteral("version"));
    QStringList allowed{QStringLiteral("format"),   QStringLiteral("version"),
                        QStringLiteral("method"),   QStringLiteral("dphi"),
                        QStringLiteral("seed"),     QStringLiteral("name"),
                        QStringLiteral("settings"), QStringLiteral("state")};
    if (!versionValue.isDouble() || versionValue.toDouble() >= 2)
        allowed << QStringLiteral("legs") << QStringLiteral("theta")
                << QStringLiteral("failed_legs") << QStringLiteral("adapt");
    const QStringList required{QStringLiteral("version"), QStringLiteral("method"),
                               QStringLiteral("dphi"), QStringLiteral("seed")};
    r.checkKeys(o, QString(), allowed, required);
    std::int64_t version = 0;
    if (r.readInteger(versionValue, QStringLiteral("version"), &version) &&
        (version < kFirstVersion || version > kVersion))
        r.fail(QStringLiteral("version = %1: this GaitLab reads session files of versions %2 to "
                              "%3")
                   .arg(version)
                   .arg(kFirstVersion)
                   .arg(kVersion));

    Session session;
    if (!r.failed()) {
        const QJsonValue method = o.value(QStringLiteral("method"));
        const auto parsed = gaitlab::parseMethod(method.toString().toStdString());
        if (method.isString() && parsed)
            session.method = *parsed;
        else
            r.fail(
                QStringLiteral("method must be \"plm\" or \"snm\", not %1").arg(typeName(method)));
    }
    if (r.readDouble(o.value(QStringLiteral("dphi")), QStringLiteral("dphi"), &session.dphi))
        if (const auto why = gaitlab::validateDphi(session.dphi))
            r.fail(QString::fromStdString(*why));
    r.readSeed(o.value(QStringLiteral("seed")), QStringLiteral("seed"), &session.seed);
    if (!r.failed() && o.contains(QStringLiteral("name"))) {
        const QJsonValue name = o.value(QStringLiteral("name"));
        bool clean = name.isString() && name.toString().size() <= kMaxNameLength;
        for (QChar c : name.toString())
            clean = clean && c.category() != QChar::Other_Control;
        if (clean)
            session.name = name.toString();
        else
            r.fail(QStringLiteral("name must be a string of at most %1 characters without "
                                  "control characters, not %2")
                       .arg(kMaxNameLength)
                       .arg(typeName(name)));
    }
    if (!r.failed() && o.contains(QStringLiteral("legs"))) {
        std::int64_t legs = 0;
        if (r.readInteger(o.value(QStringLiteral("legs")), QStringLiteral("legs"), &legs)) {
            if (legs >= 0 && legs <= gaitlab::kMaxLegs &&
                gaitlab::LegLayout::validLegCount(int(legs)))
                session.legs = gaitlab::LegLayout::symmetric(int(legs) / 2);
            else
                r.fail(QStringLiteral("legs = %1: a body has 4, 6 or 8 legs").arg(legs));
        }
    }
    if (!r.failed() && o.contains(QStringLiteral("theta")) &&
        r.readDouble(o.value(QStringLiteral("theta")), QStringLiteral("theta"), &session.theta))
        if (const auto why = gaitlab::validateTheta(session.theta))
            r.fail(QString::fromStdString(*why));
    if (!r.failed() && o.contains(QStringLiteral("failed_legs"))) {
        const QJsonValue value = o.value(QStringLiteral("failed_legs"));
        if (!value.isArray())
            r.fail(QStringLiteral("failed_legs must be an array of leg numbers, not %1")
                       .arg(typeName(value)));
        for (const QJsonValue &leg : value.toArray()) {
            const double number = leg.toDouble(-1.0);
            const int count = session.legs.count();
            if (!leg.isDouble() || number != std::floor(number) || number < 1 || number > count) {
                r.fail(QStringLiteral("failed_legs: %1 is not a leg number 1-%2 of the %3")
                           .arg(leg.isDouble() ? QString::number(number) : typeName(leg))
                           .arg(count)
                           .arg(QString::fromStdString(session.legs.bodyName())));
                break;
            }
            if (session.failedLegs[std::size_t(number - 1)]) {
                r.fail(QStringLiteral("failed_legs: leg %1 is listed twice").arg(number));
                break;
            }
            session.failedLegs.set(std::size_t(number - 1));
        }
        if (!r.failed() && session.failedLegs.any() && session.failedLegs == session.legs.all())
            r.fail(QStringLiteral("failed_legs: at least one leg must keep working"));
    }
    if (!r.failed() && o.contains(QStringLiteral("adapt")))
        r.readBool(o.value(QStringLiteral("adapt")), QStringLiteral("adapt"), &session.adapt);
    QJsonObject settings;
    if (o.contains(QStringLiteral("settings")) &&
        r.readObject(o.value(QStringLiteral("settings")), QStringLiteral("settings"), &settings))
        settingsFromJson(settings, r, &session.settings);
    QJsonObject state;
    if (o.contains(QStringLiteral("state")) &&
        r.readObject(o.value(QStringLiteral("state")), QStringLiteral("state"), &state)) {
        LearnerState learnerState;
        if (stateFromJson(state, session.method, session.legs, session.failedLegs, r,
                          &learnerState))
            session.state = learnerState;
    }
    if (r.failed()) {
        setError(error, r.error());
        return std::nullopt;
    }
    return session;
}

bool SessionFile::save(const QString &path, const Session &session, QString *error)
{
    const QByteArray json = toJson(session);
    // Never write what could not be read back: the same validation as loading.
    QString why;
    if (!fromJson(json, &why)) {
        setError(error, QStringLiteral("%1 was not saved: %2").arg(path, why));
        return false;
    }
    return AtomicFile::save(path, json, error);
}

std::optional<Session> SessionFile::load(const QString &path, QString *error)
{
    const QFileInfo info(path);
    if (!info.exists()) {
        setError(error, QStringLiteral("%1: no such file").arg(path));
        return std::nullopt;
    }
    if (!info.isFile()) {
        setError(error, QStringLiteral("%1: not a regular file").arg(path));
        return std::nullopt;
    }
    // Refused before reading: a file of several hundred MB never reaches memory.
    if (info.size() > kMaxBytes) {
        setError(error, QStringLiteral("%1: %2 bytes is larger than a session file can be (at most "
                                       "%3 bytes)")
                            .arg(path)
                            .arg(info.size())
                            .arg(kMaxBytes));
        return std::nullopt;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, QStringLiteral("cannot read %1: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    // At most one byte past the limit, in case the file grew after the size check.
    const QByteArray data = file.read(kMaxBytes + 1);
    if (file.error() != QFileDevice::NoError) {
        setError(error, QStringLiteral("cannot read %1: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    QString why;
    auto session = fromJson(data, &why);
    if (!session)
        setError(error, QStringLiteral("%1: %2").arg(path, why));
    return session;
}
