#include "core/rig/drive/gear_backlash.h"

#include <algorithm>

namespace deltapick::rig {

GearBacklash::GearBacklash(double gap, double rotorInertia)
    : m_gap(std::max(0.0, gap))
    , m_inertia(std::max(rotorInertia, 1e-9))
{
}

double GearBacklash::update(double dt, double motorTorque)
{
    if (m_gap <= 0.0)
        return motorTorque;
    const double half = 0.5 * m_gap;
    const bool atUpper = m_play >= half && m_playVelocity >= 0.0;
    const bool atLower = m_play <= -half && m_playVelocity <= 0.0;
    if ((atUpper && motorTorque >= 0.0) || (atLower && motorTorque <= 0.0)) {
        m_playVelocity = 0.0;
        return motorTorque;
    }
    m_playVelocity += motorTorque / m_inertia * dt;
    m_play += m_playVelocity * dt;
    if (m_play >= half) {
        m_play = half;
        m_playVelocity = 0.0;
    } else if (m_play <= -half) {
        m_play = -half;
        m_playVelocity = 0.0;
    }
    return 0.0;
}

void GearBacklash::reset(double play)
{
    m_play = std::clamp(play, -0.5 * m_gap, 0.5 * m_gap);
    m_playVelocity = 0.0;
}

} // namespace deltapick::rig
