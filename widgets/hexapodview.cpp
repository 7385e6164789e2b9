#include "hexapodview.h"

#include <QMouseEvent>

#include <algorithm>
#include <cmath>

#include <QPainter>
#include <QPainterPath>

#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr double kViewMetres = 0.55; // the shorter side of the view shows this much ground
constexpr double kGridMetres = 0.05;

} // namespace

// The HexapodDraw callbacks on a QPainter in this view's coordinates.
class HexapodView::Painter : public HexapodDraw
{
public:
    Painter(const HexapodView &view, QPainter &painter) : m_view(view), m_painter(painter) {}

    void drawSupportPolygon(const std::vector<Point2> &hull, bool stable) override
    {
        if (hull.empty())
            return;
        QPolygonF polygon;
        for (const Point2 &p : hull)
            polygon << m_view.toView(p);
        const QColor edge = stable ? QColor(0x2c, 0xa0, 0x2c) : QColor(0xd6, 0x27, 0x28);
        QColor fill = edge;
        fill.setAlphaF(0.16);
        m_painter.setPen(QPen(edge, 1.5, Qt::DashLine));
        m_painter.setBrush(fill);
        if (polygon.size() >= 3)
            m_painter.drawPolygon(polygon);
        else
            m_painter.drawPolyline(polygon);
    }

    void drawTrunk(const std::vector<Point2> &outline, Point2 centre, double heading) override
    {
        QPolygonF polygon;
        for (const Point2 &p : outline)
            polygon << m_view.toView(p);
        m_painter.setPen(QPen(QColor(0x44, 0x4c, 0x56), 2.0));
        m_painter.setBrush(QColor(0xc8, 0xd0, 0xda, 0xd0));
        m_painter.drawPolygon(polygon);
        // Heading arrow from the centre to the front edge.
        const double half = 0.45 * m_view.m_simulation->world().config().trunkLength;
        const Point2 tip{centre.x + half * std::cos(heading), centre.y + half * std::sin(heading)};
        m_painter.setPen(QPen(QColor(0x44, 0x4c, 0x56), 1.5));
        m_painter.drawLine(m_view.toView(centre), m_view.toView(tip));
    }

    void drawStepRange(int leg, Point2 anterior, Point2 posterior) override
    {
        QColor faded = LegPalette::color(leg);
        faded.setAlphaF(0.35);
        m_painter.setPen(QPen(faded, 5.0, Qt::SolidLine, Qt::RoundCap));
        m_painter.drawLine(m_view.toView(anterior), m_view.toView(posterior));
    }

    void drawLeg(int leg, Point2 hip, Point2 foot, bool, bool enabled) override
    {
        QColor color = enabled ? LegPalette::color(leg) : QColor(0xb0, 0xb0, 0xb0);
        m_painter.setPen(QPen(color, 3.0, enabled ? Qt::SolidLine : Qt::DotLine, Qt::RoundCap));
        m_painter.drawLine(m_view.toView(hip), m_view.toView(foot));
    }

    // Feet are drawn last, over every leg and step range.
    void drawFoot(int leg, Point2 foot, bool stance, bool enabled) override
    {
        m_feet.push_back({leg, foot, stance, enabled});
    }

    void paintFoot(int leg, Point2 foot, bool stance, bool enabled)
    {
        const QColor color = enabled ? LegPalette::color(leg) : QColor(0xb0, 0xb0, 0xb0);
        const double r = m_view.footRadius();
        m_painter.setPen(QPen(color, std::max(2.0, 0.3 * r)));
        m_painter.setBrush(stance ? QBrush(color) : QBrush(Qt::white));
        m_painter.drawEllipse(m_view.toView(foot), r, r);
    }

    void drawCentreOfMass(Point2 centre, double) override
    {
        for (const Foot &f : m_feet)
            paintFoot(f.leg, f.at, f.stance, f.enabled);
        m_feet.clear();
        const QPointF at = m_view.toView(centre);
        m_painter.setPen(QPen(Qt::black, 1.5));
        m_painter.setBrush(Qt::white);
        m_painter.drawEllipse(at, 6.0, 6.0);
        m_painter.setBrush(Qt::black);
        m_painter.drawPie(QRectF(at.x() - 6, at.y() - 6, 12, 12), 0, 90 * 16);
        m_painter.drawPie(QRectF(at.x() - 6, at.y() - 6, 12, 12), 180 * 16, 90 * 16);
    }

private:
    struct Foot
    {
        int leg;
        Point2 at;
        bool stance;
        bool enabled;
    };

