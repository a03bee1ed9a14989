// SimulatedKincoDrive without a bus: register server and exception policy, DS402 state machine,
// speed loop, current limit, alarms, fault reset, profile position, backlash and the bench plant.
// Time is stepped explicitly (DriveBench::run), so every test is deterministic.

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"
#include "core/modbus/pdu.h"
#include "core/rig/drive/drive_bench.h"
#include "core/rig/drive/simulated_kinco_drive.h"

#include <QTest>

#include <cmath>
#include <memory>

using namespace deltapick;
using namespace deltapick::rig;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;
using kinco::RegisterId;
using modbus::ExceptionCode;

namespace {

constexpr double kRpm = 2.0 * std::numbers::pi / 60.0; // rad/s per rpm

struct ReadResult
{
    std::vector<std::uint16_t> values;
    std::optional<ExceptionCode> exception;
    std::uint8_t functionByte = 0;
};

/// Talks to a drive through Modbus PDUs, as a bus would.
class PduClient
{
public:
    explicit PduClient(SimulatedKincoDrive &drive) : m_drive(drive) {}

    ReadResult read(std::uint16_t address, std::uint16_t count)
    {
        return decode(modbus::encodeRequestPdu(modbus::ReadHoldingRegistersRequest{address, count}),
                      modbus::fc::ReadHoldingRegisters);
    }
    std::optional<ExceptionCode> write(std::uint16_t address, std::uint16_t value)
    {
        return decode(modbus::encodeRequestPdu(modbus::WriteSingleRegisterRequest{address, value}),
                      modbus::fc::WriteSingleRegister)
            .exception;
    }
    std::optional<ExceptionCode> write32(std::uint16_t address, std::int32_t value)
    {
        const auto words = kinco::splitLowWordFirst(value);
        return decode(modbus::encodeRequestPdu(modbus::WriteMultipleRegistersRequest{address, {words[0], words[1]}}),
                      modbus::fc::WriteMultipleRegisters)
            .exception;
    }
    std::optional<ExceptionCode> write(RegisterId id, std::uint16_t value) { return write(kinco::registerAddress(id), value); }
    std::optional<ExceptionCode> write32(RegisterId id, std::int32_t value)
    {
        return write32(kinco::registerAddress(id), value);
    }
    std::uint16_t read16(RegisterId id) { return read(kinco::registerAddress(id), 1).values.at(0); }
    std::int32_t read32(RegisterId id)
    {
        const auto r = read(kinco::registerAddress(id), 2);
        return kinco::joinLowWordFirstSigned(r.values.at(0), r.values.at(1));
    }
    ds402::State state() { return ds402::decodeStatusword(read16(RegisterId::Statusword)).state; }

    ReadResult decode(const modbus::Bytes &request, std::uint8_t function)
    {
        ReadResult result;
        const auto reply = m_drive.handleRequestPdu(request, false);
        if (!reply || reply->empty())
            return result;
        result.functionByte = (*reply)[0];
        const auto response = modbus::decodeResponsePdu(*reply, function);
        if (!response)
            return result;
        if (const auto *ex = std::get_if<modbus::ExceptionResponse>(&*response))
            result.exception = ex->code;
        else if (const auto *read = std::get_if<modbus::ReadHoldingRegistersResponse>(&*response))
            result.values = read->values;
        return result;
    }

private:
    SimulatedKincoDrive &m_drive;
};

/// One drive on a bench plant, stepped by hand.
struct Rig
{
    explicit Rig(SimulatedKincoDriveConfig config = {}, double loadInertia = 0.3, double viscous = 1.0)
        : drive(std::make_shared<SimulatedKincoDrive>(config))
        , client(*drive)
    {
        bench.addAxis(drive, benchPlantFor(config.train, loadInertia, viscous));
    }
    void seconds(double s) { bench.run(static_cast<std::size_t>(std::llround(s * 1000.0))); }
    void enable(kinco::OperationMode mode)
    {
        QVERIFY(!client.write(RegisterId::Controlword, ds402::control::Shutdown));
        QVERIFY(!client.write(RegisterId::OperationMode, kinco::encodeOperationMode(static_cast<std::int8_t>(mode))));
        QVERIFY(!client.write(RegisterId::Controlword, ds402::control::EnableOperation));
        QCOMPARE(int(client.state()), int(ds402::State::OperationEnabled));
    }
    void setRpm(double rpm)
    {
        const int res = drive->config().train.motor.encoderResolution;
        QVERIFY(!client.write32(RegisterId::TargetVelocity, kinco::rpmToDec(rpm, res)));
    }
    double motorRpm() const { return drive->snapshot().motorSpeed / kRpm; }
    std::int64_t plantIncrements() const
    {
        const auto &t = drive->config().train;
        return kinco::jointAngleToIncrements(bench.axisState(0).angle, t.gear.ratio, t.motor.encoderResolution);
    }

