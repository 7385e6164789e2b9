// gaitlab: the GaitLab window.
//   gaitlab [--method plm|snm] [--dphi VALUE] [--seed N] [--speed F] [--run]
//   gaitlab --screenshot FILE.png|.jpg|.svg [--method …] [--dphi …] [--iterations N] [--size WxH]
//   gaitlab --record FILE.gif|.mp4 --seconds S [--view NAME] [--speed F] [as --screenshot]
//   gaitlab --figures DIR [--only fig14,fig15,…] [--seed N]   (thesis figures, issue 12)
//   any of them with the body of SPEC §12: [--legs 4|6|8] [--gait NAME] [--theta VALUE]
//   [--fail-leg N …] [--fail-at ITERATION] [--no-adapt]
#include <algorithm>
#include <cstdio>
#include <optional>
#include <string>

#include <unistd.h>

#include <QApplication>
#include <QCommandLineParser>
#include <QRegularExpression>
#include <QTimer>

#include "animationrecorder.h"
#include "atomicfile.h"
#include "bodyoptions.h"
#include "gaitspec.h"
#include "mainwindow.h"
#include "settings.h"
#include "simulation.h"
#include "thesisfigures.h"
#include "viewexporter.h"

namespace {

int fail(const QString &message)
{
    std::fprintf(stderr, "error: %s\n", qPrintable(message));
    return 2;
}

// Options that need no screen: without a display (and without the user choosing a platform)
// they run on the offscreen platform instead of aborting in the xcb plugin.
bool wantsNoScreen(int argc, char *argv[])
{
    for (int i = 1; i < argc; ++i) {
        const QByteArray arg(argv[i]);
        for (const char *option :
             {"-h", "--help", "--help-all", "-v", "--version", "--screenshot", "--record"})
            if (arg == option || arg.startsWith(QByteArray(option) + '='))
                return true;
    }
    return false;
}

} // namespace