    const HexapodView &m_view;
    QPainter &m_painter;
    std::vector<Foot> m_feet;
};

HexapodView::HexapodView(QWidget *parent) : QWidget(parent)
{
    setAttribute(Qt::WA_OpaquePaintEvent);
    setToolTip(tr("The hexapod walking with the learned pulses: filled feet are in stance, "
                  "hollow feet swing; the dashed polygon is the support polygon."));
}

void HexapodView::setSimulation(Simulation *simulation)
{
    Simulation *previous = m_simulation;
    m_simulation = simulation;
    Simulation::bindView(this, previous, simulation, [this] { update(); });
}

double HexapodView::scale() const
{
    return std::min(width(), height() - 40) / kViewMetres;
}

Point2 HexapodView::cameraCentre() const
{
    return m_simulation ? m_simulation->world().trunkPosition() : Point2{};
}

double HexapodView::cameraHeading() const
{
    return m_simulation ? m_simulation->world().trunkHeading() : 0.0;
}

QPointF HexapodView::toView(Point2 world) const
{
    // In the trunk's frame: forwards is up, left is left; the ground turns beneath.
    const Point2 c = cameraCentre();
    const double heading = cameraHeading();
    const double dx = world.x - c.x, dy = world.y - c.y;
    const double forwards = dx * std::cos(heading) + dy * std::sin(heading);
    const double left = -dx * std::sin(heading) + dy * std::cos(heading);
    const double s = scale();
    return {0.5 * width() - left * s, 0.5 * (height() - 18) + 18 - forwards * s};
}

double HexapodView::footRadius() const
{
    return std::max(5.0, 0.014 * scale());
}

