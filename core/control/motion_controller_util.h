#pragma once
// Small helpers shared by the two halves of MotionController (the cycle and the operator commands).

#include "core/drives/kinco_registers.h"
#include "core/drivebus/transaction.h"

#include <QString>
#include <QStringList>

#include <chrono>
#include <cstdint>

namespace deltapick::control::detail {

inline std::int64_t steadyNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

inline bool isPositionRead(const drivebus::TransactionResult &r)
{
    return r.kind == drivebus::Transaction::Kind::Read
           && r.requestAddress == int(drives::kinco::registerAddress(drives::kinco::RegisterId::ActualPosition));
}

inline bool isStatusRead(const drivebus::TransactionResult &r)
{
    return r.kind == drivebus::Transaction::Kind::Read
           && r.requestAddress == int(drives::kinco::registerAddress(drives::kinco::RegisterId::Statusword));
}

inline QString hex4(unsigned v)
{
    return QStringLiteral("0x%1").arg(v, 4, 16, QLatin1Char('0'));
}

/// Names of the error-state bits that are set, e.g. "over-current, I2t".
inline QString errorBits(std::uint16_t bits)
{
    QStringList names;
    for (int b = 0; b < 16; ++b) {
        if (bits & (1u << b))
            names << QString::fromLatin1(drives::kinco::errorBitName(std::uint16_t(1u << b)));
    }
    return names.isEmpty() ? QStringLiteral("none") : names.join(QStringLiteral(", "));
}

} // namespace deltapick::control::detail
