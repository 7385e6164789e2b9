#include "parameterpanel.h"

#include "gaitspec.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <QAbstractSpinBox>
#include <QCheckBox>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSignalBlocker>
#include <QSlider>
#include <QToolButton>
#include <QVBoxLayout>

#include "leglayout.h"
#include "settings.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

constexpr int kSpeedSteps = 1000;

int decimalsFor(const ParameterInfo &info)
{
    int decimals = 3;
    const double defaults = Settings{}.*info.field;
    for (double v : {info.min, info.max, defaults})
        if (v != 0.0 && std::abs(v) < 1.0)
            decimals = std::max(decimals, int(std::ceil(-std::log10(std::abs(v)))) + 2);
    return std::min(decimals, 8);
}

QString formatDphi(double dphi)
{
    return QStringLiteral("= %1 π").arg(dphi / kPi, 0, 'f', 3);
}

} // namespace

ParameterPanel::ParameterPanel(QWidget *parent) : QWidget(parent)
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(6, 6, 6, 6);
    // The one place every refused value is reported (the range named, the value kept), at
    // the top so that it is in sight wherever the panel is scrolled to.
    m_message = new QLabel(this);
    m_message->setObjectName(QStringLiteral("refusal"));
    m_message->setWordWrap(true);
    m_message->setTextFormat(Qt::PlainText);
    m_message->setStyleSheet(QStringLiteral("#refusal { color: #7a1f1f; background: #fdecea; "
                                            "border: 1px solid #d6a0a0; padding: 3px; }"));
    m_message->hide();
    layout->addWidget(m_message);
    layout->addWidget(buildLearnerGroup());
    layout->addWidget(buildRunGroup());
    layout->addWidget(buildParameterGroups());
    layout->addStretch(1);
    // The boxes take any number, so their size hint would fit "-1000000000.00000000": they
    // get the width of an ordinary value instead, and the panel can shrink with the window.
    const int boxWidth = fontMetrics().horizontalAdvance(QStringLiteral("0.00000000")) + 28;
    for (QAbstractSpinBox *box : findChildren<QAbstractSpinBox *>())
        box->setMinimumWidth(boxWidth);
}

QWidget *ParameterPanel::buildLearnerGroup()
{
    auto *group = new QGroupBox(tr("Learner"), this);
    auto *grid = new QGridLayout(group);
    grid->addWidget(new QLabel(tr("Method"), group), 0, 0);
    m_method = new QComboBox(group);
    m_method->addItem(tr("PLM – phase learning"), int(Method::Plm));
    m_method->addItem(tr("SNM – special norm"), int(Method::Snm));
    m_method->setToolTip(tr("Changing the method starts a new learner from the seed"));
    grid->addWidget(m_method, 0, 1, 1, 3);

    grid->addWidget(new QLabel(tr("Δφ"), group), 1, 0);
    m_dphiBox = new QDoubleSpinBox(group);
    // Wider than (0, π] on purpose: a typed value outside is refused with the reason.
    m_dphiBox->setRange(-1e6, 1e6);
    m_dphiBox->setDecimals(4);
    m_dphiBox->setSingleStep(0.01);
    m_dphiBox->setKeyboardTracking(false);
    m_dphiBox->setSuffix(tr(" rad"));
    m_dphiBox->setToolTip(tr("Phase offset of consecutive legs, (0, π]; Table 5: right hind 0, "
                             "middle Δφ, front 2Δφ, left legs +π"));
    grid->addWidget(m_dphiBox, 1, 1, 1, 2);
    m_dphiLabel = new QLabel(group);
    grid->addWidget(m_dphiLabel, 1, 3);
    m_dphiSlider = new QSlider(Qt::Horizontal, group);
    m_dphiSlider->setRange(1, kDphiSteps);
    m_dphiSlider->setToolTip(m_dphiBox->toolTip());
    grid->addWidget(m_dphiSlider, 2, 0, 1, 4);
    const struct
    {
        const char *name;
        double dphi;
    } gaits[] = {{QT_TR_NOOP("Wave"), kPi / 3.0},
                 {QT_TR_NOOP("Transition"), 2.0 * kPi / 3.0},
                 {QT_TR_NOOP("Tripod"), kPi}};
    auto *buttons = new QHBoxLayout;
    for (const auto &gait : gaits) {
        auto *button = new QPushButton(tr(gait.name), group);
        button->setToolTip(tr("Δφ = %1 rad (other bodies: their own wave and alternating "
                              "gait)")
                               .arg(gait.dphi, 0, 'f', 4));
        const double dphi = gait.dphi;
        const QString name = QString::fromLatin1(gait.name).toLower();
        connect(button, &QPushButton::clicked, this, [this, dphi, name] {
            // The body's own gait of that name: an octopod's wave is pi/4, a quadruped's
            // alternating gait its trot; the transition is the hexapod's.
            if (m_simulation && m_simulation->legs() != LegLayout::hexapod()) {
                const auto named =
                    findGait(m_simulation->legs(),
                             name == QStringLiteral("tripod") ? "alternating" : name.toStdString());
                if (named) {
                    m_simulation->setGait(*named);
                    syncDphi(m_simulation->requestedGait().dphi);
                    return;
                }
            }
            applyDphi(dphi);
        });
        buttons->addWidget(button);
    }
    grid->addLayout(buttons, 3, 0, 1, 4);

    grid->addWidget(new QLabel(tr("Seed"), group), 4, 0);
    m_seed = new QLineEdit(group);
    m_seed->setValidator(
        new QRegularExpressionValidator(QRegularExpression(QStringLiteral("[0-9]{1,20}")), m_seed));
    m_seed->setToolTip(tr("Seed of the initial weights; Enter resets the learner with it"));
    grid->addWidget(m_seed, 4, 1, 1, 2);
    auto *dice = new QPushButton(tr("New"), group);
    dice->setToolTip(tr("Reset with a fresh random seed"));
    grid->addWidget(dice, 4, 3);

    connect(m_method, &QComboBox::activated, this, [this](int index) {
        if (m_simulation)
            m_simulation->setMethod(Method(m_method->itemData(index).toInt()));
    });
    connect(m_dphiSlider, &QSlider::valueChanged, this,
            // The right end is pi exactly; pi * n / n may round an ulp above the range.
            [this](int value) { applyDphi(value == kDphiSteps ? kPi : kPi * value / kDphiSteps); });
    connect(m_dphiBox, &QDoubleSpinBox::valueChanged, this,
            [this](double value) { applyDphi(value); });
    connect(m_seed, &QLineEdit::returnPressed, this, [this] {
        bool ok = false;
        const qulonglong seed = m_seed->text().toULongLong(&ok);
        if (!ok) {
            showRefusal(tr("the seed must be a whole number from 0 to 18446744073709551615"));
            return;
        }
        if (m_simulation)
            m_simulation->reset(seed);
    });
    connect(dice, &QPushButton::clicked, this, [this] {
        std::random_device device;
        const std::uint64_t seed = (std::uint64_t(device()) << 32 | device()) % 1000000;
        if (m_simulation)
            m_simulation->reset(seed);
    });
    return group;
}

