#include "metricspanel.h"

#include <cmath>

#include <QFormLayout>
#include <QHeaderView>
#include <QLabel>
#include <QTableWidget>
#include <QVBoxLayout>

#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr int kRefreshMs = 100;

QString number(double value, int decimals)
{
    return std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("–");
}

} // namespace

MetricsPanel::MetricsPanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    m_form = new QWidget(this);
    auto *form = new QFormLayout(m_form);
    form->setContentsMargins(0, 0, 0, 0);
    form->setLabelAlignment(Qt::AlignRight);
    layout->addWidget(m_form);
    addRow(tr("Iteration"), tr("Iterations since the reset"));
    addRow(tr("Time t"), tr("t = iteration · dt in seconds: one CPG time unit is one second of "
                            "robot time (SPEC §8); every time axis uses it"));
    addRow(tr("Speed"), tr("Achieved speed against the chosen one (1× = 100 iterations/s)"));
    addRow(tr("CPG period T"), tr("Measured from upward crossings of u1 − u2"));
    addRow(tr("Learned period"), tr("PLM: −1/a once phase learning started; SNM: the CPG's"));
    addRow(tr("a vs −1/T"), tr("PLM phase speed a and its target −1/T (SPEC §6)"));
    addRow(tr("Gait error"),
           tr("Max over legs of |g(phase − target)|, forward / mirrored (SPEC §7)"));
    addRow(tr("Gait"), tr("correct: forward error < 0.35 rad; mirrored: only the reversed order"));
    addRow(tr("Min amplitude"), tr("Smallest pulse maximum over the legs"));
    addRow(tr("Walking speed"), tr("Current speed: the centre of mass's displacement over the "
                                   "last two CPG cycles"));
    addRow(tr("Average speed"), tr("Distance of the centre of mass over robot time since the "
                                   "robot was reset"));
    addRow(tr("Distance"), tr("Forward displacement along the initial heading"));
    addRow(tr("Stability margin"), tr("Signed distance of the centre of mass to the support "
                                      "polygon's edge (negative: statically unstable)"));
    addRow(tr("Unstable time"), tr("Share of robot time statically unstable"));
    addRow(tr("Heading drift"), QString());

    m_legs = new QTableWidget(kMaxLegs, 5, this);
    m_legs->setHorizontalHeaderLabels(
        {tr("leg"), tr("phase"), tr("target"), tr("error"), tr("ampl.")});
    m_legs->verticalHeader()->hide();
    m_legs->setEditTriggers(QAbstractItemView::NoEditTriggers);
    m_legs->setSelectionMode(QAbstractItemView::NoSelection);
    m_legs->setFocusPolicy(Qt::NoFocus);
    m_legs->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
    m_legs->verticalHeader()->setDefaultSectionSize(QFontMetrics(font()).height() + 6);
    m_legs->setToolTip(tr("Measured gait: phases relative to leg 4, in radians"));
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        for (int c = 0; c < 5; ++c) {
            auto *item = new QTableWidgetItem;
            item->setTextAlignment(c == 0 ? (Qt::AlignLeft | Qt::AlignVCenter)
                                          : (Qt::AlignRight | Qt::AlignVCenter));
            m_legs->setItem(leg, c, item);
        }
        m_legs->item(leg, 0)->setForeground(LegPalette::color(leg));
    }
    showLegs(LegLayout::hexapod());
    m_legs->setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    layout->addWidget(m_legs);
    layout->addStretch(1);
}

void MetricsPanel::showLegs(const LegLayout &legs)
{
    m_shownLegs = legs;
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        m_legs->setRowHidden(leg, leg >= legs.count());
        if (leg < legs.count())
            m_legs->item(leg, 0)->setText(
                QStringLiteral("● %1").arg(LegPalette::shortLabel(legs, leg)));
    }
    m_legs->setMinimumHeight(m_legs->horizontalHeader()->sizeHint().height() +
                             legs.count() * m_legs->verticalHeader()->defaultSectionSize() + 4);
}

QLabel *MetricsPanel::addRow(const QString &name, const QString &tip)
{
    auto *label = new QLabel(m_form);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    auto *title = new QLabel(name, m_form);
    title->setToolTip(tip);
    label->setToolTip(tip);
    static_cast<QFormLayout *>(m_form->layout())->addRow(title, label);
    m_values.append({name, label});
    return label;
}

QString MetricsPanel::value(const QString &name) const
{
    for (const auto &entry : m_values)
        if (entry.first == name)
            return entry.second->text();
    return {};
}

void MetricsPanel::setSimulation(Simulation *simulation)
{
    if (m_simulation)
        disconnect(m_simulation, nullptr, this, nullptr);
    m_simulation = simulation;
    if (simulation) {
        connect(simulation, &Simulation::stateAdvanced, this, [this] {
            if (isVisible() &&
                (!m_sinceRefresh.isValid() || m_sinceRefresh.elapsed() >= kRefreshMs))
                refresh();
        });
        connect(simulation, &Simulation::configurationChanged, this, &MetricsPanel::refresh);
        connect(simulation, &Simulation::runningChanged, this, &MetricsPanel::refresh);
        connect(simulation, &Simulation::speedChanged, this, &MetricsPanel::refresh);
    }
    refresh();
}

