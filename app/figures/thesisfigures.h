#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <memory>

#include <QString>
#include <QStringList>

#include "figurepage.h"
#include "settings.h"

class Simulation;

// One regenerated results figure: the page (its panels are the window's own views where the
// window has one) and the caption that says what is plotted, which thesis figure it mirrors
// and the measured numbers beside the thesis's.
struct ThesisFigure
{
    QString id;    // "fig14"
    QString title; // one line
    std::unique_ptr<FigurePage> page;
    QString caption;
};

// The results figures of J. Feber's thesis (Figs. 1, 11-27) and its Table 6, regenerated from
// the core the window runs (issue 12): `gaitlab --figures DIR [--only figNN,...] [--seed N]` and
// File > Export thesis figures. Every run is seeded, so the same seed gives the same figures.
class ThesisFigures
{
public:
    using Progress = std::function<bool(int done, int total, const QString &step)>;

    explicit ThesisFigures(std::uint64_t seed = 1);
    ~ThesisFigures();

    // fig01, fig11 ... fig27 and table06, in thesis order.
    static QStringList ids();
    static QString citation();

    ThesisFigure build(const QString &id);

    // Writes figNN.png, figNN.svg, figNN.txt (and table06.csv/.md) for each id (all when
    // empty) and an index.html + README.md of what it wrote. progress is called before each
    // item and once at the end; returning false cancels. Returns false with a reason on
    // failure or cancel.
    bool generate(const QString &directory, const QStringList &ids, const Progress &progress,
                  QString *error);

    // The command line: validates --only, writes, prints one line per item and the total time
    // on stderr; returns the exit code (0, or 2 with one "error:" line).
    static int runCommandLine(const QString &directory, const QString &only, std::uint64_t seed);
    // Before QApplication: --figures, --only or --screenshot without a display use the offscreen
    // platform (unless QT_QPA_PLATFORM says otherwise).
    static void preferOffscreen(int argc, char **argv);

private:
    struct LearnRun;
    LearnRun &learnRun(gaitlab::Method method, int gait);

    ThesisFigure figure01();
    ThesisFigure phaseLearning(const QString &id);                       // 11, 12, 13
    ThesisFigure limitCycles(gaitlab::Method method, const QString &id); // 14, 23
    ThesisFigure pulses(gaitlab::Method method, const QString &id);      // 15, 24
    ThesisFigure filmstrip(gaitlab::Method method, const QString &id);   // 16, 25
    ThesisFigure phaseWeights(int gait, const QString &id);              // 17-19
    ThesisFigure trainingWeights(const QString &id);                     // 20, 21
    ThesisFigure figure22();
    ThesisFigure figure26();
    ThesisFigure figure27();

    std::uint64_t m_seed;
    gaitlab::Settings m_settings;
    std::map<int, std::unique_ptr<LearnRun>> m_runs;
};