    DriveBench bench;
    std::shared_ptr<SimulatedKincoDrive> drive;
    PduClient client;
};

} // namespace

class TestSimulatedDrive : public QObject
{
    Q_OBJECT

private slots:
    void config_outOfRange_isRefusedWithTheFieldName()
    {
        SimulatedKincoDriveConfig config;
        config.unitId = 0;
        try {
            SimulatedKincoDrive drive(config);
            QFAIL("no exception");
        } catch (const std::invalid_argument &e) {
            QVERIFY(QByteArray(e.what()).contains("unitId"));
        }
    }

    void enableSequence_followsDs402()
    {
        Rig rig;
        PduClient &c = rig.client;
        QCOMPARE(c.read16(RegisterId::Statusword), std::uint16_t{0x0050}); // switch-on disabled, voltage on
        QCOMPARE(c.read16(RegisterId::ErrorState), std::uint16_t{0});
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::EnableOperation));
        QCOMPARE(int(c.state()), int(ds402::State::SwitchOnDisabled)); // 0x0F needs 0x06 first
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::Shutdown));
        QCOMPARE(c.read16(RegisterId::Statusword), std::uint16_t{0x0031});
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::SwitchOn));
        QCOMPARE(c.read16(RegisterId::Statusword), std::uint16_t{0x0033});
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::EnableOperation));
        QCOMPARE(c.read16(RegisterId::Statusword) & 0x6F, 0x27);
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::Shutdown));
        QCOMPARE(int(c.state()), int(ds402::State::ReadyToSwitchOn));
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::EnableOperation)); // 0x06 → 0x0F directly
        QCOMPARE(int(c.state()), int(ds402::State::OperationEnabled));
        QVERIFY(!c.write(RegisterId::Controlword, ds402::control::DisableVoltage));
        QCOMPARE(int(c.state()), int(ds402::State::SwitchOnDisabled));
        QCOMPARE(c.read16(RegisterId::Controlword), std::uint16_t{0});
    }

    void torque_isZeroUnlessOperationEnabled()
    {
        Rig rig;
        QVERIFY(!rig.client.write(RegisterId::OperationMode, 3));
        rig.setRpm(1000.0);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::SwitchOn));
        rig.seconds(0.2);
        QCOMPARE(rig.bench.axisState(0).motorTorque, 0.0);
        QCOMPARE(rig.bench.axisState(0).velocity, 0.0);
    }

    void exceptions_followThePolicy()
    {
        Rig rig;
        PduClient &c = rig.client;
        QCOMPARE(c.read(0x1234, 1).exception, std::optional(ExceptionCode::IllegalDataAddress)); // gap
        QCOMPARE(c.read(0x3100, 2).exception, std::optional(ExceptionCode::IllegalDataAddress)); // across a gap
        QCOMPARE(c.read(0x3700, 1).exception, std::optional(ExceptionCode::IllegalDataAddress)); // half an object
        QCOMPARE(c.read(0x3701, 1).exception, std::optional(ExceptionCode::IllegalDataAddress));
        QCOMPARE(c.write(0x3200, 0x0F), std::optional(ExceptionCode::IllegalDataAddress));      // read-only
        QCOMPARE(c.write(0x6F00, 1), std::optional(ExceptionCode::IllegalDataAddress));         // FC06 to 32-bit
        QCOMPARE(c.write(RegisterId::OperationMode, 7), std::optional(ExceptionCode::IllegalDataValue));
        QCOMPARE(c.write(RegisterId::OperationMode, 4), std::optional(ExceptionCode::IllegalDataValue)); // not simulated
        QCOMPARE(c.write(RegisterId::InvertDirection, 2), std::optional(ExceptionCode::IllegalDataValue));
        QCOMPARE(c.write(RegisterId::StoreParameters, 5), std::optional(ExceptionCode::IllegalDataValue));
        QCOMPARE(c.write32(RegisterId::ProfileAcceleration, 0), std::optional(ExceptionCode::IllegalDataValue));
        // Read input registers: not served.
        const auto fc4 = c.decode(modbus::Bytes{0x04, 0x37, 0x00, 0x00, 0x02}, 0x04);
        QCOMPARE(fc4.functionByte, std::uint8_t{0x84});
        QCOMPARE(fc4.exception, std::optional(ExceptionCode::IllegalFunction));
        // All or nothing: controlword + the gap behind it.
        QCOMPARE(c.decode(modbus::encodeRequestPdu(modbus::WriteMultipleRegistersRequest{0x3100, {6, 0}}), 0x10).exception,
                 std::optional(ExceptionCode::IllegalDataAddress));
        QCOMPARE(int(c.state()), int(ds402::State::SwitchOnDisabled));
        QCOMPARE(c.read16(RegisterId::Statusword), std::uint16_t{0x0050});
        QCOMPARE(c.read(0x3200, 1).functionByte, std::uint8_t{0x03});
        QCOMPARE(c.read(0x1234, 1).functionByte, std::uint8_t{0x83}); // standard style
    }

    void exceptions_alternativePolicies()
    {
        SimulatedKincoDriveConfig config;
        config.registers.exceptionStyle = modbus::ExceptionStyle::KincoManual;
        config.registers.acknowledgeReadOnlyWrites = true;
        config.registers.allowPartialObjectAccess = true;
        config.registers.readOnlyWrite = ExceptionCode::IllegalFunction;
        config.registers.signExtendOperationMode = false;
        Rig rig(config);
        PduClient &c = rig.client;
        QCOMPARE(c.read(0x1234, 1).functionByte, std::uint8_t{0x81}); // as the Kinco manuals print it
        QVERIFY(!c.write(0x3200, 0x0F));                               // acknowledged and ignored
        QCOMPARE(c.read16(RegisterId::Statusword), std::uint16_t{0x0050});
        QVERIFY(!c.write(0x6F00, 0x4E82));                             // low word only
        QVERIFY(!c.write(0x6F01, 0x001B));                             // high word only
        QCOMPARE(c.read32(RegisterId::TargetVelocity), 0x001B4E82);
        QCOMPARE(c.read(0x6F01, 1).values, (std::vector<std::uint16_t>{0x001B}));
        QVERIFY(!c.write(RegisterId::OperationMode, 0xFFFD));
        QCOMPARE(c.read16(RegisterId::OperationMode), std::uint16_t{0x00FD});

        SimulatedKincoDriveConfig strict;
        strict.registers.readOnlyWrite = ExceptionCode::IllegalFunction;
        Rig other(strict);
        QCOMPARE(other.client.write(0x1F00, 0), std::optional(ExceptionCode::IllegalFunction));
    }

    void broadcastWrites_areExecutedAndNeverAnswered()
    {
        Rig rig;
        const auto write = modbus::encodeRequestPdu(modbus::WriteSingleRegisterRequest{0x3100, 0x06});
        QVERIFY(!rig.drive->handleRequestPdu(write, true));
        QCOMPARE(int(rig.client.state()), int(ds402::State::ReadyToSwitchOn));
        const auto read = modbus::encodeRequestPdu(modbus::ReadHoldingRegistersRequest{0x3200, 1});
        QVERIFY(!rig.drive->handleRequestPdu(read, true));
    }

    void velocityMode_rampsAndReachesTheCommandedSpeed()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(1000.0);
        rig.seconds(0.05);
        // Profile acceleration 100 rps/s: the ramp is at 300 rpm after 50 ms; the loop lags ~10 ms.
        QVERIFY2(rig.motorRpm() > 200.0 && rig.motorRpm() < 310.0, qPrintable(QString::number(rig.motorRpm())));
        rig.seconds(0.95);
        QVERIFY2(std::abs(rig.motorRpm() - 1000.0) < 5.0, qPrintable(QString::number(rig.motorRpm())));
        QVERIFY(std::abs(rig.bench.axisState(0).velocity - 1000.0 * kRpm / 50.0) < 0.01);
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::TargetReachedBit);
        const std::int32_t dec = rig.client.read32(RegisterId::ActualSpeed);
        QVERIFY(std::abs(kinco::decToRpm(dec, 10000) - 1000.0) < 5.0);
        // Viscous friction 1 N·m·s/rad at 2.09 rad/s through 1:50, η = 0.92: 0.0455 N·m at the motor.
        const DriveSnapshot s = rig.drive->snapshot();
        QVERIFY2(std::abs(s.motorTorque - 2.0944 / (50 * 0.92)) < 0.005, qPrintable(QString::number(s.motorTorque)));
        QVERIFY(std::abs(s.jointTorque - 50 * 0.92 * s.motorTorque) < 1e-9); // motoring: N η τ
        const double amps = s.motorTorque / rig.drive->config().train.motor.torqueConstant;
        QCOMPARE(int(s.actualCurrentUnits), int(std::lround(amps * kinco::currentUnitsPerAmp(21.0))));
    }

    void velocityImmediateMode_skipsTheRamp()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::VelocityImmediate);
        QCOMPARE(rig.client.read16(RegisterId::OperationMode), std::uint16_t{0xFFFD});
        rig.setRpm(1000.0);
        rig.seconds(0.05);
        QVERIFY2(rig.motorRpm() > 950.0, qPrintable(QString::number(rig.motorRpm())));
    }

    void currentLimit_capsTheTorqueAtPeak()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::VelocityImmediate);
        rig.setRpm(3000.0);
        rig.seconds(0.003);
        const DriveSnapshot s = rig.drive->snapshot();
        QCOMPARE(s.motorTorque, 7.1);
        QVERIFY(std::abs(s.current - 7.1 / (2.39 / 4.8)) < 1e-9);
        // Speed above the max-speed register is clamped.
        QVERIFY(!rig.client.write(RegisterId::MaxSpeed, 1500));
        rig.seconds(0.5);
        QVERIFY2(std::abs(rig.motorRpm() - 1500.0) < 10.0, qPrintable(QString::number(rig.motorRpm())));
    }

    void positionRegister_matchesThePlant()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(600.0);
        rig.seconds(0.5);
        // While moving the register lags the plant by one 1 ms step.
        const double stepIncrements = 600.0 / 60.0 * 10000 * 0.001;
        QVERIFY(std::abs(static_cast<double>(rig.client.read32(RegisterId::ActualPosition) - rig.plantIncrements()))
                <= stepIncrements + 1.0);
        rig.setRpm(0.0);
        rig.seconds(0.5);
        QCOMPARE(std::int64_t{rig.client.read32(RegisterId::ActualPosition)}, rig.plantIncrements());
        QVERIFY(rig.plantIncrements() > 40000);
        rig.drive->injectEncoderJump(1234);
        QCOMPARE(std::int64_t{rig.client.read32(RegisterId::ActualPosition)}, rig.plantIncrements() + 1234);
        rig.seconds(0.01);
        QVERIFY(std::abs(rig.client.read32(RegisterId::ActualPosition) - rig.plantIncrements() - 1234) <= 1);
    }

    void positionRegister_wrapsAt32Bits()
    {
        Rig rig;
        rig.drive->update(0.001, DriveFeedback{0.0, 0.0, std::int64_t{0x7FFFFFFF} + 10});
        QCOMPARE(rig.client.read32(RegisterId::ActualPosition), std::int32_t(-2147483647 + 8));
    }

    void invertDirection_flipsEveryDriveSideSign()
    {
        Rig rig;
        QVERIFY(!rig.client.write(RegisterId::InvertDirection, 1));
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(500.0);
        rig.seconds(0.5);
        QVERIFY(rig.bench.axisState(0).velocity < -0.9 * 500.0 * kRpm / 50.0);
        QVERIFY(rig.client.read32(RegisterId::ActualSpeed) > 0);
        QVERIFY(rig.client.read32(RegisterId::ActualPosition) > 0);
        QVERIFY(rig.plantIncrements() < 0);
    }

    void overCurrent_stalledAtTheLimit_tripsAndTurnsTorqueOff()
    {
        Rig rig;
        rig.bench.setLoadTorque(0, -1000.0); // more than 7.1 N·m × 50 × 0.92 can hold
        rig.enable(kinco::OperationMode::VelocityImmediate);
        rig.setRpm(1000.0);
        rig.seconds(0.45);
        QCOMPARE(int(rig.client.state()), int(ds402::State::OperationEnabled));
        rig.seconds(0.1);
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault));
        const std::uint16_t error = rig.client.read16(RegisterId::ErrorState);
        QVERIFY(error & kinco::error_bit::OverCurrent);
        QVERIFY(!(error & kinco::error_bit::MotorI2t));
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::FaultBit);
        rig.seconds(0.01);
        QCOMPARE(rig.bench.axisState(0).motorTorque, 0.0);
        QCOMPARE(rig.drive->snapshot().actualCurrentUnits, std::int16_t{0});
    }

    void i2t_tripsAtThePredictedTime_andResetWaitsForCooling()
    {
        SimulatedKincoDriveConfig config;
        config.alarms.i2tTimeConstant = 5.0;
        Rig rig(config);
        // Lift a load that needs about twice the rated motor torque, slowly (motoring: N η τ).
        const double load = 2.0 * 2.39 * 50 * 0.92;
        rig.bench.setLoadTorque(0, -load);
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(100.0);
        rig.seconds(0.3);
        // i² → I² once the speed has settled; the image x' = (i² − x)/τ trips at −τ ln(1 − I_rated²/I²).
        const double current = rig.drive->snapshot().current;
        QVERIFY2(current > 1.9 * 4.8 && current < 2.1 * 4.8, qPrintable(QString::number(current)));
        const double predicted = -5.0 * std::log(1.0 - std::pow(4.8 / current, 2));
        double tripped = 0.0;
        for (int ms = 301; ms <= 4000 && tripped == 0.0; ++ms) {
            rig.bench.step();
            if (rig.drive->snapshot().state == ds402::State::Fault)
                tripped = ms / 1000.0;
        }
        QVERIFY2(std::abs(tripped - predicted) < 0.05 * predicted,
                 qPrintable(QStringLiteral("tripped %1 s, predicted %2 s").arg(tripped).arg(predicted)));
        QCOMPARE(rig.client.read16(RegisterId::ErrorState), kinco::error_bit::MotorI2t);
        rig.bench.setLoadTorque(0, 0.0);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::FaultReset));
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault)); // still hot
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::WarningBit);
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0));
        rig.seconds(1.0);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::FaultReset));
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault)); // x > 0.8 × limit until τ ln(1/0.8) = 1.12 s
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0));
        rig.seconds(0.2);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::FaultReset));
        QCOMPARE(int(rig.client.state()), int(ds402::State::SwitchOnDisabled));
        QCOMPARE(rig.client.read16(RegisterId::ErrorState), std::uint16_t{0});
    }

    void faultReset_needsARisingEdge_andTheDriveCanBeEnabledAgain()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::Velocity);
        rig.drive->injectAlarm(kinco::error_bit::OverVoltage);
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault));
        QCOMPARE(rig.client.read16(RegisterId::ErrorState), kinco::error_bit::OverVoltage);
        QCOMPARE(rig.client.read16(RegisterId::Statusword), std::uint16_t{0x0018});
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::EnableOperation));
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault)); // no reset without bit 7
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0x0086));   // bit 7 rises
        QCOMPARE(int(rig.client.state()), int(ds402::State::SwitchOnDisabled));
        QCOMPARE(rig.client.read16(RegisterId::ErrorState), std::uint16_t{0});
        rig.drive->injectAlarm(kinco::error_bit::MotorTemperature);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::FaultReset)); // 0x86 → 0x80: no edge
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault));
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0));
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::FaultReset));
        QCOMPARE(int(rig.client.state()), int(ds402::State::SwitchOnDisabled));
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(300.0);
        rig.seconds(0.5);
        QVERIFY(std::abs(rig.motorRpm() - 300.0) < 5.0);
    }

    void quickStop_brakesThenDisables()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(1000.0);
        rig.seconds(0.5);
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::QuickStop));
        QCOMPARE(int(rig.client.state()), int(ds402::State::QuickStopActive));
        QCOMPARE(rig.client.read16(RegisterId::Statusword) & ds402::status::QuickStopBit, 0);
        rig.seconds(0.02); // 500 rps/s: 1000 rpm takes 33 ms
        QVERIFY(rig.motorRpm() > 100.0 && rig.motorRpm() < 700.0);
        rig.seconds(0.1);
        QCOMPARE(int(rig.client.state()), int(ds402::State::SwitchOnDisabled));
        QVERIFY(std::abs(rig.motorRpm()) < 5.0);

        SimulatedKincoDriveConfig holding;
        holding.quickStopHolds = true;
        Rig held(holding);
        held.enable(kinco::OperationMode::Velocity);
        held.setRpm(500.0);
        held.seconds(0.3);
        QVERIFY(!held.client.write(RegisterId::Controlword, ds402::control::QuickStop));
        held.seconds(0.2);
        QCOMPARE(int(held.client.state()), int(ds402::State::QuickStopActive));
        QVERIFY(!held.client.write(RegisterId::Controlword, ds402::control::EnableOperation));
        QCOMPARE(int(held.client.state()), int(ds402::State::OperationEnabled));
    }

    void profilePosition_movesToAbsoluteAndRelativeTargets()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::ProfilePosition);
        QVERIFY(!rig.client.write32(RegisterId::TargetPosition, 100000));
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0x2F));
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::StartAbsoluteMove));
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::SetPointAcknowledgeBit);
        rig.seconds(0.1);
        QVERIFY(!(rig.client.read16(RegisterId::Statusword) & ds402::status::TargetReachedBit));
        rig.seconds(1.4); // 10 turns at 1000 rpm with 100 rps/s ramps: ≈ 0.77 s
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::TargetReachedBit);
        QVERIFY(std::abs(rig.client.read32(RegisterId::ActualPosition) - 100000) <= 100);
        QVERIFY(!rig.client.write32(RegisterId::TargetPosition, -50000));
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0x4F));
        QVERIFY(!(rig.client.read16(RegisterId::Statusword) & ds402::status::SetPointAcknowledgeBit));
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::StartRelativeMove));
        rig.seconds(1.5);
        QVERIFY(std::abs(rig.client.read32(RegisterId::ActualPosition) - 50000) <= 100);
        QCOMPARE(rig.client.read16(RegisterId::ErrorState), std::uint16_t{0});
    }

    void profilePosition_blockedJoint_tripsOnFollowingError()
    {
        Rig rig;
        rig.bench.setLoadTorque(0, -1000.0);
        rig.enable(kinco::OperationMode::ProfilePosition);
        QVERIFY(!rig.client.write32(RegisterId::TargetPosition, 500000));
        QVERIFY(!rig.client.write(RegisterId::Controlword, 0x2F));
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::StartAbsoluteMove));
        rig.seconds(0.4);
        QCOMPARE(int(rig.client.state()), int(ds402::State::Fault));
        const std::uint16_t error = rig.client.read16(RegisterId::ErrorState);
        QVERIFY(error & kinco::error_bit::FollowingError);
        QVERIFY(!(error & kinco::error_bit::OverCurrent));
        QVERIFY(rig.client.read16(RegisterId::Statusword) & ds402::status::FollowingErrorBit);
    }

    void storeParameters_survivesAPowerCycle()
    {
        Rig rig;
        QCOMPARE(rig.client.read16(RegisterId::MaxSpeed), std::uint16_t{3000});
        QVERIFY(!rig.client.write(RegisterId::MaxSpeed, 2000));
        QVERIFY(!rig.client.write(RegisterId::StoreParameters, kinco::kStoreAllParameters));
        QCOMPARE(rig.client.read16(RegisterId::StoreParameters), std::uint16_t{0});
        QVERIFY(!rig.client.write(RegisterId::MaxSpeed, 1500));
        QVERIFY(!rig.client.write(RegisterId::Controlword, ds402::control::Shutdown));
        rig.drive->powerCycle();
        QCOMPARE(rig.client.read16(RegisterId::MaxSpeed), std::uint16_t{2000});
        QCOMPARE(int(rig.client.state()), int(ds402::State::SwitchOnDisabled));
        QCOMPARE(rig.drive->snapshot().storeCount, std::uint64_t{1});
    }

    void firstVersion_directDriveTripsWhereTheGearboxHolds()
    {
        // The paper: without a gearbox the drive tripped holding the loaded arm. 10 N·m of gravity at
        // the joint is 1.7 × the Bonmet's rated torque (I²t), and 0.22 N·m at the geared Kinco motor.
        SimulatedKincoDriveConfig direct;
        direct.train = bonmetDirectDrive();
        direct.alarms.i2tTimeConstant = 2.0;
        Rig bonmet(direct, 0.05);
        bonmet.bench.setLoadTorque(0, -10.0);
        bonmet.enable(kinco::OperationMode::Velocity);
        bonmet.setRpm(0.0);
        bonmet.seconds(1.5);
        QCOMPARE(int(bonmet.client.state()), int(ds402::State::Fault));
        QCOMPARE(bonmet.client.read16(RegisterId::ErrorState), kinco::error_bit::MotorI2t);

        SimulatedKincoDriveConfig geared;
        geared.alarms.i2tTimeConstant = 2.0;
        Rig kincoRig(geared, 0.05);
        kincoRig.bench.setLoadTorque(0, -10.0);
        kincoRig.enable(kinco::OperationMode::Velocity);
        kincoRig.setRpm(0.0);
        kincoRig.seconds(3.0);
        QCOMPARE(int(kincoRig.client.state()), int(ds402::State::OperationEnabled));
        QVERIFY(std::abs(kincoRig.bench.axisState(0).velocity) < 1e-3);
        // Holding still, the gear's loss sits between the motoring (η) and back-driven (1/η) cases.
        const double holding = kincoRig.drive->snapshot().motorTorque;
        QVERIFY2(holding > 10.0 * 0.92 / 50 - 1e-3 && holding < 10.0 / (50 * 0.92) + 1e-3, qPrintable(QString::number(holding)));
    }

    void backlash_separatesMotorEncoderAndJointOnReversal()
    {
        SimulatedKincoDriveConfig config;
        config.train.gear.backlash = 5.0 * kArcMinute;
        Rig rig(config);
        const double halfGap = 0.5 * 50 * 5.0 * kArcMinute;                   // [motor rad]
        const double incPerMotorRad = 10000 / (2.0 * std::numbers::pi);        // half gap ≈ 58 increments
        // The register is sampled before the last plant step: correct for one step of motion.
        const auto encoderMinusJoint = [&] {
            const double lag = rig.bench.axisState(0).velocity * 0.001 * 50 * incPerMotorRad;
            return rig.client.read32(RegisterId::ActualPosition) - (static_cast<double>(rig.plantIncrements()) - lag);
        };
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(300.0);
        rig.seconds(0.5);
        QVERIFY(std::abs(rig.drive->snapshot().play - halfGap) < 1e-12); // the motor leads
        const double forward = encoderMinusJoint();
        QVERIFY2(std::abs(forward - halfGap * incPerMotorRad) < 2.0, qPrintable(QString::number(forward)));
        rig.setRpm(-300.0);
        rig.seconds(1.0);
        QVERIFY(std::abs(rig.drive->snapshot().play + halfGap) < 1e-12); // now it trails
        const double backward = encoderMinusJoint();
        QVERIFY2(std::abs(backward + halfGap * incPerMotorRad) < 2.0, qPrintable(QString::number(backward)));
    }

    void bench_threadStepsInRealTime()
    {
        Rig rig;
        rig.enable(kinco::OperationMode::Velocity);
        rig.setRpm(500.0);
        rig.bench.start();
        QTest::qWait(300);
        rig.bench.stop();
        const auto steps = rig.bench.stepCount();
        QVERIFY2(steps > 200 && steps < 400, qPrintable(QString::number(steps)));
        QVERIFY(rig.bench.axisState(0).velocity > 0.0);
    }
};

QTEST_GUILESS_MAIN(TestSimulatedDrive)
#include "test_simulated_drive.moc"
