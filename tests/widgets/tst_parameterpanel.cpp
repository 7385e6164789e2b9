#include <QComboBox>
#include <QDoubleSpinBox>
#include <QGroupBox>
#include <QPushButton>
#include <QSignalSpy>
#include <QSlider>
#include <QTest>
#include <QToolButton>

#include "parameterpanel.h"
#include "simulation.h"

using namespace gaitlab;

namespace {

void typeInto(QDoubleSpinBox *box, const QString &text)
{
    box->setFocus();
    box->selectAll();
    QTest::keyClicks(box, text);
    QTest::keyClick(box, Qt::Key_Return);
}

QPushButton *buttonWithText(QWidget *parent, const QString &text)
{
    for (QPushButton *button : parent->findChildren<QPushButton *>())
        if (button->text() == text)
            return button;
    return nullptr;
}

} // namespace

// The panel re-targets the learner live and refuses what the validation refuses.
class TestParameterPanel : public QObject
{
    Q_OBJECT

private slots:
    void init();
    void cleanup();
    void dphiSliderRetargetsTheLearner_data();
    void dphiSliderRetargetsTheLearner();
    void gaitButtonsSetExactDphi_data();
    void gaitButtonsSetExactDphi();
    void outOfRangeTypedValueIsRefused_data();
    void outOfRangeTypedValueIsRefused();
    void validTypedValueIsApplied();
    void resetToDefault();
    void everyHyperparameterHasABoxWithItsEquation();
    void methodSwitchesAndDisablesPlmGroups();
    void playStepAndSpeed();

private:
    Simulation *m_sim = nullptr;
    ParameterPanel *m_panel = nullptr;
};

void TestParameterPanel::init()
{
    m_sim = new Simulation;
    m_sim->setWalking(false);
    m_sim->step(200);
    m_panel = new ParameterPanel;
    m_panel->setSimulation(m_sim);
    m_panel->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_panel));
}

void TestParameterPanel::cleanup()
{
    delete m_panel;
    delete m_sim;
}

void TestParameterPanel::dphiSliderRetargetsTheLearner_data()
{
    QTest::addColumn<int>("position");
    QTest::newRow("low") << 1;
    QTest::newRow("a third") << ParameterPanel::kDphiSteps / 3;
    QTest::newRow("half") << ParameterPanel::kDphiSteps / 2;
    QTest::newRow("pi") << ParameterPanel::kDphiSteps;
}

void TestParameterPanel::dphiSliderRetargetsTheLearner()
{
    QFETCH(int, position);
    QSignalSpy spy(m_sim, &Simulation::dphiChanged);
    const std::int64_t iteration = m_sim->iteration();
    const auto m = m_sim->state().m;
    m_panel->dphiSlider()->setValue(position);
    QCOMPARE(spy.count(), 1);
    const double expected = kPi * position / ParameterPanel::kDphiSteps;
    QCOMPARE(spy.first().first().toDouble(), expected);
    QCOMPARE(m_sim->dphi(), expected);
    QCOMPARE(m_sim->learner().dphi(), expected);
    QCOMPARE(m_panel->dphiBox()->value(), QString::number(expected, 'f', 4).toDouble());
    // Re-targeted, not reset.
    QCOMPARE(m_sim->iteration(), iteration);
    QCOMPARE(m_sim->state().m, m);
    // A keyboard step moves it too.
    m_panel->dphiSlider()->setFocus();
    QTest::keyClick(m_panel->dphiSlider(), position > 1 ? Qt::Key_Left : Qt::Key_Right);
    QCOMPARE(spy.count(), 2);
    QVERIFY(m_sim->dphi() != expected);
}

void TestParameterPanel::gaitButtonsSetExactDphi_data()
{
    QTest::addColumn<QString>("button");
    QTest::addColumn<double>("dphi");
    QTest::newRow("wave") << QStringLiteral("Wave") << kPi / 3.0;
    QTest::newRow("transition") << QStringLiteral("Transition") << 2.0 * kPi / 3.0;
    QTest::newRow("tripod") << QStringLiteral("Tripod") << kPi;
}

void TestParameterPanel::gaitButtonsSetExactDphi()
{
    QFETCH(QString, button);
    QFETCH(double, dphi);
    QPushButton *b = buttonWithText(m_panel, button);
    QVERIFY(b);
    QTest::mouseClick(b, Qt::LeftButton);
    QCOMPARE(m_sim->dphi(), dphi);
}

void TestParameterPanel::outOfRangeTypedValueIsRefused_data()
{
    QTest::addColumn<QString>("key");
    QTest::addColumn<QString>("typed");
    QTest::newRow("dt too large") << QStringLiteral("dt") << QStringLiteral("0.9");
    QTest::newRow("dt zero") << QStringLiteral("dt") << QStringLiteral("0");
    QTest::newRow("mu negative") << QStringLiteral("mu") << QStringLiteral("-1");
    QTest::newRow("kappa above one") << QStringLiteral("kappa") << QStringLiteral("1.5");
    QTest::newRow("a0 positive") << QStringLiteral("a0") << QStringLiteral("0.5");
    QTest::newRow("dphi above pi") << QStringLiteral("dphi") << QStringLiteral("4");
    QTest::newRow("dphi zero") << QStringLiteral("dphi") << QStringLiteral("0");
}

