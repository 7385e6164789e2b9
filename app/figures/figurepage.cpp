#include "figurepage.h"

#include <QApplication>
#include <QChart>
#include <QChartView>
#include <QGridLayout>
#include <QLabel>
#include <QVBoxLayout>

FigurePage::FigurePage(const QString &title, QSize size, QWidget *parent) : QWidget(parent)
{
    setAttribute(Qt::WA_DontShowOnScreen);
    setAutoFillBackground(true);
    QPalette background = palette();
    background.setColor(QPalette::Window, Qt::white);
    setPalette(background);
    setFixedSize(size);
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(8, 6, 8, 8);
    layout->setSpacing(4);
    auto *heading = new QLabel(title, this);
    QFont font = heading->font();
    font.setBold(true);
    font.setPointSizeF(font.pointSizeF() * 1.15);
    heading->setFont(font);
    heading->setAlignment(Qt::AlignCenter);
    layout->addWidget(heading);
    m_grid = new QGridLayout;
    m_grid->setSpacing(4);
    layout->addLayout(m_grid, 1);
}

void FigurePage::addPanel(QWidget *panel, int row, int column, const QString &label, int rowSpan,
                          int columnSpan)
{
    m_panels.append(panel);
    if (auto *chartView = qobject_cast<QChartView *>(panel)) {
        if (!label.isEmpty())
            chartView->chart()->setTitle(label + QLatin1Char(' ') + chartView->chart()->title());
        m_grid->addWidget(panel, row, column, rowSpan, columnSpan);
        return;
    }
    if (label.isEmpty()) {
        m_grid->addWidget(panel, row, column, rowSpan, columnSpan);
        return;
    }
    auto *box = new QWidget(this);
    auto *layout = new QVBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->setSpacing(2);
    auto *caption = new QLabel(label, box);
    QFont font = caption->font();
    font.setBold(true);
    caption->setFont(font);
    caption->setAlignment(Qt::AlignCenter);
    layout->addWidget(caption);
    layout->addWidget(panel, 1);
    m_grid->addWidget(box, row, column, rowSpan, columnSpan);
}

void FigurePage::setColumnStretch(int column, int stretch)
{
    m_grid->setColumnStretch(column, stretch);
}

void FigurePage::setRowStretch(int row, int stretch)
{
    m_grid->setRowStretch(row, stretch);
}

void FigurePage::prepare()
{
    show(); // WA_DontShowOnScreen: laid out and polished, never mapped
    QApplication::processEvents();
    layout()->activate();
    QApplication::processEvents();
}
