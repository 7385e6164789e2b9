// gaitlab: the GaitLab window.
//   gaitlab [--method plm|snm] [--dphi VALUE] [--seed N] [--speed F] [--run]
//   gaitlab --screenshot FILE.png [--method …] [--dphi …] [--iterations N] [--size WxH]
#include <cstdio>

#include <QApplication>
#include <QCommandLineParser>
#include <QRegularExpression>
#include <QTimer>

#include "mainwindow.h"
#include "settings.h"
#include "simulation.h"
#include "viewexporter.h"

namespace {

int fail(const QString &message)
{
    std::fprintf(stderr, "error: %s\n", qPrintable(message));
    return 2;
}

} // namespace

int main(int argc, char *argv[])
{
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
        QStringLiteral("Learn, render the window to FILE.png and exit."), QStringLiteral("file"));
    const QCommandLineOption iterations(
        QStringLiteral("iterations"),
        QStringLiteral("Iterations to learn before the screenshot (default 20000)."),
        QStringLiteral("n"), QStringLiteral("20000"));
    const QCommandLineOption size(
        QStringLiteral("size"),
        QStringLiteral("Window size for the screenshot, WxH (default 1600x1000)."),
        QStringLiteral("WxH"), QStringLiteral("1600x1000"));
    parser.addOptions({method, dphi, seed, speed, run, screenshot, iterations, size});
    parser.process(app);
    if (!parser.positionalArguments().isEmpty())
        return fail(
            QStringLiteral("unexpected argument %1").arg(parser.positionalArguments().first()));

    const bool shooting = parser.isSet(screenshot);
    MainWindow window;
    window.setPersistent(!shooting);
    if (!shooting)
        window.restorePersistentState();

    Session session = window.currentSession();
    session.state.reset();
    bool changed = false;
    if (parser.isSet(method)) {
        const auto parsed = gaitlab::parseMethod(parser.value(method).toStdString());
        if (!parsed)
            return fail(
                QStringLiteral("--method must be plm or snm, not '%1'").arg(parser.value(method)));
        session.method = *parsed;
        changed = true;
    }
    if (parser.isSet(dphi)) {
        const auto parsed = gaitlab::parseDphi(parser.value(dphi).toStdString());
        if (!parsed)
            return fail(QStringLiteral("--dphi '%1' is not a number, a pi fraction or a gait name")
                            .arg(parser.value(dphi)));
        if (const auto error = gaitlab::validateDphi(*parsed))
            return fail(QString::fromStdString(*error));
        session.dphi = *parsed;
        changed = true;
    }
    if (parser.isSet(seed)) {
        bool ok = false;
        session.seed = parser.value(seed).toULongLong(&ok);
        if (!ok)
            return fail(
                QStringLiteral("--seed must be a whole number, not '%1'").arg(parser.value(seed)));
        changed = true;
    }
    if (changed) {
        session.name.clear();
        QString error;
        if (!window.applySession(session, &error))
            return fail(error);
    }
    if (parser.isSet(speed)) {
        bool ok = false;
        const double factor = parser.value(speed).toDouble(&ok);
        if (!ok || !(factor >= Simulation::kMinSpeed && factor <= Simulation::kMaxSpeed))
            return fail(QStringLiteral("--speed must be in [%1, %2]")
                            .arg(Simulation::kMinSpeed)
                            .arg(Simulation::kMaxSpeed));
        window.simulation()->setSpeed(factor);
    }

    if (shooting) {
        const QRegularExpressionMatch match =
            QRegularExpression(QStringLiteral("^(\\d{3,5})x(\\d{3,5})$")).match(parser.value(size));
        if (!match.hasMatch())
            return fail(QStringLiteral("--size must be WxH in pixels, e.g. 1600x1000"));
        bool ok = false;
        const qlonglong count = parser.value(iterations).toLongLong(&ok);
        if (!ok || count < 0)
            return fail(QStringLiteral("--iterations must be a whole number >= 0"));
        window.resize(match.captured(1).toInt(), match.captured(2).toInt());
        window.show();
        QApplication::processEvents();
        window.simulation()->step(count);
        window.resize(match.captured(1).toInt(), match.captured(2).toInt());
        QApplication::processEvents();
        window.refreshViews();
        QApplication::processEvents();
        QString error;
        if (!ViewExporter::savePng(&window, parser.value(screenshot), 1.0, &error))
            return fail(
                QStringLiteral("could not write %1: %2").arg(parser.value(screenshot), error));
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
