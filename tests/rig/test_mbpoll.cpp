// A standard Modbus master against the virtual drives: Debian's mbpoll (libmodbus) on the pty path,
// exactly as docs/virtual-drives.md tells an integrator to run it. mbpoll uses 1-based references
// (-r 12801 is protocol address 0x3200) and, for -t 4:int, low word first (Kinco's order).

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/drives/kinco_units.h"
#include "core/rig/bus/rtu_bus_server.h"
#include "core/rig/drive/drive_bench.h"

#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTest>

#include <memory>

using namespace deltapick;
using namespace deltapick::rig;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;
using kinco::RegisterId;

namespace {

struct MbpollRun
{
    int exitCode = -1;
    QString output;
    QList<qint64> values; ///< the values printed as "[ref]: value", in order
};

class TestMbpoll : public QObject
{
    Q_OBJECT

private:
    QString m_mbpoll;
    std::unique_ptr<DriveBench> m_bench;
    std::shared_ptr<SimulatedKincoDrive> m_drive;
    std::unique_ptr<RtuBusServer> m_bus;

    /// mbpoll -m rtu -a 1 -b 19200 -P none -t <type> -r <address + 1> -c <count> -1 <pty> [-- values]
    MbpollRun run(const QString &type, RegisterId id, int count, const QStringList &writeValues = {})
    {
        QStringList args{QStringLiteral("-m"), QStringLiteral("rtu"), QStringLiteral("-a"), QStringLiteral("1"),
                         QStringLiteral("-b"), QStringLiteral("19200"), QStringLiteral("-P"), QStringLiteral("none"),
                         QStringLiteral("-o"), QStringLiteral("0.5"), QStringLiteral("-t"), type, QStringLiteral("-r"),
                         QString::number(kinco::registerAddress(id) + 1)};
        if (writeValues.isEmpty())
            args << QStringLiteral("-c") << QString::number(count);
        args << QStringLiteral("-1") << QString::fromStdString(m_bus->devicePath());
        if (!writeValues.isEmpty())
            args << QStringLiteral("--") << writeValues;
        QProcess process;
        process.setProcessChannelMode(QProcess::MergedChannels);
        process.start(m_mbpoll, args);
        MbpollRun result;
        if (!process.waitForFinished(5000)) {
            process.kill();
            process.waitForFinished();
            return result;
        }
        result.exitCode = process.exitCode();
        result.output = QString::fromLocal8Bit(process.readAll());
        static const QRegularExpression value(QStringLiteral("\\[(\\d+)\\]:\\s+(-?\\d+)"));
        auto it = value.globalMatch(result.output);
        while (it.hasNext())
            result.values << it.next().captured(2).toLongLong();
        return result;
    }

private slots:
    void initTestCase()
    {
        m_mbpoll = QStandardPaths::findExecutable(QStringLiteral("mbpoll"));
        if (m_mbpoll.isEmpty())
            QSKIP("mbpoll is not installed (Debian package mbpoll)");
        m_bench = std::make_unique<DriveBench>();
        m_drive = std::make_shared<SimulatedKincoDrive>();
        m_bench->addAxis(m_drive, benchPlantFor(m_drive->config().train, 0.3, 1.0));
        RtuBusConfig config; // 19200 baud 8N1, 1 ms latency: the Kinco defaults
        m_bus = std::make_unique<RtuBusServer>(config);
        m_bus->addDevice(m_drive);
        m_bus->start();
        m_bench->start();
    }

    void cleanupTestCase()
    {
        if (m_bus)
            m_bus->stop();
        if (m_bench)
            m_bench->stop();
    }

    void readsTheStatusword()
    {
        const MbpollRun r = run(QStringLiteral("4"), RegisterId::Statusword, 1);
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.values, QList<qint64>{0x0050});
    }

    void writesTheEnableSequence_andAVelocity()
    {
        QCOMPARE(run(QStringLiteral("4"), RegisterId::Controlword, 0, {QStringLiteral("6")}).exitCode, 0);
        QCOMPARE(run(QStringLiteral("4"), RegisterId::OperationMode, 0, {QStringLiteral("3")}).exitCode, 0);
        QCOMPARE(run(QStringLiteral("4"), RegisterId::Controlword, 0, {QStringLiteral("15")}).exitCode, 0);
        QCOMPARE(int(m_drive->snapshot().state), int(ds402::State::OperationEnabled));
        const std::int32_t dec = kinco::rpmToDec(-300.0, 10000); // negative: needs "--"
        const MbpollRun w = run(QStringLiteral("4:int"), RegisterId::TargetVelocity, 0, {QString::number(dec)});
        QCOMPARE(w.exitCode, 0);
        QCOMPARE(m_drive->snapshot().targetVelocity, dec);
        QTest::qWait(500);
        QVERIFY(m_bench->axisState(0).velocity < -0.9 * kinco::motorRpmToJoint(300.0, 50.0));
    }

    void readsThePositionInIncrements_lowWordFirst()
    {
        QCOMPARE(run(QStringLiteral("4:int"), RegisterId::TargetVelocity, 0, {QStringLiteral("0")}).exitCode, 0);
        QTest::qWait(400);
        QCOMPARE(run(QStringLiteral("4"), RegisterId::Controlword, 0, {QStringLiteral("6")}).exitCode, 0);
        QTest::qWait(20);
        const std::int64_t plant = kinco::jointAngleToIncrements(m_bench->axisState(0).angle, 50.0, 10000);
        QVERIFY(plant < -10000);
        const MbpollRun words = run(QStringLiteral("4"), RegisterId::ActualPosition, 2);
        QCOMPARE(words.exitCode, 0);
        QCOMPARE(words.values.size(), 2);
        const qint32 fromWords = kinco::joinLowWordFirstSigned(static_cast<std::uint16_t>(words.values[0]),
                                                               static_cast<std::uint16_t>(words.values[1]));
        QVERIFY(std::abs(fromWords - plant) <= 1);
        const MbpollRun integer = run(QStringLiteral("4:int"), RegisterId::ActualPosition, 1);
        QCOMPARE(integer.exitCode, 0);
        QCOMPARE(integer.values, QList<qint64>{fromWords});
    }

    void unknownRegister_isReportedAsIllegalDataAddress()
    {
        QStringList args{QStringLiteral("-m"), QStringLiteral("rtu"), QStringLiteral("-a"), QStringLiteral("1"),
                         QStringLiteral("-b"), QStringLiteral("19200"), QStringLiteral("-P"), QStringLiteral("none"),
                         QStringLiteral("-o"), QStringLiteral("0.5"), QStringLiteral("-t"), QStringLiteral("4"),
                         QStringLiteral("-r"), QString::number(0x1234 + 1), QStringLiteral("-1"),
                         QString::fromStdString(m_bus->devicePath())};
        QProcess process;
        process.setProcessChannelMode(QProcess::MergedChannels);
        process.start(m_mbpoll, args);
        QVERIFY(process.waitForFinished(5000));
        const QString output = QString::fromLocal8Bit(process.readAll());
        QVERIFY2(output.contains(QStringLiteral("Illegal data address")), qPrintable(output));
    }
};

} // namespace

QTEST_GUILESS_MAIN(TestMbpoll)
#include "test_mbpoll.moc"
