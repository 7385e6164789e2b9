#pragma once

#include <QChart>
#include <QChartView>
#include <QFont>
#include <QPen>
#include <QValueAxis>

#include <array>

#include "leglayout.h"

// The shared look of the Qt Charts views: no animations, no OpenGL, antialiased, compact.
class ChartStyle
{
public:
    // Hand the chart to the QChartView constructor: setChart() on a view built without one
    // orphans the default chart the view made.
    static QChart *makeChart(const QString &title)
    {
        auto *chart = new QChart;
        chart->setAnimationOptions(QChart::NoAnimation);
        chart->setTheme(QChart::ChartThemeLight);
        chart->setBackgroundRoundness(0);
        chart->setMargins(QMargins(4, 4, 4, 4));
        QFont titleFont = chart->titleFont();
        titleFont.setBold(true);
        titleFont.setPointSizeF(titleFont.pointSizeF() * 0.95);
        chart->setTitleFont(titleFont);
        chart->setTitle(title);
        chart->legend()->setAlignment(Qt::AlignBottom);
        QFont legendFont = chart->legend()->font();
        legendFont.setPointSizeF(legendFont.pointSizeF() * 0.85);
        chart->legend()->setFont(legendFont);
        return chart;
    }

    static QValueAxis *makeAxis(const QString &title)
    {
        auto *axis = new QValueAxis;
        axis->setTitleText(title);
        QFont labels = axis->labelsFont();
        labels.setPointSizeF(labels.pointSizeF() * 0.85);
        axis->setLabelsFont(labels);
        QFont titleFont = axis->titleFont();
        titleFont.setPointSizeF(titleFont.pointSizeF() * 0.85);
        titleFont.setBold(false);
        axis->setTitleFont(titleFont);
        axis->setGridLineColor(QColor(0xe6, 0xe6, 0xe6));
        return axis;
    }

    // An axis for values in [0, 1] (pulses, s-hat, p): a little headroom, ticks at 0, 0.5, 1.
    static QValueAxis *makeUnitAxis(const QString &title)
    {
        QValueAxis *axis = makeAxis(title);
        axis->setRange(0.0, 1.08);
        axis->setTickType(QValueAxis::TicksDynamic);
        axis->setTickAnchor(0.0);
        axis->setTickInterval(0.5);
        axis->setLabelFormat(QStringLiteral("%.1f"));
        axis->setProperty("gaitlabFixedTicks", true);
        return axis;
    }

    // Adds the axes to the chart and attaches every series already in it to both.
    static void attachAxes(QChart *chart, QValueAxis *x, QValueAxis *y)
    {
        chart->addAxis(x, Qt::AlignBottom);
        chart->addAxis(y, Qt::AlignLeft);
        for (QAbstractSeries *series : chart->series()) {
            series->attachAxis(x);
            series->attachAxis(y);
        }
    }

    static void prepareView(QChartView *view)
    {
        view->setRenderHint(QPainter::Antialiasing);
        view->setFrameShape(QFrame::NoFrame);
    }

    static QPen pen(const QColor &color, double width, Qt::PenStyle style = Qt::SolidLine)
    {
        QPen p(color, width, style);
        p.setCosmetic(true);
        return p;
    }

    // Shows one series per leg of the body, named by name(leg), and hides the rest: views
    // keep a series for every leg a body can have and follow the body they are shown.
    template <typename Series, typename Name>
    static void showLegs(const std::array<Series *, gaitlab::kMaxLegs> &series,
                         const gaitlab::LegLayout &legs, Name name)
    {
        for (int leg = 0; leg < gaitlab::kMaxLegs; ++leg) {
            const bool shown = leg < legs.count();
            if (series[leg]->isVisible() != shown)
                series[leg]->setVisible(shown);
            const QString text = shown ? name(leg) : QString();
            if (shown && series[leg]->name() != text)
                series[leg]->setName(text);
        }
    }
};
