// Autosave: the interval save, recovery after a real crash (a child process that aborts),
// a clean exit leaving nothing to recover, and failures reported rather than swallowed.

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <cstdlib>
#include <limits>
#include <memory>

#include <sys/wait.h>
#include <unistd.h>

#include "autosave.h"
#include "learner.h"

namespace {

Session sessionWithState(std::uint64_t seed, std::int64_t iterations)
{
    Session session;
    session.method = gaitlab::Method::Plm;
    session.dphi = gaitlab::kPi / 3.0;
    session.seed = seed;
    session.settings.mu = 4.5;
    session.name = QStringLiteral("overnight run");
    gaitlab::Learner learner(session.method, session.settings, session.dphi, seed);
    learner.step(iterations);
    session.state = learner.state();
    return session;
}

void expectSame(const Session &a, const Session &b)
{
    QCOMPARE(SessionFile::toJson(a), SessionFile::toJson(b));
}

} // namespace

class TestAutosave : public QObject
{
    Q_OBJECT

private slots:
    void defaults();
    void saveNowThenRecover();
    void cleanExitLeavesNothingToRecover();
    void intervalSavesWithTheLatestSession();
    void recoversAfterACrash();
    void discardRecovery();
    void corruptAutosaveIsReportedNotLoaded();
    void failedSaveIsReportedAndKeepsThePreviousAutosave();
    void noSourceWritesNothing();
    void twoWindowsKeepTheirOwnAutosaves();
    void adoptedRecoveryStaysUntilReplaced();
};

void TestAutosave::defaults()
{
    QStandardPaths::setTestModeEnabled(true);
    Autosave autosave;
    QCOMPARE(autosave.interval(), 60000);
    QCOMPARE(autosave.directory(),
             QStandardPaths::writableLocation(QStandardPaths::AppDataLocation));
    QVERIFY(!autosave.directory().isEmpty());
    QVERIFY(autosave.filePath().startsWith(autosave.directory()));
    autosave.setInterval(250);
    QCOMPARE(autosave.interval(), 250);
}

void TestAutosave::saveNowThenRecover()
{
    QTemporaryDir dir;
    const Session session = sessionWithState(3, 1500);
    {
        Autosave autosave;
        autosave.setDirectory(dir.path() + QStringLiteral("/created/on/demand"));
        autosave.setSource([&session] { return session; });
        QSignalSpy failed(&autosave, &Autosave::saveFailed);
        autosave.saveNow();
        QCOMPARE(failed.count(), 0);
    }
    // A new object (the next start) finds it: no clean exit was marked.
    Autosave next;
    next.setDirectory(dir.path() + QStringLiteral("/created/on/demand"));
    QString error;
    const auto recovered = next.recoverable(&error);
    QVERIFY2(recovered, qPrintable(error));
    expectSame(*recovered, session);
}

void TestAutosave::cleanExitLeavesNothingToRecover()
{
    QTemporaryDir dir;
    {
        Autosave autosave;
        autosave.setDirectory(dir.path());
        autosave.setSource([] { return sessionWithState(4, 100); });
        autosave.saveNow();
        QVERIFY(QFile::exists(autosave.filePath()));
        autosave.markCleanExit();
        QVERIFY(!QFile::exists(autosave.filePath()));
    }
    Autosave next;
    next.setDirectory(dir.path());
    QString error = QStringLiteral("unchanged");
    QVERIFY(!next.recoverable(&error));
    QCOMPARE(error, QStringLiteral("unchanged"));
}

void TestAutosave::intervalSavesWithTheLatestSession()
{
    QTemporaryDir dir;
    Autosave autosave;
    autosave.setDirectory(dir.path());
    autosave.setInterval(20);
    int calls = 0;
    autosave.setSource([&calls] {
        ++calls;
        return sessionWithState(5, 10 * calls);
    });
    autosave.start();
    QTRY_VERIFY_WITH_TIMEOUT(calls >= 3, 5000);
    autosave.stop();
    const int last = calls;
    QTest::qWait(100);
    QCOMPARE(calls, last); // stop() stops
    const auto recovered = autosave.recoverable();
    QVERIFY(recovered);
    QCOMPARE(recovered->state->iteration, std::int64_t(10 * last));
}

void TestAutosave::recoversAfterACrash()
{
    QTemporaryDir dir;
    const Session session = sessionWithState(6, 2500);
    const pid_t pid = fork();
    if (pid == 0) {
        // The child runs the timer-driven autosave, then crashes without any clean-up.
        Autosave autosave;
        autosave.setDirectory(dir.path());
        autosave.setInterval(10);
        autosave.setSource([&session] { return session; });
        autosave.start();
        for (int i = 0; i < 500 && !QFile::exists(autosave.filePath()); ++i)
            QTest::qWait(10);
        std::signal(SIGABRT, SIG_DFL);
        std::abort();
    }
    int status = 0;
    QCOMPARE(waitpid(pid, &status, 0), pid);
    QVERIFY(WIFSIGNALED(status));
    QCOMPARE(WTERMSIG(status), SIGABRT);

    Autosave next;
    next.setDirectory(dir.path());
    QString error;
    const auto recovered = next.recoverable(&error);
    QVERIFY2(recovered, qPrintable(error));
    expectSame(*recovered, session);
    // The recovered state resumes in a learner.
    gaitlab::Learner learner(recovered->method, recovered->settings, recovered->dphi,
                             recovered->seed);
    QVERIFY(!learner.restore(*recovered->state));
    QCOMPARE(learner.iteration(), std::int64_t(2500));
}

