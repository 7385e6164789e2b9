// SessionFile: bit-exact round trips, one refusal per class of bad input (issue 6), the
// size limit before reading, and saves that fail without touching the old file.

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <random>

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "learner.h"
#include "sessionfile.h"

using gaitlab::LearnerState;
using gaitlab::Method;

// The thesis's body (SPEC §1): format version 1 holds six legs.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

std::uint64_t bits(double v)
{
    std::uint64_t b = 0;
    std::memcpy(&b, &v, sizeof b);
    return b;
}

template <typename Array> bool sameBits(const Array &a, const Array &b)
{
    for (std::size_t i = 0; i < a.size(); ++i)
        if (bits(a[i]) != bits(b[i]))
            return false;
    return true;
}

bool sameState(const LearnerState &a, const LearnerState &b)
{
    bool same = a.method == b.method && a.iteration == b.iteration && a.started == b.started &&
                a.resets == b.resets;
    for (double LearnerState::*f :
         {&LearnerState::time, &LearnerState::eta, &LearnerState::epsSig, &LearnerState::s,
          &LearnerState::sPrev, &LearnerState::sPrev2, &LearnerState::sHat, &LearnerState::p,
          &LearnerState::a, &LearnerState::phiHat})
        same = same && bits(a.*f) == bits(b.*f);
    same = same && sameBits(a.y, b.y) && sameBits(a.eps, b.eps) && sameBits(a.m, b.m) &&
           sameBits(a.pulses, b.pulses) && sameBits(a.wSig, b.wSig);
    for (int leg = 0; leg < kSixLegs; ++leg)
        same = same && sameBits(a.w[leg], b.w[leg]);
    return same;
}

bool sameSession(const Session &a, const Session &b)
{
    bool same = a.method == b.method && bits(a.dphi) == bits(b.dphi) && a.seed == b.seed &&
                a.name == b.name && a.state.has_value() == b.state.has_value();
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable())
        same = same && bits(a.settings.*info.field) == bits(b.settings.*info.field);
    return same && (!a.state || sameState(*a.state, *b.state));
}

// Any double: random bit patterns (finite ones), random magnitudes, and awkward values.
double anyDouble(std::mt19937_64 &rng)
{
    static const double special[] = {0.0,
                                     -0.0,
                                     5e-324,
                                     -5e-324,
                                     2.2250738585072014e-308,
                                     1.7976931348623157e308,
                                     -1.7976931348623157e308,
                                     0.1,
                                     1.0 / 3.0,
                                     9007199254740993.0,
                                     1e21,
                                     1e-7};
    switch (rng() % 3) {
    case 0: {
        double v = 0.0;
        do {
            const std::uint64_t b = rng();
            std::memcpy(&v, &b, sizeof v);
        } while (!std::isfinite(v));
        return v;
    }
    case 1:
        return std::ldexp(double(rng() >> 11) / double(1ULL << 53) - 0.5, int(rng() % 80) - 40);
    default:
        return special[rng() % (sizeof special / sizeof special[0])];
    }
}

double inRange(std::mt19937_64 &rng, double lo, double hi, bool openHigh)
{
    const double u = double(rng() >> 11) / double(1ULL << 53); // [0, 1)
    double v = lo + (hi - lo) * u;
    if (rng() % 8 == 0)
        v = rng() % 2 ? lo : (openHigh ? std::nextafter(hi, lo) : hi);
    return v;
}

Session randomSession(std::mt19937_64 &rng, bool withState)
{
    Session session;
    session.method = rng() % 2 ? Method::Plm : Method::Snm;
    session.dphi = inRange(rng, std::nextafter(0.0, 1.0), gaitlab::kPi, false);
    session.seed = rng() % 4 == 0 ? std::numeric_limits<std::uint64_t>::max() - rng() % 3 : rng();
    session.name = QStringLiteral("Séance %1 — φ ∆ \"quoted\" \\ /").arg(rng() % 1000);
    for (const gaitlab::ParameterInfo &info : gaitlab::parameterTable())
        session.settings.*info.field = inRange(rng, info.min, info.max, false);
    if (!withState)
        return session;
    LearnerState s;
    s.method = session.method;
    s.iteration = std::int64_t(rng() % (1ULL << 53));
    s.time = std::fabs(anyDouble(rng));
    s.eta = std::fabs(anyDouble(rng));
    for (double &v : s.y)
        v = anyDouble(rng);
    for (int leg = 0; leg < kSixLegs; ++leg)
        for (double &v : s.w[leg])
            v = anyDouble(rng);
    for (int leg = 0; leg < kSixLegs; ++leg) {
        s.eps[leg] = anyDouble(rng);
        s.m[leg] = inRange(rng, 0.0, gaitlab::kTwoPi, true);
        s.pulses[leg] = inRange(rng, 0.0, 1.0, false);
    }
    for (double &v : s.wSig)
        v = anyDouble(rng);
    s.epsSig = anyDouble(rng);
    s.s = inRange(rng, 0.0, 1.0, false);
    s.sPrev = inRange(rng, 0.0, 1.0, false);
    s.sPrev2 = inRange(rng, 0.0, 1.0, false);
    s.sHat = inRange(rng, 0.0, 1.0, false);
    s.p = anyDouble(rng);
    s.a = anyDouble(rng);
    s.phiHat = inRange(rng, 0.0, gaitlab::kTwoPi, true);
    s.started = rng() % 2;
    s.resets = std::int64_t(rng() % 1000000);
    session.state = s;
    return session;
}

