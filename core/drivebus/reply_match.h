#pragma once
/// Whether the answer Qt paired with a request can be that request's answer.
///
/// Modbus RTU has no transaction id: Qt's RTU client takes the next frame from the same unit with the
/// same function code for the answer to the request it has open. An answer that comes after its own
/// request timed out and after the bus's wait for it (drive_bus.h: a drive that answers very late, or on
/// the virtual rig a PC that did not run the rig's bus thread for 100 ms) is then taken for the answer
/// to the next request. Its shape gives most of these away: a read's answer carries as many registers as
/// were asked for, a write's answer echoes the register written and, for one register, the value. Two
/// reads of one register each still look alike (see drive_bus.h).

#include "core/drivebus/transaction.h"

#include <QModbusDataUnit>
#include <QString>

namespace deltapick::drivebus {

/// Empty when `answer` (what Qt reports for `request`) can be its answer; else what does not fit, e.g.
/// "2 registers in the answer to a read of 1".
[[nodiscard]] QString replyMismatch(const Transaction &request, const QModbusDataUnit &answer);

} // namespace deltapick::drivebus
