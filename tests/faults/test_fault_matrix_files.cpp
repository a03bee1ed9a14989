// Fault matrix, part 3: what survives on disk and on the IO link without the whole cell.
// - A broken or invalid configuration file: defaults and a message naming the field.
// - The process killed (SIGKILL) while saving the configuration, the calibration and the teach points:
//   a child process (fault_save_writer) saves them in a loop and is killed at seeded random moments;
//   afterwards every file parses and is exactly the old or the new version.
// - The IO board unplugged (its serial link gone) while the belt runs: the board stops the belt on its
//   own, the driver notices, and after replugging the link comes back without a restart. (VirtualRig
//   does not expose the board's unplug; the board and driver are used directly, as in tests/io.)
#include "fault_matrix_table.h"
#include "io/io_sim_fixture.h"
#include "save_variants.h"

#include <QDir>
#include <QDirIterator>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace deltapick;
using namespace std::chrono_literals;

namespace {

std::vector<faultmatrix::FaultRow> g_rows;

QString writerPath()
{
    return QDir(QCoreApplication::applicationDirPath()).filePath(QStringLiteral("fault_save_writer"));
}

} // namespace

class TestFaultMatrixFiles : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void cleanupTestCase()
    {
        faultmatrix::printTable(QStringLiteral("files and IO link"), g_rows);
        const QString why = faultmatrix::writeJson(QStringLiteral("files"), g_rows);
        QVERIFY2(why.isEmpty(), qPrintable(why));
    }

    void brokenConfiguration_givesDefaultsAndAMessage()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("deltapick.json"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{\"version\": 2, \"geometry\": {\"baseRadius\": 0.2,,, garbage");
        f.close();
        const auto r = config::loadConfigFile(path);
        QVERIFY(!r.ok);
        QVERIFY(r.usedDefaults);
        QVERIFY(!r.errors.isEmpty());
        QCOMPARE(config::configToJson(r.config), config::configToJson(config::defaultConfig()));
        g_rows.push_back({QStringLiteral("config file not JSON"), std::nan(""), r.errors.join(QStringLiteral("; ")),
                          QStringLiteral("n/a: loads the defaults"), QStringLiteral("yes: defaults, file untouched"), {}});
    }

    void invalidConfigurationField_isNamed()
    {
        // A valid document with one geometry length made negative: the whole file is refused.
        QJsonObject top = QJsonDocument::fromJson(config::configToJson(config::defaultConfig())).object();
        QJsonObject geometry = top.value(QStringLiteral("geometry")).toObject();
        QString field;
        for (auto it = geometry.begin(); it != geometry.end(); ++it)
            if (it.value().isDouble() && it.value().toDouble() > 0.0) {
                field = it.key();
                break;
            }
        QVERIFY2(!field.isEmpty(), "no positive number in geometry");
        geometry.insert(field, -1.0);
        top.insert(QStringLiteral("geometry"), geometry);
        const auto r = config::configFromJson(QJsonDocument(top).toJson());
        QVERIFY(!r.ok);
        QVERIFY(r.usedDefaults);
        const QString all = r.errors.join(QStringLiteral("; "));
        QVERIFY2(all.contains(field), qPrintable(all));
        QCOMPARE(config::configToJson(r.config), config::configToJson(config::defaultConfig()));
        g_rows.push_back({QStringLiteral("config field invalid (%1 = -1)").arg(field), std::nan(""), all,
                          QStringLiteral("n/a: loads the defaults"), QStringLiteral("yes: defaults, field named"), {}});
    }

    void killedWhileSaving_leavesTheOldOrTheNewFile()
    {
        QTemporaryDir dir;
        QVERIFY(QFileInfo::exists(writerPath()));
        std::mt19937 rng(9);
        std::uniform_int_distribution<int> delayMs(0, 40);
        constexpr int kKills = 24;
        int seen[2] = {0, 0};
        int killedRunning = 0;
        for (int i = 0; i < kKills; ++i) {
            QProcess p;
            p.setProgram(writerPath());
            p.setArguments({dir.path()});
            p.start();
            QVERIFY2(p.waitForStarted(5000), qPrintable(p.errorString()));
            QVERIFY2(QTest::qWaitFor([&] { return p.canReadLine() || p.state() != QProcess::Running; }, 10000)
                         && p.readLine().startsWith("ready"),
                     qPrintable(QString::fromLocal8Bit(p.readAllStandardError())));
            QTest::qWait(delayMs(rng));
            if (p.state() == QProcess::Running)
                ++killedRunning;
            p.kill(); // SIGKILL
            QVERIFY(p.waitForFinished(5000));
            const QString why = faultmatrix::checkAll(dir.path(), seen);
            QVERIFY2(why.isEmpty(), qPrintable(QStringLiteral("after kill %1: %2").arg(i + 1).arg(why)));
        }
        QCOMPARE(killedRunning, kKills);
        // The kills landed at different points of the loop: both versions were found on disk.
        QVERIFY2(seen[0] > 0 && seen[1] > 0, qPrintable(QStringLiteral("versions seen %1 / %2").arg(seen[0]).arg(seen[1])));
        int leftovers = 0;
        for (QDirIterator it(dir.path(), QDir::Files, QDirIterator::Subdirectories); it.hasNext();) {
            it.next();
            if (!it.fileName().endsWith(QStringLiteral(".json")))
                ++leftovers;
        }
#ifdef DELTAPICK_FAULTS_HAVE_TEACH
        const QString files = QStringLiteral("configuration, calibration, teach points");
#else
        const QString files = QStringLiteral("configuration, calibration");
#endif
        g_rows.push_back({QStringLiteral("killed while saving x%1").arg(kKills), std::nan(""),
                          QStringLiteral("none needed: every file loads"), QStringLiteral("yes: next start loads"),
                          QStringLiteral("yes: %1 each old or new").arg(files),
                          QStringLiteral("versions found old/new %1/%2 over the files; %3 stray temporary files left")
                              .arg(seen[0]).arg(seen[1]).arg(leftovers)});
    }

    void ioBoardUnplugged_boardStopsTheBeltAndTheLinkComesBack()
    {
        iosim::Rig rig;
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) { s.linkTimeout = 500ms; }));
        QSignalSpy disconnects(rig.driver.get(), &io::IoBoard::disconnected);
        QSignalSpy errors(rig.driver.get(), &io::IoBoard::errorOccurred);
        rig.driver->setConveyorSetpoint(0.5);
        rig.driver->setValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.49 && rig.board->valveRelay(), iosim::kEventTimeoutMs);

        // Timed twice: on the wall clock, and on the MCU's clock (simavr paced to real time stretches MCU
        // time on a loaded host, so the board's own watchdog is judged on the MCU's clock).
        QElapsedTimer t;
        t.start();
        const double mcuAtUnplug = rig.board->stats().simulatedTime;
        rig.board->unplug(false); // an externally powered board: it keeps running, alone
        QVERIFY2(QTest::qWaitFor([&] { return rig.board->conveyorDuty() == 0.0 && !rig.board->valveRelay(); }, 10000),
                 iosim::describe(*rig.board, *rig.driver).constData());
        const double safeMs = double(t.nsecsElapsed()) * 1e-6;
        const double mcuMs = (rig.board->stats().simulatedTime - mcuAtUnplug) * 1e3;
        QVERIFY(disconnects.count() > 0 || disconnects.wait(5000));
        const double noticedMs = double(t.nsecsElapsed()) * 1e-6;
        // Link watchdog 500 ms: tripped within 1.5 s of MCU time, 8 s of wall time on a loaded host.
        QVERIFY2(mcuMs < 1500.0 && safeMs < 8000.0,
                 qPrintable(QStringLiteral("belt stopped after %1 ms (MCU %2 ms)").arg(safeMs).arg(mcuMs)));
        const QString message = errors.isEmpty() ? QString() : errors.last().at(0).toString();
        QVERIFY(!message.isEmpty());

        t.restart();
        rig.board->replug();
        QVERIFY(QTest::qWaitFor([&] { return rig.driver->isConnected(); }, iosim::kConnectTimeoutMs));
        rig.driver->clearTrip();
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().valid && !rig.driver->status().tripped, iosim::kEventTimeoutMs);
        rig.driver->setConveyorSetpoint(0.5);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.49, iosim::kEventTimeoutMs);
        const double backMs = double(t.nsecsElapsed()) * 1e-6;
        g_rows.push_back({QStringLiteral("IO board unplugged (board)"), safeMs, message, QStringLiteral("yes"),
                          QStringLiteral("n/a: no data on the board"),
                          QStringLiteral("belt and valve off on the board's own watchdog after %1 ms (MCU clock %5 ms), driver noticed "
                                         "after %2 ms, replug to belt running again %3 ms, %4 reconnect(s)")
                              .arg(safeMs, 0, 'f', 0).arg(noticedMs, 0, 'f', 0).arg(backMs, 0, 'f', 0)
                              .arg(rig.driver->counters().reconnects).arg(mcuMs, 0, 'f', 0)});
    }
};

QTEST_GUILESS_MAIN(TestFaultMatrixFiles)
#include "test_fault_matrix_files.moc"