// A valid session file with a state, as text, for the edits of the bad-input rows.
QByteArray makeValidJson()
{
    gaitlab::Learner learner(Method::Plm, gaitlab::Settings{}, 2.0 * gaitlab::kPi / 3.0, 7);
    learner.step(3000);
    Session session;
    session.seed = 7;
    session.name = QStringLiteral("valid");
    session.state = learner.state();
    return SessionFile::toJson(session);
}

QByteArray validJson()
{
    static const QByteArray json = makeValidJson();
    return json;
}

// QTemporaryDir is private to its owner; "nobody" must reach the files inside.
void openToOthers(const QTemporaryDir &dir)
{
    QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                          QFileDevice::ExeOwner | QFileDevice::ReadOther |
                                          QFileDevice::ExeOther);
}

// Replaces the first match of a pattern in the valid file; the test fails if nothing matched,
// so a row cannot silently test the valid file.
QByteArray edited(const QString &pattern, const QString &replacement)
{
    const QString text = QString::fromUtf8(validJson());
    const QRegularExpression re(pattern);
    const QRegularExpressionMatch match = re.match(text);
    if (!match.hasMatch())
        qFatal("pattern %s is not in the valid file", qPrintable(pattern));
    QString result = text;
    result.replace(match.capturedStart(), match.capturedLength(), replacement);
    return result.toUtf8();
}

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writeAll(const QString &path, const QByteArray &data)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(data) == data.size();
}

// Runs body in a child process, so limits set there stay there; unprivileged drops root to
// "nobody" (root ignores permissions, and CI runs as root). Returns body's exit code, or -1
// if the child did not exit.
int runInChild(const std::function<int()> &body, bool unprivileged)
{
    const pid_t pid = fork();
    if (pid == 0) {
        if (unprivileged && geteuid() == 0 && (setgid(65534) != 0 || setuid(65534) != 0))
            _exit(100);
        _exit(body());
    }
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

} // namespace

class TestSessionFile : public QObject
{
    Q_OBJECT

private slots:
    void roundTripIsBitExact();
    void roundTripOfLearnerStatesResumesExactly();
    void divergedLearnerStateSavesAndLoads();
    void presetsInTheQrcLoad();
    void refusesBadInput_data();
    void refusesBadInput();
    void refusesEveryTruncation();
    void missingSettingsKeepDefaults();
    void refusesOversizeFileBeforeReading();
    void refusesThingsThatAreNotFiles();
    void saveThenLoad();
    void saveThroughSymlinkWritesTheTarget();
    void saveRefusesInvalidSessionAndKeepsOldFile();
    void failedSaveInReadOnlyFolderKeepsOldFile();
    void failedSaveOnFullDiskKeepsOldFile();
    void failedSaveToMissingFolderOrDevice();
};

void TestSessionFile::roundTripIsBitExact()
{
    std::mt19937_64 rng(20240601);
    for (int i = 0; i < 2000; ++i) {
        const Session session = randomSession(rng, i % 4 != 0);
        const QByteArray json = SessionFile::toJson(session);
        QString error;
        const auto back = SessionFile::fromJson(json, &error);
        QVERIFY2(back, qPrintable(error + QStringLiteral("\n") + QString::fromUtf8(json)));
        QVERIFY2(sameSession(session, *back), json.constData());
        QCOMPARE(SessionFile::toJson(*back), json);
    }
}

void TestSessionFile::roundTripOfLearnerStatesResumesExactly()
{
    for (Method method : {Method::Plm, Method::Snm}) {
        for (std::uint64_t seed : {1ULL, 2ULL, 12345678901234567890ULL}) {
            gaitlab::Learner learner(method, gaitlab::Settings{}, gaitlab::kPi, seed);
            for (int chunk = 0; chunk < 5; ++chunk) {
                learner.step(777);
                Session session;
                session.method = method;
                session.dphi = gaitlab::kPi;
                session.seed = seed;
                session.state = learner.state();
                QString error;
                const auto back = SessionFile::fromJson(SessionFile::toJson(session), &error);
                QVERIFY2(back, qPrintable(error));
                QVERIFY(sameState(*back->state, learner.state()));

                gaitlab::Learner resumed(method, back->settings, back->dphi, back->seed);
                const auto refused = resumed.restore(*back->state);
                QVERIFY2(!refused, refused ? refused->c_str() : "");
                gaitlab::Learner reference(method, gaitlab::Settings{}, gaitlab::kPi, seed);
                QVERIFY(!reference.restore(learner.state()));
                resumed.step(500);
                reference.step(500);
                QVERIFY(sameState(resumed.state(), reference.state()));
            }
        }
    }
}

