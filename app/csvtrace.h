#pragma once

#include <QString>
#include <QTextStream>

#include "atomicfile.h"

// The CSV trace of a gaitlab-cli run. Written through AtomicFile, so the file at the path is
// either the whole trace or whatever was there before. With an empty path it writes nothing.
class CsvTrace
{
public:
    explicit CsvTrace(const QString &path);

    bool enabled() const { return !m_path.isEmpty(); }
    // Opens the file and writes the header; on failure prints one "error: ..." line.
    bool open(const QString &header, QTextStream &err);
    // False once a write failed (a full disk): the caller may stop early, commit() reports it.
    bool write(const QString &row);
    // Moves the finished trace into place; on failure prints one "error: ..." line.
    bool commit(QTextStream &err);

private:
    QString m_path;
    AtomicFile m_file;
};