void HexapodView::paintEvent(QPaintEvent *)
{
    QPainter painter(this);
    painter.fillRect(rect(), QColor(0xfa, 0xf8, 0xf3));
    painter.setRenderHint(QPainter::Antialiasing);
    if (!m_simulation)
        return;
    const Simulation &sim = *m_simulation;
    const HexapodWorld &world = sim.world();

    // Ground grid, fixed to the world so the walking shows.
    const Point2 c = cameraCentre();
    const double s = scale();
    const double half = 0.75 * std::hypot(width(), height()) / s + kGridMetres;
    const double halfX = half, halfY = half;
    painter.setPen(QPen(QColor(0xe4, 0xe0, 0xd6), 1.0));
    for (double x = std::floor((c.x - halfX) / kGridMetres) * kGridMetres; x < c.x + halfX;
         x += kGridMetres)
        painter.drawLine(toView({x, c.y - halfY}), toView({x, c.y + halfY}));
    for (double y = std::floor((c.y - halfY) / kGridMetres) * kGridMetres; y < c.y + halfY;
         y += kGridMetres)
        painter.drawLine(toView({c.x - halfX, y}), toView({c.x + halfX, y}));

    // The trail of the centre of mass.
    const auto &trail = sim.centreTrail();
    if (trail.size() > 1) {
        QPolygonF line;
        for (std::size_t i = 0; i < trail.size(); ++i)
            line << toView(trail.at(i));
        line << toView(world.trunkPosition());
        painter.setPen(QPen(QColor(0x55, 0x55, 0x55, 0xa0), 1.5, Qt::SolidLine, Qt::RoundCap));
        painter.setBrush(Qt::NoBrush);
        painter.drawPolyline(line);
    }

    Painter adapter(*this, painter);
    world.draw(adapter);

    // Title and figures.
    const HexapodReport &report = world.report();
    QFont titleFont = font();
    titleFont.setBold(true);
    painter.setFont(titleFont);
    painter.setPen(QColor(0x33, 0x33, 0x33));
    painter.drawText(QRectF(6, 2, width() - 12, 18), Qt::AlignLeft | Qt::AlignVCenter,
                     tr("Hexapod (top view)"));
    painter.setFont(font());
    const double margin = world.stabilityMargin();
    // The robot's clock runs while it walks (t = iteration · dt seconds, from the robot's
    // reset); the speed now is over the last two cycles, the average since the reset.
    const QStringList items{tr("robot t %1 s").arg(report.time, 0, 'f', 1),
                            tr("distance %1 m").arg(report.forwardDistance, 0, 'f', 3),
                            tr("speed %1 cm/s").arg(100.0 * sim.recentWalkingSpeed(), 0, 'f', 2),
                            tr("average %1 cm/s").arg(100.0 * report.speed, 0, 'f', 2),
                            tr("margin %1 cm").arg(100.0 * margin, 0, 'f', 1),
                            tr("unstable %1%").arg(100.0 * report.unstableFraction, 0, 'f', 1),
                            tr("drift %1°").arg(report.headingDriftDeg, 0, 'f', 1)};
    const QFontMetrics metrics = painter.fontMetrics();
    // Two figures a line when they fit, else one: nothing is clipped in a narrow view.
    const auto pairWidth = [&](int i) {
        return metrics.horizontalAdvance(items[i] + QStringLiteral("   ") +
                                         (i + 1 < items.size() ? items[i + 1] : QString()));
    };
    bool pairs = true;
    for (int i = 0; i < items.size(); i += 2)
        pairs = pairs && pairWidth(i) <= width() - 12;
    QStringList rows;
    for (int i = 0; i < items.size(); i += pairs ? 2 : 1)
        rows << (pairs && i + 1 < items.size() ? items[i] + QStringLiteral("   ") + items[i + 1]
                                               : items[i]);
    painter.setPen(margin < 0.0 ? QColor(0xb0, 0x20, 0x20) : QColor(0x44, 0x44, 0x44));
    const double lines = rows.size() * metrics.lineSpacing() + 4.0;
    painter.drawText(QRectF(6, height() - lines, width() - 12, lines - 2),
                     Qt::AlignLeft | Qt::AlignBottom, rows.join(QLatin1Char('\n')));

    // A scale bar of a round length, about a fifth of the view, top right under the title.
    const double metres = scaleBarMetres(0.2 * width() / s);
    const double barPixels = metres * s;
    const QPointF right(width() - 10.0, 34.0);
    painter.setPen(QPen(QColor(0x33, 0x33, 0x33), 2.0));
    painter.drawLine(right - QPointF(barPixels, 0), right);
    painter.drawLine(right - QPointF(barPixels, 4), right - QPointF(barPixels, -4));
    painter.drawLine(right - QPointF(0, 4), right + QPointF(0, 4));
    painter.drawText(QRectF(right.x() - barPixels - 40, right.y() + 4, barPixels + 40, 16),
                     Qt::AlignRight | Qt::AlignTop,
                     metres >= 1.0 ? tr("%1 m").arg(metres) : tr("%1 cm").arg(metres * 100.0));
    if (!sim.walksNow()) {
        painter.setPen(QColor(0x99, 0x99, 0x99));
        painter.drawText(
            QRectF(0, 54, width() - 6, 18), Qt::AlignRight | Qt::AlignVCenter,
            sim.isWalking()
                ? tr("standing above %1").arg(Simulation::formatSpeed(Simulation::kMaxWalkingSpeed))
                : tr("walking off"));
    }
}

int HexapodView::legAt(QPointF point) const
{
    if (!m_simulation)
        return -1;
    const HexapodWorld &world = m_simulation->world();
    int nearest = -1;
    double best = 2.0 * footRadius() + 6.0; // a generous target for a small foot
    for (int leg = 0; leg < world.legCount(); ++leg) {
        const QPointF at = toView(world.footPosition(leg));
        const double distance = std::hypot(at.x() - point.x(), at.y() - point.y());
        if (distance < best) {
            best = distance;
            nearest = leg;
        }
    }
    return nearest;
}

void HexapodView::mousePressEvent(QMouseEvent *event)
{
    const int leg = event->button() == Qt::LeftButton ? legAt(event->position()) : -1;
    if (leg < 0 || !m_simulation)
        return QWidget::mousePressEvent(event);
    const bool failed = !m_simulation->failedLegs()[leg];
    const QString refusal = m_simulation->setLegFailed(leg, failed);
    emit legToggled(leg, failed, refusal);
    update();
}

double HexapodView::scaleBarMetres(double about)
{
    if (!(about > 0.0) || !std::isfinite(about))
        return 0.1;
    const double magnitude = std::pow(10.0, std::floor(std::log10(about)));
    double best = magnitude;
    for (double m : {1.0, 2.0, 5.0})
        if (m * magnitude <= about)
            best = m * magnitude;
    return best;
}
