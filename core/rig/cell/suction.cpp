#include "core/rig/cell/suction.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::rig {

Suction::Suction(const SuctionParams &params)
    : m_params(params)
{
    auto &p = m_params;
    p.buildTime = std::isfinite(p.buildTime) ? std::max(0.0, p.buildTime) : 0.0;
    p.decayTime = std::isfinite(p.decayTime) ? std::max(0.0, p.decayTime) : 0.0;
    p.openFlowLevel = std::isfinite(p.openFlowLevel) ? std::clamp(p.openFlowLevel, 0.0, 1.0) : 0.0;
}

std::uint64_t Suction::contactPart(const Vec3 &toolPosition, const PartWorld &world) const
{
    std::uint64_t best = 0;
    double bestDistance = m_params.centreTolerance;
    for (const Part &p : world.parts()) {
        if (p.state != PartState::OnBelt) // held, or placed in a bin (which the cup cannot reach)
            continue;
        const double top = p.robotPose.position.z() + world.classOf(p).height;
        if (std::abs(toolPosition.z() - top) > m_params.contactTolerance)
            continue;
        const double d = std::hypot(toolPosition.x() - p.robotPose.position.x(), toolPosition.y() - p.robotPose.position.y());
        if (d <= bestDistance) {
            bestDistance = d;
            best = p.id;
        }
    }
    return best;
}

void Suction::step(double dt, const Vec3 &toolPosition, double toolPhi, double beltPosition, PartWorld &world)
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    m_sealedOn = m_held != 0 ? m_held : contactPart(toolPosition, world);

    const double target = !m_valveOpen || m_supplyLost ? 0.0 : (m_sealedOn != 0 ? 1.0 : m_params.openFlowLevel);
    const double t90 = m_valveOpen && !m_supplyLost ? m_params.buildTime : m_params.decayTime;
    const double alpha = t90 > 0.0 ? -std::expm1(-dt * std::numbers::ln10 / t90) : 1.0;
    m_vacuum = std::clamp(m_vacuum + (target - m_vacuum) * alpha, 0.0, 1.0);

    if (m_held == 0 && m_sealedOn != 0 && m_vacuum >= m_params.holdThreshold) {
        if (world.attach(m_sealedOn, toolPosition, toolPhi))
            m_held = m_sealedOn;
    } else if (m_held != 0 && m_vacuum < m_params.holdThreshold) {
        world.release(m_held, beltPosition);
        m_held = 0;
        m_sealedOn = 0;
    }
    if (m_held != 0)
        world.followTool(toolPosition, toolPhi);

    if (m_switch)
        m_switch = m_vacuum >= m_params.switchThreshold - m_params.switchHysteresis;
    else
        m_switch = m_vacuum >= m_params.switchThreshold;
}

double Suction::payloadMass(const PartWorld &world) const
{
    const Part *p = m_held != 0 ? world.find(m_held) : nullptr;
    return p ? world.classOf(*p).mass : 0.0;
}

std::optional<bool> Suction::vacuumSwitch() const
{
    if (!m_params.switchFitted)
        return std::nullopt;
    return m_switch;
}

} // namespace deltapick::rig
