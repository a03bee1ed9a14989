// The configuration file: defaults round-trip; a broken file is reported field by field and the
// documented defaults are used instead; saving is atomic and never leaves a half-written file.
#include "core/config/app_config.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick::config;

class TestAppConfig : public QObject
{
    Q_OBJECT

private:
    static QByteArray withField(const char *section, const char *key, const QJsonValue &value)
    {
        QJsonObject top = QJsonDocument::fromJson(configToJson(defaultConfig())).object();
        QJsonObject s = top.value(QLatin1String(section)).toObject();
        s.insert(QLatin1String(key), value);
        top.insert(QLatin1String(section), s);
        return QJsonDocument(top).toJson();
    }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void defaults_roundTripThroughJson()
    {
        const AppConfig d = defaultConfig();
        const ConfigLoadResult r = configFromJson(configToJson(d));
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QVERIFY(r.errors.isEmpty());
        QCOMPARE(r.config.geometry.forearm, d.geometry.forearm);
        QCOMPARE(r.config.geometry.armAzimuth, d.geometry.armAzimuth);
        QCOMPARE(r.config.geometry.platform, d.geometry.platform);
        QCOMPARE(r.config.driveTrain.gearRatio, 50.0);
    }

    void changedValues_areRead()
    {
        const ConfigLoadResult r = configFromJson(withField("geometry", "forearm", 0.65));
        QVERIFY(r.ok);
        QCOMPARE(r.config.geometry.forearm, 0.65);
        // Without explicit azimuths a platform takes its own defaults (0/120/240° for three arms).
        QJsonObject top = QJsonDocument::fromJson(withField("geometry", "platform", QStringLiteral("three-arms-rotary"))).object();
        QJsonObject g = top.value(QLatin1String("geometry")).toObject();
        g.remove(QLatin1String("armAzimuth"));
        top.insert(QLatin1String("geometry"), g);
        const ConfigLoadResult p = configFromJson(QJsonDocument(top).toJson());
        QVERIFY(p.ok);
        QCOMPARE(p.config.geometry.platform, deltapick::kinematics::PlatformKind::ThreeArmsRotary);
        QVERIFY(std::abs(p.config.geometry.armAzimuth[1] - 2 * M_PI / 3) < 1e-12); // that platform's default azimuths
    }

    void badField_namesFieldAndValue_andFallsBackToDefaults_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("negative forearm") << withField("geometry", "forearm", -0.7) << QStringLiteral("geometry.forearm = -0.7");
        QTest::newRow("string length") << withField("geometry", "upperArm", QStringLiteral("long"))
                                       << QStringLiteral("geometry.upperArm = \"long\": must be a number");
        QTest::newRow("forearm too short") << withField("geometry", "forearm", 0.1) << QStringLiteral("geometry.forearm = 0.1");
        QTest::newRow("unknown platform") << withField("geometry", "platform", QStringLiteral("hexapod"))
                                          << QStringLiteral("geometry.platform = \"hexapod\"");
        QTest::newRow("short azimuth list") << withField("geometry", "armAzimuth", QJsonArray{0, 1})
                                            << QStringLiteral("geometry.armAzimuth = [0,1]");
        QTest::newRow("gear ratio") << withField("driveTrain", "gearRatio", 0) << QStringLiteral("driveTrain.gearRatio = 0");
        QTest::newRow("joint limits") << withField("limits", "jointMin", QJsonArray{0, 0, 2, 0})
                                      << QStringLiteral("limits.jointMax[2]");
        QTest::newRow("not json") << QByteArray("{ \"version\": 1, ") << QStringLiteral("not valid JSON");
        QTest::newRow("array on top") << QByteArray("[1, 2]") << QStringLiteral("top level must be a JSON object");
        QTest::newRow("no version") << QByteArray("{}") << QStringLiteral("config.version: missing");
        QTest::newRow("newer version") << QByteArray("{\"version\": 7}") << QStringLiteral("written by a newer DeltaPick");
        QTest::newRow("fractional version") << QByteArray("{\"version\": 1.5}") << QStringLiteral("config.version = 1.5");
    }
    void badField_namesFieldAndValue_andFallsBackToDefaults()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const ConfigLoadResult r = configFromJson(json);
        QVERIFY(!r.ok);
        QVERIFY(r.usedDefaults);
        QVERIFY2(r.errors.join(QLatin1Char('\n')).contains(expected), qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.config.geometry.forearm, defaultConfig().geometry.forearm);
        QCOMPARE(r.config.geometry.upperArm, defaultConfig().geometry.upperArm);
    }

    void unknownKey_isWarningNotError()
    {
        const ConfigLoadResult r = configFromJson(withField("geometry", "colour", QStringLiteral("blue")));
        QVERIFY(r.ok);
        QCOMPARE(r.errors.size(), 1);
        QVERIFY(r.errors.front().contains(QLatin1String("geometry.colour: unknown key")));
    }

    void missingFile_reportsPathAndUsesDefaults()
    {
        QTemporaryDir dir;
        const ConfigLoadResult r = loadConfigFile(dir.filePath(QStringLiteral("nope.json")));
        QVERIFY(!r.ok);
        QVERIFY(r.errors.front().contains(QLatin1String("nope.json")));
    }

    void save_thenLoad_givesSameConfig()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/deltapick.json"));
        AppConfig c = defaultConfig();
        c.geometry.upperArm = 0.31;
        QCOMPARE(saveConfigFile(path, c), QString());
        const ConfigLoadResult r = loadConfigFile(path);
        QVERIFY(r.ok);
        QCOMPARE(r.config.geometry.upperArm, 0.31);
    }

    void saveFailure_keepsOldFileIntact()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deltapick.json"));
        QCOMPARE(saveConfigFile(path, defaultConfig()), QString());
        const QByteArray before = [&] { QFile f(path); f.open(QIODevice::ReadOnly); return f.readAll(); }();
        // Make the folder read-only: QSaveFile cannot create its temporary file, the save fails with
        // a reason, and the existing file is untouched (root ignores permissions, so skip there).
        QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner);
        AppConfig c = defaultConfig();
        c.geometry.upperArm = 0.33;
        const QString why = saveConfigFile(path, c);
        QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
        if (why.isEmpty())
            QSKIP("running as root: directory permissions are not enforced");
        QVERIFY(why.contains(QLatin1String("deltapick.json")));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    void saveIntoUnusableFolder_failsWithReason()
    {
        QTemporaryDir dir;
        const QString blocker = dir.filePath(QStringLiteral("not-a-folder"));
        QFile f(blocker);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.close();
        const QString why = saveConfigFile(blocker + QStringLiteral("/deltapick.json"), defaultConfig());
        QVERIFY(!why.isEmpty());
        QVERIFY(why.contains(QLatin1String("not-a-folder")));
    }

    void hugeFile_isRefused()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("big.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(5 * 1024 * 1024, ' '));
        f.close();
        const ConfigLoadResult r = loadConfigFile(path);
        QVERIFY(!r.ok);
        QVERIFY(r.errors.front().contains(QLatin1String("at most")));
    }
};

QTEST_GUILESS_MAIN(TestAppConfig)
#include "test_app_config.moc"