void TestSessionFile::divergedLearnerStateSavesAndLoads()
{
    // After a divergence the GUI keeps (and autosaves) the last finite state, which can sit
    // next to an overflow: it must still save and load exactly.
    for (Method method : {Method::Plm, Method::Snm}) {
        for (double gaitlab::Settings::*field :
             {&gaitlab::Settings::mu, &gaitlab::Settings::gamma}) {
            gaitlab::Settings settings;
            settings.dt = 0.5;
            settings.*field = field == &gaitlab::Settings::mu ? 100.0 : 0.01;
            gaitlab::Learner learner(method, settings, gaitlab::kPi, 3);
            learner.step(20000);
            QVERIFY(learner.divergence());
            Session session;
            session.method = method;
            session.dphi = gaitlab::kPi;
            session.seed = 3;
            session.settings = settings;
            session.state = learner.state();
            QString error;
            const auto back = SessionFile::fromJson(SessionFile::toJson(session), &error);
            QVERIFY2(back, qPrintable(error));
            QVERIFY(sameSession(*back, session));
        }
    }
}

void TestSessionFile::presetsInTheQrcLoad()
{
    const QString root = QStringLiteral(GAITLAB_RESOURCES_DIR);
    QFile qrc(root + QStringLiteral("/gaitlab.qrc"));
    QVERIFY(qrc.open(QIODevice::ReadOnly));
    QXmlStreamReader xml(&qrc);
    QStringList aliases;
    QString prefix;
    while (!xml.atEnd()) {
        xml.readNext();
        if (xml.isStartElement() && xml.name() == QStringLiteral("qresource"))
            prefix = xml.attributes().value(QStringLiteral("prefix")).toString();
        if (xml.isStartElement() && xml.name() == QStringLiteral("file") &&
            prefix == QStringLiteral("/presets")) {
            const QString alias = xml.attributes().value(QStringLiteral("alias")).toString();
            const QString file = xml.readElementText();
            QString error;
            const auto session = SessionFile::load(root + QLatin1Char('/') + file, &error);
            QVERIFY2(session, qPrintable(error));
            QVERIFY(!session->state);
            QVERIFY(!session->name.isEmpty());
            // The file name says method, body (six legs when not named) and gait, or that a
            // leg is lost.
            const QStringList parts = QFileInfo(alias).baseName().split(QLatin1Char('-'));
            QVERIFY(parts.size() >= 2);
            QCOMPARE(QString::fromLatin1(gaitlab::methodName(session->method)), parts[0]);
            const QString body = parts.size() > 2 ? parts[1] : QStringLiteral("hexapod");
            QCOMPARE(QString::fromStdString(session->legs.bodyName()), body);
            if (parts.endsWith(QStringLiteral("lost"))) {
                QVERIFY(session->failedLegs.any());
            } else {
                const auto gait = gaitlab::findGait(session->legs, parts.last().toStdString());
                QVERIFY2(gait, qPrintable(alias));
                QCOMPARE(session->dphi, gait->dphi);
                QCOMPARE(session->theta, gait->theta);
            }
            aliases << alias;
        }
    }
    QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
    aliases.sort();
    QCOMPARE(aliases,
             QStringList({"plm-hexapod-leg-lost.gaitlab", "plm-octopod-wave.gaitlab",
                          "plm-quadruped-bound.gaitlab", "plm-quadruped-trot.gaitlab",
                          "plm-ripple.gaitlab", "plm-transition.gaitlab", "plm-tripod.gaitlab",
                          "plm-wave.gaitlab", "snm-transition.gaitlab", "snm-tripod.gaitlab",
                          "snm-wave.gaitlab"}));
    // Every preset on disk is listed.
    QStringList onDisk = QDir(root + QStringLiteral("/presets"))
                             .entryList({QStringLiteral("*.gaitlab")}, QDir::Files, QDir::Name);
    QCOMPARE(onDisk, aliases);
}

