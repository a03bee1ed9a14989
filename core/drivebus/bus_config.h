#pragma once
/// Configuration of the drive buses: which serial port (or Modbus TCP gateway) each bus uses, its
/// frame format and timeouts, and which Kinco drive on it moves which joint.
///
/// Every value the hardware needs is here and nothing is assumed: encoder resolution and gear ratio
/// come from the configuration, never from a constant (drives-modbus.md).

#include <QString>
#include <QVector>

#include <cstdint>

namespace deltapick::drivebus {

struct DriveChannelConfig
{
    int slaveId = 1;                ///< Modbus unit id of the drive (1..247)
    int joint = 0;                  ///< 0-based joint this drive moves
    int direction = 1;              ///< +1, or −1 when the motor turns the joint backwards
    std::int64_t zeroOffset = 0;    ///< encoder increments at joint angle 0 (set by referencing)
    int encoderResolution = 10000;  ///< increments per motor turn (SME80S: 10000 [U], configurable)
    double gearRatio = 50.0;        ///< motor turns per joint turn
    std::int8_t operationMode = -3; ///< 3 = velocity with ramps, −3 = velocity immediate
};

enum class BusTransport { RtuSerial, Tcp };

struct DriveBusConfig
{
    QString name = QStringLiteral("bus 1");
    BusTransport transport = BusTransport::RtuSerial;
    QString portName;               ///< serial device, e.g. /dev/ttyUSB0 or a pty path
    int baud = 115200;
    char parity = 'N';              ///< 'N', 'E' or 'O'
    int dataBits = 8;
    int stopBits = 1;
    QString host = QStringLiteral("127.0.0.1"); ///< Modbus TCP gateway
    int tcpPort = 502;
    int timeoutMs = 30;             ///< per transaction; Qt ignores values < 10 ms
    int retries = 0;                ///< cyclic traffic: a retry costs a whole cycle, better report
    int driveLatencyUs = 1000;      ///< expected drive response latency, for the bus budget [µs]
    QVector<DriveChannelConfig> drives;

    [[nodiscard]] int bitsPerCharacter() const { return 1 + dataBits + (parity == 'N' ? 0 : 1) + stopBits; }
};

/// Checks ids, joints, directions and serial parameters; returns "" or the first problem, naming the
/// field, e.g. "buses[0].drives[2].slaveId = 300: must be 1..247".
[[nodiscard]] QString validate(const QVector<DriveBusConfig> &buses, int jointCount);

/// The physical lower bound of one control cycle on this bus [s]: for every drive an FC03 read of the
/// position (8 + 9 bytes) and an FC10 write of the velocity (13 + 8 bytes), each with t3.5 before the
/// next frame and the drive latency (drives-modbus.md, "The physical limit of the bus").
[[nodiscard]] double physicalCycleLimit(const DriveBusConfig &bus);

} // namespace deltapick::drivebus
