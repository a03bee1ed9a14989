#include "core/drives/kinco_units.h"

#include <cmath>
#include <limits>

namespace deltapick::drives::kinco {

namespace {

template<typename Int>
Int roundSaturated(double value)
{
    if (std::isnan(value))
        return 0;
    const double rounded = std::round(value);
    if (rounded <= static_cast<double>(std::numeric_limits<Int>::min()))
        return std::numeric_limits<Int>::min();
    if (rounded >= static_cast<double>(std::numeric_limits<Int>::max()))
        return std::numeric_limits<Int>::max();
    return static_cast<Int>(rounded);
}

constexpr double kTwoPi = 2.0 * std::numbers::pi;

} // namespace

std::int32_t rpmToDec(double rpm, int encoderResolution)
{
    return roundSaturated<std::int32_t>(rpm * decPerRpm(encoderResolution));
}

double decToRpm(std::int32_t dec, int encoderResolution)
{
    return dec / decPerRpm(encoderResolution);
}

std::int32_t jointVelocityToDec(double jointRadPerSec, double gearRatio, int encoderResolution)
{
    return rpmToDec(jointToMotorRpm(jointRadPerSec, gearRatio), encoderResolution);
}

double decToJointVelocity(std::int32_t dec, double gearRatio, int encoderResolution)
{
    return motorRpmToJoint(decToRpm(dec, encoderResolution), gearRatio);
}

std::int64_t jointAngleToIncrements(double jointRad, double gearRatio, int encoderResolution)
{
    return roundSaturated<std::int64_t>(jointRad * gearRatio * encoderResolution / kTwoPi);
}

double incrementsToJointAngle(std::int64_t increments, double gearRatio, int encoderResolution)
{
    return static_cast<double>(increments) * kTwoPi / (gearRatio * encoderResolution);
}

std::uint32_t rpsPerSecondToAccelDec(double rpsPerSecond, int encoderResolution)
{
    return roundSaturated<std::uint32_t>(rpsPerSecond * 65536.0 * encoderResolution / 4'000'000.0);
}

double accelDecToRpsPerSecond(std::uint32_t dec, int encoderResolution)
{
    return dec * 4'000'000.0 / (65536.0 * encoderResolution);
}

double currentUnitsPerAmp(double drivePeakCurrent)
{
    return 2048.0 / (drivePeakCurrent * std::numbers::sqrt2);
}

std::optional<std::int8_t> decodeOperationMode(std::uint16_t word)
{
    const auto asSigned = static_cast<std::int16_t>(word);
    if (asSigned >= -128 && asSigned <= 127)
        return static_cast<std::int8_t>(asSigned);
    if (word <= 0xFF)
        return static_cast<std::int8_t>(static_cast<std::uint8_t>(word));
    return std::nullopt;
}

} // namespace deltapick::drives::kinco
