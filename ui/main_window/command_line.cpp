#include "ui/main_window/command_line.h"

#include <QCommandLineParser>

namespace deltapick::ui {

namespace {
const QString kConfig = QStringLiteral("config");
const QString kScreenshot = QStringLiteral("screenshot");
const QString kPage = QStringLiteral("page");
const QString kLanguage = QStringLiteral("language");
} // namespace

void CommandLine::setUp(QCommandLineParser &parser)
{
    parser.setApplicationDescription(
        tr("DeltaPick: operator application for camera-guided 4-DOF delta picking robots."));
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addOption(QCommandLineOption(
        QStringList{QStringLiteral("c"), kConfig},
        tr("Read the robot configuration (JSON) from <file>. Default: the user's deltapick.json; when that "
           "does not exist the documented defaults are used."),
        tr("file")));
    parser.addOption(QCommandLineOption(
        kScreenshot,
        tr("Render the main window offscreen to the PNG <file> and exit (for documentation and tests). On the cell "
           "page the virtual cell is started and shown running for about ten seconds first."),
        tr("file")));
    parser.addOption(QCommandLineOption(
        kPage, tr("Open on <page>: cell (the live cell, default), manual (jog and teach), plots, alarms or explorer "
                  "(the kinematics explorer)."), tr("page"),
        QStringLiteral("cell")));
    parser.addOption(QCommandLineOption(
        kLanguage, tr("Window language: system (follow the system locale), en (English) or fa (Persian, right to left). "
                      "Remembered for the next start."), tr("language")));
}

CommandLine CommandLine::from(const QCommandLineParser &parser, const QString &defaultConfig)
{
    CommandLine c;
    c.configGiven = parser.isSet(kConfig);
    c.configPath = c.configGiven ? parser.value(kConfig) : defaultConfig;
    c.screenshotPath = parser.value(kScreenshot);
    const QString page = parser.value(kPage);
    static const QStringList pages{QStringLiteral("cell"), QStringLiteral("manual"), QStringLiteral("plots"),
                                   QStringLiteral("alarms"), QStringLiteral("explorer")};
    if (pages.contains(page))
        c.page = page;
    else
        c.error = tr("--page %1: expected cell, manual, plots, alarms or explorer").arg(page);
    if (parser.isSet(kLanguage)) {
        const QString language = parser.value(kLanguage);
        if (language == QLatin1String("system") || language == QLatin1String("en") || language == QLatin1String("fa"))
            c.language = language;
        else if (c.error.isEmpty())
            c.error = tr("--language %1: expected system, en or fa").arg(language);
    }
    return c;
}

bool CommandLine::needsGui(const QStringList &arguments)
{
    for (const QString &a : arguments.mid(1)) {
        if (a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("-?")
            || a == QLatin1String("--help-all") || a == QLatin1String("-v") || a == QLatin1String("--version")
            || a == QLatin1String("--headless"))
            return false;
        if (a == QLatin1String("--"))
            break;
    }
    return true;
}

} // namespace deltapick::ui
