#include "atomicfile.h"

#include <QFileInfo>

#include <cerrno>
#include <cstring>

namespace {

// Large enough that a trace of millions of rows costs few system calls.
constexpr qsizetype kChunkBytes = 1 << 16;

} // namespace

AtomicFile::AtomicFile(const QString &path) : m_path(path), m_file(path) {}

QString AtomicFile::checkTarget(const QString &path)
{
    const QFileInfo info(path);
    if (info.exists() && !info.isFile())
        return QStringLiteral("%1 is not a regular file").arg(path);
    return QString();
}

bool AtomicFile::open()
{
    m_error = checkTarget(m_path);
    if (failed())
        return false;
    errno = 0;
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Unbuffered)) {
        fail(m_file.errorString());
        return false;
    }
    return true;
}

void AtomicFile::fail(const QString &reason)
{
    // Qt says "Unknown error" for some failures that errno names (no space left, file too
    // large); the system's own words are the useful ones.
    const int code = errno;
    QString why = reason;
    if (code != 0 && (why.isEmpty() || why == QLatin1String("Unknown error")))
        why = QString::fromLocal8Bit(std::strerror(code));
    if (why.isEmpty())
        why = QStringLiteral("unknown error");
    m_error = QStringLiteral("cannot write %1: %2").arg(m_path, why);
}

bool AtomicFile::flushPending()
{
    if (m_pending.isEmpty())
        return true;
    errno = 0;
    const qint64 written = m_file.write(m_pending);
    if (written != m_pending.size()) {
        fail(m_file.errorString());
        m_file.cancelWriting();
        m_pending.clear();
        return false;
    }
    m_pending.clear();
    return true;
}

bool AtomicFile::write(const QByteArray &data)
{
    if (failed() || !m_file.isOpen())
        return false;
    m_pending.append(data);
    return m_pending.size() < kChunkBytes || flushPending();
}

bool AtomicFile::commit()
{
    if (failed() || !m_file.isOpen())
        return false;
    if (!flushPending())
        return false;
    errno = 0;
    if (!m_file.commit()) {
        fail(m_file.errorString());
        return false;
    }
    return true;
}

bool AtomicFile::save(const QString &path, const QByteArray &data, QString *error)
{
    AtomicFile file(path);
    if (file.open() && file.write(data) && file.commit())
        return true;
    if (error)
        *error = file.errorString();
    return false;
}