void TestSessionFile::refusesBadInput_data()
{
    QTest::addColumn<QByteArray>("data");
    QTest::addColumn<QString>("expected"); // a regular expression the message must match

    // Files of another program.
    QTest::newRow("other: empty") << QByteArray() << "empty";
    QTest::newRow("other: whitespace") << QByteArray(" \n\t ") << "empty";
    QTest::newRow("other: png") << QByteArray("\x89PNG\r\n\x1a\n\0\0\0\rIHDR", 16)
                                << "not a GaitLab session file: invalid JSON";
    QTest::newRow("other: zeros") << QByteArray(4096, '\0') << "invalid JSON";
    QTest::newRow("other: csv") << QByteArray("iteration,time,y0\n0,0,0.1\n") << "invalid JSON";
    QTest::newRow("other: xml") << QByteArray("<RCC><qresource/></RCC>") << "invalid JSON";
    const QString utf16 = QString::fromUtf8(validJson());
    QTest::newRow("other: utf16") << QByteArray(reinterpret_cast<const char *>(utf16.utf16()),
                                                utf16.size() * 2)
                                         .prepend("\xff\xfe")
                                  << "invalid JSON";
    QTest::newRow("other: json array")
        << QByteArray("[1, 2, 3]") << "top level is not a JSON object";
    QTest::newRow("other: json number") << QByteArray("42") << "invalid JSON|not a JSON object";
    QTest::newRow("other: random json") << QByteArray(R"({"name": "x", "version": 1})")
                                        << R"("format" must be "gaitlab-session", not nothing)";
    QTest::newRow("other: other format")
        << edited(R"("gaitlab-session")", R"("gaitlab-trace")")
        << R"("format" must be "gaitlab-session", not the string "gaitlab-trace")";
    QTest::newRow("other: deep nesting") << QByteArray(100000, '[') << "invalid JSON";

    // Wrong types.
    QTest::newRow("type: dphi string") << edited(R"("dphi": [^,]*)", R"("dphi": "2pi/3")")
                                       << R"(dphi must be a number, not the string "2pi/3")";
    QTest::newRow("type: dphi null")
        << edited(R"("dphi": [^,]*)", R"("dphi": null)") << "dphi must be a number, not null";
    QTest::newRow("type: method number") << edited(R"("method": "plm")", R"("method": 1)")
                                         << R"(^method must be "plm" or "snm", not a number)";
    QTest::newRow("type: seed bool")
        << edited(R"("seed": "7")", R"("seed": true)")
        << R"(seed must be a whole number in \[0, 18446744073709551615\])";
    QTest::newRow("type: seed float")
        << edited(R"("seed": "7")", R"("seed": 7.5)") << R"(seed = 7.5 is not a whole number)";
    QTest::newRow("type: seed signed string")
        << edited(R"("seed": "7")", R"("seed": "-7")") << R"(seed must be a whole number)";
    QTest::newRow("type: version string")
        << edited(R"("version": 2)", R"("version": "2")") << "version must be a whole number";
    QTest::newRow("type: name number")
        << edited(R"("name": "valid")", R"("name": 5)") << "name must be a string";
    QTest::newRow("type: settings array") << edited(R"("settings": \{[^}]*\})", R"("settings": [])")
                                          << "settings must be an object, not an array";
    QTest::newRow("type: settings.mu string")
        << edited(R"("mu": [^,]*)", R"("mu": "5")")
        << R"(settings.mu must be a number, not the string "5")";
    QTest::newRow("type: state string") << edited(R"("state": \{[^}]*\})", R"("state": "x")")
                                        << R"(state must be an object, not the string "x")";
    QTest::newRow("type: state.y object") << edited(R"("y": \[[^\]]*\])", R"("y": {})")
                                          << "state.y must be an array of 4 numbers, not an object";
    QTest::newRow("type: state.w row number") << edited(R"("w": \[\s*\[[^\]]*\])", R"("w": [3)")
                                              << R"(state.w\[0\] must be an array of 4 numbers)";
    QTest::newRow("type: state.started number")
        << edited(R"("started": \w+)", R"("started": 1)")
        << "state.started must be true or false, not a number";
    QTest::newRow("type: state.iteration float")
        << edited(R"("iteration": \d+)", R"("iteration": 0.5)")
        << R"(state.iteration = 0.5 is not a whole number in the allowed range \[0, 2\^53\])";

    // Missing fields.
    for (const char *key : {"format", "version", "method", "dphi", "seed"}) {
        const QByteArray row = QByteArray("missing: ") + key;
        QTest::newRow(row.constData())
            << (QByteArray(key) == "version"
                    ? edited(R"(,\n\s*"version": 2)", QString())
                    : edited(QStringLiteral(R"(\n\s*"%1": [^\n]*,)").arg(QLatin1String(key)),
                             QString()))
            << (QByteArray(key) == "format"
                    ? QStringLiteral(R"("format" must be)")
                    : QStringLiteral("the required field %1 is missing").arg(QLatin1String(key)));
    }
    QTest::newRow("missing: state.a")
        << edited(R"(\n\s*"a": [^\n]*,)", QString()) << "the required field state.a is missing";
    QTest::newRow("missing: state.y entry") << edited(R"("y": \[\s*[^,]*,)", R"("y": [)")
                                            << "state.y must hold exactly 4 entries, not 3";
    QTest::newRow("missing: state.m entries") << edited(R"("m": \[[^\]]*\])", R"("m": [])")
                                              << "state.m must hold exactly 6 entries, not 0";

    // Extra fields.
    QTest::newRow("extra: top level") << edited(R"("dphi")", R"("colour": "red", "dphi")")
                                      << R"("colour" is not a known field \(allowed: format, )";
    QTest::newRow("extra: settings key")
        << edited(R"("mu")", R"("mew": 5, "mu")") << R"(settings: "mew" is not a known field)";
    QTest::newRow("extra: state key")
        << edited(R"("phiHat")", R"("phi": 1, "phiHat")") << R"(state: "phi" is not a known field)";
    QTest::newRow("extra: state.y entry")
        << edited(R"("y": \[)", R"("y": [0, )") << "state.y must hold exactly 4 entries, not 5";

    // Huge numbers.
    QTest::newRow("huge: overflowing literal") << edited(R"("dphi": [^,]*)", R"("dphi": 1e400)")
                                               << "invalid JSON \\(illegal number at line";
    QTest::newRow("huge: dphi") << edited(R"("dphi": [^,]*)", R"("dphi": 1e300)")
                                << R"(dphi = 1e\+300 is outside the allowed range \(0, pi\])";
    QTest::newRow("huge: settings.dt")
        << edited(R"("dt": [^,]*)", R"("dt": 1.7976931348623157e308)")
        << R"(settings.dt = 1.7976931348623157e\+308 is outside the allowed range \[0.0001, 0.5\])";
    // Issue 10: QJsonDocument would keep the last of two equal keys silently.
    QTest::newRow("duplicate: top-level key")
        << edited(R"("seed": "7")", R"("seed": "7", "seed": "8")")
        << R"(^"seed" is given more than once$)";
    QTest::newRow("duplicate: settings key")
        << edited(R"("dt": [^,]*)", R"("dt": 0.01, "dt": 0.02)")
        << R"(^"settings.dt" is given more than once$)";
    QTest::newRow("duplicate: escaped key")
        << edited(R"("seed": "7")", R"("seed": "7", "\u0073eed": "8")")
        << R"(^"seed" is given more than once$)";
    QTest::newRow("huge: seed number")
        << edited(R"("seed": "7")", R"("seed": 1e30)") << R"(seed = 1e\+30 is not a whole number)";
    QTest::newRow("huge: seed string")
        << edited(R"("seed": "7")", R"("seed": "18446744073709551616")")
        << R"(seed must be a whole number in \[0, 18446744073709551615\])";
    QTest::newRow("huge: seed 2^53+1 number")
        << edited(R"("seed": "7")", R"("seed": 9007199254740993)") << R"(not a whole number)";
    QTest::newRow("huge: iteration") << edited(R"("iteration": \d+)", R"("iteration": 1e300)")
                                     << R"(state.iteration = 1e\+300 is not a whole number)";
    QTest::newRow("huge: version")
        << edited(R"("version": 2)", R"("version": 3)")
        << "version = 3: this GaitLab reads session files of versions 1 to 2";
    // Format version 2: the body (SPEC §12).
    QTest::newRow("body: legs 5") << edited(R"("legs": 6)", R"("legs": 5)")
                                  << "legs = 5: a body has 4, 6 or 8 legs";
    QTest::newRow("body: legs string")
        << edited(R"("legs": 6)", R"("legs": "6")") << "legs must be a whole number";
    QTest::newRow("body: theta 7") << edited(R"("theta": [^,]*)", R"("theta": 7)")
                                   << R"(theta = 7 is outside the allowed range \[0, 2pi\))";
    QTest::newRow("body: failed leg 7")
        << edited(R"("failed_legs": \[\s*\])", R"("failed_legs": [7])")
        << "failed_legs: 7 is not a leg number 1-6 of the hexapod";
    QTest::newRow("body: failed leg twice")
        << edited(R"("failed_legs": \[\s*\])", R"("failed_legs": [2, 2])") << "listed twice";
    QTest::newRow("body: every leg failed")
        << edited(R"("failed_legs": \[\s*\])", R"("failed_legs": [1, 2, 3, 4, 5, 6])")
        << "at least one leg must keep working";
    QTest::newRow("body: adapt number")
        << edited(R"("adapt": true)", R"("adapt": 1)") << "adapt must be";
    QTest::newRow("body: state of another body")
        << edited(R"("legs": 6)", R"("legs": 8)") << R"(state.w must hold exactly 8 entries)";
    QTest::newRow("body: keys in a version-1 file")
        << edited(R"("version": 2)", R"("version": 1)") << R"(is not a known field)";
    QTest::newRow("huge: name")
        << edited(R"("name": "valid")",
                  QStringLiteral(R"("name": "%1")").arg(QString(201, QLatin1Char('x'))))
        << "name must be a string of at most 200 characters";

    // NaN and infinity written as text.
    QTest::newRow("nan: string") << edited(R"("dphi": [^,]*)", R"("dphi": "nan")")
                                 << R"(dphi must be a number, not the string "nan")";
    QTest::newRow("nan: token") << edited(R"("dphi": [^,]*)", R"("dphi": NaN)") << "invalid JSON";
    QTest::newRow("nan: lowercase token")
        << edited(R"("mu": [^,]*)", R"("mu": nan)") << "invalid JSON";
    QTest::newRow("nan: Infinity token")
        << edited(R"("mu": [^,]*)", R"("mu": Infinity)") << "invalid JSON";
    QTest::newRow("nan: -inf string") << edited(R"("a": [^,]*)", R"("a": "-inf")")
                                      << R"(state.a must be a number, not the string "-inf")";
    QTest::newRow("nan: null in state")
        << edited(R"("p": [^,]*)", R"("p": null)") << "state.p must be a number, not null";

    // Values out of range.
    QTest::newRow("range: dphi zero") << edited(R"("dphi": [^,]*)", R"("dphi": 0)")
                                      << R"(dphi = 0 is outside the allowed range \(0, pi\])";
    QTest::newRow("range: dphi negative")
        << edited(R"("dphi": [^,]*)", R"("dphi": -1)") << R"(dphi = -1 is outside)";
    QTest::newRow("range: method") << edited(R"("method": "plm")", R"("method": "cpg")")
                                   << R"(method must be "plm" or "snm", not the string "cpg")";
    QTest::newRow("range: settings.dt")
        << edited(R"("dt": [^,]*)", R"("dt": 0.6)")
        << R"(settings.dt = 0.6 is outside the allowed range \[0.0001, 0.5\])";
    QTest::newRow("range: settings.a0 positive")
        << edited(R"("a0": [^,]*)", R"("a0": 0.4)")
        << R"(settings.a0 = 0.4 is outside the allowed range \[-10, -0.001\])";
    QTest::newRow("range: state.method") << edited(R"("method": "plm")", R"("method": "snm")")
                                         << "state.method is plm but the session's method is snm";
    QTest::newRow("range: state.m[0] = 2pi")
        << edited(R"("m": \[\s*[^,]*,)", R"("m": [6.283185307179586,)")
        << R"(state.m\[0\] = 6.283185307179586 is outside the allowed range \[0, 6.283185307179586\))";
    QTest::newRow("range: state.s") << edited(R"("s": [^,]*)", R"("s": 1.5)")
                                    << R"(state.s = 1.5 is outside the allowed range \[0, 1\])";
    QTest::newRow("range: state.iteration negative")
        << edited(R"("iteration": \d+)", R"("iteration": -1)")
        << R"(state.iteration = -1 is not a whole number in the allowed range \[0, 2\^53\])";
    QTest::newRow("range: name control character")
        << edited(R"("name": "valid")", R"("name": "a\nb")") << "without control characters";

    // Truncated and corrupted files.
    const QByteArray valid = validJson();
    QTest::newRow("truncated: half") << valid.left(valid.size() / 2) << "invalid JSON";
    QTest::newRow("truncated: last brace") << valid.left(valid.lastIndexOf('}')) << "invalid JSON";
    QByteArray flipped = valid;
    flipped[flipped.indexOf(':')] = ';';
    QTest::newRow("corrupted: colon") << flipped << "invalid JSON";
    QTest::newRow("corrupted: trailing garbage") << valid + "}"
                                                 << "invalid JSON";
}

