#include "animationrecorder.h"

#include <cmath>

#include <QApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QProcess>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QWidget>

#include "atomicfile.h"
#include "gifwriter.h"
#include "simulation.h"
#include "viewexporter.h"

AnimationRecorder::AnimationRecorder(QObject *parent) : QObject(parent) {}

QString AnimationRecorder::formatForPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("gif"))
        return QStringLiteral("GIF");
    if (suffix == QLatin1String("mp4"))
        return QStringLiteral("MP4");
    return {};
}

QString AnimationRecorder::ffmpeg()
{
    return QStandardPaths::findExecutable(QStringLiteral("ffmpeg"));
}

QString AnimationRecorder::check(const QString &path, double seconds)
{
    const QString format = formatForPath(path);
    if (format.isEmpty())
        return tr("%1: an animation is .gif or .mp4").arg(path);
    if (format == QLatin1String("MP4") && ffmpeg().isEmpty())
        return tr("%1: MP4 needs ffmpeg, which is not installed; record a .gif instead").arg(path);
    if (!(seconds > 0.0 && seconds <= kMaxSeconds))
        return tr("the recording must last more than 0 and at most %1 seconds, not %2")
            .arg(kMaxSeconds)
            .arg(seconds);
    return AtomicFile::checkTarget(path);
}

bool AnimationRecorder::record(QWidget *view, Simulation *simulation, const QString &path,
                               double seconds, const std::function<void()> &refresh, QString *error)
{
    const auto failWith = [error](const QString &message) {
        if (error)
            *error = message;
        return false;
    };
    if (const QString refusal = check(path, seconds); !refusal.isEmpty())
        return failWith(refusal);
    m_cancelled = false;
    const int frames = std::max(1, int(std::lround(seconds * kFramesPerSecond)));
    // The iterations of one frame at the chosen speed; fractions carry over.
    const double perFrame =
        simulation->speed() * Simulation::kIterationsPerSecond / kFramesPerSecond;
    const bool wasRunning = simulation->isRunning();
    simulation->pause();
    const QSize size = view->size() / 2 * 2; // even sides for the MP4 encoder
    const bool gif = formatForPath(path) == QLatin1String("GIF");

    GifWriter writer;
    QProcess encoder;
    QTemporaryDir scratch;
    const QString video = scratch.filePath(QStringLiteral("recording.mp4"));
    if (gif) {
        if (!writer.begin(size))
            return failWith(writer.errorString());
    } else {
        if (!scratch.isValid())
            return failWith(tr("no temporary folder for ffmpeg"));
        encoder.start(ffmpeg(),
                      {QStringLiteral("-loglevel"), QStringLiteral("error"), QStringLiteral("-f"),
                       QStringLiteral("rawvideo"), QStringLiteral("-pix_fmt"),
                       QStringLiteral("rgb24"), QStringLiteral("-s"),
                       QStringLiteral("%1x%2").arg(size.width()).arg(size.height()),
                       QStringLiteral("-r"), QString::number(kFramesPerSecond),
                       QStringLiteral("-i"), QStringLiteral("-"), QStringLiteral("-pix_fmt"),
                       QStringLiteral("yuv420p"), QStringLiteral("-y"), video});
        if (!encoder.waitForStarted())
            return failWith(tr("ffmpeg did not start: %1").arg(encoder.errorString()));
    }

    double due = 0.0;
    bool ok = true;
    for (int frame = 0; frame < frames && ok && !m_cancelled; ++frame) {
        if (frame > 0) {
            due += perFrame;
            const auto steps = static_cast<std::int64_t>(due);
            due -= double(steps);
            if (steps > 0)
                simulation->step(steps);
        }
        if (refresh)
            refresh();
        QImage image = ViewExporter::renderImage(view, 1.0).copy(QRect(QPoint(0, 0), size));
        if (gif) {
            ok = writer.addFrame(image, 100 / kFramesPerSecond);
        } else {
            image = image.convertToFormat(QImage::Format_RGB888);
            for (int y = 0; y < size.height() && ok; ++y)
                ok = encoder.write(reinterpret_cast<const char *>(image.constScanLine(y)),
                                   size.width() * 3) == size.width() * 3;
            while (ok && encoder.bytesToWrite() > (8 << 20))
                ok = encoder.waitForBytesWritten(10000);
        }
        emit progress(frame + 1, frames);
        QApplication::processEvents();
    }
    if (wasRunning)
        simulation->play();
    if (m_cancelled) {
        encoder.kill();
        encoder.waitForFinished();
        return failWith(tr("the recording was cancelled; nothing was written"));
    }
    QByteArray data;
    if (gif) {
        if (!ok || !writer.finish())
            return failWith(writer.errorString());
        data = writer.data();
    } else {
        encoder.closeWriteChannel();
        if (!encoder.waitForFinished(600000) || encoder.exitCode() != 0 || !ok)
            return failWith(
                tr("ffmpeg failed: %1")
                    .arg(QString::fromLocal8Bit(encoder.readAllStandardError()).trimmed()));
        QFile file(video);
        if (!file.open(QIODevice::ReadOnly))
            return failWith(tr("cannot read ffmpeg's output: %1").arg(file.errorString()));
        data = file.readAll();
    }
    return AtomicFile::save(path, data, error);
}
