#include "viewexporter.h"

#include "atomicfile.h"

#include <QAbstractScrollArea>
#include <QBuffer>
#include <QContextMenuEvent>
#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>
#include <QPainter>
#include <QSvgGenerator>
#include <QWidget>

namespace {

// Hides the overlay controls of a view for as long as it lives.
class HiddenOverlays
{
public:
    explicit HiddenOverlays(QWidget *view)
    {
        for (QWidget *child : view->findChildren<QWidget *>())
            if (child->property("gaitlabExportHidden").toBool() && child->isVisible()) {
                child->hide();
                m_hidden.append(child);
            }
    }
    ~HiddenOverlays()
    {
        for (QWidget *child : m_hidden)
            child->show();
    }

private:
    QList<QWidget *> m_hidden;
};

} // namespace

ViewExporter::ViewExporter(QWidget *view, const QString &baseName)
    : QObject(view), m_view(view), m_baseName(baseName)
{}

ViewExporter *ViewExporter::attach(QWidget *view, const QString &baseName)
{
    auto *exporter = new ViewExporter(view, baseName);
    view->installEventFilter(exporter);
    if (auto *area = qobject_cast<QAbstractScrollArea *>(view))
        area->viewport()->installEventFilter(exporter);
    return exporter;
}

bool ViewExporter::eventFilter(QObject *, QEvent *event)
{
    if (event->type() != QEvent::ContextMenu)
        return false;
    auto *contextEvent = static_cast<QContextMenuEvent *>(event);
    QMenu menu(m_view);
    addActions(&menu, m_view, m_baseName);
    menu.exec(contextEvent->globalPos());
    return true;
}

void ViewExporter::addActions(QMenu *menu, QWidget *view, const QString &baseName)
{
    menu->addAction(tr("Export %1 as PNG…").arg(baseName), view,
                    [view, baseName] { exportPngInteractively(view, baseName, view->window()); });
    menu->addAction(tr("Export %1 as SVG…").arg(baseName), view,
                    [view, baseName] { exportSvgInteractively(view, baseName, view->window()); });
}

QImage ViewExporter::renderImage(QWidget *view, double scale)
{
    HiddenOverlays hidden(view);
    const QSize size(qRound(view->width() * scale), qRound(view->height() * scale));
    QImage image(size, QImage::Format_ARGB32_Premultiplied);
    image.fill(Qt::white);
    QPainter painter(&image);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setRenderHint(QPainter::TextAntialiasing);
    painter.scale(scale, scale);
    view->render(&painter, QPoint(), QRegion(),
                 QWidget::DrawWindowBackground | QWidget::DrawChildren);
    painter.end();
    return image;
}

bool ViewExporter::savePng(QWidget *view, const QString &path, double scale, QString *error)
{
    return saveRaster(view, path, scale, "PNG", error);
}

QString ViewExporter::formatForPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("png"))
        return QStringLiteral("PNG");
    if (suffix == QLatin1String("jpg") || suffix == QLatin1String("jpeg"))
        return QStringLiteral("JPEG");
    if (suffix == QLatin1String("svg"))
        return QStringLiteral("SVG");
    return {};
}

bool ViewExporter::saveImage(QWidget *view, const QString &path, double scale, QString *error)
{
    const QString format = formatForPath(path);
    if (format.isEmpty()) {
        if (error)
            *error = tr("%1: the image format is chosen from the suffix, one of .png, .jpg, "
                        ".jpeg or .svg")
                         .arg(path);
        return false;
    }
    if (format == QLatin1String("SVG"))
        return saveSvg(view, path, error);
    return saveRaster(view, path, scale, format.toLatin1().constData(), error);
}

bool ViewExporter::saveRaster(QWidget *view, const QString &path, double scale, const char *format,
                              QString *error)
{
    if (!(scale > 0.0 && scale <= 8.0)) {
        if (error)
            *error = tr("the scale %1 is outside (0, 8]").arg(scale);
        return false;
    }
    // Refused before rendering: a device is never replaced, and no work is wasted on it.
    if (const QString refusal = AtomicFile::checkTarget(path); !refusal.isEmpty()) {
        if (error)
            *error = refusal;
        return false;
    }
    // Encoded in memory, so that every byte goes through AtomicFile's checked writes.
    QByteArray data;
    QBuffer buffer(&data);
    buffer.open(QIODevice::WriteOnly);
    if (!renderImage(view, scale).save(&buffer, format, format == QByteArray("JPEG") ? 92 : -1)) {
        if (error)
            *error = tr("the %1 could not be encoded").arg(QString::fromLatin1(format));
        return false;
    }
    return AtomicFile::save(path, data, error);
}

bool ViewExporter::saveSvg(QWidget *view, const QString &path, QString *error)
{
    if (const QString refusal = AtomicFile::checkTarget(path); !refusal.isEmpty()) {
        if (error)
            *error = refusal;
        return false;
    }
    QByteArray svg;
    QBuffer buffer(&svg);
    buffer.open(QIODevice::WriteOnly);
    {
        HiddenOverlays hidden(view);
        QSvgGenerator generator;
        generator.setOutputDevice(&buffer);
        generator.setSize(view->size());
        generator.setViewBox(QRect(QPoint(0, 0), view->size()));
        generator.setTitle(QStringLiteral("GaitLab"));
        generator.setDescription(view->accessibleName().isEmpty() ? view->objectName()
                                                                  : view->accessibleName());
        QPainter painter;
        if (!painter.begin(&generator)) {
            if (error)
                *error = tr("the SVG painter could not start");
            return false;
        }
        view->render(&painter, QPoint(), QRegion(),
                     QWidget::DrawWindowBackground | QWidget::DrawChildren);
        painter.end();
    }
    return AtomicFile::save(path, svg, error);
}

void ViewExporter::exportPngInteractively(QWidget *view, const QString &baseName, QWidget *parent)
{
    const QStringList scales{QStringLiteral("1×"), QStringLiteral("2×"), QStringLiteral("3×"),
                             QStringLiteral("4×")};
    bool ok = false;
    const QString choice = QInputDialog::getItem(
        parent, tr("Export PNG"),
        tr("Scale (the view is %1 × %2 pixels):").arg(view->width()).arg(view->height()), scales, 1,
        false, &ok);
    if (!ok)
        return;
    const double scale = scales.indexOf(choice) + 1.0;
    const QString fileName =
        QString(baseName).replace(QLatin1Char(' '), QLatin1Char('-')).toLower();
    const QString path = QFileDialog::getSaveFileName(
        parent, tr("Export %1 as PNG").arg(baseName),
        QDir::home().filePath(fileName + QStringLiteral(".png")), tr("PNG images (*.png)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!savePng(view, path, scale, &error))
        QMessageBox::warning(parent, tr("Export PNG"), tr("Not exported: %1").arg(error));
}

void ViewExporter::exportSvgInteractively(QWidget *view, const QString &baseName, QWidget *parent)
{
    const QString fileName =
        QString(baseName).replace(QLatin1Char(' '), QLatin1Char('-')).toLower();
    const QString path = QFileDialog::getSaveFileName(
        parent, tr("Export %1 as SVG").arg(baseName),
        QDir::home().filePath(fileName + QStringLiteral(".svg")), tr("SVG images (*.svg)"));
    if (path.isEmpty())
        return;
    QString error;
    if (!saveSvg(view, path, &error))
        QMessageBox::warning(parent, tr("Export SVG"), tr("Not exported: %1").arg(error));
}
