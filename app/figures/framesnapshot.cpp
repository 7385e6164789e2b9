#include "framesnapshot.h"

#include <algorithm>

#include <QPainter>

FrameSnapshot::FrameSnapshot(QWidget *view, QSize size, const QString &stamp, QWidget *parent)
    : QWidget(parent), m_size(size), m_stamp(stamp)
{
    view->resize(size);
    QPainter painter(&m_picture);
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setClipRect(QRect(QPoint(0, 0), size));
    view->render(&painter, QPoint(), QRegion(),
                 QWidget::DrawWindowBackground | QWidget::DrawChildren);
    painter.end();
    setMinimumSize(size / 3);
}

void FrameSnapshot::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.setRenderHint(QPainter::Antialiasing);
    const double scale =
        std::min(double(width()) / m_size.width(), double(height()) / m_size.height());
    const QSizeF drawn(m_size.width() * scale, m_size.height() * scale);
    const QPointF origin((width() - drawn.width()) / 2.0, (height() - drawn.height()) / 2.0);
    painter.save();
    painter.translate(origin);
    painter.scale(scale, scale);
    painter.setClipRect(QRect(QPoint(0, 0), m_size));
    painter.drawPicture(0, 0, m_picture);
    painter.restore();
    const QRectF frame(origin, drawn);
    painter.setPen(QPen(QColor(0x80, 0x80, 0x80), 1.0));
    painter.setBrush(Qt::NoBrush);
    painter.drawRect(frame.adjusted(0.5, 0.5, -0.5, -0.5));
    QFont font = painter.font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 1.1);
    painter.setFont(font);
    const QRectF box(frame.topRight() + QPointF(-76, 6), QSizeF(70, 22));
    painter.setPen(Qt::NoPen);
    painter.setBrush(QColor(255, 255, 255, 220));
    painter.drawRect(box);
    painter.setPen(Qt::black);
    painter.drawText(box, Qt::AlignCenter, m_stamp);
}
