#pragma once
/// Modbus requests to a Kinco FD drive and the decoding of their replies, as QModbusDataUnits.
/// Pure functions over the register table of core/drives: the one place where a joint velocity
/// becomes DEC in two low-word-first registers and increments become a joint angle.

#include "core/drivebus/bus_config.h"

#include <QModbusDataUnit>

#include <optional>

namespace deltapick::drivebus {

/// FC03 of the actual position (2 registers).
[[nodiscard]] QModbusDataUnit readPositionRequest();
/// FC03 of the actual current (1 register).
[[nodiscard]] QModbusDataUnit readCurrentRequest();
/// FC03 of the statusword (1 register).
[[nodiscard]] QModbusDataUnit readStatuswordRequest();
/// FC03 of the error state (1 register).
[[nodiscard]] QModbusDataUnit readErrorStateRequest();
/// FC10 of the target velocity for a joint speed [rad/s] through the drive's direction, gear and
/// encoder resolution.
[[nodiscard]] QModbusDataUnit writeVelocityRequest(const DriveChannelConfig &drive, double jointVelocity);
/// FC06 of the controlword.
[[nodiscard]] QModbusDataUnit writeControlwordRequest(std::uint16_t controlword);
/// FC06 of the operation mode.
[[nodiscard]] QModbusDataUnit writeOperationModeRequest(std::int8_t mode);

/// Raw 32-bit increments of an actual-position reply; nullopt if the unit is not that reply.
[[nodiscard]] std::optional<std::int32_t> decodePositionIncrements(const QModbusDataUnit &unit);
/// One 16-bit register of a reply; nullopt if the unit holds no value.
[[nodiscard]] std::optional<std::uint16_t> decodeWord(const QModbusDataUnit &unit);

/// Joint angle [rad] from raw increments through the drive's zero offset, direction, gear ratio and
/// resolution. `unwrapped` carries the previous raw reading to unwrap the 32-bit counter.
[[nodiscard]] double jointAngleFromIncrements(const DriveChannelConfig &drive, std::int64_t increments);

/// Extends a 32-bit counter reading to 64 bits given the last extended value (shortest step).
[[nodiscard]] std::int64_t unwrapCounter(std::int32_t raw, std::int64_t previous);

} // namespace deltapick::drivebus
