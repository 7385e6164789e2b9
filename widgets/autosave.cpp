#include "autosave.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

#include <atomic>

namespace {

std::atomic<int> g_nextAutosave{0};

} // namespace

Autosave::Autosave(QObject *parent)
    // The start time as well: a later process may get the pid of one that crashed.
    : QObject(parent), m_fileName(QStringLiteral("autosave-%1-%2-%3.gaitlab")
                                      .arg(QCoreApplication::applicationPid())
                                      .arg(QDateTime::currentMSecsSinceEpoch())
                                      .arg(g_nextAutosave++))
{
    m_timer.setInterval(kDefaultIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
}

// The lock goes (QLockFile's destructor), the file stays: an orphan for the next start.
Autosave::~Autosave() = default;

void Autosave::setDirectory(const QString &directory)
{
    if (directory == m_directory)
        return;
    m_lock.reset();
    m_directory = directory;
}

QString Autosave::directory() const
{
    // Resolved late: the application name that AppDataLocation depends on may be set after
    // this object is made.
    if (!m_directory.isEmpty())
        return m_directory;
    return QStandardPaths::writableLocation(QStandardPaths::AppDataLocation);
}

QString Autosave::filePath() const
{
    return QDir(directory()).filePath(m_fileName);
}

QString Autosave::lockPathFor(const QString &path)
{
    const QFileInfo info(path);
    // Hidden, so that a listing of the folder shows the sessions only.
    return info.dir().filePath(QLatin1Char('.') + info.fileName() + QStringLiteral(".lock"));
}

bool Autosave::lockOwnFile()
{
    if (m_lock)
        return true;
    auto lock = std::make_unique<QLockFile>(lockPathFor(filePath()));
    lock->setStaleLockTime(0); // stale only when its process is gone, however long it ran
    if (!lock->tryLock(0))
        return false;
    m_lock = std::move(lock);
    return true;
}

void Autosave::setInterval(int ms)
{
    m_timer.setInterval(ms < 1 ? 1 : ms);
}

void Autosave::setSource(std::function<Session()> source)
{
    m_source = std::move(source);
}

void Autosave::start()
{
    m_timer.start();
}

void Autosave::stop()
{
    m_timer.stop();
}

void Autosave::saveNow()
{
    if (!m_source)
        return;
    const QString dir = directory();
    if (dir.isEmpty() || !QDir().mkpath(dir)) {
        emit saveFailed(tr("Autosave failed: cannot create the folder %1").arg(dir));
        return;
    }
    if (!lockOwnFile()) {
        emit saveFailed(tr("Autosave failed: cannot lock %1").arg(lockPathFor(filePath())));
        return;
    }
    QString error;
    if (!SessionFile::save(filePath(), m_source(), &error))
        emit saveFailed(tr("Autosave failed: %1").arg(error));
}

void Autosave::markCleanExit()
{
    m_timer.stop();
    QFile::remove(filePath());
    m_lock.reset();
}

QStringList Autosave::orphans() const
{
    QDir dir(directory());
    // "autosave.gaitlab" is what versions before per-window autosaves wrote.
    const QFileInfoList files =
        dir.entryInfoList({QStringLiteral("autosave*.gaitlab")}, QDir::Files, QDir::Time);
    QStringList found;
    for (const QFileInfo &file : files) {
        if (file.fileName() == m_fileName)
            continue;
        // Held by a running window: not an orphan. Otherwise the probe takes the lock (a
        // dead process's lock is stale) and lets it go again.
        QLockFile probe(lockPathFor(file.filePath()));
        probe.setStaleLockTime(0);
        if (probe.tryLock(0))
            found << file.filePath();
    }
    return found;
}

std::optional<Session> Autosave::recoverable(QString *error) const
{
    if (QFileInfo::exists(filePath()))
        return SessionFile::load(filePath(), error);
    const QStringList candidates = orphans();
    if (candidates.isEmpty())
        return std::nullopt;
    return SessionFile::load(candidates.first(), error);
}

bool Autosave::adopt(const QString &path)
{
    if (path == filePath())
        return lockOwnFile();
    QLockFile theirs(lockPathFor(path));
    theirs.setStaleLockTime(0);
    if (!theirs.tryLock(0) || !lockOwnFile())
        return false;
    // rename() does not replace; this object's own file, if any, is older than the orphan.
    QFile::remove(filePath());
    return QFile::rename(path, filePath());
}

void Autosave::discard(const QString &path)
{
    QLockFile theirs(lockPathFor(path));
    theirs.setStaleLockTime(0);
    if (theirs.tryLock(0))
        QFile::remove(path);
}

void Autosave::discardRecovery()
{
    QFile::remove(filePath());
    for (const QString &path : orphans())
        discard(path);
}
