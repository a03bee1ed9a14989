// The virtual drives over a pseudo-terminal, driven by Qt's own QModbusRtuSerialClient as the
// application will drive real ones: enable sequence, velocity commands turning the bench plant,
// positions in increments, faults and reset, exceptions, four drives on one bus, fault injection.

#include "rig_test_support.h"

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"
#include "core/rig/bus/bus_topology.h"
#include "core/rig/bus/rtu_bus_server.h"
#include "core/rig/drive/drive_bench.h"
#include "realtime_probe.h"

#include <QDir>
#include <QTest>

#include <sched.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <memory>
#include <string>
#include <thread>
#include <vector>

using namespace deltapick;
using namespace deltapick::rig;
using namespace deltapick::rig::test;
using namespace std::chrono_literals;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;
using kinco::RegisterId;

namespace {

constexpr int kBaud = 115200;
constexpr int kTimeoutMs = 200;  ///< for requests that must succeed, also on a loaded machine
constexpr int kNoAnswerMs = 50;  ///< where a timeout is the expected outcome

quint16 reg(RegisterId id)
{
    return kinco::registerAddress(id);
}

/// Drives 1..n on benches (stepped at 1 kHz by the bench thread) behind one RTU bus, and a Qt client.
struct PtyRig
{
    explicit PtyRig(int driveCount = 1, SimulatedKincoDriveConfig base = {}, RtuBusConfig busConfig = defaultBus())
    {
        for (int i = 0; i < driveCount; ++i) {
            SimulatedKincoDriveConfig config = base;
            config.unitId = static_cast<std::uint8_t>(i + 1);
            auto drive = std::make_shared<SimulatedKincoDrive>(config);
            bench.addAxis(drive, benchPlantFor(config.train, 0.3, 1.0));
            drives.push_back(drive);
        }
        bus = std::make_unique<RtuBusServer>(busConfig);
        for (const auto &d : drives)
            bus->addDevice(d);
        bus->start();
        bench.start();
        client = makeRtuClient(bus->devicePath(), busConfig.line.baud, kTimeoutMs, 0);
    }
    ~PtyRig()
    {
        client.reset();
        bus->stop();
        bench.stop();
    }
    static RtuBusConfig defaultBus()
    {
        RtuBusConfig c;
        c.line = {kBaud, 10};
        c.responseLatency = 200us;
        c.seed = 7;
        return c;
    }
    std::int64_t plantIncrements(std::size_t axis = 0) const
    {
        return kinco::jointAngleToIncrements(bench.axisState(axis).angle, 50.0, 10000);
    }
    ModbusResult write16(int unit, RegisterId id, quint16 value) { return writeHolding(*client, unit, reg(id), {value}); }
    ModbusResult write32(int unit, RegisterId id, qint32 value)
    {
        return writeHolding(*client, unit, reg(id), lowWordFirst(value));
    }
    quint16 read16(int unit, RegisterId id)
    {
        const ModbusResult r = readHolding(*client, unit, reg(id), 1);
        return r.ok() ? r.values.value(0) : quint16{0xDEAD};
    }
    qint32 read32(int unit, RegisterId id)
    {
        const ModbusResult r = readHolding(*client, unit, reg(id), 2);
        return r.ok() ? fromLowWordFirst(r.values) : std::numeric_limits<qint32>::min();
    }
    ds402::State state(int unit) { return ds402::decodeStatusword(read16(unit, RegisterId::Statusword)).state; }

    DriveBench bench;
    std::vector<std::shared_ptr<SimulatedKincoDrive>> drives;
    std::unique_ptr<RtuBusServer> bus;
    std::unique_ptr<QModbusRtuSerialClient> client;
};

/// The documented enable sequence (drives-modbus.md): check faults, shutdown, mode, enable.
void enable(PtyRig &rig, int unit, kinco::OperationMode mode)
{
    QCOMPARE(rig.read16(unit, RegisterId::ErrorState), quint16{0});
    QVERIFY(rig.write16(unit, RegisterId::Controlword, ds402::control::Shutdown).ok());
    QVERIFY(rig.write16(unit, RegisterId::OperationMode, kinco::encodeOperationMode(static_cast<std::int8_t>(mode))).ok());
    QVERIFY(rig.write16(unit, RegisterId::Controlword, ds402::control::EnableOperation).ok());
    QVERIFY(rig.read16(unit, RegisterId::Statusword) & ds402::status::OperationEnabledBit);
}

} // namespace

