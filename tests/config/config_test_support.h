#pragma once
// Helpers of the configuration tests: documents with one field changed, a configuration with every
// bus field away from its default, a version-1 file, field-by-field comparison, a file size limit.
#include "core/config/app_config.h"
#include "core/config/bus_config_json.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTest>

#include "file_size_limit.h"

#include <csignal>
#include <functional>

#include <sys/resource.h>

namespace config_test {

using namespace deltapick::config;
using deltapick::drivebus::BusTransport;
using deltapick::drivebus::DriveBusConfig;
using deltapick::drivebus::DriveChannelConfig;


inline QByteArray readAll(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

inline void writeFile(const QString &path, const QByteArray &data)
{
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly | QIODevice::Truncate));
    QCOMPARE(f.write(data), data.size());
}

inline QJsonObject defaultTop()
{
    return QJsonDocument::fromJson(configToJson(defaultConfig())).object();
}

/// The default document with `edit` applied to its driveBuses array.
inline QByteArray withBuses(const std::function<void(QJsonArray &)> &edit)
{
    QJsonObject top = defaultTop();
    QJsonArray buses = top.value(QLatin1String("driveBuses")).toArray();
    edit(buses);
    top.insert(QLatin1String("driveBuses"), buses);
    return QJsonDocument(top).toJson();
}

inline QByteArray withBusField(const char *key, const QJsonValue &value)
{
    return withBuses([&](QJsonArray &buses) {
        QJsonObject bus = buses.at(0).toObject();
        bus.insert(QLatin1String(key), value);
        buses.replace(0, bus);
    });
}

inline QByteArray withDriveField(int drive, const char *key, const QJsonValue &value)
{
    return withBuses([&](QJsonArray &buses) {
        QJsonObject bus = buses.at(0).toObject();
        QJsonArray drives = bus.value(QLatin1String("drives")).toArray();
        QJsonObject d = drives.at(drive).toObject();
        d.insert(QLatin1String(key), value);
        drives.replace(drive, d);
        bus.insert(QLatin1String("drives"), drives);
        buses.replace(0, bus);
    });
}

inline QByteArray tcpWith(const char *key, const QJsonValue &value)
{
    return withBuses([&](QJsonArray &buses) {
        QJsonObject bus = buses.at(0).toObject();
        bus.insert(QLatin1String("transport"), QStringLiteral("tcp"));
        bus.insert(QLatin1String(key), value);
        buses.replace(0, bus);
    });
}

/// Two buses with every field away from its default.
inline QVector<DriveBusConfig> unusualBuses()
{
    DriveBusConfig a;
    a.name = QStringLiteral("left arms");
    a.portName = QStringLiteral("/dev/serial/by-id/usb-FTDI_FT232R-if00-port0");
    a.baud = 19200;
    a.parity = 'E';
    a.stopBits = 2;
    a.timeoutMs = 45;
    a.retries = 1;
    a.driveLatencyUs = 1500;
    DriveChannelConfig d0;
    d0.slaveId = 3;
    d0.joint = 2;
    d0.direction = -1;
    d0.zeroOffset = (std::int64_t{1} << 52) + 1; // exact only if written as an integer
    d0.encoderResolution = 131072;
    d0.gearRatio = 30.5;
    d0.operationMode = 3;
    DriveChannelConfig d1;
    d1.slaveId = 9;
    d1.joint = 0;
    d1.zeroOffset = -123456789;
    a.drives = {d0, d1};
    DriveBusConfig b;
    b.name = QStringLiteral("gateway");
    b.transport = BusTransport::Tcp;
    b.host = QStringLiteral("gateway.cell.local");
    b.tcpPort = 5020;
    b.portName.clear();
    DriveChannelConfig d2;
    d2.slaveId = 1;
    d2.joint = 1;
    DriveChannelConfig d3;
    d3.slaveId = 2;
    d3.joint = 3;
    d3.gearRatio = 10;
    b.drives = {d2, d3};
    return {a, b};
}

inline void compareBuses(const QVector<DriveBusConfig> &got, const QVector<DriveBusConfig> &want)
{
    QCOMPARE(got.size(), want.size());
    for (qsizetype b = 0; b < want.size(); ++b) {
        const DriveBusConfig &g = got[b], &w = want[b];
        QCOMPARE(g.name, w.name);
        QCOMPARE(g.transport, w.transport);
        QCOMPARE(g.portName, w.portName);
        QCOMPARE(g.baud, w.baud);
        QCOMPARE(g.parity, w.parity);
        QCOMPARE(g.dataBits, w.dataBits);
        QCOMPARE(g.stopBits, w.stopBits);
        QCOMPARE(g.host, w.host);
        QCOMPARE(g.tcpPort, w.tcpPort);
        QCOMPARE(g.timeoutMs, w.timeoutMs);
        QCOMPARE(g.retries, w.retries);
        QCOMPARE(g.driveLatencyUs, w.driveLatencyUs);
        QCOMPARE(g.drives.size(), w.drives.size());
        for (qsizetype d = 0; d < w.drives.size(); ++d) {
            QCOMPARE(g.drives[d].slaveId, w.drives[d].slaveId);
            QCOMPARE(g.drives[d].joint, w.drives[d].joint);
            QCOMPARE(g.drives[d].direction, w.drives[d].direction);
            QCOMPARE(g.drives[d].zeroOffset, w.drives[d].zeroOffset);
            QCOMPARE(g.drives[d].encoderResolution, w.drives[d].encoderResolution);
            QCOMPARE(g.drives[d].gearRatio, w.drives[d].gearRatio);
            QCOMPARE(g.drives[d].operationMode, w.drives[d].operationMode);
        }
    }
}

/// A version-1 file as DeltaPick 1 wrote it: no driveBuses, one changed geometry value.
inline QByteArray version1File()
{
    QJsonObject top = defaultTop();
    top.remove(QLatin1String("driveBuses"));
    top.insert(QLatin1String("version"), 1);
    QJsonObject g = top.value(QLatin1String("geometry")).toObject();
    g.insert(QLatin1String("upperArm"), 0.31);
    top.insert(QLatin1String("geometry"), g);
    return QJsonDocument(top).toJson();
}

using deltapick::testsupport::FileSizeLimit;

} // namespace config_test
