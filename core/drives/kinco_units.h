#pragma once
/// Unit conversions and word packing for Kinco FD drives. Hardware-neutral.
///
///   velocity      DEC = rpm × 512 × res / 1875             (res = encoder increments per motor turn)
///   acceleration  DEC = rps/s × 65536 × res / 4 000 000
///   position      increments = motor turns × res = joint rad × N × res / 2π
///   current       DEC = A × 2048 / (I_peak,drive × √2)     [U: formula of public Kinco code; see docs]
///   32-bit values LOW WORD FIRST: 0x001B4E82 is sent as the words 0x4E82, 0x001B.
///
/// The encoder resolution is a parameter everywhere: read it from the drive or the configuration,
/// never assume 10000.

#include <array>
#include <cstdint>
#include <numbers>
#include <optional>

namespace deltapick::drives::kinco {

/// DEC per motor rpm (2730.67 at 10000 increments per turn).
[[nodiscard]] constexpr double decPerRpm(int encoderResolution)
{
    return 512.0 * encoderResolution / 1875.0;
}

/// Rounded, saturated to int32.
[[nodiscard]] std::int32_t rpmToDec(double rpm, int encoderResolution);
[[nodiscard]] double decToRpm(std::int32_t dec, int encoderResolution);

/// Joint speed [rad/s] ↔ motor speed [rpm] through gear ratio N (477.5 rpm per rad/s at N = 50).
[[nodiscard]] constexpr double jointToMotorRpm(double jointRadPerSec, double gearRatio)
{
    return jointRadPerSec * gearRatio * 60.0 / (2.0 * std::numbers::pi);
}
[[nodiscard]] constexpr double motorRpmToJoint(double rpm, double gearRatio)
{
    return rpm * 2.0 * std::numbers::pi / 60.0 / gearRatio;
}

/// Joint speed [rad/s] ↔ DEC.
[[nodiscard]] std::int32_t jointVelocityToDec(double jointRadPerSec, double gearRatio, int encoderResolution);
[[nodiscard]] double decToJointVelocity(std::int32_t dec, double gearRatio, int encoderResolution);

/// Joint angle [rad] ↔ motor encoder increments (rounded). 64-bit: the drive's 32-bit register wraps.
[[nodiscard]] std::int64_t jointAngleToIncrements(double jointRad, double gearRatio, int encoderResolution);
[[nodiscard]] double incrementsToJointAngle(std::int64_t increments, double gearRatio, int encoderResolution);

/// Profile / quick-stop acceleration: motor rps/s ↔ DEC (rounded, saturated to uint32).
[[nodiscard]] std::uint32_t rpsPerSecondToAccelDec(double rpsPerSecond, int encoderResolution);
[[nodiscard]] double accelDecToRpsPerSecond(std::uint32_t dec, int encoderResolution);

/// Actual-current units per ampere for a drive of peak current `drivePeakCurrent` [A].
[[nodiscard]] double currentUnitsPerAmp(double drivePeakCurrent);

/// 32-bit value → {low word, high word}, the order in which Kinco sends them.
[[nodiscard]] constexpr std::array<std::uint16_t, 2> splitLowWordFirst(std::uint32_t value)
{
    return {static_cast<std::uint16_t>(value & 0xFFFFu), static_cast<std::uint16_t>(value >> 16)};
}
[[nodiscard]] constexpr std::uint32_t joinLowWordFirst(std::uint16_t low, std::uint16_t high)
{
    return (std::uint32_t{high} << 16) | low;
}
[[nodiscard]] constexpr std::array<std::uint16_t, 2> splitLowWordFirst(std::int32_t value)
{
    return splitLowWordFirst(static_cast<std::uint32_t>(value));
}
[[nodiscard]] constexpr std::int32_t joinLowWordFirstSigned(std::uint16_t low, std::uint16_t high)
{
    return static_cast<std::int32_t>(joinLowWordFirst(low, high));
}

/// The 8-bit operation mode as a 16-bit register. Kinco's read-back encoding of −3 is not confirmed
/// [U]: sign-extended gives 0xFFFD, otherwise 0x00FD.
[[nodiscard]] constexpr std::uint16_t encodeOperationMode(std::int8_t mode, bool signExtend = true)
{
    return signExtend ? static_cast<std::uint16_t>(static_cast<std::int16_t>(mode))
                      : static_cast<std::uint16_t>(static_cast<std::uint8_t>(mode));
}
/// Accepts both encodings (0xFFFD and 0x00FD are −3); nullopt for values that are not an int8.
[[nodiscard]] std::optional<std::int8_t> decodeOperationMode(std::uint16_t word);

} // namespace deltapick::drives::kinco
