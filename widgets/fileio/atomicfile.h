#pragma once

#include <QByteArray>
#include <QSaveFile>
#include <QString>

// Writes a file so that the path holds either the whole new content or what it held before:
// QSaveFile, unbuffered so that a full disk shows as a short write rather than a "successful"
// buffered flush, every write and the commit checked, the system's reason kept. A target that
// exists and is not a regular file (/dev/null, a FIFO, a folder) is refused, because renaming
// the temporary file over it would replace the device. Every file GaitLab writes goes here.
class AtomicFile
{
public:
    explicit AtomicFile(const QString &path);

    QString path() const { return m_path; }

    bool open();
    // Collected and written in large pieces; false from the first failure on.
    bool write(const QByteArray &data);
    // Writes what is left and renames the file into place; false leaves the old file intact.
    // Without a commit the temporary file goes with this object.
    bool commit();
    // "PATH is not a regular file" or "cannot write PATH: <the system's reason>".
    QString errorString() const { return m_error; }
    bool failed() const { return !m_error.isEmpty(); }

    // open + write + commit; on failure sets *error (if given).
    static bool save(const QString &path, const QByteArray &data, QString *error);
    // The refusal save() gives for path, or an empty string when path may be written.
    static QString checkTarget(const QString &path);

private:
    bool flushPending();
    void fail(const QString &reason);

    QString m_path;
    QSaveFile m_file;
    QByteArray m_pending;
    QString m_error;
};
