/// MainWindow and the start-up path: renders to a PNG, reports an invalid configuration in the status
/// bar and falls back to the defaults (without a modal dialog in test mode), uses a valid one, parses
/// the command line, remembers its geometry, and shares one kinematics instance with the view.

#include "core/config/app_config.h"
#include "ui/cell_view/cell_control_bar.h"
#include "ui/cell_view/cell_page.h"
#include "ui/explorer/explorer_panel.h"
#include "ui/main_window/command_line.h"
#include "ui/main_window/main_window.h"
#include "ui/main_window/startup_config.h"
#include "ui/robot_model/robot_model.h"
#include "ui/robot_view/robot_view.h"
#include "ui/version.h"
#include "gui_test_util.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QComboBox>
#include <QFile>
#include <QIcon>
#include <QLabel>
#include <QSettings>
#include <QStatusBar>
#include <QTabWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;

namespace {

/// The window without the virtual cell: these tests are about the window, not the rig.
MainWindow::Options noCell()
{
    MainWindow::Options o;
    o.openCell = false;
    return o;
}

QString writeFile(const QTemporaryDir &dir, const QString &name, const QByteArray &content)
{
    const QString path = dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly) || f.write(content) != content.size())
        return {};
    return path;
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        test::redirectSettings(m_dir.path());
    }

    void window_rendersToNonEmptyPng()
    {
        MainWindow w(StartupConfig{}, noCell());
        const QString path = m_dir.filePath(QStringLiteral("window.png"));
        const QString error = w.saveScreenshot(path, QSize(1200, 760));
        QVERIFY2(error.isEmpty(), qPrintable(error));
        const QImage image(path);
        QVERIFY(!image.isNull());
        QCOMPARE(image.size(), QSize(1200, 760) * w.devicePixelRatio());
        QVERIFY2(test::distinctColours(image) > 50, "the screenshot is (nearly) a single colour");
        QVERIFY(QFileInfo(path).size() > 20000);
    }

    void invalidConfig_showsErrorInStatusBarAndUsesDefaults()
    {
        const QString path = writeFile(m_dir, QStringLiteral("bad.json"),
                                       R"({"version": 1, "geometry": {"forearm": -1}})");
        QVERIFY(!path.isEmpty());
        const StartupConfig startup = StartupConfig::load(path, true);
        QVERIFY(startup.refused);
        MainWindow w(startup, noCell());
        // Test mode: the critical dialog must never open. Should one open anyway, close it and fail
        // instead of hanging the test.
        bool dialogOpened = false;
        QTimer watchdog;
        connect(&watchdog, &QTimer::timeout, this, [&dialogOpened] {
            if (QWidget *modal = QApplication::activeModalWidget()) {
                dialogOpened = true;
                modal->close();
            }
        });
        watchdog.start(20);
        w.show();
        QTest::qWait(200);
        QVERIFY2(!dialogOpened, "a modal dialog opened in test mode");
        QCOMPARE(QApplication::activeModalWidget(), nullptr);

        const QString message = w.configStatusText();
        QVERIFY(w.statusBar()->isAncestorOf(w.findChild<QLabel *>(QStringLiteral("configProblemLabel"))));
        QVERIFY2(message.startsWith(QStringLiteral("Configuration ignored: ")), qPrintable(message));
        QVERIFY2(message.contains(QStringLiteral("geometry.forearm = -1")), qPrintable(message));
        QVERIFY2(message.endsWith(QStringLiteral("using defaults")), qPrintable(message));
        // A status tip (menu hover) passes over it and leaves it in place.
        w.statusBar()->showMessage(QStringLiteral("a status tip"));
        w.statusBar()->clearMessage();
        QCOMPARE(w.configStatusText(), message);
        const kinematics::DeltaGeometry defaults;
        QCOMPARE(w.robotModel()->kinematics()->geometry().forearm, defaults.forearm);
        QCOMPARE(w.robotModel()->kinematics()->geometry().upperArm, defaults.upperArm);
        auto *source = w.findChild<QLabel *>(QStringLiteral("configSourceLabel"));
        QVERIFY(source && source->text().contains(QStringLiteral("defaults")));
    }

    void notJson_isRefusedWithTheParserMessage()
    {
        const QString path = writeFile(m_dir, QStringLiteral("broken.json"), "{ this is not json");
        const StartupConfig startup = StartupConfig::load(path, false);
        QVERIFY(startup.refused);
        MainWindow w(startup, noCell());
        QVERIFY(w.configStatusText().contains(QStringLiteral("not valid JSON")));
    }

    void validConfig_isUsed()
    {
        config::AppConfig c = config::defaultConfig();
        c.geometry.forearm = 0.75;
        c.geometry.platform = kinematics::PlatformKind::ThreeArmsRotary;
        c.geometry.armAzimuth = kinematics::DeltaGeometry::defaultFor(c.geometry.platform).armAzimuth;
        const QString path = m_dir.filePath(QStringLiteral("good.json"));
        QCOMPARE(config::saveConfigFile(path, c), QString());
        const StartupConfig startup = StartupConfig::load(path, true);
        QVERIFY2(!startup.refused, qPrintable(startup.errors.join(QLatin1Char('\n'))));
        MainWindow w(startup, noCell());
        QCOMPARE(w.robotModel()->kinematics()->geometry().forearm, 0.75);
        QCOMPARE(w.robotModel()->platform(), kinematics::PlatformKind::ThreeArmsRotary);
        QCOMPARE(w.explorer()->platformCombo()->currentData().toInt(),
                 static_cast<int>(kinematics::PlatformKind::ThreeArmsRotary));
        QVERIFY(w.configStatusText().isEmpty());
        QVERIFY(w.findChild<QLabel *>(QStringLiteral("configSourceLabel"))->text().contains(QStringLiteral("good.json")));
    }

    void missingDefaultFile_isAFirstRun_missingExplicitFile_isAnError()
    {
        // A first run: the defaults, silently, and a valid file written with them to edit.
        const QString first = m_dir.filePath(QStringLiteral("first-run/deltapick.json"));
        const StartupConfig silent = StartupConfig::load(first, false);
        QVERIFY(!silent.refused);
        QVERIFY(silent.created);
        QVERIFY(silent.errors.isEmpty());
        QVERIFY(silent.summary().isEmpty());
        QVERIFY(silent.sourceText().contains(QStringLiteral("first run")));
        const config::ConfigLoadResult written = config::loadConfigFile(first);
        QVERIFY2(written.ok && written.errors.isEmpty(), qPrintable(written.errors.join(QLatin1Char('\n'))));
        QCOMPARE(written.config.devices, config::DeviceMode::Virtual);
        QVERIFY(!StartupConfig::load(first, false).created); // the second run reads it

        const QString missing = m_dir.filePath(QStringLiteral("nothing-here.json"));
        const StartupConfig loud = StartupConfig::load(missing, true);
        QVERIFY(loud.refused);
        QCOMPARE(loud.errors.size(), 1);
        QVERIFY(loud.errors.first().contains(missing));
        MainWindow w(loud, noCell());
        QVERIFY(w.configStatusText().contains(QStringLiteral("does not exist")));
    }

    void commandLine_readsConfigAndScreenshot()
    {
        QCommandLineParser parser;
        CommandLine::setUp(parser);
        QVERIFY(parser.parse({QStringLiteral("deltapick"), QStringLiteral("--config"), QStringLiteral("a.json"),
                              QStringLiteral("--screenshot"), QStringLiteral("b.png")}));
        const CommandLine c = CommandLine::from(parser, QStringLiteral("/default.json"));
        QCOMPARE(c.configPath, QStringLiteral("a.json"));
        QVERIFY(c.configGiven);
        QCOMPARE(c.screenshotPath, QStringLiteral("b.png"));

        QCommandLineParser plain;
        CommandLine::setUp(plain);
        QVERIFY(plain.parse({QStringLiteral("deltapick")}));
        const CommandLine d = CommandLine::from(plain, QStringLiteral("/default.json"));
        QCOMPARE(d.configPath, QStringLiteral("/default.json"));
        QVERIFY(!d.configGiven);
        QVERIFY(d.screenshotPath.isEmpty());
        QCOMPARE(d.page, QStringLiteral("cell")); // the window opens on the live cell
        QVERIFY(d.error.isEmpty());

        QCommandLineParser paged;
        CommandLine::setUp(paged);
        QVERIFY(paged.parse({QStringLiteral("deltapick"), QStringLiteral("--page"), QStringLiteral("explorer")}));
        QCOMPARE(CommandLine::from(paged, {}).page, QStringLiteral("explorer"));
        QCommandLineParser wrongPage;
        CommandLine::setUp(wrongPage);
        QVERIFY(wrongPage.parse({QStringLiteral("deltapick"), QStringLiteral("--page"), QStringLiteral("robots")}));
        QCOMPARE(CommandLine::from(wrongPage, {}).error, QStringLiteral("--page robots: expected cell, manual, plots, alarms or explorer"));
        QCommandLineParser language;
        CommandLine::setUp(language);
        QVERIFY(language.parse({QStringLiteral("deltapick"), QStringLiteral("--language"), QStringLiteral("fa")}));
        QCOMPARE(CommandLine::from(language, {}).language, QStringLiteral("fa"));
        QCommandLineParser badLanguage;
        CommandLine::setUp(badLanguage);
        QVERIFY(badLanguage.parse({QStringLiteral("deltapick"), QStringLiteral("--language"), QStringLiteral("de")}));
        QCOMPARE(CommandLine::from(badLanguage, {}).error, QStringLiteral("--language de: expected system, en or fa"));

        QCommandLineParser bad;
        CommandLine::setUp(bad);
        QVERIFY(!bad.parse({QStringLiteral("deltapick"), QStringLiteral("--config")}));

        QVERIFY(!CommandLine::needsGui({QStringLiteral("deltapick"), QStringLiteral("--help")}));
        QVERIFY(!CommandLine::needsGui({QStringLiteral("deltapick"), QStringLiteral("--version")}));
        QVERIFY(CommandLine::needsGui({QStringLiteral("deltapick"), QStringLiteral("--screenshot"), QStringLiteral("x.png")}));
        QVERIFY(!CommandLine::needsGui({QStringLiteral("deltapick"), QStringLiteral("--headless"), QStringLiteral("--parts"), QStringLiteral("3")}));
        QVERIFY(CommandLine::needsGui({QStringLiteral("deltapick"), QStringLiteral("--"), QStringLiteral("--help")}));
    }

    void about_namesTheVersion_andIconIsBuiltIn()
    {
        MainWindow w(StartupConfig{}, noCell());
        QVERIFY(w.aboutText().contains(QString::fromLatin1(kVersion)));
        QVERIFY(QString::fromLatin1(kVersion).count(QLatin1Char('.')) == 2);
        QVERIFY(QFile::exists(QStringLiteral(":/icons/deltapick.svg")));
        QVERIFY(!w.windowIcon().isNull());
        QVERIFY(!w.windowIcon().pixmap(32, 32).isNull());
    }

    void pages_cellFirst_explorerLast_titleFollows()
    {
        MainWindow w(StartupConfig{}, noCell());
        QCOMPARE(w.currentPage(), MainWindow::Page::Cell);
        QCOMPARE(w.windowTitle(), QStringLiteral("Cell"));
        auto *tabs = w.findChild<QTabWidget *>(QStringLiteral("pages"));
        QVERIFY(tabs);
        QCOMPARE(tabs->count(), 5);
        QCOMPARE(tabs->widget(0), static_cast<QWidget *>(w.cellPage()));
        QVERIFY(tabs->widget(4)->isAncestorOf(w.robotView()));
        QVERIFY(tabs->widget(4)->isAncestorOf(w.explorer()));
        for (const auto &[name, page] : {std::pair{"manual", MainWindow::Page::Manual}, std::pair{"plots", MainWindow::Page::Plots},
                                         std::pair{"alarms", MainWindow::Page::Alarms}, std::pair{"explorer", MainWindow::Page::Explorer}}) {
            QCOMPARE(MainWindow::pageFromName(QLatin1String(name)), std::optional(page));
            w.showPage(page);
            QCOMPARE(w.currentPage(), page);
        }
        QVERIFY(!MainWindow::pageFromName(QStringLiteral("nowhere")));
        // Without a cell the manual page says why nothing can be jogged.
        w.showPage(MainWindow::Page::Manual);
        QCOMPARE(w.windowTitle(), QStringLiteral("Manual"));
        w.showPage(MainWindow::Page::Explorer);
        QCOMPARE(w.currentPage(), MainWindow::Page::Explorer);
        QCOMPARE(w.windowTitle(), QStringLiteral("Kinematics explorer"));
        // The control bar is not on a page: it stays whichever page is shown.
        QVERIFY(!tabs->isAncestorOf(w.controlBar()));
        QVERIFY(w.aboutText().contains(QStringLiteral("Cell page")));
    }

    void view_sharesTheModelsKinematics()
    {
        MainWindow w(StartupConfig{}, noCell());
        QCOMPARE(w.robotView()->kinematics().get(), w.robotModel()->kinematics().get());
        const int index = w.explorer()->platformCombo()->findData(static_cast<int>(kinematics::PlatformKind::PaperRigid));
        w.explorer()->platformCombo()->setCurrentIndex(index);
        QCOMPARE(w.robotView()->kinematics().get(), w.robotModel()->kinematics().get());
        QCOMPARE(w.robotView()->scene().platform, kinematics::PlatformKind::PaperRigid);
        QVERIFY(w.robotView()->state() != RobotViewState::Empty);
    }

    void windowGeometry_isRemembered()
    {
        {
            MainWindow w(StartupConfig{}, noCell());
            w.show();
            w.resize(1111, 777);
            QCoreApplication::processEvents();
            w.close();
        }
        QVERIFY(QSettings().contains(QStringLiteral("mainWindow/geometry")));
        MainWindow again(StartupConfig{}, noCell());
        QCOMPARE(again.size(), QSize(1111, 777));
    }
};

QTEST_MAIN(TestMainWindow)
#include "test_main_window.moc"
