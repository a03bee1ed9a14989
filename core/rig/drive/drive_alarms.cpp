#include "core/rig/drive/drive_alarms.h"

#include "core/drives/kinco_registers.h"

#include <cmath>

namespace deltapick::rig {

namespace error_bit = drives::kinco::error_bit;

AlarmMonitor::AlarmMonitor(const AlarmParams &params, double ratedCurrent, double peakCurrent)
    : m_params(params)
    , m_i2tLimit(std::pow(params.i2tLimitFactor * ratedCurrent, 2))
    , m_overCurrentLevel(params.overCurrentLevel > 0.0 ? params.overCurrentLevel : peakCurrent)
{
}

std::uint16_t AlarmMonitor::update(double dt, double current, bool checkFollowing, double followingError,
                                   double followingWindow)
{
    std::uint16_t tripped = 0;
    const double magnitude = std::abs(current);

    if (m_params.overCurrentTime > 0.0) {
        // 0.1 % margin: a loop clamped exactly at the limit counts as "at the limit".
        m_overCurrentTime = magnitude >= 0.999 * m_overCurrentLevel ? m_overCurrentTime + dt : 0.0;
        if (m_overCurrentTime > m_params.overCurrentTime)
            tripped |= error_bit::OverCurrent;
    }
    if (m_params.i2tTimeConstant > 0.0) {
        m_i2t += (magnitude * magnitude - m_i2t) * dt / m_params.i2tTimeConstant;
        if (m_i2t > m_i2tLimit)
            tripped |= error_bit::MotorI2t;
    }
    if (checkFollowing && followingWindow > 0.0 && std::abs(followingError) > followingWindow)
        tripped |= error_bit::FollowingError;
    return tripped;
}

double AlarmMonitor::i2tLevel() const
{
    return m_i2tLimit > 0.0 ? m_i2t / m_i2tLimit : 0.0;
}

bool AlarmMonitor::resetAllowed() const
{
    return m_params.i2tTimeConstant <= 0.0 || m_i2t < m_params.i2tResetRatio * m_i2tLimit;
}

} // namespace deltapick::rig
