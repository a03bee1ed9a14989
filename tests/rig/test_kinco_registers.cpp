// The Kinco register table, unit conversions, word order and the DS402 helpers.

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"

#include <QTest>

#include <cmath>
#include <set>

using namespace deltapick::drives;
using namespace deltapick::drives::kinco;

class TestKincoRegisters : public QObject
{
    Q_OBJECT

private slots:
    void table_isUniqueSortedAndCoversEveryId()
    {
        std::set<std::uint16_t> addresses;
        std::set<int> ids;
        std::uint32_t previousEnd = 0;
        for (const RegisterInfo &r : registerTable()) {
            QVERIFY(addresses.insert(r.address).second);
            QVERIFY(ids.insert(int(r.id)).second);
            QVERIFY(r.address >= previousEnd);
            QVERIFY(r.words == 1 || r.words == 2);
            previousEnd = r.address + r.words;
            QCOMPARE(&registerInfo(r.id), &r);
        }
        QCOMPARE(ids.size(), std::size_t{int(RegisterId::StoreParameters) + 1});
    }

    void table_hasTheDocumentedAddresses_data()
    {
        QTest::addColumn<int>("id");
        QTest::addColumn<int>("address");
        QTest::addColumn<int>("words");
        QTest::addColumn<bool>("writable");
        QTest::newRow("controlword") << int(RegisterId::Controlword) << 0x3100 << 1 << true;
        QTest::newRow("statusword") << int(RegisterId::Statusword) << 0x3200 << 1 << false;
        QTest::newRow("operation mode") << int(RegisterId::OperationMode) << 0x3500 << 1 << true;
        QTest::newRow("actual position") << int(RegisterId::ActualPosition) << 0x3700 << 2 << false;
        QTest::newRow("actual speed") << int(RegisterId::ActualSpeed) << 0x3B00 << 2 << false;
        QTest::newRow("actual current") << int(RegisterId::ActualCurrent) << 0x3E00 << 1 << false;
        QTest::newRow("target velocity") << int(RegisterId::TargetVelocity) << 0x6F00 << 2 << true;
        QTest::newRow("target position") << int(RegisterId::TargetPosition) << 0x4000 << 2 << true;
        QTest::newRow("max speed") << int(RegisterId::MaxSpeed) << 0x4900 << 1 << true;
        QTest::newRow("profile acc") << int(RegisterId::ProfileAcceleration) << 0x4B00 << 2 << true;
        QTest::newRow("profile dec") << int(RegisterId::ProfileDeceleration) << 0x4C00 << 2 << true;
        QTest::newRow("invert direction") << int(RegisterId::InvertDirection) << 0x4700 << 1 << true;
        QTest::newRow("error state") << int(RegisterId::ErrorState) << 0x1F00 << 1 << false;
        QTest::newRow("store parameters") << int(RegisterId::StoreParameters) << 0x2910 << 1 << true;
    }
    void table_hasTheDocumentedAddresses()
    {
        QFETCH(int, id);
        QFETCH(int, address);
        QFETCH(int, words);
        QFETCH(bool, writable);
        const RegisterInfo &r = registerInfo(RegisterId(id));
        QCOMPARE(int(r.address), address);
        QCOMPARE(int(r.words), words);
        QCOMPARE(r.access == Access::ReadWrite, writable);
    }

    void findRegister_knowsSecondWordsAndGaps()
    {
        const auto low = findRegister(0x3700);
        QVERIFY(low);
        QCOMPARE(low->info->id, RegisterId::ActualPosition);
        QCOMPARE(int(low->wordOffset), 0);
        const auto high = findRegister(0x3701);
        QVERIFY(high);
        QCOMPARE(high->info->id, RegisterId::ActualPosition);
        QCOMPARE(int(high->wordOffset), 1);
        QVERIFY(!findRegister(0x3702));
        QVERIFY(!findRegister(0x3101));
        QVERIFY(!findRegister(0x0000));
        QVERIFY(!findRegister(0xFFFF));
    }

    void velocity_decScaling()
    {
        QCOMPARE(decPerRpm(10000), 512.0 * 10000 / 1875);
        QVERIFY(std::abs(decPerRpm(10000) - 2730.6667) < 1e-3);
        QCOMPARE(rpmToDec(3000.0, 10000), 8192000);
        QCOMPARE(rpmToDec(-1.0, 10000), -2731);
        QCOMPARE(rpmToDec(1000.0, 65536), 17895697); // the resolution is a parameter, not 10000
        QVERIFY(std::abs(decToRpm(8192000, 10000) - 3000.0) < 1e-9);
        QVERIFY(std::abs(jointToMotorRpm(1.0, 50.0) - 477.4648) < 1e-3);
        QVERIFY(std::abs(motorRpmToJoint(3000.0, 50.0) - 6.2832) < 1e-3);
        QCOMPARE(jointVelocityToDec(1.0, 50.0, 10000), rpmToDec(jointToMotorRpm(1.0, 50.0), 10000));
        QVERIFY(std::abs(decToJointVelocity(jointVelocityToDec(2.5, 50.0, 10000), 50.0, 10000) - 2.5) < 1e-5);
        QCOMPARE(rpmToDec(1e12, 10000), std::numeric_limits<std::int32_t>::max());
    }

    void position_incrementsThroughTheGear()
    {
        // 10000 inc/rev × 50 = 500 000 increments per joint turn.
        QCOMPARE(jointAngleToIncrements(2.0 * std::numbers::pi, 50.0, 10000), std::int64_t{500000});
        QCOMPARE(jointAngleToIncrements(-std::numbers::pi, 50.0, 10000), std::int64_t{-250000});
        QVERIFY(std::abs(incrementsToJointAngle(500000, 50.0, 10000) - 2.0 * std::numbers::pi) < 1e-12);
        QCOMPARE(jointAngleToIncrements(1.0, 1.0, 10000), std::int64_t{1592}); // direct drive
    }

