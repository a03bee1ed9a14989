#include "ui/settings/field_errors.h"

#include "ui/common/status_colors.h"

#include <QLabel>

namespace deltapick::ui {

FieldErrors::FieldErrors(QLabel *general)
    : m_generalLabel(general)
{
}

void FieldErrors::add(const QString &key, QLabel *label)
{
    label->setWordWrap(true);
    label->setStyleSheet(QStringLiteral("color: %1;").arg(colors::severity(Severity::Error).name()));
    label->setVisible(false);
    m_labels.insert(key, label);
}

void FieldErrors::clear()
{
    m_messages.clear();
    m_general.clear();
}

void FieldErrors::report(const QString &key, const QString &message)
{
    if (!m_labels.contains(key)) {
        m_general << message;
        return;
    }
    QString &slot = m_messages[key];
    slot = slot.isEmpty() ? message : slot + QLatin1Char('\n') + message;
}

QString FieldErrors::fieldOf(const QString &message)
{
    const qsizetype equals = message.indexOf(QLatin1String(" = "));
    const qsizetype colon = message.indexOf(QLatin1String(": "));
    qsizetype end = equals;
    if (end < 0 || (colon >= 0 && colon < end))
        end = colon;
    return end < 0 ? QString() : message.left(end);
}

void FieldErrors::reportMessage(const QString &message)
{
    const QString key = fieldOf(message);
    if (key.isEmpty() || !m_labels.contains(key)) {
        m_general << message;
        return;
    }
    const qsizetype dot = key.lastIndexOf(QLatin1Char('.'));
    report(key, dot < 0 ? message : message.mid(dot + 1));
}

void FieldErrors::show()
{
    for (auto it = m_labels.cbegin(); it != m_labels.cend(); ++it) {
        const QString text = m_messages.value(it.key());
        it.value()->setText(text);
        it.value()->setVisible(!text.isEmpty());
    }
    if (m_generalLabel) {
        m_generalLabel->setText(m_general.join(QLatin1Char('\n')));
        m_generalLabel->setVisible(!m_general.isEmpty());
    }
}

} // namespace deltapick::ui
