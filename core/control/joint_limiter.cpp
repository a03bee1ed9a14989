#include "core/control/joint_limiter.h"

#include <algorithm>
#include <cmath>

namespace deltapick::control {

double JointLimiter::softLimitMargin(int joint, double position) const
{
    const auto j = std::size_t(joint);
    return std::min(position - m_config.positionMin[j], m_config.positionMax[j] - position);
}

LimiterReport JointLimiter::enforce(const Eigen::Vector4d &position, const Eigen::Vector4d &previous,
                                    Eigen::Vector4d &desired, double dt) const
{
    LimiterReport report;
    auto note = [&report](int joint, LimitReason why) {
        if (!report.changed) {
            report.changed = true;
            report.joint = joint;
            report.reason = why;
        }
    };
    const double a = m_config.maxAcceleration;
    const double step = (dt > 0.0 && std::isfinite(dt)) ? a * dt : 0.0;
    for (int i = 0; i < 4; ++i) {
        const auto j = std::size_t(i);
        double v = desired[i];
        if (!std::isfinite(v) || !std::isfinite(position[i])) {
            desired[i] = 0.0;
            note(i, LimitReason::NonFinite);
            continue;
        }
        if (std::abs(v) > m_config.maxVelocity) {
            v = std::copysign(m_config.maxVelocity, v);
            note(i, LimitReason::Velocity);
        }
        const double prev = std::isfinite(previous[i]) ? previous[i] : 0.0;
        if (v > prev + step) {
            v = prev + step;
            note(i, LimitReason::Acceleration);
        } else if (v < prev - step) {
            v = prev - step;
            note(i, LimitReason::Acceleration);
        }
        // Braking envelope towards each soft limit. The command holds for one cycle before the next
        // one can brake, so the joint travels v·dt first: v dt + v²/(2a) ≤ d  ⇒
        // v ≤ −a dt + √((a dt)² + 2 a d).
        const double toMax = m_config.positionMax[j] - position[i];
        const double toMin = position[i] - m_config.positionMin[j];
        auto brakingSpeed = [a, step](double d) { return d > 0.0 ? -step + std::sqrt(step * step + 2.0 * a * d) : 0.0; };
        const double vMaxUp = brakingSpeed(toMax);
        const double vMaxDown = brakingSpeed(toMin);
        if (v > vMaxUp) {
            v = vMaxUp;
            note(i, LimitReason::SoftLimit);
        } else if (v < -vMaxDown) {
            v = -vMaxDown;
            note(i, LimitReason::SoftLimit);
        }
        desired[i] = v;
    }
    return report;
}

} // namespace deltapick::control