QWidget *ParameterPanel::buildRunGroup()
{
    auto *group = new QGroupBox(tr("Run"), this);
    auto *grid = new QGridLayout(group);
    m_play = new QPushButton(tr("Play"), group);
    m_play->setCheckable(true);
    m_play->setToolTip(tr("Run or pause the learner (Space)"));
    m_step = new QPushButton(tr("Step"), group);
    m_step->setToolTip(tr("One iteration (paused)"));
    m_reset = new QPushButton(tr("Reset"), group);
    m_reset->setToolTip(tr("Start over from the seed, with the current settings"));
    grid->addWidget(m_play, 0, 0);
    grid->addWidget(m_step, 0, 1);
    grid->addWidget(m_reset, 0, 2);

    grid->addWidget(new QLabel(tr("Speed"), group), 1, 0);
    m_speed = new QSlider(Qt::Horizontal, group);
    m_speed->setRange(0, kSpeedSteps);
    m_speed->setToolTip(tr("Speed factor: 1× = %1 iterations per second, from %2× to %3×")
                            .arg(Simulation::kIterationsPerSecond)
                            .arg(Simulation::kMinSpeed)
                            .arg(Simulation::kMaxSpeed));
    grid->addWidget(m_speed, 1, 1);
    m_speedLabel = new QLabel(group);
    m_speedLabel->setMinimumWidth(
        QFontMetrics(font()).horizontalAdvance(QStringLiteral("10000×  ")));
    grid->addWidget(m_speedLabel, 1, 2);

    m_perturb = new QPushButton(tr("Perturb CPG"), group);
    m_perturb->setToolTip(tr("Kick the CPG state off its limit cycle and watch it return"));
    grid->addWidget(m_perturb, 2, 0, 1, 2);
    m_walk = new QCheckBox(tr("Walk"), group);
    m_walk->setChecked(true);
    m_walk->setToolTip(tr("Step the hexapod with the pulses (while running, up to %1×)")
                           .arg(Simulation::kMaxWalkingSpeed));
    grid->addWidget(m_walk, 2, 2);

    connect(m_play, &QPushButton::toggled, this, [this](bool on) {
        if (m_simulation) {
            m_simulation->setRunning(on);
            syncRunning(m_simulation->isRunning());
        }
    });
    connect(m_step, &QPushButton::clicked, this, [this] {
        if (m_simulation) {
            m_simulation->pause();
            m_simulation->step(1);
        }
    });
    connect(m_reset, &QPushButton::clicked, this, [this] {
        if (m_simulation)
            m_simulation->reset();
    });
    connect(m_perturb, &QPushButton::clicked, this, [this] {
        if (m_simulation)
            m_simulation->perturbCpg();
    });
    connect(m_walk, &QCheckBox::toggled, this, [this](bool on) {
        if (m_simulation)
            m_simulation->setWalking(on);
    });
    connect(m_speed, &QSlider::valueChanged, this, [this](int position) {
        const double speed = speedForSlider(position);
        if (m_simulation)
            m_simulation->setSpeed(speed);
        m_speedLabel->setText(Simulation::formatSpeed(speed));
    });
    return group;
}

