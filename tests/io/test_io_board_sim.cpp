// Firmware in the loop, normal operation: SerialIoBoard (the production driver) talks through a
// pseudo-terminal to the real io-board.elf running in simavr (SimulatedIoBoard), and every effect
// is checked on the simulated MCU pins: PWM duty → set-point voltage, relay pin, inputs → status.

#include "io_sim_fixture.h"
#include "raw_board_client.h"
#include "realtime_probe.h"

#include "core/io/io_protocol.h"

#include <QtTest>

using namespace deltapick;
using io::IoCommandResult;
using io::IoStatus;

class TestIoBoardSim : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase()
    {
        const QString elf = QString::fromStdString(rig::SimulatedIoBoard::defaultFirmwarePath());
        QVERIFY2(QFileInfo::exists(elf), qPrintable(QStringLiteral("firmware ELF missing: ") + elf));
    }

    void handshake_reportsIdentity_andClearsBootTrip()
    {
        iosim::Rig rig;
        QElapsedTimer timer;
        timer.start();
        QVERIFY(rig.up());
        qInfo("handshake after open (bootloader 0.1 s included): %lld ms", static_cast<long long>(timer.elapsed()));
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().valid && !rig.driver->status().tripped, iosim::kEventTimeoutMs);
        const IoStatus status = rig.driver->status();
        QCOMPARE(status.firmwareVersion, QStringLiteral("1.0.0"));
        QCOMPARE(status.protocolVersion, io::kProtocolVersion);
        QCOMPARE(status.lastResetCause, io::ResetCause::External); // the DTR reset of the open
        QCOMPARE(int(status.linkTimeoutMs), int(iosim::kTestLinkTimeout.count())); // sent in the handshake
        QCOMPARE(status.tripCause, io::TripCause::None);
        QCOMPARE(rig.board->conveyorDuty(), 0.0);
        QVERIFY(!rig.board->valveRelay());
        QCOMPARE(rig.board->stats().resets, std::uint64_t{2}); // power-on, then reset-on-open
    }

    void conveyorSetpoint_givesPwmDutyAndVoltage_data()
    {
        QTest::addColumn<double>("fraction");
        QTest::addColumn<double>("fullScale");
        QTest::newRow("40 % of 5 V") << 0.4 << 5.0;
        QTest::newRow("25 % of 5 V") << 0.25 << 5.0;
        QTest::newRow("100 % of 5 V") << 1.0 << 5.0;
        QTest::newRow("40 % of 10 V") << 0.4 << 10.0;
        QTest::newRow("0.5 % of 10 V") << 0.005 << 10.0;
    }

    void conveyorSetpoint_givesPwmDutyAndVoltage()
    {
        QFETCH(double, fraction);
        QFETCH(double, fullScale);
        rig::SimulatedIoBoardOptions options = iosim::boardOptions();
        options.outputFullScale = fullScale;
        iosim::Rig rig(options);
        QVERIFY(rig.up());
        QSignalSpy results(rig.driver.get(), &io::IoBoard::commandFinished);
        rig.driver->setConveyorSetpoint(fraction);
        const IoCommandResult result = iosim::waitForResult(results, QStringLiteral("SPEED"));
        QVERIFY2(result.ok, qPrintable(result.reason));
        // 8-bit PWM: the duty is the nearest n/256, so within half a step of the request.
        const double step = 1.0 / 256.0;
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(rig.board->conveyorDuty() - fraction) <= step / 2 + 1e-9, iosim::kEventTimeoutMs);
        QVERIFY(std::abs(rig.board->conveyorSetpointVolts() - fraction * fullScale) <= fullScale * step / 2 + 1e-9);
        qInfo("set-point %.3f → duty %.4f → %.3f V (ack after %.1f ms)", fraction, rig.board->conveyorDuty(),
              rig.board->conveyorSetpointVolts(), result.latencyMs);
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().conveyorSetpoint, std::round(fraction * 1000) / 1000, iosim::kEventTimeoutMs);

        rig.driver->setConveyorSetpoint(0.0);
        QTRY_COMPARE_WITH_TIMEOUT(rig.board->conveyorDuty(), 0.0, iosim::kEventTimeoutMs);
    }

    void valve_drivesRelayPin()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        rig.driver->setValve(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->valveRelay(), iosim::kEventTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().valveOn, iosim::kEventTimeoutMs);
        rig.driver->setValve(false);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.board->valveRelay(), iosim::kEventTimeoutMs);
        rig.driver->setLamp(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->lamp(), iosim::kEventTimeoutMs);
    }

    void vacuumSwitch_reachesStatus()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().valid, iosim::kEventTimeoutMs);
        QVERIFY(!rig.driver->status().vacuumPresent);
        QElapsedTimer timer;
        timer.start();
        rig.board->setVacuumSwitch(true);
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().vacuumPresent, iosim::kEventTimeoutMs);
        qInfo("vacuum switch → driver status: %lld ms (10 ms debounce included)", static_cast<long long>(timer.elapsed()));
        rig.board->setVacuumSwitch(false);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.driver->status().vacuumPresent, iosim::kEventTimeoutMs);
    }

    void encoderPulses_areCounted()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        rig.board->addEncoderCounts(5000);
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().encoderCount, 5000, iosim::kEventTimeoutMs);
        rig.board->addEncoderCounts(-1200);
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().encoderCount, 3800, iosim::kEventTimeoutMs);
    }

    void encoderPulseMode_countsRisingEdges()
    {
        iosim::Rig rig;
        rig.board->setEncoderPulseMode(true);
        QVERIFY(rig.up([](io::SerialIoBoardSettings &s) { s.encoderPulseMode = true; }));
        rig.board->addEncoderCounts(750);
        QTRY_COMPARE_WITH_TIMEOUT(rig.driver->status().encoderCount, 750, iosim::kEventTimeoutMs);
    }

    void estop_stopsConveyor_andBlocksClear()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        QSignalSpy trips(rig.driver.get(), &io::IoBoard::tripChanged);
        QSignalSpy results(rig.driver.get(), &io::IoBoard::commandFinished);
        rig.driver->setConveyorSetpoint(0.6);
        QTRY_VERIFY_WITH_TIMEOUT(rig.board->conveyorDuty() > 0.5, iosim::kEventTimeoutMs);
        rig.board->setEStop(true);
        QTRY_COMPARE_WITH_TIMEOUT(rig.board->conveyorDuty(), 0.0, iosim::kEventTimeoutMs);
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->status().tripped, iosim::kEventTimeoutMs);
        QCOMPARE(rig.driver->status().tripCause, io::TripCause::EStop);
        QVERIFY(rig.driver->status().estopActive);
        QTRY_VERIFY_WITH_TIMEOUT(!trips.isEmpty(), iosim::kEventTimeoutMs); // the signal trails the snapshot
        results.clear();
        rig.driver->clearTrip();
        const IoCommandResult refused = iosim::waitForResult(results, QStringLiteral("CLEAR"));
        QVERIFY(!refused.ok);
        QCOMPARE(refused.reason, QStringLiteral("ESTOP"));
        rig.board->setEStop(false);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.driver->status().estopActive, iosim::kEventTimeoutMs);
        results.clear();
        rig.driver->clearTrip();
        QVERIFY(iosim::waitForResult(results, QStringLiteral("CLEAR")).ok);
        QTRY_VERIFY_WITH_TIMEOUT(!rig.driver->status().tripped, iosim::kEventTimeoutMs);
        QCOMPARE(rig.board->conveyorDuty(), 0.0); // clearing never restarts the belt by itself
    }

    /// The simulator thread stands for the board's own MCU: asked for, it runs under SCHED_FIFO where
    /// this process may have it (issue #9; it was left at normal priority beside the real-time plant).
    void simulatorThread_runsUnderSchedFifo_whereAllowed()
    {
        const bool allowed = test::realTimeAllowed(40);
        for (const int priority : {40, 0}) {
            rig::SimulatedIoBoardOptions options = iosim::boardOptions();
            options.realTimePriority = priority;
            rig::SimulatedIoBoard board(options);
            QVERIFY(iosim::startBoard(board));
            if (priority != 0 && allowed) {
                QTRY_VERIFY(board.realTime());
            } else {
                QTest::qWait(100);
                QVERIFY(!board.realTime());
            }
            board.stop();
        }
    }

    /// Damaged frames reach the real firmware through the pty: each is NAKed and none moves a pin.
    void corruptedAndTruncatedFrames_nakedAndNotActedOn()
    {
        rig::SimulatedIoBoard board(iosim::boardOptions());
        QVERIFY(iosim::startBoard(board));
        RawBoardClient client;
        QVERIFY(client.open(QString::fromStdString(board.portPath())));
        QVERIFY(client.waitForType<io::IdentityFrame>(iosim::kEventTimeoutMs));
        client.send(1, "CLEAR");
        QVERIFY(client.waitForType<io::AckFrame>(iosim::kEventTimeoutMs));
        client.send(2, "SPEED 300");
        QVERIFY(client.waitForType<io::AckFrame>(iosim::kEventTimeoutMs));
        QTRY_VERIFY_WITH_TIMEOUT(board.conveyorDuty() > 0.29, iosim::kEventTimeoutMs);
        const double duty = board.conveyorDuty();

        const auto expectNak = [&client](io::NakReason reason) {
            const auto nak = client.waitForType<io::NakFrame>(iosim::kEventTimeoutMs);
            return nak && nak->reason == reason && !nak->seq;
        };
        QByteArray badCrc = QByteArray::fromStdString(io::encodeCommand(3, "SPEED 900"));
        badCrc[8] = '8'; // "3 SPEED 800" under the CRC of 900
        client.sendRaw(badCrc);
        QVERIFY(expectNak(io::NakReason::Crc));

        client.sendRaw(QByteArray::fromStdString(io::encodeCommand(4, "VALVE 1")).left(9).append('\n'));
        QVERIFY(expectNak(io::NakReason::Frame)); // cut short, then a line end

        client.sendRaw(QByteArray::fromStdString(io::encodeCommand(5, "SPEED 1000")).left(10));
        QVERIFY(expectNak(io::NakReason::Trunc)); // cut short, then silence

        client.sendRaw(QByteArray(90, '5').append('\n'));
        QVERIFY(expectNak(io::NakReason::Long));

        QTest::qWait(20);
        QCOMPARE(board.conveyorDuty(), duty);
        QVERIFY(!board.valveRelay());
        const auto status = client.waitForType<io::StatusFrame>(iosim::kEventTimeoutMs);
        QVERIFY(status);
        QCOMPARE(status->speedPermille, std::uint16_t{300});
        QVERIFY(status->rejectedFrames >= 4);

        client.send(6, "SPEED 450"); // and the link is back in step
        QVERIFY(client.waitForType<io::AckFrame>(iosim::kEventTimeoutMs, [](const io::AckFrame &a) { return a.seq == 6; }));
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(board.conveyorDuty() - 0.45) < 0.003, iosim::kEventTimeoutMs);
    }

    /// Bit errors on the wire, both ways: the driver retries commands the board could not read
    /// and counts the board's damaged frames; the commanded state still arrives.
    void lineNoise_retried_andCounted()
    {
        iosim::Rig rig;
        QVERIFY(rig.up());
        QSignalSpy results(rig.driver.get(), &io::IoBoard::commandFinished);
        const io::IoCounters before = rig.driver->counters();
        rig.board->injectNoiseToBoard(1);
        rig.driver->setConveyorSetpoint(0.3);
        const IoCommandResult result = iosim::waitForResult(results, QStringLiteral("SPEED"));
        QVERIFY2(result.ok, qPrintable(result.reason));
        QTRY_VERIFY_WITH_TIMEOUT(std::abs(rig.board->conveyorDuty() - 0.3) < 0.003, iosim::kEventTimeoutMs);
        rig.board->injectNoiseFromBoard(3);
        QTRY_VERIFY_WITH_TIMEOUT(rig.driver->counters().crcErrors > before.crcErrors, iosim::kEventTimeoutMs);
        const io::IoCounters after = rig.driver->counters();
        QVERIFY(after.naks > before.naks);
        QVERIFY(after.retries > before.retries);
        qInfo("noise: SPEED took %d attempts, %.1f ms; counters: naks %llu retries %llu crcErrors %llu",
              result.attempts, result.latencyMs, static_cast<unsigned long long>(after.naks),
              static_cast<unsigned long long>(after.retries), static_cast<unsigned long long>(after.crcErrors));
        QVERIFY(rig.driver->isConnected());
    }

    void commandsWhileDisconnected_failAtOnce()
    {
        rig::SimulatedIoBoard board(iosim::boardOptions());
        io::SerialIoBoard driver(iosim::driverSettings(board));
        QSignalSpy results(&driver, &io::IoBoard::commandFinished);
        driver.setValve(true);
        const IoCommandResult result = iosim::waitForResult(results, QStringLiteral("VALVE"));
        QVERIFY(!result.ok);
        QCOMPARE(result.reason, QStringLiteral("DISCONNECTED"));
    }
};

QTEST_GUILESS_MAIN(TestIoBoardSim)
#include "test_io_board_sim.moc"
