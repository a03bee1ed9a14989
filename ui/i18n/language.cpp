#include "ui/i18n/language.h"

#include <QGuiApplication>
#include <QLibraryInfo>
#include <QSettings>
#include <QTranslator>

namespace deltapick::ui {

namespace {
const QString kSettingKey = QStringLiteral("ui/language");
const QString kSystem = QStringLiteral("system");
} // namespace

Language::Language() = default;
Language::~Language() { clear(); }

QStringList Language::available() { return {QStringLiteral("en"), QStringLiteral("fa")}; }

QString Language::nativeName(const QString &code)
{
    if (code == QLatin1String("fa"))
        return QStringLiteral("فارسی");
    if (code == QLatin1String("en"))
        return QStringLiteral("English");
    return code;
}

QString Language::stored()
{
    const QString value = QSettings().value(kSettingKey).toString();
    return available().contains(value) ? value : kSystem;
}

bool Language::store(const QString &choice)
{
    if (choice != kSystem && !available().contains(choice))
        return false;
    QSettings().setValue(kSettingKey, choice);
    return true;
}

QString Language::resolve(const QString &choice, const QLocale &system)
{
    if (available().contains(choice))
        return choice;
    for (const QString &name : system.uiLanguages()) {
        const QString code = name.section(QLatin1Char('-'), 0, 0).toLower();
        if (available().contains(code))
            return code;
    }
    return QStringLiteral("en");
}

QString Language::apply(const QString &code)
{
    clear();
    if (!available().contains(code))
        return tr("language %1 is not shipped (available: %2)").arg(code, available().join(QStringLiteral(", ")));
    if (code == QLatin1String("en"))
        return {};
    auto own = std::make_unique<QTranslator>();
    if (!own->load(QStringLiteral(":/i18n/deltapick_%1.qm").arg(code)))
        return tr("the %1 translation is missing from this build").arg(nativeName(code));
    QCoreApplication::installTranslator(own.get());
    m_translators.push_back(std::move(own));
    // Qt's own strings (standard buttons, file dialogs): from the Qt translations package when it is
    // installed (Debian: qt6-translations-l10n); without it those few stay English.
    auto qt = std::make_unique<QTranslator>();
    if (qt->load(QLocale(code), QStringLiteral("qtbase"), QStringLiteral("_"), QLibraryInfo::path(QLibraryInfo::TranslationsPath))) {
        QCoreApplication::installTranslator(qt.get());
        m_translators.push_back(std::move(qt));
    }
    m_current = code;
    QGuiApplication::setLayoutDirection(QLocale(code).textDirection());
    return {};
}

void Language::clear()
{
    for (const auto &t : m_translators)
        QCoreApplication::removeTranslator(t.get());
    m_translators.clear();
    m_current = QStringLiteral("en");
    QGuiApplication::setLayoutDirection(Qt::LeftToRight);
}

} // namespace deltapick::ui
