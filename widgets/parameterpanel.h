#pragma once

#include <map>
#include <string>

#include <QPointer>
#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QLineEdit;
class QPushButton;
class QSlider;
class Simulation;

// The controls of a Simulation: method, a continuous Δφ over (0, π] with the named gaits,
// every hyperparameter of gaitlab::Settings (built from parameterTable(): range from the
// validation, the equation as tooltip, reset to default), the seed, play/pause, single step,
// reset, the speed factor and the CPG kick. A refused value is reported and changes nothing.
class ParameterPanel : public QWidget
{
    Q_OBJECT

public:
    static constexpr int kDphiSteps = 1800; // slider resolution over (0, π]

    explicit ParameterPanel(QWidget *parent = nullptr);

    void setSimulation(Simulation *simulation);

    QComboBox *methodBox() const { return m_method; }
    QSlider *dphiSlider() const { return m_dphiSlider; }
    QDoubleSpinBox *dphiBox() const { return m_dphiBox; }
    QDoubleSpinBox *parameterBox(const std::string &key) const;
    QLineEdit *seedEdit() const { return m_seed; }
    QPushButton *playButton() const { return m_play; }
    QPushButton *stepButton() const { return m_step; }
    QPushButton *resetButton() const { return m_reset; }
    QPushButton *perturbButton() const { return m_perturb; }
    QSlider *speedSlider() const { return m_speed; }
    QString lastMessage() const;

    static double speedForSlider(int position);
    static int sliderForSpeed(double speed);

signals:
    // A typed value the learner refused, with the reason.
    void refused(const QString &message);

private:
    QWidget *buildLearnerGroup();
    QWidget *buildRunGroup();
    QWidget *buildParameterGroups();
    void applyDphi(double dphi);
    void applyParameter(const std::string &key, double value);
    void showRefusal(const QString &message, QWidget *field = nullptr);
    void clearRefusal();
    void syncFromSimulation();
    void syncDphi(double dphi);
    void syncRunning(bool running);
    void syncSpeed(double speed);

    QPointer<Simulation> m_simulation;
    QComboBox *m_method = nullptr;
    QSlider *m_dphiSlider = nullptr;
    QDoubleSpinBox *m_dphiBox = nullptr;
    QLabel *m_dphiLabel = nullptr;
    QLineEdit *m_seed = nullptr;
    QPushButton *m_play = nullptr;
    QPushButton *m_step = nullptr;
    QPushButton *m_reset = nullptr;
    QPushButton *m_perturb = nullptr;
    QCheckBox *m_walk = nullptr;
    QSlider *m_speed = nullptr;
    QLabel *m_speedLabel = nullptr;
    QLabel *m_message = nullptr;
    QPointer<QWidget> m_marked;
    std::map<std::string, QDoubleSpinBox *> m_boxes;
    std::map<std::string, QGroupBox *> m_groups;
};
