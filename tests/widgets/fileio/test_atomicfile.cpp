// AtomicFile, the one save path of the CLI and the window: the target holds either the whole
// new content or the old one, devices are never replaced, and every failure names the reason.

#include <gtest/gtest.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryDir>

#include <csignal>
#include <functional>
#include <sys/resource.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include "atomicfile.h"

namespace {

QByteArray readAll(const QString &path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

bool writePlain(const QString &path, const QByteArray &data)
{
    QFile file(path);
    return file.open(QIODevice::WriteOnly) && file.write(data) == data.size();
}

// Runs body in a child process (a file-size limit must not reach the test runner); returns
// the child's exit code.
int runInChild(const std::function<int()> &body)
{
    const pid_t pid = fork();
    if (pid == 0)
        _exit(body());
    int status = 0;
    waitpid(pid, &status, 0);
    return WIFEXITED(status) ? WEXITSTATUS(status) : 100;
}

} // namespace

TEST(AtomicFile, WritesInPiecesAndCommits)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("a.csv"));
    AtomicFile file(path);
    ASSERT_TRUE(file.open());
    QByteArray expected;
    for (int i = 0; i < 20000; ++i) {
        const QByteArray row = QByteArray::number(i) + ",0.125\n";
        expected += row;
        ASSERT_TRUE(file.write(row));
    }
    ASSERT_TRUE(file.commit()) << file.errorString().toStdString();
    EXPECT_EQ(readAll(path), expected);
    EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("a.csv")});
}

TEST(AtomicFile, RefusesTargetsThatAreNotRegularFiles)
{
    QTemporaryDir dir;
    const QString fifo = dir.filePath(QStringLiteral("fifo"));
    ASSERT_EQ(mkfifo(QFile::encodeName(fifo).constData(), 0600), 0);
    QString error;
    EXPECT_FALSE(AtomicFile::save(fifo, "x", &error));
    EXPECT_EQ(error, fifo + QStringLiteral(" is not a regular file"));
    struct stat info;
    ASSERT_EQ(stat(QFile::encodeName(fifo).constData(), &info), 0);
    EXPECT_TRUE(S_ISFIFO(info.st_mode));
    // Devices too: a rename over /dev/null would replace it (the check runs before anything
    // is created, so this is safe to try as root).
    EXPECT_FALSE(AtomicFile::save(QStringLiteral("/dev/null"), "x", &error));
    EXPECT_EQ(error, QStringLiteral("/dev/null is not a regular file"));
    EXPECT_FALSE(AtomicFile::save(dir.path(), "x", &error));
    EXPECT_TRUE(QFileInfo(dir.path()).isDir());
}

TEST(AtomicFile, FullDiskKeepsTheOldFileAndNamesTheReason)
{
    QTemporaryDir dir;
    const QString path = dir.filePath(QStringLiteral("t.csv"));
    ASSERT_TRUE(writePlain(path, "old\n"));
    // A file-size limit fails the write part-way, as a full disk does (root included).
    for (const qsizetype size : {qsizetype(5000), qsizetype(300000)}) {
        const int code = runInChild([&path, size] {
            std::signal(SIGXFSZ, SIG_IGN);
            const rlimit limit{4096, 4096};
            if (setrlimit(RLIMIT_FSIZE, &limit) != 0)
                return 2;
            AtomicFile file(path);
            if (!file.open())
                return 3;
            // Row by row, as a trace is written: a failure must stick until commit().
            const QByteArray row(100, 'x');
            for (qsizetype written = 0; written < size; written += row.size())
                file.write(row + '\n');
            if (file.commit())
                return 4;
            return file.errorString() == QStringLiteral("cannot write %1: File too large").arg(path)
                       ? 0
                       : 5;
        });
        EXPECT_EQ(code, 0) << "size " << size;
        EXPECT_EQ(readAll(path), QByteArray("old\n"));
        EXPECT_EQ(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("t.csv")});
    }
}

TEST(AtomicFile, MissingFolderNamesTheReason)
{
    QTemporaryDir dir;
    QString error;
    EXPECT_FALSE(AtomicFile::save(dir.filePath(QStringLiteral("no/such/x")), "x", &error));
    EXPECT_TRUE(error.startsWith(QStringLiteral("cannot write "))) << error.toStdString();
    EXPECT_FALSE(error.endsWith(QStringLiteral("Unknown error"))) << error.toStdString();
}