void TestParameterPanel::outOfRangeTypedValueIsRefused()
{
    QFETCH(QString, key);
    QFETCH(QString, typed);
    const Settings settings = m_sim->settings();
    const double dphi = m_sim->dphi();
    const LearnerState state = m_sim->state();
    QSignalSpy refused(m_panel, &ParameterPanel::refused);
    QSignalSpy changed(m_sim, &Simulation::configurationChanged);
    QDoubleSpinBox *box = key == QStringLiteral("dphi") ? m_panel->dphiBox()
                                                        : m_panel->parameterBox(key.toStdString());
    QVERIFY(box);
    const double shown = box->value();
    typeInto(box, typed);
    QCOMPARE(refused.count(), 1);
    QCOMPARE(changed.count(), 0);
    QVERIFY2(refused.first().first().toString().contains(key),
             qPrintable(refused.first().first().toString()));
    QVERIFY(m_panel->lastMessage().contains(QStringLiteral("Refused")));
    // The learner is unchanged and the box shows its value again.
    for (const ParameterInfo &info : parameterTable())
        QCOMPARE(m_sim->settings().*info.field, settings.*info.field);
    QCOMPARE(m_sim->dphi(), dphi);
    QCOMPARE(m_sim->iteration(), state.iteration);
    QCOMPARE(m_sim->state().y, state.y);
    QCOMPARE(box->value(), shown);
}

void TestParameterPanel::validTypedValueIsApplied()
{
    QSignalSpy spy(m_sim, &Simulation::settingsChanged);
    typeInto(m_panel->parameterBox("mu"), QStringLiteral("7.5"));
    QCOMPARE(spy.count(), 1);
    QCOMPARE(m_sim->settings().mu, 7.5);
    QCOMPARE(m_sim->iteration(), 200);
    typeInto(m_panel->dphiBox(), QStringLiteral("1.5"));
    QCOMPARE(m_sim->dphi(), 1.5);
    QCOMPARE(m_panel->dphiSlider()->value(),
             int(std::lround(1.5 / kPi * ParameterPanel::kDphiSteps)));
}

void TestParameterPanel::resetToDefault()
{
    typeInto(m_panel->parameterBox("kappa"), QStringLiteral("0.05"));
    QCOMPARE(m_sim->settings().kappa, 0.05);
    QToolButton *reset = nullptr;
    for (QToolButton *button : m_panel->findChildren<QToolButton *>())
        if (button->toolTip().startsWith(QStringLiteral("Reset kappa ")))
            reset = button;
    QVERIFY(reset);
    QTest::mouseClick(reset, Qt::LeftButton);
    QCOMPARE(m_sim->settings().kappa, Settings{}.kappa);
    QCOMPARE(m_panel->parameterBox("kappa")->value(), Settings{}.kappa);
}

void TestParameterPanel::everyHyperparameterHasABoxWithItsEquation()
{
    for (const ParameterInfo &info : parameterTable()) {
        QDoubleSpinBox *box = m_panel->parameterBox(info.key);
        QVERIFY2(box, info.key);
        QVERIFY(box->toolTip().contains(QString::fromUtf8(info.equation).toHtmlEscaped()) ||
                box->toolTip().contains(QString::fromUtf8(info.equation)));
        QVERIFY(box->toolTip().contains(QString::fromStdString(formatRange(info))));
        QCOMPARE(box->value(),
                 QString::number(m_sim->settings().*info.field, 'f', box->decimals()).toDouble());
        QVERIFY(box->minimum() < info.min && box->maximum() > info.max);
    }
}

void TestParameterPanel::methodSwitchesAndDisablesPlmGroups()
{
    QSignalSpy spy(m_sim, &Simulation::methodChanged);
    QComboBox *method = m_panel->methodBox();
    method->setFocus();
    QTest::keyClick(method, Qt::Key_Down);
    QCOMPARE(spy.count(), 1);
    QCOMPARE(m_sim->method(), Method::Snm);
    QVERIFY(!m_panel->parameterBox("mu")->isEnabled());
    QVERIFY(m_panel->parameterBox("psi")->isEnabled());
    QCOMPARE(m_sim->iteration(), 0);
}

void TestParameterPanel::playStepAndSpeed()
{
    QTest::mouseClick(m_panel->stepButton(), Qt::LeftButton);
    QCOMPARE(m_sim->iteration(), 201);
    QTest::mouseClick(m_panel->playButton(), Qt::LeftButton);
    QVERIFY(m_sim->isRunning());
    QTest::mouseClick(m_panel->playButton(), Qt::LeftButton);
    QVERIFY(!m_sim->isRunning());
    m_panel->speedSlider()->setValue(m_panel->speedSlider()->maximum());
    QCOMPARE(m_sim->speed(), Simulation::kMaxSpeed);
    m_panel->speedSlider()->setValue(0);
    QCOMPARE(m_sim->speed(), Simulation::kMinSpeed);
    m_panel->speedSlider()->setValue(ParameterPanel::sliderForSpeed(1000.0));
    QCOMPARE(m_sim->speed(), 1000.0);
    QTest::mouseClick(m_panel->resetButton(), Qt::LeftButton);
    QCOMPARE(m_sim->iteration(), 0);
}

QTEST_MAIN(TestParameterPanel)
#include "tst_parameterpanel.moc"
