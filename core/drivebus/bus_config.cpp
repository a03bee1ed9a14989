#include "core/drivebus/bus_config.h"

#include "core/modbus/wire_timing.h"

#include <QSet>

#include <chrono>

namespace deltapick::drivebus {

QString validate(const QVector<DriveBusConfig> &buses, int jointCount)
{
    if (buses.isEmpty())
        return QStringLiteral("buses: at least one drive bus is needed");
    QSet<int> joints;
    for (qsizetype b = 0; b < buses.size(); ++b) {
        const DriveBusConfig &bus = buses[b];
        const QString p = QStringLiteral("buses[%1]").arg(b);
        if (bus.transport == BusTransport::RtuSerial && bus.portName.isEmpty())
            return p + QStringLiteral(".portName: empty; name the serial device (e.g. /dev/ttyUSB0)");
        static const int bauds[] = {9600, 19200, 38400, 57600, 115200, 230400, 460800};
        if (bus.transport == BusTransport::RtuSerial && std::find(std::begin(bauds), std::end(bauds), bus.baud) == std::end(bauds))
            return p + QStringLiteral(".baud = %1: must be one of 9600, 19200, 38400, 57600, 115200, 230400, 460800").arg(bus.baud);
        if (bus.parity != 'N' && bus.parity != 'E' && bus.parity != 'O')
            return p + QStringLiteral(".parity = %1: must be N, E or O").arg(QLatin1Char(bus.parity));
        if (bus.dataBits != 8)
            return p + QStringLiteral(".dataBits = %1: Modbus RTU uses 8 data bits").arg(bus.dataBits);
        if (bus.stopBits != 1 && bus.stopBits != 2)
            return p + QStringLiteral(".stopBits = %1: must be 1 or 2").arg(bus.stopBits);
        if (bus.transport == BusTransport::Tcp && (bus.tcpPort < 1 || bus.tcpPort > 65535))
            return p + QStringLiteral(".tcpPort = %1: must be 1..65535").arg(bus.tcpPort);
        if (bus.timeoutMs < 10 || bus.timeoutMs > 5000)
            return p + QStringLiteral(".timeoutMs = %1: must be 10..5000 (Qt ignores less than 10)").arg(bus.timeoutMs);
        if (bus.retries < 0 || bus.retries > 3)
            return p + QStringLiteral(".retries = %1: must be 0..3").arg(bus.retries);
        if (bus.drives.isEmpty())
            return p + QStringLiteral(".drives: empty");
        QSet<int> ids;
        for (qsizetype d = 0; d < bus.drives.size(); ++d) {
            const DriveChannelConfig &c = bus.drives[d];
            const QString q = p + QStringLiteral(".drives[%1]").arg(d);
            if (c.slaveId < 1 || c.slaveId > 247)
                return q + QStringLiteral(".slaveId = %1: must be 1..247").arg(c.slaveId);
            if (ids.contains(c.slaveId))
                return q + QStringLiteral(".slaveId = %1: used twice on this bus").arg(c.slaveId);
            ids.insert(c.slaveId);
            if (c.joint < 0 || c.joint >= jointCount)
                return q + QStringLiteral(".joint = %1: must be 0..%2").arg(c.joint).arg(jointCount - 1);
            if (joints.contains(c.joint))
                return q + QStringLiteral(".joint = %1: another drive already moves this joint").arg(c.joint);
            joints.insert(c.joint);
            if (c.direction != 1 && c.direction != -1)
                return q + QStringLiteral(".direction = %1: must be 1 or -1").arg(c.direction);
            if (c.encoderResolution < 100 || c.encoderResolution > (1 << 24))
                return q + QStringLiteral(".encoderResolution = %1: must be 100..16777216 increments per turn").arg(c.encoderResolution);
            if (!(c.gearRatio >= 1.0 && c.gearRatio <= 1000.0))
                return q + QStringLiteral(".gearRatio = %1: must be 1..1000").arg(c.gearRatio);
            if (c.operationMode != 3 && c.operationMode != -3)
                return q + QStringLiteral(".operationMode = %1: DeltaPick commands speed: 3 or -3").arg(int(c.operationMode));
        }
    }
    if (joints.size() != jointCount)
        return QStringLiteral("buses: %1 joints have a drive, the robot has %2").arg(joints.size()).arg(jointCount);
    return {};
}

double physicalCycleLimit(const DriveBusConfig &bus)
{
    const modbus::SerialLine line{bus.baud, bus.bitsPerCharacter()};
    const auto latency = std::chrono::microseconds(bus.driveLatencyUs);
    const auto read = modbus::pollPeriod(8, 9, line, latency);
    const auto write = modbus::pollPeriod(13, 8, line, latency);
    return std::chrono::duration<double>(read + write).count() * double(bus.drives.size());
}

} // namespace deltapick::drivebus
