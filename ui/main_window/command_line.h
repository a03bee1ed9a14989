#pragma once
/// DeltaPick's command line: --help, --version, --config <file>, --page cell|manual|plots|alarms|explorer, --screenshot
/// <file.png>, --language system|en|fa; the headless production options are declared by core/headless (headless_run.h).
/// Lives in the library (not in app/) so its parsing is tested without starting the executable.

#include <QCoreApplication>
#include <QString>
#include <QStringList>

class QCommandLineParser;

namespace deltapick::ui {

class CommandLine
{
    Q_DECLARE_TR_FUNCTIONS(CommandLine)

public:
    QString configPath;     ///< the configuration file to read
    bool configGiven = false; ///< true when --config was given (a missing file is then an error)
    QString screenshotPath; ///< non-empty: render the main window to this PNG and exit
    QString page = QStringLiteral("cell"); ///< the page the window opens on: cell, manual, plots, alarms, explorer
    QString language;       ///< --language: "system", "en" or "fa"; empty = the stored setting
    QString error;          ///< a bad option value, naming the option and the value; empty when fine

    /// Declares the options (and the standard --help / --version) on a parser.
    static void setUp(QCommandLineParser &parser);
    /// Reads the options of a parser that has parsed the arguments. `defaultConfig` is used when
    /// --config is absent (normally config::defaultConfigPath()).
    [[nodiscard]] static CommandLine from(const QCommandLineParser &parser, const QString &defaultConfig);
    /// True unless the arguments ask for --help, --version or --headless (which need no display).
    [[nodiscard]] static bool needsGui(const QStringList &arguments);
};

} // namespace deltapick::ui
