/// deltapick: the operator application. Parses the command line, loads the configuration and shows
/// the main window; see `deltapick --help`, docs/gui.md and docs/explorer.md.

#include "core/config/app_config.h"
#include "core/headless/hardware_run.h"
#include "core/headless/headless_run.h"
#include "ui/i18n/language.h"
#include "ui/main_window/command_line.h"
#include "ui/main_window/main_window.h"
#include "ui/main_window/startup_config.h"
#include "ui/version.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QIcon>
#include <QTextStream>

#include <cstdio>
#include <memory>

namespace {

/// --help and --version must work without a display, so they get a QCoreApplication (the pattern of
/// the QApplication documentation); everything else needs the GUI.
std::unique_ptr<QCoreApplication> createApplication(int &argc, char **argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    if (!deltapick::ui::CommandLine::needsGui(arguments))
        return std::make_unique<QCoreApplication>(argc, argv);
    // A screenshot needs no screen: render offscreen unless the caller chose a platform.
    if (arguments.contains(QStringLiteral("--screenshot")) && qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    return std::make_unique<QApplication>(argc, argv);
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication::setOrganizationName(QStringLiteral("DeltaPick"));
    QCoreApplication::setApplicationName(QStringLiteral("deltapick"));
    QCoreApplication::setApplicationVersion(QString::fromLatin1(deltapick::kVersion));
    const std::unique_ptr<QCoreApplication> app = createApplication(argc, argv);

    QCommandLineParser parser;
    deltapick::ui::CommandLine::setUp(parser);
    deltapick::headless::addHeadlessOptions(parser);
    parser.process(*app); // handles --help, --version and bad options (prints, exits)
    const auto options = deltapick::ui::CommandLine::from(parser, deltapick::config::defaultConfigPath());

    if (parser.isSet(QStringLiteral("headless"))) {
        QString error;
        const auto headless = deltapick::headless::parseHeadlessOptions(parser, &error);
        if (!error.isEmpty()) {
            std::fprintf(stderr, "deltapick: %s\n", qPrintable(error));
            return 2;
        }
        // The configuration decides the devices: the virtual rig unless it says "devices": "hardware".
        const auto loaded = deltapick::config::loadAtStartup(options.configPath, options.configGiven);
        for (const QString &e : loaded.result.errors)
            std::fprintf(stderr, "deltapick: %s: %s\n", qPrintable(options.configPath), qPrintable(e));
        if (loaded.created)
            std::fprintf(stderr, "deltapick: first run: wrote the default configuration to %s\n", qPrintable(options.configPath));
        if (!loaded.result.ok) {
            if (options.configGiven) { // asked for a file that cannot be used: never guess the devices
                std::fprintf(stderr, "deltapick: configuration refused\n");
                return 2;
            }
            std::fprintf(stderr, "deltapick: configuration ignored, running on the virtual rig\n");
        }
        QTextStream out(stdout);
        if (loaded.result.ok && loaded.result.config.devices == deltapick::config::DeviceMode::Hardware) {
            deltapick::headless::HardwareRunOptions hw;
            hw.cell.config = loaded.result.config;
            hw.cell.configPath = options.configPath;
            hw.cell.databasePath = headless.cell.databasePath;
            hw.duration = headless.duration;
            return deltapick::headless::runHardwareHeadless(hw, out);
        }
        const auto report = deltapick::headless::runHeadless(headless, out);
        return report.error.isEmpty() && report.completed ? 0 : 1;
    }

    if (!qobject_cast<QApplication *>(app.get()))
        return 0; // only --help / --version come here, and process() has answered them
    if (!options.error.isEmpty()) {
        std::fprintf(stderr, "deltapick: %s\n", qPrintable(options.error));
        return 2;
    }
    deltapick::ui::Language language;
    if (!options.language.isEmpty())
        deltapick::ui::Language::store(options.language);
    const QString languageError = language.apply(deltapick::ui::Language::resolve(deltapick::ui::Language::stored()));
    if (!languageError.isEmpty())
        std::fprintf(stderr, "deltapick: %s; the window stays English\n", qPrintable(languageError));
    QGuiApplication::setApplicationDisplayName(QStringLiteral("DeltaPick"));
    QGuiApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/deltapick.svg")));

    const auto startup = deltapick::ui::StartupConfig::load(options.configPath, options.configGiven);
    for (const QString &e : startup.errors)
        std::fprintf(stderr, "deltapick: %s%s\n", qPrintable(e), startup.refused ? "" : " (warning)");
    if (startup.refused)
        std::fprintf(stderr, "deltapick: configuration ignored, using the documented defaults\n");

    using deltapick::ui::MainWindow;
    MainWindow::Options windowOptions;
    const MainWindow::Page page = MainWindow::pageFromName(options.page).value_or(MainWindow::Page::Cell);
    if (!options.screenshotPath.isEmpty()) {
        windowOptions.startupDialogs = false;
        windowOptions.rememberGeometry = false;
        windowOptions.openCell = false; // the cell screenshot opens it itself, and waits for it
        MainWindow window(startup, windowOptions);
        window.showPage(page);
        const QString error = page == MainWindow::Page::Cell ? window.saveCellScreenshot(options.screenshotPath)
                                                             : window.saveScreenshot(options.screenshotPath);
        if (!error.isEmpty()) {
            std::fprintf(stderr, "deltapick: %s\n", qPrintable(error));
            return 1;
        }
        return 0;
    }
    MainWindow window(startup, windowOptions);
    window.showPage(page);
    window.show();
    return QCoreApplication::exec();
}
