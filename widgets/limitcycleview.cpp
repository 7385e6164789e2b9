#include "limitcycleview.h"

#include <algorithm>
#include <cmath>

#include <QComboBox>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QValueAxis>

#include "chartstyle.h"
#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr int kMaxTrajectoryPoints = 1500;
constexpr double kPlausibleState = 50.0;
constexpr int kTrailSamples = 40; // x Simulation::kTrailEvery iterations
constexpr std::array<std::array<int, 2>, 6> kPairs{
    {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}}};
const char *const kNames[] = {"u1", "u2", "v1", "v2"};

double niceFloor(double x, double step)
{
    return std::floor(x / step) * step;
}
double niceCeil(double x, double step)
{
    return std::ceil(x / step) * step;
}

} // namespace

LimitCycleView::LimitCycleView(QWidget *parent)
    : ChartView(ChartStyle::makeChart(tr("Limit cycle")), parent)
{
    QChart *chart = this->chart();
    ChartStyle::prepareView(this);

    m_trajectory = new QLineSeries;
    m_trajectory->setName(tr("y(t), last cycles"));
    m_trajectory->setPen(ChartStyle::pen(QColor(0x9a, 0xa0, 0xa6), 1.3));
    chart->addSeries(m_trajectory);
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        auto *trail = new QLineSeries;
        QColor faded = LegPalette::color(leg);
        faded.setAlphaF(0.55);
        trail->setPen(ChartStyle::pen(faded, 2.0));
        chart->addSeries(trail);
        m_trails[leg] = trail;
    }
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        auto *weight = new QScatterSeries;
        weight->setMarkerShape(LegPalette::markerShape(leg));
        weight->setMarkerSize(13.0);
        weight->setColor(LegPalette::color(leg));
        weight->setBorderColor(leg == 6 ? QColor(0x60, 0x60, 0x60) : QColor(Qt::white));
        // The leg's label beside its marker: colour alone never tells legs apart.
        weight->setPointLabelsVisible(true);
        weight->setPointLabelsClipping(false);
        weight->setPointLabelsColor(QColor(0x30, 0x30, 0x30));
        QFont labelFont = weight->pointLabelsFont();
        labelFont.setPointSizeF(labelFont.pointSizeF() * 0.8);
        weight->setPointLabelsFont(labelFont);
        chart->addSeries(weight);
        m_weights[leg] = weight;
    }
    m_signalWeight = new QScatterSeries;
    m_signalWeight->setName(tr("w_sig"));
    m_signalWeight->setMarkerShape(QScatterSeries::MarkerShapeRectangle);
    m_signalWeight->setMarkerSize(10.0);
    m_signalWeight->setColor(Qt::white);
    m_signalWeight->setBorderColor(QColor(0x20, 0x20, 0x20));
    chart->addSeries(m_signalWeight);
    m_current = new QScatterSeries;
    m_current->setName(tr("y"));
    m_current->setMarkerShape(QScatterSeries::MarkerShapeCircle);
    m_current->setMarkerSize(8.0);
    m_current->setColor(QColor(0x20, 0x20, 0x20));
    m_current->setBorderColor(QColor(0x20, 0x20, 0x20));
    chart->addSeries(m_current);

    m_axisX = ChartStyle::makeAxis(QStringLiteral("u1"));
    m_axisY = ChartStyle::makeAxis(QStringLiteral("u2"));
    ChartStyle::attachAxes(chart, m_axisX, m_axisY);
    for (QLineSeries *trail : m_trails)
        for (QLegendMarker *marker : chart->legend()->markers(trail))
            marker->setVisible(false);
    chart->legend()->setAlignment(Qt::AlignRight);

    m_selector = new QComboBox(this);
    m_selector->setProperty("gaitlabExportHidden", true);
    m_selector->setToolTip(tr("Projection of the 4D CPG state onto the chart's plane; PC1–PC2 "
                              "is the plane of the two largest principal components"));
    for (int p = 0; p < ProjectionCount; ++p)
        m_selector->addItem(projectionName(Projection(p)), p);
    m_selector->setCurrentIndex(int(m_projection));
    connect(m_selector, &QComboBox::activated, this,
            [this](int index) { setProjection(Projection(m_selector->itemData(index).toInt())); });
    placeSelector();
}

QString LimitCycleView::projectionName(Projection projection)
{
    if (projection == Principal)
        return tr("PC1–PC2");
    const auto pair = kPairs[projection];
    return QStringLiteral("%1–%2").arg(kNames[pair[0]], kNames[pair[1]]);
}

void LimitCycleView::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(this, previous, simulation, [this] { refresh(); });
}

void LimitCycleView::setProjection(Projection projection)
{
    if (projection == m_projection)
        return;
    m_projection = projection;
    m_selector->setCurrentIndex(int(projection));
    refresh();
    emit projectionChanged(projection);
}

QPointF LimitCycleView::project(const Vec4 &point) const
{
    if (m_projection == Principal) {
        const auto xy = m_plane.project(point);
        return {xy[0], xy[1]};
    }
    const auto pair = kPairs[m_projection];
    return {point[pair[0]], point[pair[1]]};
}

QPointF LimitCycleView::viewPosition(const Vec4 &point) const
{
    const QPointF scene = chart()->mapToScene(chart()->mapToPosition(project(point), m_trajectory));
    return mapFromScene(scene);
}