void MetricsPanel::refresh()
{
    if (!m_simulation)
        return;
    m_sinceRefresh.start();
    const Simulation &sim = *m_simulation;
    const LearnerState &s = sim.state();
    const GaitMeasurement &gait = sim.gait();
    const HexapodWorld &world = sim.world();
    const HexapodReport &report = world.report();
    const double period = sim.cpgPeriod();
    const bool plm = sim.method() == Method::Plm;
    auto set = [this](int row, const QString &text, const QString &color = QString()) {
        QLabel *label = m_values[row].second;
        label->setText(text);
        label->setStyleSheet(color.isEmpty() ? QString() : QStringLiteral("color: %1;").arg(color));
    };
    set(0, QString::number(s.iteration));
    set(1, tr("%1 s").arg(number(s.time, 2)));
    // The achieved speed only when it falls short (the frame budget), so 0.1× reads 0.1×.
    const double achieved = sim.achievedSpeed();
    set(2, !sim.isRunning() ? tr("paused (%1)").arg(Simulation::formatSpeed(sim.speed()))
           : achieved < 0.9 * sim.speed()
               ? tr("%1 (reaching %2)")
                     .arg(Simulation::formatSpeed(sim.speed()), Simulation::formatSpeed(achieved))
               : Simulation::formatSpeed(sim.speed()));
    set(3, period > 0.0
               ? tr("%1 (%2 it.)").arg(number(period, 4)).arg(period / sim.settings().dt, 0, 'f', 1)
               : tr("not yet measured"));
    set(4, sim.learnedPeriod() > 0.0 ? number(sim.learnedPeriod(), 4) : tr("not yet measured"));
    if (!plm)
        set(5, tr("PLM only"));
    else if (!s.started)
        set(5, tr("not started"));
    else {
        const double target = period > 0.0 ? -1.0 / period : NAN;
        const double off = period > 0.0 ? 100.0 * (s.a - target) / std::abs(target) : NAN;
        set(5, tr("%1 vs %2 (%3%)").arg(number(s.a, 4), number(target, 4)).arg(number(off, 1)),
            std::abs(off) < 1.5 ? QStringLiteral("#237a23") : QString());
    }
    if (gait.valid) {
        set(6, tr("%1 / %2 rad").arg(number(gait.gaitError, 3), number(gait.mirroredError, 3)));
        set(7,
            gait.correct    ? tr("correct")
            : gait.mirrored ? tr("mirrored (reversed order)")
                            : tr("not the target gait"),
            gait.correct    ? QStringLiteral("#237a23")
            : gait.mirrored ? QStringLiteral("#a06000")
                            : QStringLiteral("#a02020"));
        set(8, number(gait.minimumAmplitude(), 3));
    } else {
        set(6, tr("–"));
        set(7, tr("no oscillation"));
        set(8, tr("–"));
    }
    set(9,
        sim.walksNow() || sim.recentWalkingSpeed() > 0.0
            ? tr("%1 cm/s").arg(number(100.0 * sim.recentWalkingSpeed(), 2))
            : tr("standing (above %1)").arg(Simulation::formatSpeed(Simulation::kMaxWalkingSpeed)));
    set(10, tr("%1 cm/s since reset").arg(number(100.0 * report.speed, 2)));
    set(11, tr("%1 m").arg(number(report.forwardDistance, 3)));
    const double margin = world.stabilityMargin();
    set(12,
        tr("%1 cm (min %2)")
            .arg(number(100.0 * margin, 2), number(100.0 * report.minStabilityMargin, 2)),
        margin < 0.0 ? QStringLiteral("#a02020") : QString());
    set(13, tr("%1 %").arg(number(100.0 * report.unstableFraction, 1)));
    set(14, tr("%1°").arg(number(report.headingDriftDeg, 1)));

    if (m_shownLegs != sim.legs())
        showLegs(sim.legs());
    for (int leg = 0; leg < m_shownLegs.count(); ++leg) {
        if (gait.failed[std::size_t(leg)]) { // a lost leg has no phase (SPEC §12)
            m_legs->item(leg, 1)->setText(tr("failed"));
            for (int column = 2; column < 5; ++column)
                m_legs->item(leg, column)->setText(QStringLiteral("–"));
            continue;
        }
        m_legs->item(leg, 1)->setText(gait.valid ? number(gait.phase[leg], 3)
                                                 : QStringLiteral("–"));
        m_legs->item(leg, 2)->setText(number(gait.target[leg], 3));
        m_legs->item(leg, 3)->setText(gait.valid ? number(gait.error[leg], 3)
                                                 : QStringLiteral("–"));
        m_legs->item(leg, 4)->setText(gait.valid ? number(gait.amplitude[leg], 3)
                                                 : QStringLiteral("–"));
    }
}
