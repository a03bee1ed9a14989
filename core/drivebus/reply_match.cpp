#include "core/drivebus/reply_match.h"

namespace deltapick::drivebus {

namespace {

QString hex(int value) { return QStringLiteral("0x%1").arg(value, 4, 16, QLatin1Char('0')); }

QString registers(qsizetype count) { return count == 1 ? QStringLiteral("1 register") : QStringLiteral("%1 registers").arg(count); }

} // namespace

QString replyMismatch(const Transaction &request, const QModbusDataUnit &answer)
{
    const QModbusDataUnit &asked = request.unit;
    if (request.kind == Transaction::Kind::Read) {
        if (answer.valueCount() != asked.valueCount())
            return QStringLiteral("%1 in the answer to a read of %2").arg(registers(answer.valueCount())).arg(asked.valueCount());
        return {};
    }
    // Qt fills a write's result from the echo in the answer (FC06: register and value, FC10: first
    // register and count).
    if (answer.startAddress() != asked.startAddress())
        return QStringLiteral("an echo of register %1 for a write to %2").arg(hex(answer.startAddress()), hex(asked.startAddress()));
    if (answer.valueCount() != 0 && answer.valueCount() != asked.valueCount())
        return QStringLiteral("an echo of %1 for a write of %2").arg(registers(answer.valueCount())).arg(asked.valueCount());
    if (asked.valueCount() == 1 && answer.valueCount() == 1 && answer.value(0) != asked.value(0))
        return QStringLiteral("an echo of value %1 for a write of %2").arg(hex(answer.value(0)), hex(asked.value(0)));
    return {};
}

} // namespace deltapick::drivebus