class TestRtuBusPty : public QObject
{
    Q_OBJECT

private slots:
    void enableSequence_overThePty()
    {
        PtyRig rig;
        QVERIFY(rig.client);
        QVERIFY(std::filesystem::exists(rig.bus->devicePath()));
        QCOMPARE(rig.read16(1, RegisterId::ErrorState), quint16{0});
        QCOMPARE(rig.read16(1, RegisterId::Statusword), quint16{0x0050});
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::Shutdown).ok());
        QCOMPARE(rig.read16(1, RegisterId::Statusword), quint16{0x0031});
        QVERIFY(rig.write16(1, RegisterId::OperationMode, 3).ok());
        QCOMPARE(rig.read16(1, RegisterId::OperationMode), quint16{3});
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::EnableOperation).ok());
        QCOMPARE(int(rig.state(1)), int(ds402::State::OperationEnabled));
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::Shutdown).ok());
        QCOMPARE(int(rig.state(1)), int(ds402::State::ReadyToSwitchOn));
    }

    void velocityCommand_turnsTheJointWithTheDriveDynamics()
    {
        PtyRig rig;
        enable(rig, 1, kinco::OperationMode::Velocity);
        // The speed follows the 100 rps/s (6000 rpm/s) profile ramp in plant time, whatever the bus is doing.
        const double before = rig.bench.simulatedTime();
        QVERIFY(rig.write32(1, RegisterId::TargetVelocity, kinco::rpmToDec(1000.0, 10000)).ok());
        const double commanded = rig.bench.simulatedTime();
        const double early = kinco::decToRpm(rig.read32(1, RegisterId::ActualSpeed), 10000);
        const double sampled = rig.bench.simulatedTime();
        QVERIFY2(early <= 6000.0 * (sampled - before) + 20.0,
                 qPrintable(QStringLiteral("%1 rpm after %2 s").arg(early).arg(sampled - before)));
        if (sampled - before < 0.15) // still on the ramp: not far behind it either
            QVERIFY(early >= 6000.0 * (sampled - commanded) - 150.0);
        QCOMPARE(rig.read32(1, RegisterId::TargetVelocity), kinco::rpmToDec(1000.0, 10000));
        QTest::qWait(600);
        const double rpm = kinco::decToRpm(rig.read32(1, RegisterId::ActualSpeed), 10000);
        QVERIFY2(std::abs(rpm - 1000.0) < 10.0, qPrintable(QString::number(rpm)));
        QVERIFY(std::abs(rig.bench.axisState(0).velocity - kinco::motorRpmToJoint(1000.0, 50.0)) < 0.02);
        QVERIFY(rig.read16(1, RegisterId::Statusword) & ds402::status::TargetReachedBit);
        // Stop as the application must: speed 0, then disable.
        QVERIFY(rig.write32(1, RegisterId::TargetVelocity, 0).ok());
        QTest::qWait(300);
        QVERIFY(std::abs(rig.bench.axisState(0).velocity) < 0.01);
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::Shutdown).ok());
    }

    void positionsReadBackInIncrements_matchThePlant()
    {
        PtyRig rig;
        enable(rig, 1, kinco::OperationMode::Velocity);
        QVERIFY(rig.write32(1, RegisterId::TargetVelocity, kinco::rpmToDec(600.0, 10000)).ok());
        QTest::qWait(300);
        for (int i = 0; i < 5; ++i) {
            // The drive samples the plant between the two bench readings (± one 1 ms step).
            const std::int64_t before = rig.plantIncrements();
            const qint32 position = rig.read32(1, RegisterId::ActualPosition);
            const std::int64_t after = rig.plantIncrements();
            const std::int64_t step = 600 * 10000 / 60 / 1000; // increments per 1 ms step
            QVERIFY2(position >= before - step - 1 && position <= after + 1,
                     qPrintable(QStringLiteral("%1 not in [%2, %3]").arg(position).arg(before).arg(after)));
        }
        QVERIFY(rig.write32(1, RegisterId::TargetVelocity, 0).ok());
        QTest::qWait(400);
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::Shutdown).ok());
        QTest::qWait(20);
        const std::int64_t atRest = rig.plantIncrements();
        QVERIFY(atRest > 20000);
        QVERIFY(std::abs(rig.read32(1, RegisterId::ActualPosition) - atRest) <= 1);
    }

    void driveFault_setsTheErrorRegister_andResetWorks()
    {
        PtyRig rig;
        rig.bench.setLoadTorque(0, -1000.0); // a blocked joint: the drive sits at its current limit
        enable(rig, 1, kinco::OperationMode::VelocityImmediate);
        QVERIFY(rig.write32(1, RegisterId::TargetVelocity, kinco::rpmToDec(500.0, 10000)).ok());
        QVERIFY(waitUntil([&] { return rig.drives[0]->snapshot().state == ds402::State::Fault; }, 3000));
        QCOMPARE(rig.read16(1, RegisterId::ErrorState), kinco::error_bit::OverCurrent);
        QVERIFY(rig.read16(1, RegisterId::Statusword) & ds402::status::FaultBit);
        QCOMPARE(rig.bench.axisState(0).motorTorque, 0.0);
        rig.bench.setLoadTorque(0, 0.0);
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::FaultReset).ok());
        QCOMPARE(rig.read16(1, RegisterId::ErrorState), quint16{0});
        QCOMPARE(int(rig.state(1)), int(ds402::State::SwitchOnDisabled));
        // An injected alarm behaves the same way.
        rig.drives[0]->injectAlarm(kinco::error_bit::UnderVoltage);
        QCOMPARE(rig.read16(1, RegisterId::ErrorState), kinco::error_bit::UnderVoltage);
        QVERIFY(rig.write16(1, RegisterId::Controlword, 0).ok());
        QVERIFY(rig.write16(1, RegisterId::Controlword, ds402::control::FaultReset).ok());
        QCOMPARE(rig.read16(1, RegisterId::ErrorState), quint16{0});
        enable(rig, 1, kinco::OperationMode::Velocity);
    }

    void unknownRegister_getsAStandardException()
    {
        PtyRig rig;
        ModbusResult r = readHolding(*rig.client, 1, 0x1234, 1);
        QCOMPARE(r.error, QModbusDevice::ProtocolError);
        QCOMPARE(r.exception, QModbusPdu::IllegalDataAddress);
        r = writeHolding(*rig.client, 1, reg(RegisterId::Statusword), {0x000F});
        QCOMPARE(r.error, QModbusDevice::ProtocolError);
        QCOMPARE(r.exception, QModbusPdu::IllegalDataAddress);
        r = writeHolding(*rig.client, 1, reg(RegisterId::OperationMode), {7});
        QCOMPARE(r.exception, QModbusPdu::IllegalDataValue);
        QElapsedTimer clock;
        clock.start();
        r = finish(rig.client->sendReadRequest(QModbusDataUnit(QModbusDataUnit::InputRegisters, 0x3700, 2), 1), clock);
        QCOMPARE(r.exception, QModbusPdu::IllegalFunction);
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok()); // the bus carries on
    }

    void kincoStyleException_isATimeoutForQt64()
    {
        // drives-modbus.md: 0x81 for a FC 0x03 request cannot be matched by Qt 6.4; it times out and
        // keeps the mismatch as an intermediate error.
        SimulatedKincoDriveConfig config;
        config.registers.exceptionStyle = modbus::ExceptionStyle::KincoManual;
        PtyRig rig(1, config);
        const ModbusResult r = readHolding(*rig.client, 1, 0x1234, 1);
        QCOMPARE(r.error, QModbusDevice::TimeoutError);
        QVERIFY(r.intermediateErrors.contains(QModbusDevice::ResponseRequestMismatch));
        // FC 0x06 exceptions are standard (0x86) even in the manuals' style.
        const ModbusResult w = writeHolding(*rig.client, 1, reg(RegisterId::OperationMode), {7});
        QCOMPARE(w.exception, QModbusPdu::IllegalDataValue);
    }

    void fourDrivesOnOneBus_answerOnlyTheirOwnIds()
    {
        PtyRig rig(4);
        for (int unit = 1; unit <= 4; ++unit)
            QVERIFY(rig.write32(unit, RegisterId::TargetVelocity, unit * 1000).ok());
        for (int unit = 1; unit <= 4; ++unit) {
            QCOMPARE(rig.read32(unit, RegisterId::TargetVelocity), unit * 1000);
            QCOMPARE(rig.drives[std::size_t(unit - 1)]->snapshot().targetVelocity, unit * 1000);
        }
        QVERIFY(rig.write16(3, RegisterId::Controlword, ds402::control::Shutdown).ok());
        QCOMPARE(int(rig.state(3)), int(ds402::State::ReadyToSwitchOn));
        for (const int other : {1, 2, 4})
            QCOMPARE(int(rig.state(other)), int(ds402::State::SwitchOnDisabled));
        const auto before = rig.bus->statistics().foreignUnits;
        rig.client->setTimeout(kNoAnswerMs);
        QCOMPARE(readHolding(*rig.client, 5, reg(RegisterId::Statusword), 1).error, QModbusDevice::TimeoutError);
        rig.client->setTimeout(kTimeoutMs);
        QCOMPARE(rig.bus->statistics().foreignUnits, before + 1);
        // A broadcast write reaches everybody and nobody answers (Qt finishes it at once).
        QVERIFY(writeHolding(*rig.client, 0, reg(RegisterId::Controlword), {ds402::control::Shutdown}).ok());
        QVERIFY(waitUntil([&] { return rig.bus->statistics().broadcasts == 1; }, 1000));
        for (int unit = 1; unit <= 4; ++unit)
            QCOMPARE(int(rig.state(unit)), int(ds402::State::ReadyToSwitchOn));
    }

    void busPerDrive_eachPortServesOnlyItsDrive()
    {
        std::vector<std::shared_ptr<modbus::SlaveDevice>> devices;
        for (int unit = 1; unit <= 2; ++unit) {
            SimulatedKincoDriveConfig config;
            config.unitId = static_cast<std::uint8_t>(unit);
            devices.push_back(std::make_shared<SimulatedKincoDrive>(config));
        }
        auto buses = makeRtuBuses(devices, BusTopology::BusPerDrive, PtyRig::defaultBus());
        QCOMPARE(buses.size(), std::size_t{2});
        QVERIFY(buses[0]->devicePath() != buses[1]->devicePath());
        for (auto &bus : buses)
            bus->start();
        auto first = makeRtuClient(buses[0]->devicePath(), kBaud, kTimeoutMs, 0);
        auto second = makeRtuClient(buses[1]->devicePath(), kBaud, kTimeoutMs, 0);
        QVERIFY(first && second);
        QVERIFY(readHolding(*first, 1, reg(RegisterId::Statusword), 1).ok());
        QCOMPARE(readHolding(*first, 2, reg(RegisterId::Statusword), 1).error, QModbusDevice::TimeoutError);
        QVERIFY(readHolding(*second, 2, reg(RegisterId::Statusword), 1).ok());
        QCOMPARE(readHolding(*second, 1, reg(RegisterId::Statusword), 1).error, QModbusDevice::TimeoutError);
    }

    void crcCorruption_givesQtErrors_andTheBusRecovers()
    {
        PtyRig rig;
        rig.client->setTimeout(100);
        rig.bus->setCrcCorruptionProbability(0.3);
        int failed = 0;
        qsizetype crcErrors = 0;
        for (int i = 0; i < 30; ++i) {
            const ModbusResult r = readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1);
            if (!r.ok()) {
                ++failed;
                QCOMPARE(r.error, QModbusDevice::TimeoutError);
                crcErrors += r.intermediateErrors.count(QModbusDevice::ResponseCrcError);
            }
        }
        const auto stats = rig.bus->statistics();
        QCOMPARE(std::uint64_t(failed), stats.corruptedReplies);
        QCOMPARE(crcErrors, failed);
        QVERIFY2(failed >= 3 && failed <= 18, qPrintable(QString::number(failed))); // seeded: same every run
        rig.bus->setCrcCorruptionProbability(0.0);
        for (int i = 0; i < 10; ++i)
            QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok());
    }

    void silentDrive_unplug_andLatencySpikes()
    {
        PtyRig rig(2);
        rig.client->setTimeout(kNoAnswerMs);
        rig.bus->setUnitSilent(2, true);
        QCOMPARE(readHolding(*rig.client, 2, reg(RegisterId::Statusword), 1).error, QModbusDevice::TimeoutError);
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok());
        rig.bus->setUnitSilent(2, false);
        QVERIFY(readHolding(*rig.client, 2, reg(RegisterId::Statusword), 1).ok());

        rig.bus->setUnplugged(true);
        QCOMPARE(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).error, QModbusDevice::TimeoutError);
        rig.bus->setUnplugged(false);
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok());

        rig.client->setTimeout(500);
        rig.bus->setLatencySpikes(1.0, 100ms);
        const ModbusResult slow = readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1);
        QVERIFY(slow.ok());
        QVERIFY2(slow.elapsedMs > 100.0, qPrintable(QString::number(slow.elapsedMs)));
        rig.bus->setLatencySpikes(0.0, 0ms);
        const ModbusResult fast = readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1);
        QVERIFY(fast.ok());
        QVERIFY2(fast.elapsedMs < 60.0, qPrintable(QString::number(fast.elapsedMs)));
        QVERIFY(rig.bus->statistics().latencySpikes == 1);
        QVERIFY(rig.bus->statistics().swallowed == 2);
    }

    void servingThreadHeldOff_isCounted()
    {
        // Every other thread of this process on CPU 0, the test's on CPU 1; a SCHED_FIFO thread spins
        // 150 ms on CPU 0 while a request arrives: the serving thread is ready and not run, and counts it.
        if (!deltapick::test::realTimeAllowed(50) || std::thread::hardware_concurrency() < 2)
            QSKIP("needs SCHED_FIFO 50 and two CPUs");
        PtyRig rig;
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok());
        QCOMPARE(rig.bus->holdOffs(), std::uint64_t(0));
        cpu_set_t cpu0, cpu1;
        CPU_ZERO(&cpu0);
        CPU_SET(0, &cpu0);
        CPU_ZERO(&cpu1);
        CPU_SET(1, &cpu1);
        cpu_set_t all;
        QCOMPARE(sched_getaffinity(0, sizeof all, &all), 0);
        const auto pinAll = [](const cpu_set_t *self, const cpu_set_t &others) {
            const pid_t me = static_cast<pid_t>(::syscall(SYS_gettid));
            for (const auto &task : std::filesystem::directory_iterator("/proc/self/task")) {
                const pid_t tid = static_cast<pid_t>(std::stol(task.path().filename().string()));
                if (tid != me)
                    sched_setaffinity(tid, sizeof others, &others);
            }
            if (self)
                sched_setaffinity(0, sizeof *self, self);
        };
        pinAll(&cpu1, cpu0);
        std::atomic<bool> spinning{false};
        std::thread hog([&] {
            sched_setaffinity(0, sizeof cpu0, &cpu0);
            sched_param p{};
            p.sched_priority = 50;
            sched_setscheduler(0, SCHED_FIFO, &p);
            spinning = true;
            const auto until = std::chrono::steady_clock::now() + 150ms;
            while (std::chrono::steady_clock::now() < until) {
            }
        });
        while (!spinning.load())
            std::this_thread::sleep_for(1ms);
        std::this_thread::sleep_for(20ms); // the hog has CPU 0
        (void)readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1); // answered late, or timed out
        hog.join();
        pinAll(&all, all); // the next tests run as before
        QVERIFY(QTest::qWaitFor([&] { return rig.bus->holdOffs() > 0; }, 2000));
        qInfo("held off %.0f ms", rig.bus->lastHoldOff() * 1e3);
        QVERIFY2(rig.bus->lastHoldOff() > 0.05 && rig.bus->lastHoldOff() < 1.0, qPrintable(QString::number(rig.bus->lastHoldOff())));
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok()); // and it serves on
    }

    void hangUp_failsThePort_andReopenServesOnANewPath()
    {
        PtyRig rig;
        const std::string oldPath = rig.bus->devicePath();
        rig.bus->hangUp();
        QVERIFY(rig.bus->devicePath().empty());
        const ModbusResult r = readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1);
        QVERIFY(!r.ok());
        rig.client.reset();
        rig.bus->reopen();
        QVERIFY(!rig.bus->devicePath().empty());
        rig.client = makeRtuClient(rig.bus->devicePath(), kBaud, kTimeoutMs, 0);
        QVERIFY(rig.client);
        QVERIFY(readHolding(*rig.client, 1, reg(RegisterId::Statusword), 1).ok());
        Q_UNUSED(oldPath);
    }

    void symlink_givesAStableName_andIsRemoved()
    {
        const std::string link = QDir::tempPath().toStdString() + "/deltapick-test-bus-" + std::to_string(::getpid());
        {
            RtuBusConfig config = PtyRig::defaultBus();
            config.linkPath = link;
            RtuBusServer bus(config);
            SimulatedKincoDriveConfig driveConfig;
            bus.addDevice(std::make_shared<SimulatedKincoDrive>(driveConfig));
            bus.start();
            QCOMPARE(bus.clientPath(), link);
            QCOMPARE(std::filesystem::read_symlink(link).string(), bus.devicePath());
            auto client = makeRtuClient(link, kBaud, kTimeoutMs, 0);
            QVERIFY(client);
            QVERIFY(readHolding(*client, 1, reg(RegisterId::Statusword), 1).ok());
        }
        QVERIFY(!std::filesystem::exists(std::filesystem::symlink_status(link)));
    }
};

QTEST_GUILESS_MAIN(TestRtuBusPty)
#include "test_rtu_bus_pty.moc"
