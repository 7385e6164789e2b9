#include "autosave.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QStandardPaths>

Autosave::Autosave(QObject *parent) : QObject(parent)
{
    m_timer.setInterval(kDefaultIntervalMs);
    connect(&m_timer, &QTimer::timeout, this, &Autosave::saveNow);
}

void Autosave::setDirectory(const QString &directory)
{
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
    return QDir(directory()).filePath(QStringLiteral("autosave.gaitlab"));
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
    QString error;
    if (!SessionFile::save(filePath(), m_source(), &error))
        emit saveFailed(tr("Autosave failed: %1").arg(error));
}

void Autosave::markCleanExit()
{
    m_timer.stop();
    discardRecovery();
}

std::optional<Session> Autosave::recoverable(QString *error) const
{
    const QString path = filePath();
    if (!QFileInfo::exists(path))
        return std::nullopt;
    return SessionFile::load(path, error);
}

void Autosave::discardRecovery()
{
    QFile::remove(filePath());
}
