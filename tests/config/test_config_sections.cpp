// The optional sections of format version 2: controller gains, camera and the colour-class file. A
// file without them loads with the defaults; each one round-trips; a bad field is named with its value.
#include "core/config/app_config.h"

#include <QDir>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTest>

using namespace deltapick::config;
using deltapick::control::ControlLaw;

class TestConfigSections : public QObject
{
    Q_OBJECT

private:
    static QJsonObject defaultsTop() { return QJsonDocument::fromJson(configToJson(defaultConfig())).object(); }

    static QByteArray withField(const char *section, const char *key, const QJsonValue &value)
    {
        QJsonObject top = defaultsTop();
        QJsonObject s = top.value(QLatin1String(section)).toObject();
        s.insert(QLatin1String(key), value);
        top.insert(QLatin1String(section), s);
        return QJsonDocument(top).toJson();
    }

private slots:
    void fileWithoutSections_takesDefaults()
    {
        QJsonObject top = defaultsTop();
        top.remove(QStringLiteral("controller"));
        top.remove(QStringLiteral("camera"));
        top.remove(QStringLiteral("vision"));
        top.remove(QStringLiteral("devices"));
        top.remove(QStringLiteral("ioBoard"));
        top.remove(QStringLiteral("cell"));
        const ConfigLoadResult r = configFromJson(QJsonDocument(top).toJson());
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QVERIFY(r.errors.isEmpty());
        QCOMPARE(r.config.gains.kp, deltapick::control::ControllerGains{}.kp);
        QCOMPARE(r.config.camera.width, 1280);
        QCOMPARE(r.config.detectorParamsFile, defaultDetectorParamsFile());
        QCOMPARE(r.config.devices, DeviceMode::Virtual); // no hardware configured: the virtual rig
        QCOMPARE(r.config.ioBoard.portName, QStringLiteral("/dev/ttyACM0"));
        QCOMPARE(r.config.cell.bins.size(), 2);
    }