QWidget *ParameterPanel::buildParameterGroups()
{
    auto *container = new QWidget(this);
    auto *layout = new QVBoxLayout(container);
    layout->setContentsMargins(0, 0, 0, 0);
    const Settings defaults;
    QFormLayout *form = nullptr;
    QString currentGroup;
    for (const ParameterInfo &info : parameterTable()) {
        const QString group = QString::fromUtf8(info.group);
        if (group != currentGroup || !form) {
            auto *box = new QGroupBox(group, container);
            form = new QFormLayout(box);
            form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
            form->setContentsMargins(6, 4, 6, 4);
            layout->addWidget(box);
            currentGroup = group;
            m_groups[info.key] = box;
        } else {
            m_groups[info.key] = qobject_cast<QGroupBox *>(form->parentWidget());
        }
        const QString tip =
            tr("<b>%1</b> — %2<br>%3<br>allowed %4, default %5")
                .arg(QString::fromUtf8(info.key), QString::fromUtf8(info.description),
                     QString::fromUtf8(info.equation), QString::fromStdString(formatRange(info)))
                .arg(defaults.*info.field);
        auto *spin = new QDoubleSpinBox(container);
        spin->setObjectName(QString::fromUtf8(info.key));
        spin->setDecimals(decimalsFor(info));
        // The box accepts any number (a box range would clamp or swallow it silently); the
        // validation of the core decides and names the range.
        spin->setRange(-1e9, 1e9);
        spin->setStepType(QAbstractSpinBox::AdaptiveDecimalStepType);
        spin->setKeyboardTracking(false);
        spin->setToolTip(tip);
        spin->setAccelerated(true);
        auto *reset = new QToolButton(container);
        reset->setText(QStringLiteral("↺"));
        reset->setToolTip(tr("Reset %1 to its default %2")
                              .arg(QString::fromUtf8(info.key))
                              .arg(defaults.*info.field));
        reset->setAutoRaise(true);
        auto *row = new QHBoxLayout;
        row->setSpacing(2);
        row->addWidget(spin, 1);
        row->addWidget(reset);
        auto *label = new QLabel(QString::fromUtf8(info.key), container);
        label->setToolTip(tip);
        form->addRow(label, row);
        m_boxes[info.key] = spin;
        const std::string key = info.key;
        const double fallback = defaults.*info.field;
        connect(spin, &QDoubleSpinBox::valueChanged, this,
                [this, key](double value) { applyParameter(key, value); });
        connect(reset, &QToolButton::clicked, this,
                [this, key, fallback] { applyParameter(key, fallback); });
    }
    auto *all = new QPushButton(tr("All hyperparameters to defaults"), container);
    connect(all, &QPushButton::clicked, this, [this] {
        if (!m_simulation)
            return;
        const QString error = m_simulation->setSettings(Settings{});
        if (!error.isEmpty())
            showRefusal(error);
    });
    layout->addWidget(all);
    return container;
}

QDoubleSpinBox *ParameterPanel::parameterBox(const std::string &key) const
{
    const auto it = m_boxes.find(key);
    return it == m_boxes.end() ? nullptr : it->second;
}

QString ParameterPanel::lastMessage() const
{
    return m_message->isVisible() ? m_message->text() : QString();
}

double ParameterPanel::speedForSlider(int position)
{
    const double lo = std::log10(Simulation::kMinSpeed), hi = std::log10(Simulation::kMaxSpeed);
    const double speed = std::pow(10.0, lo + (hi - lo) * position / kSpeedSteps);
    // Round to two significant digits so the label reads 1×, 10×, 250×.
    const double magnitude = std::pow(10.0, std::floor(std::log10(speed)) - 1.0);
    return std::clamp(std::round(speed / magnitude) * magnitude, Simulation::kMinSpeed,
                      Simulation::kMaxSpeed);
}

