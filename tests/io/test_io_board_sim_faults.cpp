// Firmware in the loop, faults: the PC going silent (link watchdog), board resets (RESET pin,
// power cycle, MCU watchdog) and USB unplug/replug, between SerialIoBoard and the real
// io-board.elf in simavr.

#include "io_sim_fixture.h"

#include <QtTest>

#include <thread>

using namespace deltapick;
using namespace std::chrono_literals;

class TestIoBoardSimFaults : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        const QString elf = QString::fromStdString(rig::SimulatedIoBoard::defaultFirmwarePath());
        QVERIFY2(QFileInfo::exists(elf), qPrintable(QStringLiteral("firmware ELF missing: ") + elf));
    }

    /// The PC stops sending (hook: setLinkSilent): the firmware must stop the conveyor exactly one
    /// link-watchdog time after the last byte it received, latch the trip, and the driver report it.
    void pcSilent_conveyorStopsWithinWatchdogTime()
    {
        static constexpr int kWatchdogMs = 300;
        iosim::Rig rig;
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) { s.linkTimeout = std::chrono::milliseconds(kWatchdogMs); }));
        QSignalSpy trips(rig.driver.get(), &io::IoBoard::tripChanged);
        QSignalSpy results(rig.driver.get(), &io::IoBoard::commandFinished);
        rig.driver->setConveyorSetpoint(0.5);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.49, iosim::kEventTimeoutMs);

        // Heartbeats keep it running well past the watchdog time.
        QTest::qWait(2 * kWatchdogMs);
        QVERIFY2(rig.board->conveyorDuty() > 0.49, iosim::describe(*rig.board, *rig.driver).constData());

        const double mcuAtSilence = rig.board->stats().simulatedTime;
        rig.driver->setLinkSilent(true);
        QElapsedTimer wall;
        wall.start();
        while (rig.board->conveyorDuty() > 0.0 && wall.elapsed() < 10 * kWatchdogMs)
            std::this_thread::sleep_for(1ms);
        const qint64 wallMs = wall.elapsed();
        QCOMPARE(rig.board->conveyorDuty(), 0.0);
        const rig::SimulatedIoBoard::Stats stats = rig.board->stats();
        const double afterLastByteMs = (stats.lastConveyorChangeAt - stats.lastByteToBoardAt) * 1000.0;
        const double afterSilenceMs = (stats.lastConveyorChangeAt - mcuAtSilence) * 1000.0;
        qInfo("watchdog %d ms: conveyor stopped %.1f ms (MCU time) after the last byte received, %.1f ms (MCU "
              "time) and %lld ms (wall) after the PC went silent; simulator pacing overruns so far: %llu",
              kWatchdogMs, afterLastByteMs, afterSilenceMs, static_cast<long long>(wallMs),
              static_cast<unsigned long long>(stats.overruns));
        // The firmware's timing, in the MCU's own time (exact whatever the host load): the watchdog
        // counts from the end of the last frame; the main loop and the 1 ms pin sampling add a little.
        QVERIFY2(afterLastByteMs >= kWatchdogMs - 1.0 && afterLastByteMs <= kWatchdogMs + 10.0,
                 qPrintable(QString::number(afterLastByteMs)));
        // Seen from the PC: never later than the watchdog time after it went silent; earlier by the
        // age of its last frame (one heartbeat interval, 100 ms, more on a loaded host).
        QVERIFY2(afterSilenceMs >= kWatchdogMs - 200.0 && afterSilenceMs <= kWatchdogMs + 10.0,
                 qPrintable(QString::number(afterSilenceMs)));
        // Wall time adds the simulator's lag on a loaded host; the pacing never runs ahead of real
        // time, it only catches up on a lag of at most 20 ms.
        QVERIFY2(static_cast<double>(wallMs) >= afterSilenceMs - 25.0, qPrintable(QString::number(wallMs)));

        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().tripped, iosim::kEventTimeoutMs);
        QCOMPARE(rig.driver->status().tripCause, io::TripCause::Link);
        const auto linkTripReported = [&trips] {
            for (const QList<QVariant> &args : trips) {
                if (args.at(0).toBool() && args.at(1).value<io::TripCause>() == io::TripCause::Link)
                    return true;
            }
            return false;
        };
        QTRY_VERIFY_WITH_TIMEOUT(linkTripReported(), iosim::kEventTimeoutMs); // the signal trails the snapshot
        QVERIFY(!rig.board->valveRelay());

        // Back on line: the trip is latched until the application clears it.
        rig.driver->setLinkSilent(false);
        results.clear();
        rig.driver->setConveyorSetpoint(0.5);
        const io::IoCommandResult refused = iosim::waitForResult(results, QStringLiteral("SPEED"));
        QCOMPARE(refused.reason, QStringLiteral("TRIPPED"));
        QCOMPARE(rig.board->conveyorDuty(), 0.0);
        results.clear();
        rig.driver->clearTrip();
        QVERIFY(iosim::waitForResult(results, QStringLiteral("CLEAR")).ok);
        rig.driver->setConveyorSetpoint(0.5);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.49, iosim::kEventTimeoutMs);
    }

    void valveSafeKeep_holdsPartThroughTrip()
    {
        iosim::Rig rig;
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) {
            s.linkTimeout = 200ms;
            s.valveSafeKeep = true;
        }));
        rig.driver->setValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->valveRelay(), iosim::kEventTimeoutMs);
        rig.driver->setLinkSilent(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().tripped, iosim::kEventTimeoutMs);
        QVERIFY2(rig.board->valveRelay(), iosim::describe(*rig.board, *rig.driver).constData());
    }

    void boardReset_driverRehandshakes_data()
    {
        QTest::addColumn<bool>("powerCycle");
        QTest::addColumn<int>("cause");
        QTest::newRow("reset pin") << false << int(io::ResetCause::External);
        QTest::newRow("power cycle") << true << int(io::ResetCause::PowerOn);
    }

    void boardReset_driverRehandshakes()
    {
        QFETCH(bool, powerCycle);
        QFETCH(int, cause);
        iosim::Rig rig;
        QVERIFY(rig.up());
        QSignalSpy resets(rig.driver.get(), &io::IoBoard::boardReset);
        QSignalSpy disconnects(rig.driver.get(), &io::IoBoard::disconnected);
        QSignalSpy results(rig.driver.get(), &io::IoBoard::commandFinished);
        rig.driver->setConveyorSetpoint(0.7);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.69, iosim::kEventTimeoutMs);
        if (powerCycle)
            rig.board->powerCycle();
        else
            rig.board->resetBoard();
        QVERIFY(resets.wait(iosim::kEventTimeoutMs));
        QCOMPARE(int(resets.at(0).at(0).value<io::ResetCause>()), cause);
        QCOMPARE(rig.board->conveyorDuty(), 0.0);
        QCOMPARE(rig.driver->counters().boardResets, std::uint64_t{1});
        // Handshake again (configuration resent: the board is back at its 500 ms default after a
        // reset), stays connected, but the BOOT trip stays latched.
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().tripCause, io::TripCause::Boot, iosim::kEventTimeoutMs);
        QTRY_COMPARE_WITH_TIMEOUT(int(rig.driver->status().linkTimeoutMs), int(iosim::kTestLinkTimeout.count()), iosim::kEventTimeoutMs);
        QVERIFY(disconnects.isEmpty());
        QVERIFY(rig.driver->isConnected());
        results.clear();
        rig.driver->clearTrip();
        QVERIFY(iosim::waitForResult(results, QStringLiteral("CLEAR")).ok);
        rig.driver->setConveyorSetpoint(0.2);
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(rig.board->conveyorDuty() - 0.2) < 0.003, iosim::kEventTimeoutMs);
    }

    /// Commissioning check of the MCU watchdog in simavr: the firmware stops feeding it and the
    /// MCU must reset with WDRF, which the board reports and the driver follows.
    void hardwareWatchdog_resetsBoard_andIsReported()
    {
        iosim::Rig rig;
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) { s.clearBootTrip = false; }));
        QSignalSpy resets(rig.driver.get(), &io::IoBoard::boardReset);
        QElapsedTimer timer;
        timer.start();
        rig.driver->testHardwareWatchdog();
        QVERIFY(resets.wait(iosim::kEventTimeoutMs));
        qInfo("MCU watchdog (250 ms) reset reported after %lld ms", static_cast<long long>(timer.elapsed()));
        QCOMPARE(resets.at(0).at(0).value<io::ResetCause>(), io::ResetCause::Watchdog);
        QCOMPARE(rig.board->stats().watchdogResets, std::uint64_t{1});
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().lastResetCause, io::ResetCause::Watchdog, iosim::kEventTimeoutMs);
        QVERIFY(rig.driver->isConnected());
    }

    void unplugReplug_recoversWithoutRestart()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        QSignalSpy disconnects(rig.driver.get(), &io::IoBoard::disconnected);
        QSignalSpy connects(rig.driver.get(), &io::IoBoard::connected);
        QSignalSpy errors(rig.driver.get(), &io::IoBoard::errorOccurred);
        rig.driver->setValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->valveRelay(), iosim::kEventTimeoutMs);

        QElapsedTimer timer;
        timer.start();
        rig.board->unplug();
        QVERIFY(disconnects.wait(iosim::kEventTimeoutMs));
        qInfo("unplug → disconnected: %lld ms", static_cast<long long>(timer.elapsed()));
        QVERIFY(!rig.driver->isConnected());
        QVERIFY(!errors.isEmpty());
        QVERIFY2(!rig.board->valveRelay(), "USB-powered board: power gone, relay released");

        // Unplugged for a while: the driver keeps trying (failed opens are reported only once).
        QTest::qWait(700);
        QCOMPARE(errors.count(), 1);

        timer.restart();
        rig.board->replug();
        QVERIFY(connects.wait(iosim::kConnectTimeoutMs));
        qInfo("replug → connected again: %lld ms", static_cast<long long>(timer.elapsed()));
        QVERIFY(rig.driver->isConnected());
        QCOMPARE(rig.driver->counters().reconnects, std::uint64_t{1});
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().valid && !rig.driver->status().tripped, iosim::kEventTimeoutMs);
        rig.driver->setValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->valveRelay(), iosim::kEventTimeoutMs);
    }

    void unplugKeepingPower_boardTripsOnItsOwn()
    {
        iosim::Rig rig;
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) { s.linkTimeout = 200ms; }));
        QSignalSpy disconnects(rig.driver.get(), &io::IoBoard::disconnected);
        rig.driver->setConveyorSetpoint(0.5);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.49, iosim::kEventTimeoutMs);
        rig.board->unplug(false); // externally powered board: it keeps running, alone
        QVERIFY(disconnects.wait(iosim::kEventTimeoutMs));
        QTRY_COMPARE_WITH_TIMEOUT(rig.board->conveyorDuty(), 0.0, iosim::kEventTimeoutMs);
        rig.board->replug();
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->isConnected(), iosim::kConnectTimeoutMs);
    }
};

QTEST_GUILESS_MAIN(TestIoBoardSimFaults)
#include "test_io_board_sim_faults.moc"