void TestSessionFile::refusesBadInput()
{
    QFETCH(QByteArray, data);
    QFETCH(QString, expected);
    QString error;
    const auto session = SessionFile::fromJson(data, &error);
    QVERIFY(!session);
    QVERIFY2(QRegularExpression(expected).match(error).hasMatch(),
             qPrintable(QStringLiteral("message: ") + error));
    // The same refusal through a file, named in the message.
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("bad.gaitlab"));
    QVERIFY(writeAll(path, data));
    QString fileError;
    QVERIFY(!SessionFile::load(path, &fileError));
    QVERIFY2(fileError.startsWith(path), qPrintable(fileError));
}

void TestSessionFile::refusesEveryTruncation()
{
    const QByteArray valid = validJson();
    const int end = valid.lastIndexOf('}');
    QVERIFY(SessionFile::fromJson(valid.left(end + 1), nullptr));
    for (int length = 0; length <= end; ++length) {
        QString error;
        QVERIFY2(!SessionFile::fromJson(valid.left(length), &error),
                 qPrintable(QStringLiteral("prefix of %1 bytes").arg(length)));
        QVERIFY(!error.isEmpty());
    }
}

void TestSessionFile::missingSettingsKeepDefaults()
{
    const QByteArray data = R"({"format": "gaitlab-session", "version": 1, "method": "snm",
                               "dphi": 1, "seed": 3, "settings": {"mu": 7}})";
    QString error;
    const auto session = SessionFile::fromJson(data, &error);
    QVERIFY2(session, qPrintable(error));
    QCOMPARE(session->method, Method::Snm);
    QCOMPARE(session->seed, std::uint64_t(3));
    QCOMPARE(session->settings.mu, 7.0);
    QCOMPARE(session->settings.dt, gaitlab::Settings{}.dt);
    QCOMPARE(session->settings.psi, gaitlab::Settings{}.psi);
    QVERIFY(session->name.isEmpty());
    QVERIFY(!session->state);
}