    void acceleration_decScaling()
    {
        // rps/s × 65536 × res / 4 000 000: 163.84 DEC per rps/s at 10000.
        QCOMPARE(rpsPerSecondToAccelDec(100.0, 10000), std::uint32_t{16384});
        QVERIFY(std::abs(accelDecToRpsPerSecond(16384, 10000) - 100.0) < 1e-9);
        QCOMPARE(rpsPerSecondToAccelDec(-5.0, 10000), std::uint32_t{0});
    }

    void current_unitsFollowThePublicFormula()
    {
        QVERIFY(std::abs(currentUnitsPerAmp(36.0) - 2048.0 / 36.0 / std::numbers::sqrt2) < 1e-12);
    }

    void words_lowWordFirst_matchesTheManualFrame()
    {
        const auto words = splitLowWordFirst(std::uint32_t{0x001B4E82});
        QCOMPARE(words[0], std::uint16_t{0x4E82});
        QCOMPARE(words[1], std::uint16_t{0x001B});
        QCOMPARE(joinLowWordFirst(0x4E82, 0x001B), std::uint32_t{0x001B4E82});
        const auto negative = splitLowWordFirst(std::int32_t{-2});
        QCOMPARE(negative[0], std::uint16_t{0xFFFE});
        QCOMPARE(negative[1], std::uint16_t{0xFFFF});
        QCOMPARE(joinLowWordFirstSigned(0xFFFE, 0xFFFF), -2);
    }

    void operationMode_bothEncodingsOfMinusThree()
    {
        QCOMPARE(encodeOperationMode(-3, true), std::uint16_t{0xFFFD});
        QCOMPARE(encodeOperationMode(-3, false), std::uint16_t{0x00FD});
        QCOMPARE(encodeOperationMode(3), std::uint16_t{3});
        QCOMPARE(decodeOperationMode(0xFFFD), std::optional<std::int8_t>(-3));
        QCOMPARE(decodeOperationMode(0x00FD), std::optional<std::int8_t>(-3));
        QCOMPARE(decodeOperationMode(0x0001), std::optional<std::int8_t>(1));
        QVERIFY(!decodeOperationMode(0x0180));
    }

    void ds402_commandsDecode_data()
    {
        QTest::addColumn<int>("controlword");
        QTest::addColumn<int>("command");
        QTest::newRow("0x06 shutdown") << 0x06 << int(ds402::Command::Shutdown);
        QTest::newRow("0x07 switch on") << 0x07 << int(ds402::Command::SwitchOn);
        QTest::newRow("0x0F enable") << 0x0F << int(ds402::Command::EnableOperation);
        QTest::newRow("0x2F enable (PP)") << 0x2F << int(ds402::Command::EnableOperation);
        QTest::newRow("0x0B quick stop") << 0x0B << int(ds402::Command::QuickStop);
        QTest::newRow("0x02 quick stop") << 0x02 << int(ds402::Command::QuickStop);
        QTest::newRow("0x00 disable voltage") << 0x00 << int(ds402::Command::DisableVoltage);
        QTest::newRow("0x0D disable voltage") << 0x0D << int(ds402::Command::DisableVoltage);
        QTest::newRow("0x80 fault reset") << 0x80 << int(ds402::Command::FaultReset);
    }
    void ds402_commandsDecode()
    {
        QFETCH(int, controlword);
        QFETCH(int, command);
        QCOMPARE(int(ds402::decodeCommand(static_cast<std::uint16_t>(controlword))), command);
    }

    void ds402_statuswordDecodesEveryState()
    {
        using ds402::State;
        for (const State s : {State::NotReadyToSwitchOn, State::SwitchOnDisabled, State::ReadyToSwitchOn,
                              State::SwitchedOn, State::OperationEnabled, State::QuickStopActive,
                              State::FaultReactionActive, State::Fault}) {
            const std::uint16_t word = ds402::stateBits(s) | ds402::status::VoltageEnabledBit
                                     | ds402::status::TargetReachedBit;
            const ds402::StatusInfo info = ds402::decodeStatusword(word);
            QCOMPARE(int(info.state), int(s));
            QVERIFY(info.voltageEnabled);
            QVERIFY(info.targetReached);
        }
        // Values seen on Kinco drives: 0x0437 = operation enabled + target reached.
        QCOMPARE(int(ds402::decodeStatusword(0x0437).state), int(State::OperationEnabled));
        QCOMPARE(int(ds402::decodeStatusword(0x0050).state), int(State::SwitchOnDisabled));
        QCOMPARE(int(ds402::decodeStatusword(0x0018).state), int(State::Fault));
        QVERIFY(ds402::decodeStatusword(0x2000).followingError);
    }

    void errorBits_haveNames()
    {
        QCOMPARE(QByteArray(errorBitName(error_bit::OverCurrent)), QByteArray("over-current"));
        QCOMPARE(QByteArray(errorBitName(error_bit::MotorI2t)), QByteArray("motor I2t"));
        QCOMPARE(QByteArray(errorBitName(error_bit::FollowingError)), QByteArray("following error"));
        QCOMPARE(QByteArray(errorBitName(0x0003)), QByteArray("unknown"));
    }
};

QTEST_GUILESS_MAIN(TestKincoRegisters)
#include "test_kinco_registers.moc"
