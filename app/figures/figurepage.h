#pragma once

#include <QList>
#include <QSize>
#include <QString>
#include <QWidget>

class QGridLayout;

// One thesis figure as a widget: a title and a grid of panels laid out as the thesis does,
// each panel a live view (detached from its simulation once filled), a FigureChart or a
// FrameSnapshot, labelled (a), (b), ... It is rendered, never shown on screen: prepare() lays
// it out at its fixed size without a window, then ViewExporter writes PNG and SVG.
class FigurePage : public QWidget
{
    Q_OBJECT

public:
    FigurePage(const QString &title, QSize size, QWidget *parent = nullptr);

    // A QChartView's label goes in front of its chart title; other panels get a label above.
    void addPanel(QWidget *panel, int row, int column, const QString &label = QString(),
                  int rowSpan = 1, int columnSpan = 1);
    void setColumnStretch(int column, int stretch);
    void setRowStretch(int row, int stretch);

    const QList<QWidget *> &panels() const { return m_panels; }
    template <typename T> QList<T *> panelsOf() const
    {
        QList<T *> found;
        for (QWidget *panel : m_panels)
            if (auto *typed = qobject_cast<T *>(panel))
                found.append(typed);
        return found;
    }

    // Lays the page out at its size, off screen, so that rendering sees the final geometry.
    void prepare();

private:
    QGridLayout *m_grid = nullptr;
    QList<QWidget *> m_panels;
};