void TestSessionFile::refusesOversizeFileBeforeReading()
{
    QTemporaryDir dir;
    // A sparse file of 400 MB: refused on its size, so reading it would show in the time and
    // memory of this test rather than silently pass.
    const QString huge = dir.filePath(QStringLiteral("huge.gaitlab"));
    {
        QFile file(huge);
        QVERIFY(file.open(QIODevice::WriteOnly));
        QVERIFY(file.write("{\"format\": \"gaitlab-session\", ") > 0);
        QVERIFY(file.resize(400LL * 1024 * 1024));
    }
    QString error;
    QVERIFY(!SessionFile::load(huge, &error));
    QVERIFY2(error.contains(QStringLiteral("419430400 bytes is larger than a session file can be")),
             qPrintable(error));

    // One byte over the limit, and the in-memory variant.
    QByteArray over(SessionFile::kMaxBytes + 1, ' ');
    QVERIFY(!SessionFile::fromJson(over, &error));
    QVERIFY2(error.contains(QStringLiteral("at most 16777216 bytes")), qPrintable(error));
    const QString justOver = dir.filePath(QStringLiteral("over.gaitlab"));
    QVERIFY(writeAll(justOver, over));
    QVERIFY(!SessionFile::load(justOver, &error));
    QVERIFY2(error.contains(QStringLiteral("16777217 bytes")), qPrintable(error));

    // Exactly at the limit is allowed (a valid file padded with whitespace).
    QByteArray padded = validJson();
    padded.append(QByteArray(SessionFile::kMaxBytes - padded.size(), ' '));
    const QString atLimit = dir.filePath(QStringLiteral("limit.gaitlab"));
    QVERIFY(writeAll(atLimit, padded));
    QVERIFY2(SessionFile::load(atLimit, &error), qPrintable(error));
}

