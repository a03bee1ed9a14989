#include "core/rig/assembly/fault_options.h"

#include "core/drives/kinco_registers.h"
#include "core/rig/assembly/virtual_rig.h"

namespace deltapick::rig {

namespace {

QCommandLineOption opt(const char *name, const char *help, const char *value = nullptr)
{
    return value ? QCommandLineOption(QString::fromLatin1(name), QString::fromUtf8(help), QString::fromLatin1(value))
                 : QCommandLineOption(QString::fromLatin1(name), QString::fromUtf8(help));
}

bool jointValue(const QString &text, int &joint)
{
    bool ok = false;
    const int j = text.toInt(&ok);
    if (!ok || j < 1 || j > 4)
        return false;
    joint = j - 1;
    return true;
}

} // namespace

void addFaultOptions(QCommandLineParser &parser)
{
    parser.addOptions({
        opt("fault-silent-drive", "Fault: the drive of joint N (1-4) stops answering.", "N"),
        opt("fault-crc", "Fault: corrupt the CRC of this fraction of replies (0-1).", "rate"),
        opt("fault-latency-spike", "Fault: add MS milliseconds to a fraction P of replies.", "P:MS"),
        opt("fault-alarm", "Fault: the drive of joint N raises an over-current alarm.", "N"),
        opt("fault-encoder-jump", "Fault: the encoder of joint N jumps by INC increments.", "N:INC"),
        opt("fault-unplug", "Fault: bus B (1-based) has its cable pulled.", "B"),
        opt("fault-conveyor-stall", "Fault: the conveyor belt is stalled."),
    });
}

FaultOptions parseFaultOptions(const QCommandLineParser &p, QString *error)
{
    FaultOptions f;
    auto fail = [error](const QString &flag, const QString &value, const QString &why) {
        if (error)
            *error = QStringLiteral("--%1 %2: %3").arg(flag, value, why);
        return FaultOptions{};
    };
    for (const QString &v : p.values(QStringLiteral("fault-silent-drive"))) {
        int j = 0;
        if (!jointValue(v, j))
            return fail(QStringLiteral("fault-silent-drive"), v, QStringLiteral("must be a joint 1-4"));
        f.silentJoints.push_back(j);
    }
    if (p.isSet(QStringLiteral("fault-crc"))) {
        bool ok = false;
        const QString v = p.value(QStringLiteral("fault-crc"));
        f.crcRate = v.toDouble(&ok);
        if (!ok || !(f.crcRate >= 0.0 && f.crcRate <= 1.0))
            return fail(QStringLiteral("fault-crc"), v, QStringLiteral("must be a fraction from 0 to 1"));
    }
    if (p.isSet(QStringLiteral("fault-latency-spike"))) {
        const QString v = p.value(QStringLiteral("fault-latency-spike"));
        const QStringList parts = v.split(QLatin1Char(':'));
        bool ok1 = false, ok2 = false;
        const double prob = parts.value(0).toDouble(&ok1);
        const int ms = parts.value(1).toInt(&ok2);
        if (parts.size() != 2 || !ok1 || !ok2 || !(prob >= 0 && prob <= 1) || ms < 0 || ms > 10000)
            return fail(QStringLiteral("fault-latency-spike"), v, QStringLiteral("must be P:MS with P in 0-1 and MS in 0-10000"));
        f.spikeProbability = prob;
        f.spike = std::chrono::milliseconds(ms);
    }
    for (const QString &v : p.values(QStringLiteral("fault-alarm"))) {
        int j = 0;
        if (!jointValue(v, j))
            return fail(QStringLiteral("fault-alarm"), v, QStringLiteral("must be a joint 1-4"));
        f.alarmJoints.push_back(j);
    }
    if (p.isSet(QStringLiteral("fault-encoder-jump"))) {
        const QString v = p.value(QStringLiteral("fault-encoder-jump"));
        const QStringList parts = v.split(QLatin1Char(':'));
        int j = 0;
        bool ok = false;
        const qlonglong inc = parts.value(1).toLongLong(&ok);
        if (parts.size() != 2 || !jointValue(parts[0], j) || !ok)
            return fail(QStringLiteral("fault-encoder-jump"), v, QStringLiteral("must be N:INC with N a joint 1-4"));
        f.encoderJump = std::make_pair(j, std::int64_t(inc));
    }
    for (const QString &v : p.values(QStringLiteral("fault-unplug"))) {
        bool ok = false;
        const int b = v.toInt(&ok);
        if (!ok || b < 1 || b > 4)
            return fail(QStringLiteral("fault-unplug"), v, QStringLiteral("must be a bus number 1-4"));
        f.unpluggedBuses.push_back(b - 1);
    }
    f.conveyorStall = p.isSet(QStringLiteral("fault-conveyor-stall"));
    return f;
}

void applyFaults(VirtualRig &rig, const FaultOptions &f)
{
    for (int j : f.silentJoints)
        rig.setDriveSilent(j, true);
    if (f.crcRate > 0.0)
        rig.setCrcCorruption(f.crcRate);
    if (f.spikeProbability > 0.0)
        rig.setLatencySpikes(f.spikeProbability, f.spike);
    for (int j : f.alarmJoints)
        rig.injectDriveAlarm(j, drives::kinco::error_bit::OverCurrent);
    if (f.encoderJump)
        rig.injectEncoderJump(f.encoderJump->first, f.encoderJump->second);
    for (int b : f.unpluggedBuses)
        rig.setBusUnplugged(b, true);
    if (f.conveyorStall)
        rig.setConveyorStall(true);
}

} // namespace deltapick::rig
