#pragma once

#include <QPicture>
#include <QString>
#include <QWidget>

// A frozen frame of a live view (the hexapod at one moment of a filmstrip, thesis Figs. 16
// and 25): the view's own painting recorded as a QPicture, so PNG and SVG get the same
// vector drawing, with a time stamp in its corner.
class FrameSnapshot : public QWidget
{
    Q_OBJECT

public:
    // Renders view at size now; the view may go on changing afterwards.
    FrameSnapshot(QWidget *view, QSize size, const QString &stamp, QWidget *parent = nullptr);

    QString stamp() const { return m_stamp; }
    QSize frameSize() const { return m_size; }
    const QPicture &picture() const { return m_picture; }

    QSize sizeHint() const override { return m_size; }

protected:
    void paintEvent(QPaintEvent *event) override;

private:
    QPicture m_picture;
    QSize m_size;
    QString m_stamp;
};