void TestAutosave::discardRecovery()
{
    QTemporaryDir dir;
    Autosave autosave;
    autosave.setDirectory(dir.path());
    autosave.setSource([] { return sessionWithState(7, 10); });
    autosave.saveNow();
    QVERIFY(autosave.recoverable());
    autosave.discardRecovery();
    QVERIFY(!autosave.recoverable());
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList());
}

void TestAutosave::corruptAutosaveIsReportedNotLoaded()
{
    QTemporaryDir dir;
    Autosave autosave;
    autosave.setDirectory(dir.path());
    QFile file(autosave.filePath());
    QVERIFY(file.open(QIODevice::WriteOnly));
    file.write("{\"format\": \"gaitlab-session\", \"version\": 1, \"meth");
    file.close();
    QString error;
    QVERIFY(!autosave.recoverable(&error));
    QVERIFY2(error.contains(QStringLiteral("invalid JSON")), qPrintable(error));
    QVERIFY(error.startsWith(autosave.filePath()));
}

void TestAutosave::failedSaveIsReportedAndKeepsThePreviousAutosave()
{
    QTemporaryDir dir;
    Autosave autosave;
    autosave.setDirectory(dir.path());
    Session current = sessionWithState(8, 300);
    autosave.setSource([&current] { return current; });
    autosave.saveNow();
    const Session saved = current;

    // A diverged learner would hand over a non-finite state: refused, reported, old kept.
    current.state->y[1] = std::numeric_limits<double>::infinity();
    QSignalSpy failed(&autosave, &Autosave::saveFailed);
    autosave.saveNow();
    QCOMPARE(failed.count(), 1);
    const QString message = failed.at(0).at(0).toString();
    QVERIFY2(message.contains(QStringLiteral("state.y[1]")), qPrintable(message));
    expectSame(*autosave.recoverable(), saved);

    // A folder that cannot be created (a regular file is in the way).
    QFile blocker(dir.filePath(QStringLiteral("blocker")));
    QVERIFY(blocker.open(QIODevice::WriteOnly));
    blocker.close();
    autosave.setDirectory(blocker.fileName() + QStringLiteral("/sub"));
    autosave.saveNow();
    QCOMPARE(failed.count(), 2);
    QVERIFY2(failed.at(1).at(0).toString().contains(QStringLiteral("cannot create the folder")),
             qPrintable(failed.at(1).at(0).toString()));
}

void TestAutosave::noSourceWritesNothing()
{
    QTemporaryDir dir;
    Autosave autosave;
    autosave.setDirectory(dir.path());
    QSignalSpy failed(&autosave, &Autosave::saveFailed);
    autosave.saveNow();
    QCOMPARE(failed.count(), 0);
    QVERIFY(!QFile::exists(autosave.filePath()));
}

// Issue 10: two windows never share an autosave, quitting one leaves the other's, and a
// running window's autosave is never offered as an orphan.
void TestAutosave::twoWindowsKeepTheirOwnAutosaves()
{
    QTemporaryDir dir;
    const Session first = sessionWithState(11, 100);
    const Session second = sessionWithState(12, 200);
    auto a = std::make_unique<Autosave>();
    Autosave b;
    a->setDirectory(dir.path());
    b.setDirectory(dir.path());
    a->setSource([&first] { return first; });
    b.setSource([&second] { return second; });
    a->saveNow();
    b.saveNow();
    QVERIFY(a->filePath() != b.filePath());
    a->markCleanExit();
    QVERIFY(!QFile::exists(a->filePath()));
    QVERIFY(QFile::exists(b.filePath()));
    Autosave next;
    next.setDirectory(dir.path());
    QVERIFY(next.orphans().isEmpty()); // b is running
    QVERIFY(!next.recoverable());
    // b's process dies without a clean exit (its lock goes with it): now b's file is one.
    const QString bPath = b.filePath();
    const pid_t pid = fork();
    if (pid == 0) {
        Autosave crashing;
        crashing.setDirectory(dir.path());
        crashing.setSource([&second] { return second; });
        crashing.saveNow();
        std::signal(SIGABRT, SIG_DFL);
        std::abort();
    }
    int status = 0;
    QCOMPARE(waitpid(pid, &status, 0), pid);
    const QStringList orphans = next.orphans();
    QCOMPARE(orphans.size(), 1);
    QVERIFY(orphans.first() != bPath);
    QString error;
    const auto recovered = SessionFile::load(orphans.first(), &error);
    QVERIFY2(recovered, qPrintable(error));
    expectSame(*recovered, second);
}

// Issue 10: the recovered session stays on disk, as the recovering window's own autosave,
// until that window's next autosave replaces it; a crash in between loses nothing.
void TestAutosave::adoptedRecoveryStaysUntilReplaced()
{
    QTemporaryDir dir;
    const Session session = sessionWithState(13, 700);
    {
        Autosave crashed;
        crashed.setDirectory(dir.path());
        crashed.setSource([&session] { return session; });
        crashed.saveNow();
    } // destroyed without a clean exit: what a crash leaves
    QString orphan;
    {
        Autosave recovering;
        recovering.setDirectory(dir.path());
        const QStringList orphans = recovering.orphans();
        QCOMPARE(orphans.size(), 1);
        orphan = orphans.first();
        QVERIFY(recovering.adopt(orphan));
        QVERIFY(!QFile::exists(orphan));
        QVERIFY(QFile::exists(recovering.filePath()));
        // Adopted means owned: no other window is offered it.
        Autosave other;
        other.setDirectory(dir.path());
        QVERIFY(other.orphans().isEmpty());
    } // the recovering window crashes before its first autosave
    Autosave after;
    after.setDirectory(dir.path());
    QString error;
    const auto again = after.recoverable(&error);
    QVERIFY2(again, qPrintable(error));
    expectSame(*again, session);
}

QTEST_GUILESS_MAIN(TestAutosave)
#include "tst_autosave.moc"
