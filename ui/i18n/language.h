#pragma once
/// The window's language: English (the source language) or Persian, from Qt Linguist translations
/// compiled at build time (resources/translations/*.ts → :/i18n/deltapick_<lang>.qm). The language
/// follows the system locale unless the operator chose one (setting "ui/language" or --language);
/// Persian lays the window out right to left. Applied at start-up: a change takes effect on restart.

#include <QCoreApplication>
#include <QLocale>
#include <QString>
#include <QStringList>

#include <memory>
#include <vector>

class QTranslator;

namespace deltapick::ui {

class Language
{
    Q_DECLARE_TR_FUNCTIONS(Language)

public:
    /// The languages shipped, as BCP 47 codes ("en", "fa").
    [[nodiscard]] static QStringList available();
    /// Human-readable name of a shipped language in that language ("English", "فارسی").
    [[nodiscard]] static QString nativeName(const QString &code);
    /// "system", a shipped code, or empty (= "system"): the setting's value after validation.
    [[nodiscard]] static QString stored();
    /// Remembers the operator's choice ("system" or a shipped code); false for anything else.
    static bool store(const QString &choice);
    /// The code the choice resolves to on this system ("system" → the best shipped match, else "en").
    [[nodiscard]] static QString resolve(const QString &choice, const QLocale &system = QLocale::system());

    /// Installs the translators for `code` into the application (DeltaPick's own and, when the Qt
    /// translations are installed, Qt's dialogs' too) and sets the layout direction. English needs no
    /// translator. Returns an empty string on success, else why the language could not be loaded (the
    /// window then stays English, left to right).
    QString apply(const QString &code);
    Language();
    ~Language();
    Language(const Language &) = delete;
    Language &operator=(const Language &) = delete;
    /// Removes what apply() installed.
    void clear();

    [[nodiscard]] QString current() const { return m_current; }

private:
    std::vector<std::unique_ptr<QTranslator>> m_translators;
    QString m_current = QStringLiteral("en");
};

} // namespace deltapick::ui
