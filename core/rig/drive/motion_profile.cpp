#include "core/rig/drive/motion_profile.h"

#include <algorithm>
#include <cmath>

namespace deltapick::rig {

double VelocityRamp::update(double dt, double target, double acceleration, double deceleration)
{
    const bool speedingUp = std::abs(target) > std::abs(m_value) && target * m_value >= 0.0;
    const double rate = speedingUp ? acceleration : deceleration;
    if (rate <= 0.0) {
        m_value = target;
        return m_value;
    }
    double goal = target;
    if (target * m_value < 0.0)
        goal = 0.0; // brake to standstill before reversing
    const double step = rate * dt;
    m_value = m_value < goal ? std::min(goal, m_value + step) : std::max(goal, m_value - step);
    return m_value;
}

void PositionProfile::reset(double position)
{
    m_position = position;
    m_target = position;
    m_velocity = 0.0;
}

void PositionProfile::setTarget(double target)
{
    m_target = target;
}

void PositionProfile::update(double dt, double maxVelocity, double acceleration, double deceleration)
{
    const double toGo = m_target - m_position;
    if (toGo == 0.0 && m_velocity == 0.0)
        return;
    const double direction = toGo >= 0.0 ? 1.0 : -1.0;
    const double acc = std::max(acceleration, 1e-9);
    const double dec = std::max(deceleration, 1e-9);
    double speed = m_velocity * direction; // along the direction of the target; < 0 means moving away
    if (speed < 0.0) {
        speed = std::min(0.0, speed + dec * dt);
    } else {
        const double brakeLimited = std::sqrt(2.0 * dec * std::abs(toGo));
        speed = std::min({std::max(0.0, maxVelocity), speed + acc * dt, brakeLimited});
    }
    m_velocity = speed * direction;
    m_position += m_velocity * dt;
    const double after = m_target - m_position;
    if (after == 0.0 || (after > 0.0) != (toGo > 0.0)) {
        if (m_velocity * direction >= 0.0) {
            m_position = m_target;
            m_velocity = 0.0;
        }
    }
}

} // namespace deltapick::rig
