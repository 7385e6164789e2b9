#pragma once

#include <QByteArray>
#include <QImage>
#include <QList>
#include <QString>

struct GifFileType;

// An animated GIF encoded in memory with giflib, frame by frame (only the compressed bytes
// are kept): one 256-colour palette for the whole animation (a 6×6×6 colour cube and 40
// greys, which keeps the views' white and grey backgrounds and the leg colours), looping
// for ever. The bytes go to disk through AtomicFile like every file GaitLab writes.
class GifWriter
{
public:
    GifWriter() = default;
    ~GifWriter();
    GifWriter(const GifWriter &) = delete;
    GifWriter &operator=(const GifWriter &) = delete;

    // Starts an animation of frames of this size; false (and errorString()) on failure.
    bool begin(const QSize &size);
    // A frame shown for delayCentiseconds; scaled to the size of begin() if it differs.
    bool addFrame(const QImage &frame, int delayCentiseconds);
    // Closes the stream; the whole file is then in data().
    bool finish();

    const QByteArray &data() const { return m_data; }
    QString errorString() const { return m_error; }
    int frameCount() const { return m_frames; }

    static const QList<QRgb> &palette();

private:
    static int write(GifFileType *gif, const unsigned char *bytes, int length);
    bool fail(const QString &what, int code);

    GifFileType *m_gif = nullptr;
    QByteArray m_data;
    QSize m_size;
    QString m_error;
    int m_frames = 0;
};