int main(int argc, char *argv[])
{
    ThesisFigures::preferOffscreen(argc, argv);
    if (wantsNoScreen(argc, argv) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM") &&
        qEnvironmentVariableIsEmpty("DISPLAY") && qEnvironmentVariableIsEmpty("WAYLAND_DISPLAY"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QApplication::setOrganizationName(QStringLiteral("GaitLab"));
    QApplication::setApplicationName(QStringLiteral("GaitLab"));
    QApplication::setApplicationVersion(QStringLiteral(PROJECT_VERSION));
    QGuiApplication::setDesktopFileName(QStringLiteral(GAITLAB_APP_ID));

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "GaitLab: self-organizing gait generation for hexapods. The window shows a Matsuoka CPG\n"
        "and its learner, the phase-learning method (PLM) or the special-norm method (SNM),\n"
        "learning a gait while you steer it: the limit cycle, the phase circle, the pulses, the\n"
        "walking hexapod and its gait diagram. gaitlab-cli(1) runs the same learners headless."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption method({QStringLiteral("m"), QStringLiteral("method")},
                                    QStringLiteral("Learner: plm or snm."),
                                    QStringLiteral("method"));
    const QCommandLineOption dphi(
        QStringLiteral("dphi"),
        QStringLiteral("Phase offset: radians, pi/3-style, wave, transition or tripod."),
        QStringLiteral("value"));
    const QCommandLineOption seed(QStringLiteral("seed"),
                                  QStringLiteral("Seed of the initial weights."),
                                  QStringLiteral("n"));
    const QCommandLineOption speed(QStringLiteral("speed"),
                                   QStringLiteral("Speed factor, 1 = 100 iterations per second."),
                                   QStringLiteral("factor"));
    const QCommandLineOption run(QStringLiteral("run"),
                                 QStringLiteral("Start learning immediately."));
    const QCommandLineOption screenshot(
        QStringLiteral("screenshot"),
        QStringLiteral(
            "Learn, render the window to FILE (.png, .jpg or .svg by its suffix) and exit."),
        QStringLiteral("file"));
    const QCommandLineOption iterations(
        QStringLiteral("iterations"),
        QStringLiteral("Iterations to learn before the screenshot (default 20000)."),
        QStringLiteral("n"), QStringLiteral("20000"));
    const QCommandLineOption size(
        QStringLiteral("size"),
        QStringLiteral("Window size for the screenshot, WxH (default 1600x1000)."),
        QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    const QCommandLineOption figures(
        QStringLiteral("figures"),
        QStringLiteral("Write the thesis's results figures and Table 6 into DIR and exit."),
        QStringLiteral("dir"));
    const QCommandLineOption only(QStringLiteral("only"),
                                  QStringLiteral("With --figures: only these, e.g. fig14,fig15."),
                                  QStringLiteral("figNN,..."));
    const QCommandLineOption record(
        QStringLiteral("record"),
        QStringLiteral("Learn, then record an animation to FILE (.gif, or .mp4 with ffmpeg) and "
                       "exit."),
        QStringLiteral("file"));
    const QCommandLineOption seconds(
        QStringLiteral("seconds"),
        QStringLiteral("Length of the --record animation in seconds (default 10, at most 600), "
                       "at --speed (default 1)."),
        QStringLiteral("s"), QStringLiteral("10"));
    const QCommandLineOption viewOption(
        QStringLiteral("view"),
        QStringLiteral("What --record shows: %1 (default hexapod).")
            .arg(MainWindow::viewNames().join(QStringLiteral(", "))),
        QStringLiteral("name"), QStringLiteral("hexapod"));
    // SPEC §12: the body, the gait family and lost legs, as gaitlab-cli takes them.
    const QCommandLineOption legs(QStringLiteral("legs"),
                                  QStringLiteral("Legs of the body: 4, 6 (default) or 8."),
                                  QStringLiteral("n"));
    const QCommandLineOption gait(
        QStringLiteral("gait"),
        QStringLiteral("A named gait of the body (sets dphi and theta): wave, alternating; 6 legs "
                       "tripod, transition, ripple; 4 legs trot, walk, bound."),
        QStringLiteral("name"));
    const QCommandLineOption theta(
        QStringLiteral("theta"),
        QStringLiteral("Contralateral offset in [0, 2pi), written as --dphi (default pi)."),
        QStringLiteral("value"));
    const QCommandLineOption failLeg(QStringLiteral("fail-leg"),
                                     QStringLiteral("A leg that fails at --fail-at (repeatable)."),
                                     QStringLiteral("n"));
    const QCommandLineOption failAt(
        QStringLiteral("fail-at"),
        QStringLiteral("Iteration at which the --fail-leg legs fail (default 0)."),
        QStringLiteral("n"));
    const QCommandLineOption noAdapt(QStringLiteral("no-adapt"),
                                     QStringLiteral("Keep the gait when legs fail."));
    parser.addOptions({method, dphi, seed, speed, run, screenshot, iterations, size, figures, only,
                       record, seconds, viewOption, legs, gait, theta, failLeg, failAt, noAdapt});
    // parse(), not process(): a bad command line exits 2 with one "error:" line, like the CLI.
    if (!parser.parse(QApplication::arguments()))
        return fail(parser.errorText());
    if (parser.isSet(QStringLiteral("help")))
        parser.showHelp(0);
    if (parser.isSet(QStringLiteral("version")))
        parser.showVersion();
    for (const QString &name : parser.optionNames())
        if (name != QStringLiteral("fail-leg") && parser.optionNames().count(name) > 1)
            return fail(QStringLiteral("--%1 is given more than once").arg(name));
    if (!parser.positionalArguments().isEmpty())
        return fail(
            QStringLiteral("unexpected argument %1").arg(parser.positionalArguments().first()));

    const bool recording = parser.isSet(record);
    if (recording && parser.isSet(screenshot))
        return fail(QStringLiteral("--record and --screenshot are separate runs; give one"));
    if (!recording)
        for (const QCommandLineOption *only : {&seconds, &viewOption})
            if (parser.isSet(*only))
                return fail(
                    QStringLiteral("--%1 applies to --record only").arg(only->names().constLast()));
    const bool shooting = parser.isSet(screenshot) || parser.isSet(figures) || recording;
    MainWindow window;
    window.setPersistent(!shooting);
    if (!shooting)
        window.restorePersistentState();

    Session session = window.currentSession();
    session.state.reset();
    bool changed = false;
    // The body first: gait names and leg numbers are the body's (SPEC §12); the rules are
    // gaitlab-cli's (bodyoptions.h).
    if (const QString error = parseLegsOption(parser, &session.legs); !error.isEmpty())
        return fail(error);
    if (parser.isSet(legs)) {
        session.failedLegs.reset();
        changed = true;
    }
    gaitlab::GaitSpec angles{session.dphi, session.theta};
    if (const QString error = parseGaitOption(parser, session.legs, &angles); !error.isEmpty())
        return fail(error);
    if (const QString error = parseThetaOption(parser, &angles.theta); !error.isEmpty())
        return fail(error);
    session.dphi = angles.dphi;
    session.theta = angles.theta;
    changed = changed || parser.isSet(gait) || parser.isSet(theta);
    gaitlab::LegMask failing;
    std::int64_t failAtIteration = 0;
    if (const QString error = parseFailureOptions(parser, session.legs, &failing, &failAtIteration);
        !error.isEmpty())
        return fail(error);
    if (parser.isSet(noAdapt)) {
        session.adapt = false;
        changed = true;
    }
    if (parser.isSet(method)) {
        const auto parsed = gaitlab::parseMethod(parser.value(method).toStdString());
        if (!parsed)
            return fail(
                QStringLiteral("--method must be plm or snm, not '%1'").arg(parser.value(method)));
        session.method = *parsed;
        changed = true;
    }
    if (parser.isSet(dphi)) {
        const std::string text = parser.value(dphi).toStdString();
        // A gait name gives the body's own dphi (an octopod's wave is pi/4).
        const auto named = gaitlab::findGait(session.legs, text);
        const auto parsed = named                       ? std::optional<double>(named->dphi)
                            : gaitlab::isGaitName(text) ? std::nullopt
                                                        : gaitlab::parseDphi(text);
        if (!parsed)
            return fail(QStringLiteral("--dphi '%1' is not a number, a pi fraction or a gait name")
                            .arg(parser.value(dphi)));
        if (const auto error = gaitlab::validateDphi(*parsed))
            return fail(QString::fromStdString(*error));
        session.dphi = *parsed;
        changed = true;
    }
    if (parser.isSet(seed)) {
        // Digits only, the range of gaitlab-cli and of the session files.
        bool ok = QRegularExpression(QStringLiteral("^[0-9]{1,20}$"))
                      .match(parser.value(seed))
                      .hasMatch();
        session.seed = parser.value(seed).toULongLong(&ok);
        if (!ok)
            return fail(QStringLiteral("--seed must be a whole number in [0, "
                                       "18446744073709551615], not '%1'")
                            .arg(parser.value(seed)));
        changed = true;
    }
    if (parser.isSet(figures) || parser.isSet(only))
        return parser.isSet(figures)
                   ? ThesisFigures::runCommandLine(parser.value(figures), parser.value(only),
                                                   parser.isSet(seed) ? session.seed : 1)
                   : fail(QStringLiteral("--only applies to --figures only"));
    if (changed) {
        session.name.clear();
        QString error;
        if (!window.applySession(session, &error))
            return fail(error);
    }
    if (failing.any())
        window.simulation()->scheduleLegFailure(failing, failAtIteration);
    if (parser.isSet(speed)) {
        bool ok = false;
        const double factor = parser.value(speed).toDouble(&ok);
        if (!ok || !(factor >= Simulation::kMinSpeed && factor <= Simulation::kMaxSpeed))
            return fail(QStringLiteral("--speed must be in [%1, %2]")
                            .arg(Simulation::kMinSpeed)
                            .arg(Simulation::kMaxSpeed));
        window.simulation()->setSpeed(factor);
    }

    if (!shooting)
        for (const QCommandLineOption *only : {&iterations, &size})
            if (parser.isSet(*only))
                return fail(QStringLiteral("--%1 applies to --screenshot only")
                                .arg(only->names().constLast()));
    if (shooting) {
        const QRegularExpressionMatch match =
            QRegularExpression(QStringLiteral("^(\\d{1,6})x(\\d{1,6})$")).match(parser.value(size));
        // Larger images crash Qt's painter or take gigabytes (99999x99999 is 37 GB); below
        // the window's minimum size the window would not shrink to it.
        constexpr int kMaxSide = 8192;
        const QSize minimum = MainWindow::kMinimumSize;
        if (!match.hasMatch())
            return fail(QStringLiteral("--size must be WxH in pixels, e.g. 1600x1000; not '%1'")
                            .arg(parser.value(size)));
        const int width = match.captured(1).toInt(), height = match.captured(2).toInt();
        if (width < minimum.width() || height < minimum.height())
            return fail(QStringLiteral("--size %1 is below the window's minimum %2x%3")
                            .arg(parser.value(size))
                            .arg(minimum.width())
                            .arg(minimum.height()));
        if (width > kMaxSide || height > kMaxSide)
            return fail(QStringLiteral("--size %1 is above the maximum %2x%2")
                            .arg(parser.value(size))
                            .arg(kMaxSide));
        bool secondsOk = false;
        const double length = parser.value(seconds).toDouble(&secondsOk);
        if (recording) {
            if (!secondsOk)
                return fail(QStringLiteral("--seconds must be a number, not '%1'")
                                .arg(parser.value(seconds)));
            if (const QString refusal = AnimationRecorder::check(parser.value(record), length);
                !refusal.isEmpty())
                return fail(refusal);
            if (!MainWindow::viewNames().contains(parser.value(viewOption)))
                return fail(QStringLiteral("--view must be one of %1, not '%2'")
                                .arg(MainWindow::viewNames().join(QStringLiteral(", ")),
                                     parser.value(viewOption)));
        }
        bool ok = false;
        const qlonglong count = parser.value(iterations).toLongLong(&ok);
        // The range of gaitlab-cli learn (about 40 minutes at 250 ns a step).
        constexpr qlonglong kMaxIterations = 10'000'000'000LL;
        if (!ok || count < 0 || count > kMaxIterations)
            return fail(QStringLiteral("--iterations must be a whole number in [0, 1e10], not "
                                       "'%1'")
                            .arg(parser.value(iterations)));
        // Refused before any work: a device is never replaced.
        if (const QString refusal =
                AtomicFile::checkTarget(parser.value(recording ? record : screenshot));
            !refusal.isEmpty())
            return fail(refusal);
        if (!recording && ViewExporter::formatForPath(parser.value(screenshot)).isEmpty())
            return fail(QStringLiteral("--screenshot %1: the format comes from the suffix, one of "
                                       ".png, .jpg, .jpeg or .svg")
                            .arg(parser.value(screenshot)));
        window.arrangeForSize(QSize(width, height));
        window.resize(width, height);
        window.show();
        QApplication::processEvents();
        for (qlonglong done = 0; done < count;) {
            const qlonglong chunk = std::min<qlonglong>(count - done, 1'000'000);
            window.simulation()->step(chunk);
            done += chunk;
            if (count >= 10'000'000)
                std::fprintf(stderr, "progress: %lld/%lld iterations\n", done, count);
        }
        window.resize(width, height);
        QApplication::processEvents();
        window.refreshViews();
        QApplication::processEvents();
        QString error;
        if (recording) {
            // A text progress bar on stderr, redrawn in place on a terminal.
            const bool terminal = isatty(fileno(stderr));
            int shown = -1;
            const bool ok = window.recordAnimation(
                parser.value(viewOption), parser.value(record), length, &error,
                [terminal, &shown](int frame, int frames) {
                    const int percent = 100 * frame / frames;
                    if (percent == shown || (!terminal && percent % 10 != 0))
                        return;
                    shown = percent;
                    const int bar = percent * 30 / 100;
                    std::fprintf(stderr, "%srecording [%s%s] %3d%% (%d/%d frames)%s",
                                 terminal ? "\r" : "", std::string(bar, '#').c_str(),
                                 std::string(30 - bar, '.').c_str(), percent, frame, frames,
                                 terminal && frame < frames ? "" : "\n");
                });
            if (!ok)
                return fail(error);
        } else if (!ViewExporter::saveImage(&window, parser.value(screenshot), 1.0, &error)) {
            return fail(error);
        }
        if (const auto &divergence = window.simulation()->divergence())
            std::fprintf(stderr, "gaitlab: %s\n",
                         qPrintable(window.simulation()->divergenceMessage()));
        return 0;
    }

    window.show();
    QTimer::singleShot(0, &window, [&window, &parser, &run] {
        window.offerRecovery();
        window.startAutosave();
        if (parser.isSet(run))
            window.simulation()->play();
    });
    return app.exec();
}
