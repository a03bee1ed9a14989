#include "core/rig/cell/conveyor.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace deltapick::rig {

Conveyor::Conveyor(const ConveyorParams &params)
    : m_params(params)
{
    auto &p = m_params;
    if (!std::isfinite(p.setPointFullScale) || p.setPointFullScale <= 0.0)
        p.setPointFullScale = 5.0;
    if (!std::isfinite(p.mmPerSecondPerVolt) || p.mmPerSecondPerVolt < 0.0)
        p.mmPerSecondPerVolt = 0.0;
    if (!std::isfinite(p.timeConstant) || p.timeConstant < 0.0)
        p.timeConstant = 0.0;
    if (!std::isfinite(p.maxAcceleration) || p.maxAcceleration <= 0.0)
        p.maxAcceleration = std::numeric_limits<double>::infinity();
    if (!std::isfinite(p.encoder.countsPerMetre) || p.encoder.countsPerMetre <= 0.0)
        p.encoder.fitted = false;
}

void Conveyor::setSetPoint(double volts)
{
    m_setPoint = std::isfinite(volts) ? std::clamp(volts, 0.0, m_params.setPointFullScale) : 0.0;
}

double Conveyor::commandedSpeed() const
{
    return m_params.mmPerSecondPerVolt * 1e-3 * m_setPoint;
}

void Conveyor::setStallFault(bool stalled)
{
    m_stalled = stalled;
}

void Conveyor::step(double dt)
{
    if (!std::isfinite(dt) || dt <= 0.0)
        return;
    const double before = m_speed;
    if (m_stalled) {
        m_speed = 0.0;
    } else {
        const double target = commandedSpeed();
        const double tau = m_params.timeConstant;
        double dv = tau > 0.0 ? (target - m_speed) * -std::expm1(-dt / tau) : target - m_speed;
        const double maxDv = m_params.maxAcceleration * dt;
        dv = std::clamp(dv, -maxDv, maxDv);
        m_speed = std::max(0.0, m_speed + dv);
    }
    m_acceleration = (m_speed - before) / dt;
    m_position += 0.5 * (before + m_speed) * dt;
}

std::optional<std::int64_t> Conveyor::encoderCount() const
{
    if (!m_params.encoder.fitted)
        return std::nullopt;
    return static_cast<std::int64_t>(std::floor(m_position * m_params.encoder.countsPerMetre));
}

std::optional<EncoderChannels> Conveyor::encoderChannels() const
{
    const auto count = encoderCount();
    if (!count)
        return std::nullopt;
    // Quadrature: one count per edge, A leads B going forwards: states 00 → 10 → 11 → 01.
    const std::int64_t phase = ((*count % 4) + 4) % 4;
    return EncoderChannels{phase == 1 || phase == 2, phase == 2 || phase == 3};
}

} // namespace deltapick::rig
