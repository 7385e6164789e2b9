#include "bodypanel.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QRadioButton>
#include <QVBoxLayout>

#include <cmath>

#include "gaitplanepicker.h"
#include "legpalette.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

QString angle(double radians)
{
    return QString::number(radians, 'f', 3);
}

} // namespace

BodyPanel::BodyPanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);

    auto *bodies = new QHBoxLayout;
    bodies->addWidget(new QLabel(tr("Body:")));
    m_bodies = new QButtonGroup(this);
    for (int pairs = LegLayout::kMinPairs; pairs <= LegLayout::kMaxPairs; ++pairs) {
        auto *button = new QRadioButton(tr("%1 legs").arg(2 * pairs), this);
        button->setToolTip(QString::fromStdString(LegLayout::symmetric(pairs).bodyName()));
        m_bodies->addButton(button, pairs);
        bodies->addWidget(button);
    }
    bodies->addStretch(1);
    layout->addLayout(bodies);
    connect(m_bodies, &QButtonGroup::idClicked, this, [this](int pairs) {
        if (m_simulation)
            m_simulation->setBody(LegLayout::symmetric(pairs));
    });

    m_plane = new GaitPlanePicker(this);
    layout->addWidget(m_plane, 1);
    connect(m_plane, &GaitPlanePicker::gaitPicked, this, [this](const GaitSpec &gait) {
        if (!m_simulation)
            return;
        const QString refusal = m_simulation->setGait(gait);
        if (!refusal.isEmpty())
            emit refused(refusal);
    });
    m_gait = new QLabel(this);
    m_gait->setTextFormat(Qt::PlainText);
    layout->addWidget(m_gait);

    auto *legs = new QGroupBox(tr("Legs (untick to break one)"), this);
    new QGridLayout(legs); // filled by showBody()
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        auto *box = new QCheckBox(legs);
        box->setChecked(true);
        // Left legs in the left column, front at the top, as the robot is seen from above.
        m_legBoxes[std::size_t(leg)] = box;
        connect(box, &QCheckBox::toggled, this, [this, leg](bool working) {
            if (!m_simulation || m_simulation->failedLegs()[std::size_t(leg)] == !working)
                return;
            const QString refusal = m_simulation->setLegFailed(leg, !working);
            if (!refusal.isEmpty()) {
                emit refused(refusal);
                refresh();
            }
        });
    }
    layout->addWidget(legs);
    m_adapt = new QCheckBox(tr("Adapt the gait to lost legs"), this);
    m_adapt->setChecked(true);
    m_adapt->setToolTip(tr("Re-target the learner to the fastest statically stable gait for "
                           "the legs that are left (unticked: only drop the legs)"));
    connect(m_adapt, &QCheckBox::toggled, this, [this](bool adapt) {
        if (m_simulation)
            m_simulation->setAdapting(adapt);
    });
    layout->addWidget(m_adapt);
    m_adaptation = new QLabel(this);
    m_adaptation->setTextFormat(Qt::PlainText);
    m_adaptation->setWordWrap(true);
    layout->addWidget(m_adaptation);
    showBody();
}

void BodyPanel::setSimulation(Simulation *simulation)
{
    if (m_simulation)
        disconnect(m_simulation, nullptr, this, nullptr);
    m_simulation = simulation;
    m_plane->setSimulation(simulation);
    if (simulation) {
        connect(simulation, &Simulation::bodyChanged, this, [this] {
            showBody();
            refresh();
        });
        connect(simulation, &Simulation::configurationChanged, this, &BodyPanel::refresh);
        connect(simulation, &Simulation::stateAdvanced, this, [this] {
            if (isVisible() && m_simulation && m_simulation->legLoss())
                m_adaptation->setText(adaptationText());
        });
    }
    showBody();
    refresh();
}

void BodyPanel::showBody()
{
    const LegLayout legs = m_simulation ? m_simulation->legs() : LegLayout::hexapod();
    if (QAbstractButton *button = m_bodies->button(legs.pairs()))
        button->setChecked(true);
    auto *grid = static_cast<QGridLayout *>(m_legBoxes[0]->parentWidget()->layout());
    for (int leg = 0; leg < kMaxLegs; ++leg) {
        QCheckBox *box = m_legBoxes[std::size_t(leg)];
        const bool shown = leg < legs.count();
        box->setVisible(shown);
        if (!shown)
            continue;
        box->setText(QStringLiteral("%1 %2").arg(leg + 1).arg(LegPalette::shortLabel(legs, leg)));
        box->setToolTip(LegPalette::label(legs, leg));
        QPalette palette = box->palette();
        palette.setColor(QPalette::WindowText, LegPalette::color(leg));
        box->setPalette(palette);
        grid->addWidget(box, legs.pairs() - 1 - legs.rank(leg), legs.isLeft(leg) ? 0 : 1);
    }
}

QString BodyPanel::adaptationText() const
{
    if (!m_simulation || !m_simulation->legLoss())
        return tr("No leg lost.");
    const Simulation::LegLoss &loss = *m_simulation->legLoss();
    QString text;
    if (!loss.choice) {
        text = tr("Legs dropped, gait kept (no adaptation).");
    } else {
        const std::string name = gaitName(m_simulation->legs(), loss.choice->gait);
        text = tr("%1: Δφ %2, θ %3%4, nominal margin %5 cm, %6 % of the speed asked for.")
                   .arg(loss.choice->stable ? tr("Adapted") : tr("No statically stable gait; best"))
                   .arg(angle(loss.choice->gait.dphi), angle(loss.choice->gait.theta))
                   .arg(name.empty() ? QString()
                                     : QStringLiteral(" (%1)").arg(QString::fromStdString(name)))
                   .arg(100.0 * loss.choice->margin, 0, 'f', 1)
                   .arg(100.0 * loss.choice->relativeSpeed, 0, 'f', 0);
    }
    text += QLatin1Char('\n') +
            tr("Unstable before: %1 %, since: %2 %. Heading change since: %3°.")
                .arg(100.0 * loss.unstableBefore, 0, 'f', 1)
                .arg(100.0 * m_simulation->unstableSinceLoss(), 0, 'f', 1)
                .arg(m_simulation->headingChangeSinceLoss() * 180.0 / kPi, 0, 'f', 1);
    return text;
}

void BodyPanel::refresh()
{
    if (!m_simulation)
        return;
    const GaitSpec asked = m_simulation->requestedGait();
    const std::string name = gaitName(m_simulation->legs(), asked);
    m_gait->setText(tr("Gait: Δφ %1, θ %2%3")
                        .arg(angle(asked.dphi), angle(asked.theta))
                        .arg(name.empty()
                                 ? QString()
                                 : QStringLiteral(" (%1)").arg(QString::fromStdString(name))));
    for (int leg = 0; leg < m_simulation->legs().count(); ++leg) {
        QCheckBox *box = m_legBoxes[std::size_t(leg)];
        const bool working = !m_simulation->failedLegs()[std::size_t(leg)];
        if (box->isChecked() != working) {
            const QSignalBlocker block(box);
            box->setChecked(working);
        }
    }
    if (m_adapt->isChecked() != m_simulation->adapts()) {
        const QSignalBlocker block(m_adapt);
        m_adapt->setChecked(m_simulation->adapts());
    }
    m_adaptation->setText(adaptationText());
    m_plane->update();
}
