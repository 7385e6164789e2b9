#pragma once

#include <QFrame>

class QLabel;
class QPushButton;

// A non-modal banner across the top of the window (a diverged run, a refused file): the
// message, an optional action button and a close button.
class MessageBanner : public QFrame
{
    Q_OBJECT

public:
    explicit MessageBanner(QWidget *parent = nullptr);

    void showMessage(const QString &text, const QString &actionText = QString());
    QString text() const;
    QPushButton *actionButton() const { return m_action; }

signals:
    void actionTriggered();

private:
    QLabel *m_label = nullptr;
    QPushButton *m_action = nullptr;
};
