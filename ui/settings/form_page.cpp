#include "ui/settings/form_page.h"

#include "ui/common/status_colors.h"
#include "ui/settings/field_errors.h"

#include <QComboBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QLocale>
#include <QVBoxLayout>

#include <cmath>

namespace deltapick::ui {

namespace {

QString numberText(double v)
{
    return QLocale::c().toString(v, 'g', 12);
}

} // namespace

FormPage::FormPage(FieldErrors &errors, QWidget *parent)
    : QWidget(parent)
    , m_errors(errors)
    , m_form(new QFormLayout(this))
{
    m_form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
}

void FormPage::addSection(const QString &title)
{
    auto *heading = new QLabel(title, this);
    QFont f = heading->font();
    f.setBold(true);
    heading->setFont(f);
    m_form->addRow(heading);
}

QWidget *FormPage::addRow(const QString &key, const QString &label, QWidget *editor, const QString &unit, QLabel **warning)
{
    auto *cell = new QWidget(this);
    auto *column = new QVBoxLayout(cell);
    column->setContentsMargins(0, 0, 0, 0);
    column->setSpacing(2);
    auto *line = new QHBoxLayout;
    line->addWidget(editor, 1);
    if (!unit.isEmpty())
        line->addWidget(new QLabel(unit, cell));
    column->addLayout(line);
    auto *error = new QLabel(cell);
    error->setObjectName(QStringLiteral("error:") + key);
    column->addWidget(error);
    m_errors.add(key, error);
    if (warning) {
        *warning = new QLabel(cell);
        (*warning)->setWordWrap(true);
        (*warning)->setStyleSheet(QStringLiteral("color: %1;").arg(colors::severity(Severity::Warning).name()));
        (*warning)->setVisible(false);
        column->addWidget(*warning);
        m_warnings.insert(key, *warning);
    }
    editor->setObjectName(key);
    m_editors.insert(key, editor);
    m_form->addRow(label, cell);
    return cell;
}

void FormPage::reportParse(const QString &key, const QString &text, const QString &reason)
{
    const qsizetype dot = key.lastIndexOf(QLatin1Char('.'));
    m_errors.report(key, QStringLiteral("%1 = \"%2\": %3").arg(key.mid(dot + 1), text, reason));
}

void FormPage::addNumber(const QString &key, const QString &label, const QString &unit, Getter<double> get, Setter<double> set)
{
    auto *edit = new QLineEdit(this);
    addRow(key, label, edit, unit);
    connect(edit, &QLineEdit::textEdited, this, &FormPage::edited);
    m_fields.push_back({key, [edit, get](const config::AppConfig &c) { edit->setText(numberText(get(c))); },
                        [this, key, edit, set](config::AppConfig &c) {
                            bool ok = false;
                            const QString text = edit->text().trimmed();
                            const double v = QLocale::c().toDouble(text, &ok);
                            if (!ok || !std::isfinite(v))
                                reportParse(key, text, tr("not a finite number"));
                            else
                                set(c, v);
                        }});
}

void FormPage::addInteger(const QString &key, const QString &label, const QString &unit, Getter<int> get, Setter<int> set)
{
    auto *edit = new QLineEdit(this);
    addRow(key, label, edit, unit);
    connect(edit, &QLineEdit::textEdited, this, &FormPage::edited);
    m_fields.push_back({key, [edit, get](const config::AppConfig &c) { edit->setText(QString::number(get(c))); },
                        [this, key, edit, set](config::AppConfig &c) {
                            bool ok = false;
                            const QString text = edit->text().trimmed();
                            const int v = QLocale::c().toInt(text, &ok);
                            if (!ok)
                                reportParse(key, text, tr("not a whole number"));
                            else
                                set(c, v);
                        }});
}

void FormPage::addText(const QString &key, const QString &label, Getter<QString> get, Setter<QString> set)
{
    auto *edit = new QLineEdit(this);
    addRow(key, label, edit, {});
    connect(edit, &QLineEdit::textEdited, this, &FormPage::edited);
    m_fields.push_back({key, [edit, get](const config::AppConfig &c) { edit->setText(get(c)); },
                        [edit, set](config::AppConfig &c) { set(c, edit->text()); }});
}

void FormPage::addChoice(const QString &key, const QString &label, const QList<QPair<QString, QString>> &items,
                         Getter<QString> get, Setter<QString> set)
{
    auto *combo = new QComboBox(this);
    for (const auto &[text, value] : items)
        combo->addItem(text, value);
    addRow(key, label, combo, {});
    connect(combo, &QComboBox::activated, this, &FormPage::edited);
    m_fields.push_back({key,
                        [combo, get](const config::AppConfig &c) {
                            const int i = combo->findData(get(c));
                            combo->setCurrentIndex(i);
                        },
                        [combo, set](config::AppConfig &c) { set(c, combo->currentData().toString()); }});
}

void FormPage::addSuggested(const QString &key, const QString &label, const QStringList &suggestions, Getter<QString> get,
                            TextSetter set, Advisory advisory)
{
    auto *combo = new QComboBox(this);
    combo->setEditable(true);
    combo->setInsertPolicy(QComboBox::NoInsert);
    combo->addItems(suggestions);
    QLabel *warning = nullptr;
    addRow(key, label, combo, {}, advisory ? &warning : nullptr);
    connect(combo, &QComboBox::editTextChanged, this, &FormPage::edited);
    m_fields.push_back({key, [combo, get](const config::AppConfig &c) { combo->setEditText(get(c)); },
                        [this, key, combo, set, advisory, warning](config::AppConfig &c) {
                            const QString text = combo->currentText().trimmed();
                            if (const QString why = set(c, text); !why.isEmpty())
                                reportParse(key, text, why);
                            if (warning) {
                                const QString why = text.isEmpty() ? QString() : advisory(text);
                                warning->setText(why);
                                warning->setVisible(!why.isEmpty());
                            }
                        }});
}

void FormPage::setSuggestions(const QString &key, const QStringList &suggestions)
{
    auto *combo = qobject_cast<QComboBox *>(m_editors.value(key));
    if (!combo || !combo->isEditable())
        return;
    const QSignalBlocker block(combo);
    const QString typed = combo->currentText();
    combo->clear();
    combo->addItems(suggestions);
    combo->setEditText(typed);
}

void FormPage::load(const config::AppConfig &config)
{
    for (const Field &f : m_fields) {
        const QSignalBlocker block(m_editors.value(f.key));
        f.load(config);
    }
}

void FormPage::apply(config::AppConfig &config)
{
    for (const Field &f : m_fields)
        f.apply(config);
}

QString FormPage::advisory(const QString &key) const
{
    const QLabel *w = m_warnings.value(key);
    return w && !w->isHidden() ? w->text() : QString();
}

} // namespace deltapick::ui
