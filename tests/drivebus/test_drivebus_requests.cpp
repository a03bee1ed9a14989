// Requests to Kinco drives: velocity in DEC, low word first, through direction and gear; positions
// back to joint angles through the zero offset; counter unwrapping; bus configuration validation; an
// answer whose shape does not fit its request (a late answer to another request).
#include "core/drivebus/bus_config.h"
#include "core/drivebus/kinco_requests.h"
#include "core/drivebus/reply_match.h"

#include <QTest>

using namespace deltapick::drivebus;

class TestDrivebusRequests : public QObject
{
    Q_OBJECT

private:
    static DriveBusConfig fourDriveBus()
    {
        DriveBusConfig bus;
        bus.portName = QStringLiteral("/dev/ttyUSB0");
        for (int i = 0; i < 4; ++i) {
            DriveChannelConfig d;
            d.slaveId = i + 1;
            d.joint = i;
            bus.drives << d;
        }
        return bus;
    }

private slots:
    void velocity_isDecLowWordFirst()
    {
        DriveChannelConfig d; // 10000 inc/rev, 1:50
        // 1 joint rad/s = 477.46 motor rpm = 477.46 × 2730.67 DEC = 1 303 797 DEC = 0x0013_E4F5.
        const QModbusDataUnit u = writeVelocityRequest(d, 1.0);
        QCOMPARE(u.startAddress(), 0x6F00);
        QCOMPARE(u.valueCount(), qsizetype(2));
        const std::uint32_t dec = (std::uint32_t(u.value(1)) << 16) | u.value(0);
        QVERIFY(std::abs(double(dec) - 1.0 * 50 * 60 / (2 * M_PI) * 512 * 10000 / 1875) <= 1.0);
        d.direction = -1;
        const QModbusDataUnit r = writeVelocityRequest(d, 1.0);
        const auto signedDec = std::int32_t((std::uint32_t(r.value(1)) << 16) | r.value(0));
        QCOMPARE(signedDec, -std::int32_t(dec));
    }

    void position_roundTripsThroughOffsetAndDirection()
    {
        DriveChannelConfig d;
        d.zeroOffset = 123456;
        d.direction = -1;
        const double theta = 0.7;
        const std::int64_t inc = d.zeroOffset - std::int64_t(std::llround(theta * 50 * 10000 / (2 * M_PI)));
        QVERIFY(std::abs(jointAngleFromIncrements(d, inc) - theta) < 2 * M_PI / (50 * 10000));
    }

    void positionReply_decodesSigned32()
    {
        QModbusDataUnit u(QModbusDataUnit::HoldingRegisters, 0x3700, 2);
        u.setValue(0, 0xFFFE); // low word
        u.setValue(1, 0xFFFF);
        QCOMPARE(decodePositionIncrements(u).value(), -2);
        QModbusDataUnit wrong(QModbusDataUnit::HoldingRegisters, 0x3200, 1);
        QVERIFY(!decodePositionIncrements(wrong).has_value());
    }

    void counter_unwrapsAcross32Bits()
    {
        const std::int64_t near = std::int64_t(INT32_MAX) - 5;
        QCOMPARE(unwrapCounter(INT32_MIN + 4, near), std::int64_t(INT32_MAX) + 5);
        QCOMPARE(unwrapCounter(-3, 2), std::int64_t(-3));
        const std::int64_t big = 10'000'000'000LL;
        QCOMPARE(unwrapCounter(std::int32_t(std::uint32_t(big + 7)), big), big + 7);
    }

    void validate_acceptsGoodBus()
    {
        QCOMPARE(validate({fourDriveBus()}, 4), QString());
    }

    void validate_namesTheBadField_data()
    {
        QTest::addColumn<int>("which");
        QTest::addColumn<QString>("expected");
        QTest::newRow("slave id") << 0 << QStringLiteral("buses[0].drives[1].slaveId = 300");
        QTest::newRow("duplicate joint") << 1 << QStringLiteral("buses[0].drives[3].joint = 0");
        QTest::newRow("baud") << 2 << QStringLiteral("buses[0].baud = 12345");
        QTest::newRow("timeout") << 3 << QStringLiteral("buses[0].timeoutMs = 5");
        QTest::newRow("port") << 4 << QStringLiteral("buses[0].portName");
        QTest::newRow("direction") << 5 << QStringLiteral("buses[0].drives[0].direction = 0");
    }
    void validate_namesTheBadField()
    {
        QFETCH(int, which);
        QFETCH(QString, expected);
        DriveBusConfig bus = fourDriveBus();
        switch (which) {
        case 0: bus.drives[1].slaveId = 300; break;
        case 1: bus.drives[3].joint = 0; break;
        case 2: bus.baud = 12345; break;
        case 3: bus.timeoutMs = 5; break;
        case 4: bus.portName.clear(); break;
        case 5: bus.drives[0].direction = 0; break;
        }
        const QString why = validate({bus}, 4);
        QVERIFY2(why.startsWith(expected), qPrintable(why));
    }

    void physicalLimit_matchesTheBusBudget()
    {
        DriveBusConfig bus = fourDriveBus();
        bus.driveLatencyUs = 0;
        bus.baud = 115200;
        QVERIFY(std::abs(physicalCycleLimit(bus) - 0.0412) < 0.0005); // drives-modbus.md: 41.2 ms
        bus.baud = 19200;
        QVERIFY(std::abs(physicalCycleLimit(bus) - 0.1083) < 0.001);  // 108.3 ms
    }

    void answerOfAnotherShape_doesNotFitTheRequest()
    {
        const Transaction status{Transaction::Kind::Read, 0, readStatuswordRequest()};
        QModbusDataUnit answer = readStatuswordRequest();
        answer.setValue(0, 0x0237);
        QVERIFY(replyMismatch(status, answer).isEmpty());
        // A position read's answer (two registers) taken for the statusword read's, as CI saw.
        QModbusDataUnit twoRegisters(QModbusDataUnit::HoldingRegisters, answer.startAddress(), 2);
        QCOMPARE(replyMismatch(status, twoRegisters), QStringLiteral("2 registers in the answer to a read of 1"));
        const Transaction position{Transaction::Kind::Read, 0, readPositionRequest()};
        QCOMPARE(replyMismatch(position, answer), QStringLiteral("1 register in the answer to a read of 2"));

        const Transaction shutdown{Transaction::Kind::Write, 0, writeControlwordRequest(0x06)};
        QVERIFY(replyMismatch(shutdown, writeControlwordRequest(0x06)).isEmpty());
        QCOMPARE(replyMismatch(shutdown, writeControlwordRequest(0x0F)), QStringLiteral("an echo of value 0x000f for a write of 0x0006"));
        QVERIFY(replyMismatch(shutdown, writeOperationModeRequest(3)).startsWith(QLatin1String("an echo of register ")));
        DriveChannelConfig d;
        const Transaction velocity{Transaction::Kind::Write, 0, writeVelocityRequest(d, 0.5)};
        // FC10's echo: the first register and the count, no values.
        QVERIFY(replyMismatch(velocity, QModbusDataUnit(QModbusDataUnit::HoldingRegisters, velocity.unit.startAddress(), 2)).isEmpty());
        QVERIFY(!replyMismatch(velocity, QModbusDataUnit(QModbusDataUnit::HoldingRegisters, velocity.unit.startAddress(), 1)).isEmpty());
    }
};

QTEST_GUILESS_MAIN(TestDrivebusRequests)
#include "test_drivebus_requests.moc"
