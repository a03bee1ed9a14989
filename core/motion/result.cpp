#include "core/motion/result.h"

#include <cmath>
#include <cstdio>

namespace deltapick::motion {

std::string MotionError::message() const
{
    char buf[64];
    // %g keeps small and large values readable and prints NaN / infinity as "nan" / "inf".
    std::snprintf(buf, sizeof buf, "%.6g", value);
    return parameter + " = " + buf + ": " + reason;
}

std::optional<MotionError> requirePositive(const std::string &parameter, double value)
{
    if (std::isfinite(value) && value > 0.0)
        return std::nullopt;
    return MotionError{parameter, value, "must be finite and > 0"};
}

std::optional<MotionError> requireNonNegative(const std::string &parameter, double value)
{
    if (std::isfinite(value) && value >= 0.0)
        return std::nullopt;
    return MotionError{parameter, value, "must be finite and >= 0"};
}

std::optional<MotionError> requireFinite(const std::string &parameter, double value)
{
    if (std::isfinite(value))
        return std::nullopt;
    return MotionError{parameter, value, "must be finite"};
}

} // namespace deltapick::motion