void TestSessionFile::refusesThingsThatAreNotFiles()
{
    QTemporaryDir dir;
    QString error;
    QVERIFY(!SessionFile::load(dir.filePath(QStringLiteral("absent.gaitlab")), &error));
    QVERIFY2(error.endsWith(QStringLiteral("no such file")), qPrintable(error));
    QVERIFY(!SessionFile::load(dir.path(), &error));
    QVERIFY2(error.endsWith(QStringLiteral("not a regular file")), qPrintable(error));
    // Endless devices would otherwise be read up to the limit.
    QVERIFY(!SessionFile::load(QStringLiteral("/dev/zero"), &error));
    QVERIFY2(error.endsWith(QStringLiteral("not a regular file")), qPrintable(error));
    // A file that cannot be read.
    const QString locked = dir.filePath(QStringLiteral("locked.gaitlab"));
    QVERIFY(writeAll(locked, validJson()));
    QVERIFY(QFile::setPermissions(locked, QFileDevice::WriteOwner));
    openToOthers(dir);
    const int code = runInChild(
        [&locked] {
            QString message;
            return !SessionFile::load(locked, &message) && message.startsWith("cannot read") ? 0
                                                                                             : 1;
        },
        true);
    QCOMPARE(code, 0);
}

void TestSessionFile::saveThenLoad()
{
    QTemporaryDir dir;
    std::mt19937_64 rng(5);
    const Session session = randomSession(rng, true);
    const QString path = dir.filePath(QStringLiteral("s.gaitlab"));
    QString error;
    QVERIFY2(SessionFile::save(path, session, &error), qPrintable(error));
    const auto back = SessionFile::load(path, &error);
    QVERIFY2(back, qPrintable(error));
    QVERIFY(sameSession(session, *back));
    // Overwriting replaces the content and leaves no temporary files behind.
    const Session other = randomSession(rng, false);
    QVERIFY2(SessionFile::save(path, other, &error), qPrintable(error));
    QVERIFY(sameSession(other, *SessionFile::load(path, &error)));
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("s.gaitlab")});
}

void TestSessionFile::saveThroughSymlinkWritesTheTarget()
{
    QTemporaryDir dir;
    const QString target = dir.filePath(QStringLiteral("target.gaitlab"));
    const QString link = dir.filePath(QStringLiteral("link.gaitlab"));
    QVERIFY(writeAll(target, validJson()));
    QVERIFY(QFile::link(target, link));
    std::mt19937_64 rng(10);
    const Session session = randomSession(rng, true);
    QString error;
    QVERIFY2(SessionFile::save(link, session, &error), qPrintable(error));
    QVERIFY(QFileInfo(link).isSymLink());
    QVERIFY(sameSession(*SessionFile::load(target, &error), session));
}