    void editedSections_roundTrip()
    {
        AppConfig c = defaultConfig();
        c.gains.law = ControlLaw::PdFiltered;
        c.gains.kp = 12.5;
        c.gains.delayCycles = 2;
        c.camera.devicePath = QStringLiteral("/dev/video2");
        c.camera.width = 640;
        c.camera.height = 480;
        c.camera.fps = 60.0;
        c.detectorParamsFile = QStringLiteral("colours/cell3.json");
        const ConfigLoadResult r = configFromJson(configToJson(c));
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.config.gains.law, ControlLaw::PdFiltered);
        QCOMPARE(r.config.gains.kp, 12.5);
        QCOMPARE(r.config.gains.delayCycles, 2);
        QCOMPARE(r.config.camera.devicePath, QStringLiteral("/dev/video2"));
        QCOMPARE(r.config.camera.height, 480);
        QCOMPARE(r.config.camera.fps, 60.0);
        QCOMPARE(r.config.detectorParamsFile, QStringLiteral("colours/cell3.json"));
    }

    void hardwareSections_roundTrip()
    {
        AppConfig c = defaultConfig();
        c.devices = DeviceMode::Hardware;
        c.ioBoard.portName = QStringLiteral("/dev/serial/by-id/usb-Arduino_Uno-if00");
        c.ioBoard.baud = 57600;
        c.ioBoard.statusPeriodMs = 50;
        c.cell.beltSpeed = 0.1;
        c.cell.fullScaleBeltSpeed = 0.4;
        c.cell.vacuumSwitchFitted = false;
        c.cell.beltWidth = 0.45;
        c.cell.waitPose = {-0.1, 0.01, -0.7, 0.2};
        c.cell.bins = {{QStringLiteral("red"), {0.0, 0.3, -0.7, 0.0}}};
        c.cell.calibrationDirectory = QStringLiteral("/var/lib/deltapick/calibration");
        const ConfigLoadResult r = configFromJson(configToJson(c));
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QVERIFY2(r.errors.isEmpty(), qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.config.devices, DeviceMode::Hardware);
        QCOMPARE(r.config.ioBoard.portName, c.ioBoard.portName);
        QCOMPARE(r.config.ioBoard.baud, 57600);
        QCOMPARE(r.config.ioBoard.statusPeriodMs, 50);
        QCOMPARE(r.config.cell.beltSpeed, 0.1);
        QCOMPARE(r.config.cell.fullScaleBeltSpeed, 0.4);
        QCOMPARE(r.config.cell.vacuumSwitchFitted, false);
        QCOMPARE(r.config.cell.beltWidth, 0.45);
        QCOMPARE(r.config.cell.waitPose[3], 0.2);
        QCOMPARE(r.config.cell.bins.size(), 1);
        QCOMPARE(r.config.cell.bins[0].name, QStringLiteral("red"));
        QCOMPARE(r.config.cell.bins[0].pose[1], 0.3);
        QCOMPARE(r.config.cell.calibrationDirectory, c.cell.calibrationDirectory);
    }

    void unknownDeviceMode_isRefused()
    {
        QJsonObject top = defaultsTop();
        top.insert(QStringLiteral("devices"), QStringLiteral("real"));
        const ConfigLoadResult r = configFromJson(QJsonDocument(top).toJson());
        QVERIFY(!r.ok);
        QCOMPARE(r.config.devices, DeviceMode::Virtual); // a broken file never selects hardware
        QVERIFY2(r.errors.value(0).startsWith(QStringLiteral("config.devices = \"real\": must be \"virtual\" or \"hardware\"")),
                 qPrintable(r.errors.join(QLatin1Char('\n'))));
    }

    void badField_isNamed_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("negative kp") << withField("controller", "kp", -1.0) << QStringLiteral("controller.kp = -1: must be in");
        QTest::newRow("law") << withField("controller", "law", QStringLiteral("fuzzy"))
                             << QStringLiteral("controller.law = \"fuzzy\": must be one of");
        QTest::newRow("delay") << withField("controller", "delayCycles", 7)
                               << QStringLiteral("controller.delayCycles = 7: must be a whole number from 0 to 3");
        QTest::newRow("fps") << withField("camera", "fps", 0) << QStringLiteral("camera.fps = 0: must be in (0, 1000]");
        QTest::newRow("half resolution") << withField("camera", "height", 0)
                                         << QStringLiteral("camera.height = 0: width and height are both 0");
        QTest::newRow("index") << withField("camera", "deviceIndex", -1)
                               << QStringLiteral("camera.deviceIndex = -1: must be a whole number from 0 to 63");
        QTest::newRow("belt above full scale") << withField("cell", "beltSpeed", 0.5)
                                               << QStringLiteral("cell.beltSpeed = 0.5: must be > 0 and at most");
        QTest::newRow("NaN-like wait pose") << withField("cell", "waitPose", QJsonArray{0.0, 0.0, QStringLiteral("low"), 0.0})
                                            << QStringLiteral("cell.waitPose[2] = \"low\": must be a finite pose");
        QTest::newRow("no bins") << withField("cell", "bins", QJsonArray{}) << QStringLiteral("cell.bins = []: must list at least one bin");
        QTest::newRow("bin not an object") << withField("cell", "bins", QJsonArray{1.0})
                                           << QStringLiteral("cell.bins[0] = 1: must be an object");
        QTest::newRow("vacuum switch") << withField("cell", "vacuumSwitchFitted", QStringLiteral("yes"))
                                       << QStringLiteral("cell.vacuumSwitchFitted = \"yes\": must be true or false");
        QTest::newRow("io port") << withField("ioBoard", "portName", QString()) << QStringLiteral("ioBoard.portName = \"\": must name");
        QTest::newRow("io baud") << withField("ioBoard", "baud", 12) << QStringLiteral("ioBoard.baud = 12: must be a whole number");
        QTest::newRow("params file") << withField("vision", "detectorParams", QStringLiteral(" "))
                                     << QStringLiteral("vision.detectorParams = \" \": must name");
    }

    void badField_isNamed()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const ConfigLoadResult r = configFromJson(json);
        QVERIFY(!r.ok);
        QVERIFY2(r.errors.value(0).startsWith(expected), qPrintable(r.errors.join(QLatin1Char('\n'))));
    }

    void defaultConfigPath_isTheDocumentedOne()
    {
        // $XDG_CONFIG_HOME/deltapick/deltapick.json, as docs/install.md says; Qt's AppConfigLocation
        // made it ~/.config/DeltaPick/deltapick/deltapick.json (found by the package check).
        QCOMPARE(defaultConfigPath(), QStandardPaths::writableLocation(QStandardPaths::GenericConfigLocation)
                                          + QStringLiteral("/deltapick/deltapick.json"));
    }

    void detectorParamsPath_isRelativeToTheConfigFolder()
    {
        QCOMPARE(resolveDetectorParamsPath(QStringLiteral("/etc/deltapick/cell.json"), QStringLiteral("colours.json")),
                 QStringLiteral("/etc/deltapick/colours.json"));
        QCOMPARE(resolveDetectorParamsPath(QStringLiteral("/etc/deltapick/cell.json"), QStringLiteral("/srv/c.json")),
                 QStringLiteral("/srv/c.json"));
        QCOMPARE(resolveDetectorParamsPath(QString(), QStringLiteral("c.json")), QDir::current().filePath(QStringLiteral("c.json")));
    }
};

QTEST_GUILESS_MAIN(TestConfigSections)
#include "test_config_sections.moc"
