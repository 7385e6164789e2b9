#include "gifwriter.h"

#include <gif_lib.h>

GifWriter::~GifWriter()
{
    if (m_gif) {
        int error = 0;
        EGifCloseFile(m_gif, &error);
    }
}

const QList<QRgb> &GifWriter::palette()
{
    static const QList<QRgb> colors = [] {
        QList<QRgb> list;
        for (int r = 0; r < 6; ++r)
            for (int g = 0; g < 6; ++g)
                for (int b = 0; b < 6; ++b)
                    list.append(qRgb(r * 51, g * 51, b * 51));
        // Greys between the cube's (0, 51, 102, …) for backgrounds and antialiasing.
        for (int i = 0; list.size() < 256; ++i) {
            const int v = 6 + i * 250 / 39;
            list.append(qRgb(v, v, v));
        }
        return list;
    }();
    return colors;
}

int GifWriter::write(GifFileType *gif, const unsigned char *bytes, int length)
{
    static_cast<GifWriter *>(gif->UserData)
        ->m_data.append(reinterpret_cast<const char *>(bytes), length);
    return length;
}

bool GifWriter::fail(const QString &what, int code)
{
    m_error = QStringLiteral("%1: %2").arg(what, QString::fromUtf8(GifErrorString(code)));
    return false;
}

bool GifWriter::begin(const QSize &size)
{
    if (size.width() < 1 || size.height() < 1 || size.width() > 65535 || size.height() > 65535) {
        m_error = QStringLiteral("a GIF frame is 1 to 65535 pixels a side");
        return false;
    }
    m_data.clear();
    m_size = size;
    m_frames = 0;
    int error = 0;
    m_gif = EGifOpen(this, &GifWriter::write, &error);
    if (!m_gif)
        return fail(QStringLiteral("cannot start the GIF"), error);
    EGifSetGifVersion(m_gif, true);
    ColorMapObject *map = GifMakeMapObject(256, nullptr);
    for (int i = 0; i < 256; ++i) {
        const QRgb c = palette().at(i);
        map->Colors[i] =
            GifColorType{GifByteType(qRed(c)), GifByteType(qGreen(c)), GifByteType(qBlue(c))};
    }
    const int status = EGifPutScreenDesc(m_gif, size.width(), size.height(), 8, 0, map);
    GifFreeMapObject(map);
    if (status != GIF_OK)
        return fail(QStringLiteral("cannot write the GIF header"), m_gif->Error);
    // NETSCAPE2.0: loop for ever.
    const unsigned char netscape[] = "NETSCAPE2.0";
    const unsigned char loop[] = {1, 0, 0};
    if (EGifPutExtensionLeader(m_gif, APPLICATION_EXT_FUNC_CODE) != GIF_OK ||
        EGifPutExtensionBlock(m_gif, 11, netscape) != GIF_OK ||
        EGifPutExtensionBlock(m_gif, 3, loop) != GIF_OK || EGifPutExtensionTrailer(m_gif) != GIF_OK)
        return fail(QStringLiteral("cannot write the GIF loop"), m_gif->Error);
    return true;
}

bool GifWriter::addFrame(const QImage &frame, int delayCentiseconds)
{
    if (!m_gif) {
        m_error = QStringLiteral("the GIF was not started");
        return false;
    }
    QImage image = frame.size() == m_size
                       ? frame
                       : frame.scaled(m_size, Qt::IgnoreAspectRatio, Qt::SmoothTransformation);
    image = image.convertToFormat(QImage::Format_RGB32)
                .convertToFormat(QImage::Format_Indexed8, palette(),
                                 Qt::ThresholdDither | Qt::AvoidDither);
    GraphicsControlBlock control{};
    control.DisposalMode = DISPOSE_DO_NOT;
    control.DelayTime = std::max(2, delayCentiseconds);
    control.TransparentColor = NO_TRANSPARENT_COLOR;
    GifByteType extension[4];
    const size_t length = EGifGCBToExtension(&control, extension);
    if (EGifPutExtension(m_gif, GRAPHICS_EXT_FUNC_CODE, int(length), extension) != GIF_OK ||
        EGifPutImageDesc(m_gif, 0, 0, m_size.width(), m_size.height(), false, nullptr) != GIF_OK)
        return fail(QStringLiteral("cannot write a GIF frame"), m_gif->Error);
    for (int y = 0; y < m_size.height(); ++y)
        if (EGifPutLine(m_gif, const_cast<GifByteType *>(image.constScanLine(y)), m_size.width()) !=
            GIF_OK)
            return fail(QStringLiteral("cannot write a GIF frame"), m_gif->Error);
    ++m_frames;
    return true;
}

bool GifWriter::finish()
{
    if (!m_gif) {
        m_error = QStringLiteral("the GIF was not started");
        return false;
    }
    int error = 0;
    const int status = EGifCloseFile(m_gif, &error);
    m_gif = nullptr;
    if (status != GIF_OK)
        return fail(QStringLiteral("cannot close the GIF"), error);
    return true;
}
