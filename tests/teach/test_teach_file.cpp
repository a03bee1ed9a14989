// The teach file: a document survives save and load unchanged; every kind of broken file is refused
// with a message naming the field and its value; saving where it cannot write reports why and leaves
// the old file as it was.
#include "core/teach/reach_check.h"
#include "core/teach/teach_file.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

#include <csignal>
#include <limits>

#include <sys/resource.h>

using namespace deltapick;
using namespace deltapick::teach;

namespace {

TeachDocument sample()
{
    TeachDocument d;
    d.points.push_back({QStringLiteral("A"), {0.05, -0.02, -0.70, 0.3}, QStringLiteral("above the belt")});
    d.points.push_back({QStringLiteral("B"), {-0.061234567890123, 0.1, -0.75, -0.25}, QString()});
    TeachProgram p;
    p.name = QStringLiteral("P1");
    p.steps = {ProgramStep::move(QStringLiteral("A"), 0.5), ProgramStep::vacuum(true), ProgramStep::wait(0.2),
               ProgramStep::vacuum(false), ProgramStep::conveyor(0.12), ProgramStep::move(QStringLiteral("B"), 1.0)};
    d.programs.push_back(p);
    d.programs.push_back({QStringLiteral("empty"), {}});
    return d;
}

QJsonObject sampleJson() { return QJsonDocument::fromJson(teachToJson(sample())).object(); }

QByteArray bytes(const QJsonObject &o) { return QJsonDocument(o).toJson(); }

/// Replaces top[array][index][key] (or removes it when value is undefined).
QJsonObject edited(QJsonObject top, const QString &array, int index, const QString &key, const QJsonValue &value)
{
    QJsonArray a = top.value(array).toArray();
    QJsonObject o = a.at(index).toObject();
    if (value.isUndefined())
        o.remove(key);
    else
        o.insert(key, value);
    a.replace(index, o);
    top.insert(array, a);
    return top;
}

QJsonObject editedStep(QJsonObject top, int step, const QString &key, const QJsonValue &value)
{
    QJsonArray programs = top.value(QStringLiteral("programs")).toArray();
    QJsonObject p = programs.at(0).toObject();
    QJsonArray steps = p.value(QStringLiteral("steps")).toArray();
    QJsonObject s = steps.at(step).toObject();
    s.insert(key, value);
    steps.replace(step, s);
    p.insert(QStringLiteral("steps"), steps);
    programs.replace(0, p);
    top.insert(QStringLiteral("programs"), programs);
    return top;
}

} // namespace

