#pragma once

#include <QTextStream>

#include <cstdint>

// Progress of a long gaitlab-cli run on stderr in tenths ("progress: 30% (3000000/10000000)"),
// only for runs of at least a million steps, so short runs stay silent.
class CliProgress
{
public:
    CliProgress(QTextStream &err, std::int64_t total) : m_err(err), m_total(total) {}
    void update(std::int64_t done);

private:
    QTextStream &m_err;
    std::int64_t m_total;
    std::int64_t m_lastTenth = 0;
};
