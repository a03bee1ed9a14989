#pragma once
/// Where the settings dialog shows each problem: one red label next to every field, keyed by the
/// field's name in the configuration file ("driveBuses[0].baud"), and one general label for problems
/// that name no field on screen. Validator messages ("driveBuses[0].baud = 1234: must be one of …")
/// are routed by the field name they start with.

#include <QHash>
#include <QString>
#include <QStringList>

class QLabel;

namespace deltapick::ui {

class FieldErrors
{
public:
    /// `general` shows the problems that match no registered field (not owned).
    explicit FieldErrors(QLabel *general);

    /// Registers the red label of field `key` (not owned); the label starts hidden.
    void add(const QString &key, QLabel *label);
    /// Forgets every message (labels are updated by show()).
    void clear();
    /// Records `message` for field `key` (shown as given).
    void report(const QString &key, const QString &message);
    /// Records a validator message by the field it names: "key = value: reason" or "key: reason". The
    /// label shows it from the field's own name on ("baud = 1234: must be …").
    void reportMessage(const QString &message);
    /// Puts every recorded message into its label and hides the labels without one.
    void show();

    [[nodiscard]] bool hasErrors() const { return !m_messages.isEmpty() || !m_general.isEmpty(); }
    /// The message shown next to `key` ("" when none).
    [[nodiscard]] QString message(const QString &key) const { return m_messages.value(key); }
    /// The messages that belong to no field on screen.
    [[nodiscard]] const QStringList &generalMessages() const { return m_general; }

    /// The field a validator message names: its text up to " = " or ": ".
    [[nodiscard]] static QString fieldOf(const QString &message);

private:
    QLabel *m_generalLabel;
    QHash<QString, QLabel *> m_labels;
    QHash<QString, QString> m_messages;
    QStringList m_general;
};

} // namespace deltapick::ui
