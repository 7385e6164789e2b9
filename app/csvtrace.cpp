#include "csvtrace.h"

CsvTrace::CsvTrace(const QString &path) : m_path(path), m_file(path) {}

bool CsvTrace::open(const QString &header, QTextStream &err)
{
    if (!enabled())
        return true;
    if (!m_file.open() || !m_file.write(header.toUtf8() + '\n')) {
        err << "error: " << m_file.errorString() << "\n";
        return false;
    }
    return true;
}

bool CsvTrace::write(const QString &row)
{
    return !enabled() || m_file.write(row.toUtf8() + '\n');
}

bool CsvTrace::commit(QTextStream &err)
{
    if (!enabled())
        return true;
    if (!m_file.commit()) {
        err << "error: " << m_file.errorString() << "\n";
        return false;
    }
    return true;
}
