#pragma once

#include <functional>

#include <QObject>
#include <QPointer>
#include <QString>

class QWidget;
class Simulation;

// Records a view (any chart, the robot, the whole window) as an animation while the
// simulation runs at its speed: each frame advances speed × 100 / fps iterations, redraws
// and grabs the view, so a recording is the same in the window and headless. Animated GIF
// through giflib (GifWriter); MP4 through ffmpeg when it is installed (frames piped to it
// as raw RGB). The file is written atomically (AtomicFile) once the last frame is in.
class AnimationRecorder : public QObject
{
    Q_OBJECT

public:
    static constexpr int kFramesPerSecond = 10;
    static constexpr double kMaxSeconds = 600.0;

    explicit AnimationRecorder(QObject *parent = nullptr);

    // "GIF", "MP4", or empty for a suffix that is neither.
    static QString formatForPath(const QString &path);
    // The ffmpeg executable on the PATH, or empty.
    static QString ffmpeg();
    // Refuses (with the reason) what record() would refuse, before any work.
    static QString check(const QString &path, double seconds);

    // Records seconds of animation of view into path; refresh pulls the views up to date
    // before each grab. Returns false with *error set. progress() is emitted per frame;
    // cancel() from a slot connected to it stops the recording and keeps any old file.
    bool record(QWidget *view, Simulation *simulation, const QString &path, double seconds,
                const std::function<void()> &refresh, QString *error);
    void cancel() { m_cancelled = true; }

signals:
    void progress(int frame, int frames);

private:
    bool m_cancelled = false;
};
