#include "csvtrace.h"

CsvTrace::CsvTrace(const QString &path) : m_path(path), m_file(path) {}

bool CsvTrace::open(const QString &header, QTextStream &err)
{
    if (!enabled())
        return true;
    if (!m_file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        err << "error: cannot write trace '" << m_path << "': " << m_file.errorString() << "\n";
        return false;
    }
    m_out.setDevice(&m_file);
    m_out << header << "\n";
    return true;
}

void CsvTrace::write(const QString &row)
{
    if (enabled())
        m_out << row << "\n";
}

bool CsvTrace::commit(QTextStream &err)
{
    if (!enabled())
        return true;
    m_out.flush();
    if (!m_file.commit()) {
        err << "error: cannot write trace '" << m_path << "': " << m_file.errorString() << "\n";
        return false;
    }
    return true;
}
