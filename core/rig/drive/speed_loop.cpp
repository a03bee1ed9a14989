#include "core/rig/drive/speed_loop.h"

#include <algorithm>

namespace deltapick::rig {

void SpeedLoop::configure(double kp, double ki, double torqueLimit, double feedforwardInertia)
{
    m_feedforwardInertia = std::max(0.0, feedforwardInertia);
    m_kp = std::max(0.0, kp);
    m_ki = std::max(0.0, ki);
    m_limit = std::max(0.0, torqueLimit);
    m_integral = std::clamp(m_integral, -m_limit, m_limit);
}

void SpeedLoop::tune(const SpeedLoopParams &params, double motorSideInertia, double torqueLimit)
{
    const double inertia = motorSideInertia * (1.0 + std::max(0.0, params.inertiaRatio));
    const double kp = inertia * params.bandwidth;
    configure(kp, kp * params.integralRatio * params.bandwidth, torqueLimit, params.accelerationFeedforward * inertia);
}

double SpeedLoop::update(double dt, double reference, double measured, double referenceAcceleration)
{
    const double error = reference - measured;
    const double candidate = m_integral + m_ki * error * dt;
    const double unclamped = m_kp * error + candidate + m_feedforwardInertia * referenceAcceleration;
    const double torque = std::clamp(unclamped, -m_limit, m_limit);
    m_saturated = torque != unclamped;
    // Integrate only while the output is inside the limit, or when the error drives it back inside.
    if (!m_saturated || (unclamped > m_limit && error < 0.0) || (unclamped < -m_limit && error > 0.0))
        m_integral = std::clamp(candidate, -m_limit, m_limit);
    return torque;
}

} // namespace deltapick::rig
