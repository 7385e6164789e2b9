#pragma once

#include <functional>
#include <optional>

#include <QObject>
#include <QString>
#include <QTimer>

#include "sessionfile.h"

// Periodically saves the current session to <directory>/autosave.gaitlab (atomically, through
// SessionFile). A clean exit removes that file, so a file found on the next start is what a
// crash left behind: recoverable() offers it, discardRecovery() drops it. Call recoverable()
// before start()/saveNow(), which overwrite the file.
class Autosave : public QObject
{
    Q_OBJECT

public:
    static constexpr int kDefaultIntervalMs = 60 * 1000;

    explicit Autosave(QObject *parent = nullptr);

    // Default: QStandardPaths::AppDataLocation (created when first saving).
    void setDirectory(const QString &directory);
    QString directory() const;
    QString filePath() const;

    void setInterval(int ms);
    int interval() const { return m_timer.interval(); }
    void setSource(std::function<Session()> source);

    void start();
    void stop();
    void saveNow();
    void markCleanExit();

    std::optional<Session> recoverable(QString *error = nullptr) const;
    void discardRecovery();

signals:
    void saveFailed(const QString &message);

private:
    QString m_directory;
    std::function<Session()> m_source;
    QTimer m_timer;
};
