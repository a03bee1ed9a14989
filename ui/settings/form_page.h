#pragma once
/// One page of the settings dialog: a form of fields, each bound to a value of the configuration by a
/// getter and a setter and named by its key in the configuration file, with its red problem label
/// right under the editor. Numbers are typed as text so that anything the operator types (NaN, "1e",
/// a negative length) reaches the validators and is answered with a message instead of being blocked.

#include "core/config/app_config.h"

#include <QHash>
#include <QString>
#include <QStringList>
#include <QWidget>

#include <functional>
#include <vector>

class QFormLayout;
class QLabel;

namespace deltapick::ui {

class FieldErrors;

class FormPage : public QWidget
{
    Q_OBJECT

public:
    template <typename T> using Getter = std::function<T(const config::AppConfig &)>;
    template <typename T> using Setter = std::function<void(config::AppConfig &, T)>;
    /// A check that does not block saving: "" or a warning shown in amber under the field.
    using Advisory = std::function<QString(const QString &)>;
    /// Stores typed text into the configuration; returns "" or why the text is refused.
    using TextSetter = std::function<QString(config::AppConfig &, const QString &)>;

    /// `errors` receives the red label of every field added (it must outlive the page).
    FormPage(FieldErrors &errors, QWidget *parent = nullptr);

    /// A bold heading row, e.g. one per drive bus.
    void addSection(const QString &title);
    /// A real number in the file's units (`unit` is shown after the editor, e.g. "m").
    void addNumber(const QString &key, const QString &label, const QString &unit, Getter<double> get, Setter<double> set);
    void addInteger(const QString &key, const QString &label, const QString &unit, Getter<int> get, Setter<int> set);
    void addText(const QString &key, const QString &label, Getter<QString> get, Setter<QString> set);
    /// A fixed list: `items` are (shown text, stored value) pairs.
    void addChoice(const QString &key, const QString &label, const QList<QPair<QString, QString>> &items,
                   Getter<QString> get, Setter<QString> set);
    /// Free text with suggestions (an editable combo box), e.g. serial ports or standard baud rates.
    void addSuggested(const QString &key, const QString &label, const QStringList &suggestions, Getter<QString> get,
                      TextSetter set, Advisory advisory = {});

    /// Replaces the suggestions of an addSuggested() field, keeping what is typed in it.
    void setSuggestions(const QString &key, const QStringList &suggestions);
    /// Shows the values of `config` in every field.
    void load(const config::AppConfig &config);
    /// Writes every field that parses into `config`; the others report "name = text: reason" to the
    /// FieldErrors and leave `config` unchanged. Also refreshes the advisory warnings.
    void apply(config::AppConfig &config);

    /// The editor of field `key` (QLineEdit or QComboBox), nullptr when there is none.
    [[nodiscard]] QWidget *editor(const QString &key) const { return m_editors.value(key); }
    /// The amber advisory text under `key` ("" when none).
    [[nodiscard]] QString advisory(const QString &key) const;

signals:
    /// Any field was changed by the operator.
    void edited();

private:
    struct Field
    {
        QString key;
        std::function<void(const config::AppConfig &)> load;
        std::function<void(config::AppConfig &)> apply;
    };

    QWidget *addRow(const QString &key, const QString &label, QWidget *editor, const QString &unit, QLabel **warning = nullptr);
    void reportParse(const QString &key, const QString &text, const QString &reason);

    FieldErrors &m_errors;
    QFormLayout *m_form;
    std::vector<Field> m_fields;
    QHash<QString, QWidget *> m_editors;
    QHash<QString, QLabel *> m_warnings;
};

} // namespace deltapick::ui
