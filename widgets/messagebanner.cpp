#include "messagebanner.h"

#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QToolButton>

MessageBanner::MessageBanner(QWidget *parent) : QFrame(parent)
{
    setObjectName(QStringLiteral("messageBanner"));
    setStyleSheet(
        QStringLiteral("#messageBanner { background: #fdecea; border: 1px solid #d6a0a0; "
                       "border-radius: 3px; } #messageBanner QLabel { color: #7a1f1f; }"));
    auto *layout = new QHBoxLayout(this);
    // At most two lines (the whole text in the tooltip): a long message must not squeeze the
    // charts below it.
    layout->setContentsMargins(8, 2, 4, 2);
    m_label = new QLabel(this);
    m_label->setWordWrap(true);
    // Callers pass escaped HTML: the text is always read as rich text, never guessed.
    m_label->setTextFormat(Qt::RichText);
    m_label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_label->setMaximumHeight(2 * m_label->fontMetrics().lineSpacing() + 2);
    m_label->setSizePolicy(QSizePolicy::Ignored, QSizePolicy::Preferred);
    layout->addWidget(m_label, 1);
    m_action = new QPushButton(this);
    layout->addWidget(m_action);
    auto *close = new QToolButton(this);
    close->setText(QStringLiteral("✕"));
    close->setAutoRaise(true);
    close->setToolTip(tr("Dismiss"));
    layout->addWidget(close);
    connect(m_action, &QPushButton::clicked, this, &MessageBanner::actionTriggered);
    connect(close, &QToolButton::clicked, this, &MessageBanner::hide);
    hide();
}

void MessageBanner::showMessage(const QString &text, const QString &actionText)
{
    m_label->setText(text);
    m_label->setToolTip(text);
    m_action->setText(actionText);
    m_action->setVisible(!actionText.isEmpty());
    show();
}

QString MessageBanner::text() const
{
    return m_label->text();
}
