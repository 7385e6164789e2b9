#pragma once

#include <functional>
#include <memory>
#include <optional>

#include <QLockFile>
#include <QObject>
#include <QString>
#include <QStringList>
#include <QTimer>

#include "sessionfile.h"

// Periodically saves the current session to a file of its own in <directory>
// (autosave-<pid>-<n>.gaitlab, atomically through SessionFile), so that two windows never
// share one. While it owns the file it holds a lock (.<file>.lock) that dies with the process.
// A clean exit removes the file, so an autosave file whose lock nobody holds is what a crash
// (or an object destroyed without markCleanExit()) left behind: orphans() lists those, and
// recovery takes one over with adopt(), which keeps it until the next save replaces it.
class Autosave : public QObject
{
    Q_OBJECT

public:
    static constexpr int kDefaultIntervalMs = 60 * 1000;

    explicit Autosave(QObject *parent = nullptr);
    ~Autosave() override;

    // Default: QStandardPaths::AppDataLocation (created when first saving).
    void setDirectory(const QString &directory);
    QString directory() const;
    // This object's own autosave file.
    QString filePath() const;

    void setInterval(int ms);
    int interval() const { return m_timer.interval(); }
    void setSource(std::function<Session()> source);

    void start();
    void stop();
    void saveNow();
    void markCleanExit();

    // Autosave files that no living Autosave owns, newest first (this object's own file, if
    // it has one, is not among them).
    QStringList orphans() const;
    // This object's own file if it exists, otherwise the newest orphan, loaded.
    std::optional<Session> recoverable(QString *error = nullptr) const;
    // Makes the orphan at path this object's own file (a rename: the recovered session stays
    // on disk until the next save replaces it). False if another Autosave took it first.
    bool adopt(const QString &path);
    // Removes one orphan.
    static void discard(const QString &path);
    // Removes this object's own file and every orphan.
    void discardRecovery();

signals:
    void saveFailed(const QString &message);

private:
    static QString lockPathFor(const QString &path);
    bool lockOwnFile();

    QString m_directory;
    QString m_fileName; // unique per process and object
    std::function<Session()> m_source;
    std::unique_ptr<QLockFile> m_lock;
    QTimer m_timer;
};