int ParameterPanel::sliderForSpeed(double speed)
{
    const double lo = std::log10(Simulation::kMinSpeed), hi = std::log10(Simulation::kMaxSpeed);
    return int(std::lround(
        (std::log10(std::clamp(speed, Simulation::kMinSpeed, Simulation::kMaxSpeed)) - lo) /
        (hi - lo) * kSpeedSteps));
}

void ParameterPanel::setSimulation(Simulation *simulation)
{
    if (m_simulation)
        disconnect(m_simulation, nullptr, this, nullptr);
    m_simulation = simulation;
    if (!simulation)
        return;
    connect(simulation, &Simulation::configurationChanged, this,
            &ParameterPanel::syncFromSimulation);
    connect(simulation, &Simulation::runningChanged, this, &ParameterPanel::syncRunning);
    connect(simulation, &Simulation::speedChanged, this, &ParameterPanel::syncSpeed);
    connect(simulation, &Simulation::walkingChanged, this, [this](bool on) {
        const QSignalBlocker blocker(m_walk);
        m_walk->setChecked(on);
    });
    syncFromSimulation();
    syncRunning(simulation->isRunning());
    syncSpeed(simulation->speed());
}

void ParameterPanel::applyDphi(double dphi)
{
    if (!m_simulation)
        return;
    const QString error = m_simulation->setDphi(dphi);
    if (!error.isEmpty()) {
        showRefusal(tr("%1; Δφ stays %2").arg(error).arg(m_simulation->dphi(), 0, 'f', 4),
                    m_dphiBox);
        syncDphi(m_simulation->dphi());
        return;
    }
    clearRefusal();
    syncDphi(m_simulation->dphi());
}

void ParameterPanel::applyParameter(const std::string &key, double value)
{
    if (!m_simulation)
        return;
    const ParameterInfo *info = findParameter(key);
    const QString error = m_simulation->setParameter(*info, value);
    if (!error.isEmpty())
        showRefusal(tr("%1; %2 stays %3")
                        .arg(error, QString::fromUtf8(info->key))
                        .arg(m_simulation->settings().*info->field),
                    m_boxes[key]);
    else
        clearRefusal();
    const QSignalBlocker blocker(m_boxes[key]);
    m_boxes[key]->setValue(m_simulation->settings().*info->field);
}

void ParameterPanel::showRefusal(const QString &message, QWidget *field)
{
    clearRefusal();
    m_message->setText(tr("Refused: %1").arg(message));
    m_message->show();
    if (field) {
        field->setStyleSheet(QStringLiteral("border: 2px solid #c03030;"));
        m_marked = field;
    }
    emit refused(message);
}

void ParameterPanel::clearRefusal()
{
    m_message->hide();
    if (m_marked)
        m_marked->setStyleSheet(QString());
    m_marked = nullptr;
}

void ParameterPanel::syncFromSimulation()
{
    const Simulation &sim = *m_simulation;
    {
        const QSignalBlocker blocker(m_method);
        m_method->setCurrentIndex(m_method->findData(int(sim.method())));
    }
    syncDphi(sim.dphi());
    if (!m_seed->hasFocus())
        m_seed->setText(QString::number(sim.seed()));
    const bool plm = sim.method() == Method::Plm;
    for (const ParameterInfo &info : parameterTable()) {
        QDoubleSpinBox *box = m_boxes[info.key];
        const QSignalBlocker blocker(box);
        box->setValue(sim.settings().*info.field);
        const bool plmOnly = QString::fromUtf8(info.group).startsWith(QStringLiteral("PLM"));
        m_groups[info.key]->setEnabled(plm || !plmOnly);
    }
    m_walk->setChecked(sim.isWalking());
}

void ParameterPanel::syncDphi(double dphi)
{
    {
        const QSignalBlocker blocker(m_dphiSlider);
        m_dphiSlider->setValue(std::max(1, int(std::lround(dphi / kPi * kDphiSteps))));
    }
    {
        const QSignalBlocker blocker(m_dphiBox);
        m_dphiBox->setValue(dphi);
    }
    m_dphiLabel->setText(formatDphi(dphi));
}

void ParameterPanel::syncRunning(bool running)
{
    const QSignalBlocker blocker(m_play);
    m_play->setChecked(running);
    m_play->setText(running ? tr("Pause") : tr("Play"));
}

void ParameterPanel::syncSpeed(double speed)
{
    {
        const QSignalBlocker blocker(m_speed);
        m_speed->setValue(sliderForSpeed(speed));
    }
    m_speedLabel->setText(Simulation::formatSpeed(speed));
}