void LimitCycleView::updatePrincipalAxes()
{
    const auto &trace = m_simulation->trace();
    const std::size_t n = std::min<std::size_t>(trace.size(), 3000);
    if (n < 8) {
        m_plane = {};
        return;
    }
    m_recentStates.clear(); // keeps its capacity: no allocation per refresh
    for (std::size_t i = trace.size() - n; i < trace.size(); ++i)
        m_recentStates.push_back(trace.at(i).y);
    m_plane = PrincipalPlane::of(m_recentStates);
}

void LimitCycleView::refresh()
{
    if (!m_simulation)
        return;
    const Simulation &sim = *m_simulation;
    const LegLayout &legs = sim.legs();
    ChartStyle::showLegs(m_trails, legs, [](int) { return QString(); });
    ChartStyle::showLegs(m_weights, legs, [&legs](int leg) {
        return QStringLiteral("w%1 %2").arg(leg + 1).arg(LegPalette::shortLabel(legs, leg));
    });
    for (int leg = 0; leg < legs.count(); ++leg) {
        const QString format = LegPalette::shortLabel(legs, leg);
        if (m_weights[leg]->pointLabelsFormat() != format)
            m_weights[leg]->setPointLabelsFormat(format);
    }
    const LearnerState &state = sim.state();
    if (m_projection == Principal)
        updatePrincipalAxes();

    // The last three cycles (or ~700 iterations before the period is known), decimated.
    const auto &trace = sim.trace();
    const double period = sim.cpgPeriod();
    const double dt = sim.settings().dt;
    std::size_t wanted = period > 0.0 ? std::size_t(3.0 * period / dt) + 2 : 700;
    wanted = std::min(wanted, trace.size());
    const std::size_t stride = std::max<std::size_t>(1, wanted / kMaxTrajectoryPoints);
    QList<QPointF> line;
    line.reserve(int(wanted / stride) + 2);
    double minX = 1e300, maxX = -1e300, minY = 1e300, maxY = -1e300;
    // A diverging run grows for a while before it is non-finite: the axes keep to the
    // values a Matsuoka state can have (|y| is a few units on the cycle).
    const auto extend = [&](QPointF p) {
        if (!plausible(p.x(), kPlausibleState) || !plausible(p.y(), kPlausibleState))
            return;
        minX = std::min(minX, p.x());
        maxX = std::max(maxX, p.x());
        minY = std::min(minY, p.y());
        maxY = std::max(maxY, p.y());
    };
    for (std::size_t i = trace.size() - wanted; i < trace.size(); i += stride) {
        const QPointF p = project(trace.at(i).y);
        line.append(p);
        extend(p);
    }
    const QPointF now = project(state.y);
    line.append(now);
    extend(now);
    m_trajectory->replace(line);
    m_current->replace(QList<QPointF>{now});

    const auto &trails = sim.trails();
    const std::size_t trailStart =
        trails.size() > std::size_t(kTrailSamples) ? trails.size() - kTrailSamples : 0;
    for (int leg = 0; leg < legs.count(); ++leg) {
        QList<QPointF> trail;
        trail.reserve(int(trails.size() - trailStart) + 1);
        for (std::size_t i = trailStart; i < trails.size(); ++i)
            trail.append(project(trails.at(i).w[leg]));
        const QPointF w = project(state.w[leg]);
        trail.append(w);
        extend(w);
        m_trails[leg]->replace(trail);
        m_weights[leg]->replace(QList<QPointF>{w});
    }
    const bool plm = sim.method() == Method::Plm;
    m_signalWeight->setVisible(plm);
    for (QLegendMarker *marker : chart()->legend()->markers(m_signalWeight))
        marker->setVisible(plm);
    if (plm) {
        const QPointF sig = project(state.wSig);
        m_signalWeight->replace(QList<QPointF>{sig});
        extend(sig);
    }

    if (minX > maxX || minY > maxY) {
        minX = minY = -1.0;
        maxX = maxY = 1.0;
    }
    // Axes on a 0.05 grid with some room, so small motions do not rescale the chart.
    const double spanX = std::max(maxX - minX, 0.1), spanY = std::max(maxY - minY, 0.1);
    const double step = std::max(spanX, spanY) > 2.0 ? 0.5 : 0.05;
    m_axisX->setRange(niceFloor(minX - 0.08 * spanX, step), niceCeil(maxX + 0.08 * spanX, step));
    m_axisY->setRange(niceFloor(minY - 0.08 * spanY, step), niceCeil(maxY + 0.08 * spanY, step));
    if (m_projection == Principal) {
        m_axisX->setTitleText(tr("PC1"));
        m_axisY->setTitleText(tr("PC2"));
    } else {
        m_axisX->setTitleText(QString::fromLatin1(kNames[kPairs[m_projection][0]]));
        m_axisY->setTitleText(QString::fromLatin1(kNames[kPairs[m_projection][1]]));
    }
    chart()->setTitle(m_projection == Principal
                          ? tr("Limit cycle, principal plane")
                          : tr("Limit cycle (%1)").arg(projectionName(m_projection)));
    finishRefresh();
}

void LimitCycleView::showEvent(QShowEvent *event)
{
    ChartView::showEvent(event);
    refresh();
}

void LimitCycleView::resizeEvent(QResizeEvent *event)
{
    ChartView::resizeEvent(event);
    placeSelector();
}

void LimitCycleView::placeSelector()
{
    m_selector->adjustSize();
    m_selector->move(width() - m_selector->width() - 6, 4);
}
