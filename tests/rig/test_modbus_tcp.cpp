// The Modbus TCP gateway stand-in on loopback, with Qt's QModbusTcpClient: the same drives as on the
// RTU buses, unit ids, broadcast, gateway exceptions and the optional RS485 timing behind the gateway.

#include "rig_test_support.h"

#include "core/drives/ds402.h"
#include "core/drives/kinco_registers.h"
#include "core/modbus/wire_timing.h"
#include "core/rig/bus/modbus_tcp_server.h"
#include "core/rig/drive/simulated_kinco_drive.h"

#include <QModbusTcpClient>
#include <QTest>

#include <algorithm>
#include <memory>
#include <vector>

using namespace deltapick;
using namespace deltapick::rig;
using namespace deltapick::rig::test;
using namespace std::chrono_literals;
namespace kinco = drives::kinco;
namespace ds402 = drives::ds402;

namespace {

std::vector<std::shared_ptr<SimulatedKincoDrive>> makeDrives(int count)
{
    std::vector<std::shared_ptr<SimulatedKincoDrive>> drives;
    for (int i = 1; i <= count; ++i) {
        SimulatedKincoDriveConfig config;
        config.unitId = static_cast<std::uint8_t>(i);
        drives.push_back(std::make_shared<SimulatedKincoDrive>(config));
    }
    return drives;
}

std::unique_ptr<QModbusTcpClient> connectTo(std::uint16_t port)
{
    auto client = std::make_unique<QModbusTcpClient>();
    client->setConnectionParameter(QModbusDevice::NetworkAddressParameter, QStringLiteral("127.0.0.1"));
    client->setConnectionParameter(QModbusDevice::NetworkPortParameter, int{port});
    client->setTimeout(200);
    client->setNumberOfRetries(0);
    if (!client->connectDevice())
        return nullptr;
    if (!waitUntil([&] { return client->state() == QModbusDevice::ConnectedState; }, 2000))
        return nullptr;
    return client;
}

const quint16 kStatusword = kinco::registerAddress(kinco::RegisterId::Statusword);
const quint16 kControlword = kinco::registerAddress(kinco::RegisterId::Controlword);

} // namespace

class TestModbusTcp : public QObject
{
    Q_OBJECT

private slots:
    void drivesBehindTheGateway_answerByUnitId()
    {
        const auto drives = makeDrives(4);
        ModbusTcpServer server;
        for (const auto &d : drives)
            server.addDevice(d);
        server.start();
        QVERIFY(server.port() != 0);
        auto client = connectTo(server.port());
        QVERIFY(client);
        for (int unit = 1; unit <= 4; ++unit) {
            const ModbusResult r = readHolding(*client, unit, kStatusword, 1);
            QVERIFY(r.ok());
            QCOMPARE(r.values, QList<quint16>{0x0050});
        }
        QVERIFY(writeHolding(*client, 2, kControlword, {ds402::control::Shutdown}).ok());
        QCOMPARE(int(drives[1]->snapshot().state), int(ds402::State::ReadyToSwitchOn));
        QCOMPARE(int(drives[0]->snapshot().state), int(ds402::State::SwitchOnDisabled));
        const ModbusResult bad = readHolding(*client, 1, 0x1234, 1);
        QCOMPARE(bad.exception, QModbusPdu::IllegalDataAddress);
        QCOMPARE(readHolding(*client, 9, kStatusword, 1).error, QModbusDevice::TimeoutError);
        server.setUnitSilent(3, true);
        QCOMPARE(readHolding(*client, 3, kStatusword, 1).error, QModbusDevice::TimeoutError);
        server.setUnitSilent(3, false);
        QVERIFY(readHolding(*client, 3, kStatusword, 1).ok());
        QVERIFY(server.statistics().connections >= 1);
    }

    void gatewayExceptions_reportMissingUnits()
    {
        const auto drives = makeDrives(1);
        ModbusTcpServerConfig config;
        config.gatewayExceptions = true;
        ModbusTcpServer server(config);
        server.addDevice(drives[0]);
        server.start();
        auto client = connectTo(server.port());
        QVERIFY(client);
        const ModbusResult r = readHolding(*client, 7, kStatusword, 1);
        QCOMPARE(r.error, QModbusDevice::ProtocolError);
        QCOMPARE(r.exception, QModbusPdu::GatewayTargetDeviceFailedToRespond);
        server.setUnplugged(true);
        QCOMPARE(readHolding(*client, 1, kStatusword, 1).error, QModbusDevice::TimeoutError);
        server.setUnplugged(false);
        QVERIFY(readHolding(*client, 1, kStatusword, 1).ok());
    }

    void rs485BehindTheGateway_takesTheWireTime()
    {
        const auto drives = makeDrives(1);
        ModbusTcpServerConfig config;
        config.rs485 = modbus::SerialLine{19200, 10};
        config.responseLatency = 1ms;
        ModbusTcpServer server(config);
        server.addDevice(drives[0]);
        server.start();
        auto client = connectTo(server.port());
        QVERIFY(client);
        std::vector<double> samples;
        for (int i = 0; i < 10; ++i) {
            const ModbusResult r = readHolding(*client, 1, 0x3700, 2);
            QVERIFY(r.ok());
            samples.push_back(r.elapsedMs);
        }
        const double expected = std::chrono::duration<double, std::milli>(
                                    modbus::transactionTime(8, 9, *config.rs485, 1ms))
                                    .count();
        const double fastest = *std::min_element(samples.begin(), samples.end());
        qInfo("TCP gateway with RS485 19200: fastest %.3f ms, formula %.3f ms", fastest, expected);
        QVERIFY2(std::abs(fastest - expected) < 0.10 * expected, qPrintable(QString::number(fastest)));

        ModbusTcpServer direct; // no RS485 emulation: loopback speed
        direct.addDevice(makeDrives(1)[0]);
        direct.start();
        auto fastClient = connectTo(direct.port());
        QVERIFY(fastClient);
        std::vector<double> quick;
        for (int i = 0; i < 10; ++i)
            quick.push_back(readHolding(*fastClient, 1, 0x3700, 2).elapsedMs);
        QVERIFY(*std::min_element(quick.begin(), quick.end()) < 2.0);
    }
};

QTEST_GUILESS_MAIN(TestModbusTcp)
#include "test_modbus_tcp.moc"