void TestSessionFile::saveRefusesInvalidSessionAndKeepsOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.gaitlab"));
    const QByteArray old = validJson();
    QVERIFY(writeAll(path, old));

    std::mt19937_64 rng(6);
    Session nonFinite = randomSession(rng, true);
    nonFinite.state->y[2] = std::numeric_limits<double>::quiet_NaN();
    Session outOfRange = randomSession(rng, false);
    outOfRange.settings.dt = 2.0;
    Session wrongMethod = randomSession(rng, true);
    wrongMethod.state->method = wrongMethod.method == Method::Plm ? Method::Snm : Method::Plm;
    const std::pair<Session, QString> cases[] = {
        {nonFinite, QStringLiteral(R"(state.y[2] must be a number, not the string "nan")")},
        {outOfRange, QStringLiteral("settings.dt = 2 is outside the allowed range")},
        {wrongMethod, QStringLiteral("state.method is")}};
    for (const auto &[session, expected] : cases) {
        QString error;
        QVERIFY(!SessionFile::save(path, session, &error));
        QVERIFY2(error.contains(expected), qPrintable(error));
        QCOMPARE(readAll(path), old);
    }
}

void TestSessionFile::failedSaveInReadOnlyFolderKeepsOldFile()
{
    QTemporaryDir dir;
    openToOthers(dir);
    const QString folder = dir.filePath(QStringLiteral("readonly"));
    QVERIFY(QDir().mkpath(folder));
    const QString path = folder + QStringLiteral("/s.gaitlab");
    const QByteArray old = validJson();
    QVERIFY(writeAll(path, old));
    // Even the file itself is writable: QSaveFile needs the folder for its temporary file.
    QVERIFY(QFile::setPermissions(path, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                            QFileDevice::ReadOther | QFileDevice::WriteOther));
    QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::ExeOwner |
                                              QFileDevice::ReadOther | QFileDevice::ExeOther));
    const int code = runInChild(
        [&path] {
            std::mt19937_64 rng(7);
            QString error;
            const bool saved = SessionFile::save(path, randomSession(rng, true), &error);
            return !saved && error.startsWith(QStringLiteral("cannot write ") + path) ? 0 : 1;
        },
        true);
    QVERIFY(QFile::setPermissions(folder, QFileDevice::ReadOwner | QFileDevice::WriteOwner |
                                              QFileDevice::ExeOwner));
    QCOMPARE(code, 0);
    QCOMPARE(readAll(path), old);
    QCOMPARE(QDir(folder).entryList(QDir::Files), QStringList{QStringLiteral("s.gaitlab")});
}

void TestSessionFile::failedSaveOnFullDiskKeepsOldFile()
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("s.gaitlab"));
    const QByteArray old = validJson();
    QVERIFY(writeAll(path, old));
    // A file-size limit makes the write fail part-way, as a full disk does (root included).
    const int code = runInChild(
        [&path] {
            signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{1024, 1024};
            if (setrlimit(RLIMIT_FSIZE, &limit) != 0)
                return 2;
            std::mt19937_64 rng(8);
            Session big = randomSession(rng, true);
            big.name = QString(200, QChar(0x00e9));
            QString error;
            const bool saved = SessionFile::save(path, big, &error);
            return !saved && error.startsWith(QStringLiteral("cannot write ") + path) ? 0 : 1;
        },
        false);
    QCOMPARE(code, 0);
    QCOMPARE(readAll(path), old);
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("s.gaitlab")});
}

void TestSessionFile::failedSaveToMissingFolderOrDevice()
{
    QTemporaryDir dir;
    std::mt19937_64 rng(9);
    const Session session = randomSession(rng, true);
    QString error;
    QVERIFY(!SessionFile::save(dir.filePath(QStringLiteral("no/such/folder/s.gaitlab")), session,
                               &error));
    QVERIFY2(error.startsWith(QStringLiteral("cannot write")), qPrintable(error));
    // A path through a regular file cannot be created, whoever runs the test.
    const QString file = dir.filePath(QStringLiteral("plain"));
    QVERIFY(writeAll(file, "x"));
    QVERIFY(!SessionFile::save(file + QStringLiteral("/s.gaitlab"), session, &error));
    QCOMPARE(readAll(file), QByteArray("x"));
    // QSaveFile would write straight into /dev/full and report success.
    QVERIFY(!SessionFile::save(QStringLiteral("/dev/full"), session, &error));
    QVERIFY2(error.contains(QStringLiteral("not a regular file")), qPrintable(error));
    QVERIFY(!SessionFile::save(dir.path(), session, &error));
    QVERIFY(QDir(dir.path()).exists());
}

QTEST_GUILESS_MAIN(TestSessionFile)
#include "tst_sessionfile.moc"
