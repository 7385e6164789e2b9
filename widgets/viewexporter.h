#pragma once

#include <QImage>
#include <QObject>
#include <QString>

class QMenu;
class QWidget;

// Image export of any view: PNG at a chosen scale and SVG (vector, through QSvgGenerator),
// written atomically through AtomicFile. attach() gives a view the context-menu entries.
// Child widgets with the property "gaitlabExportHidden" set (overlay controls) are left out.
class ViewExporter : public QObject
{
    Q_OBJECT

public:
    // Installs the context menu on view (and on its viewport, for a chart view).
    static ViewExporter *attach(QWidget *view, const QString &baseName);

    static QImage renderImage(QWidget *view, double scale = 1.0);
    static bool savePng(QWidget *view, const QString &path, double scale, QString *error);
    static bool saveSvg(QWidget *view, const QString &path, QString *error);
    // PNG, JPEG or SVG by the suffix of path (.png, .jpg/.jpeg, .svg); others are refused.
    static bool saveImage(QWidget *view, const QString &path, double scale, QString *error);
    // "PNG", "JPEG", "SVG", or empty for a suffix that is none of these.
    static QString formatForPath(const QString &path);

    // File dialogs (and a scale choice for PNG); report failures in a message box.
    static void exportPngInteractively(QWidget *view, const QString &baseName, QWidget *parent);
    static void exportSvgInteractively(QWidget *view, const QString &baseName, QWidget *parent);

    // "Export PNG…" and "Export SVG…" actions for view, e.g. for a File menu.
    static void addActions(QMenu *menu, QWidget *view, const QString &baseName);

protected:
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    static bool saveRaster(QWidget *view, const QString &path, double scale, const char *format,
                           QString *error);
    ViewExporter(QWidget *view, const QString &baseName);

    QWidget *m_view = nullptr;
    QString m_baseName;
};