class TestTeachFile : public QObject
{
    Q_OBJECT

private slots:
    void roundTrip_keepsEveryField()
    {
        const TeachDocument d = sample();
        const TeachLoadResult r = teachFromJson(teachToJson(d));
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QVERIFY(r.errors.isEmpty());
        QVERIFY(r.document == d);
        QCOMPARE(r.document.points[1].pose.x, -0.061234567890123);

        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("sub/cell.teach.json"));
        QCOMPARE(saveTeachFile(path, d), QString());
        const TeachLoadResult f = loadTeachFile(path);
        QVERIFY2(f.ok, qPrintable(f.errors.join(QLatin1Char('\n'))));
        QVERIFY(f.document == d);
        QCOMPARE(f.document.program(QStringLiteral("P1"))->steps.size(), std::size_t(6));
        QVERIFY(f.document.program(QStringLiteral("nope")) == nullptr);
    }

    void brokenFile_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        const QJsonObject top = sampleJson();
        QTest::newRow("not json") << QByteArray("{\"format\": \"deltapick-teach\", ") << QStringLiteral("not valid JSON at byte");
        QTest::newRow("array top") << QByteArray("[1, 2]") << QStringLiteral("the top level must be a JSON object");
        QTest::newRow("binary garbage") << QByteArray("\x00\xff\xfe{{", 5) << QStringLiteral("not valid JSON");
        QJsonObject t = top;
        t.insert(QStringLiteral("format"), QStringLiteral("deltapick-config"));
        QTest::newRow("format") << bytes(t) << QStringLiteral("teach.format = \"deltapick-config\": not a teach file");
        t = top;
        t.insert(QStringLiteral("version"), 2);
        QTest::newRow("newer version") << bytes(t) << QStringLiteral("teach.version = 2: written by a newer DeltaPick");
        t = top;
        t.remove(QStringLiteral("version"));
        QTest::newRow("no version") << bytes(t) << QStringLiteral("teach.version: missing");
        QTest::newRow("empty name") << bytes(edited(top, QStringLiteral("points"), 1, QStringLiteral("name"), QString()))
                                    << QStringLiteral("points[1].name = \"\": must not be empty");
        QTest::newRow("duplicate point")
            << bytes(edited(top, QStringLiteral("points"), 1, QStringLiteral("name"), QStringLiteral("A")))
            << QStringLiteral("points[1].name = \"A\": duplicate name");
        QTest::newRow("duplicate program")
            << bytes(edited(top, QStringLiteral("programs"), 1, QStringLiteral("name"), QStringLiteral("P1")))
            << QStringLiteral("programs[1].name = \"P1\": duplicate name");
        QTest::newRow("x not a number") << bytes(edited(top, QStringLiteral("points"), 0, QStringLiteral("x"), QStringLiteral("NaN")))
                                        << QStringLiteral("points[0].x = \"NaN\": must be a number");
        QTest::newRow("x missing") << bytes(edited(top, QStringLiteral("points"), 0, QStringLiteral("z"), QJsonValue(QJsonValue::Undefined)))
                                   << QStringLiteral("points[0].z: missing");
        // JSON has no NaN or infinity: such a number makes the file unreadable, never a NaN pose.
        QTest::newRow("x infinite") << QString::fromUtf8(bytes(top)).replace(QStringLiteral("0.05,"), QStringLiteral("1e999,")).toUtf8()
                                    << QStringLiteral("not valid JSON at byte");
        QTest::newRow("x NaN") << QString::fromUtf8(bytes(top)).replace(QStringLiteral("0.05,"), QStringLiteral("NaN,")).toUtf8()
                               << QStringLiteral("not valid JSON at byte");
        QTest::newRow("unknown point") << bytes(editedStep(top, 5, QStringLiteral("point"), QStringLiteral("Z")))
                                       << QStringLiteral("programs[0].steps[5].point = \"Z\": no such point");
        QTest::newRow("speed 0") << bytes(editedStep(top, 0, QStringLiteral("speed"), 0.0))
                                 << QStringLiteral("programs[0].steps[0].speed = 0: must lie in (0, 1]");
        QTest::newRow("speed 1.5") << bytes(editedStep(top, 0, QStringLiteral("speed"), 1.5))
                                   << QStringLiteral("programs[0].steps[0].speed = 1.5: must lie in (0, 1]");
        QTest::newRow("negative wait") << bytes(editedStep(top, 2, QStringLiteral("seconds"), -0.5))
                                       << QStringLiteral("programs[0].steps[2].seconds = -0.5: must be a finite number ≥ 0");
        QTest::newRow("negative conveyor") << bytes(editedStep(top, 4, QStringLiteral("conveyorSpeed"), -0.1))
                                           << QStringLiteral("programs[0].steps[4].conveyorSpeed = -0.1: must be a finite number ≥ 0 m/s");
        QTest::newRow("unknown kind") << bytes(editedStep(top, 1, QStringLiteral("kind"), QStringLiteral("jump")))
                                      << QStringLiteral("programs[0].steps[1].kind = \"jump\": unknown kind");
        QTest::newRow("vacuum not bool") << bytes(editedStep(top, 1, QStringLiteral("on"), 1))
                                         << QStringLiteral("programs[0].steps[1].on = 1: must be true or false");
        t = top;
        t.insert(QStringLiteral("points"), QStringLiteral("many"));
        QTest::newRow("points not array") << bytes(t) << QStringLiteral("teach.points = \"many\": must be an array");
        t = top;
        t.insert(QStringLiteral("points"), QJsonArray{7});
        QTest::newRow("point not object") << bytes(t) << QStringLiteral("points[0] = 7: must be an object");
    }

    void brokenFile()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        const TeachLoadResult r = teachFromJson(json);
        QVERIFY(!r.ok);
        QVERIFY(r.document.points.empty() && r.document.programs.empty());
        const QString all = r.errors.join(QLatin1Char('\n'));
        QVERIFY2(all.contains(expected), qPrintable(all));
    }

    void unknownKey_isAWarningOnly()
    {
        const QJsonObject top = edited(sampleJson(), QStringLiteral("points"), 0, QStringLiteral("colour"), QStringLiteral("red"));
        const TeachLoadResult r = teachFromJson(bytes(top));
        QVERIFY(r.ok);
        QCOMPARE(r.errors, QStringList{QStringLiteral("points[0].colour: unknown key, ignored")});
    }

    void missingOrHugeFile_reportsIt()
    {
        QTemporaryDir dir;
        const TeachLoadResult missing = loadTeachFile(dir.filePath(QStringLiteral("none.json")));
        QVERIFY(!missing.ok);
        QVERIFY2(missing.errors.value(0).contains(QLatin1String("cannot read")), qPrintable(missing.errors.value(0)));
        QFile big(dir.filePath(QStringLiteral("big.json")));
        QVERIFY(big.open(QIODevice::WriteOnly));
        QVERIFY(big.resize(5 * 1024 * 1024));
        big.close();
        const TeachLoadResult huge = loadTeachFile(big.fileName());
        QVERIFY(!huge.ok);
        QVERIFY2(huge.errors.value(0).contains(QLatin1String("at most")), qPrintable(huge.errors.value(0)));
    }

    void saveToUnwritablePath_keepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("cell.json"));
        QCOMPARE(saveTeachFile(path, sample()), QString());
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray before = f.readAll();
        f.close();

        // A full disk (a file-size limit, so it works as root too): the write fails part-way, the
        // truncated temporary file is discarded and the old file stays.
        TeachDocument bigger = sample();
        for (int i = 0; i < 50; ++i)
            bigger.points.push_back({QStringLiteral("extra%1").arg(i), {0.0, 0.0, -0.7, 0.0}, QStringLiteral("padding")});
        rlimit oldLimit{};
        QCOMPARE(getrlimit(RLIMIT_FSIZE, &oldLimit), 0);
        std::signal(SIGXFSZ, +[](int) {});
        rlimit small = oldLimit;
        small.rlim_cur = rlim_t(before.size() / 2);
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &small), 0);
        const QString fullWhy = saveTeachFile(path, bigger);
        QCOMPARE(setrlimit(RLIMIT_FSIZE, &oldLimit), 0);
        QVERIFY2(fullWhy.contains(QLatin1String("cannot write")), qPrintable(fullWhy));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("cell.json")});

        // A path that is a directory, and an invalid document: nothing written.
        QVERIFY(!saveTeachFile(dir.path(), sample()).isEmpty());
        TeachDocument invalid = sample();
        invalid.points[1].pose.z = std::numeric_limits<double>::quiet_NaN();
        const QString invalidWhy = saveTeachFile(path, invalid);
        QVERIFY2(invalidWhy.contains(QLatin1String("points[1].z = nan: must be a finite number")), qPrintable(invalidWhy));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
        f.close();

        // The folder is read-only: QSaveFile cannot create its temporary file.
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::ExeOwner));
        TeachDocument changed = sample();
        changed.points[0].name = QStringLiteral("renamed");
        changed.programs[0].steps[0].point = QStringLiteral("renamed");
        const QString why = saveTeachFile(path, changed);
        QVERIFY(QFile::setPermissions(dir.path(), QFileDevice::ReadOwner | QFileDevice::WriteOwner | QFileDevice::ExeOwner));
        if (why.isEmpty()) { // root ignores the folder's permissions: nothing to check here
            qInfo("read-only folder not checked: this user (root) may write there anyway");
            return;
        }
        QVERIFY2(why.contains(QLatin1String("cannot write")) && why.contains(path), qPrintable(why));
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll(), before);
    }

    void checkReach_acceptsTheHomeArea_refusesFarAndNaN()
    {
        const kinematics::DeltaKinematics kin;
        const kinematics::WorkspaceEnvelope env = kinematics::WorkspaceEnvelope::compute(kin);
        const kinematics::Pose home = kin.homePose();
        TeachPoint p{QStringLiteral("home"), home, {}};
        const ReachCheck ok = checkReach(p, kin, env);
        QVERIFY2(ok.ok, qPrintable(ok.reason));
        QVERIFY(ok.reason.isEmpty());
        p.pose.x = 2.0;
        const ReachCheck far = checkReach(p, kin, env);
        QVERIFY(!far.ok);
        QVERIFY2(far.reason.contains(QLatin1String("outside the workspace")), qPrintable(far.reason));
        // Without an envelope the kinematics still refuses it.
        const ReachCheck farIk = checkReach(p, kin, kinematics::WorkspaceEnvelope{});
        QVERIFY(!farIk.ok);
        QVERIFY(!farIk.reason.isEmpty());
        p.pose.x = std::numeric_limits<double>::quiet_NaN();
        QCOMPARE(checkReach(p, kin, env).reason, QStringLiteral("the pose is not a number"));
    }
};

QTEST_GUILESS_MAIN(TestTeachFile)
#include "test_teach_file.moc"
