#include "core/control/joint_controller.h"

#include <algorithm>
#include <cmath>

namespace deltapick::control {

std::string_view controlLawName(ControlLaw law)
{
    switch (law) {
    case ControlLaw::P: return "P";
    case ControlLaw::PdRaw: return "PD raw";
    case ControlLaw::PdFiltered: return "PD+LPF";
    case ControlLaw::Pid: return "PID";
    case ControlLaw::FeedForwardPid: return "FF+PID";
    }
    return "?";
}

void JointController::reset()
{
    m_integral = 0.0;
    m_lastError = 0.0;
    m_derivative = 0.0;
    m_hasLast = false;
    m_pending.fill(0.0);
}

double JointController::update(const JointControlInput &in)
{
    if (!std::isfinite(in.desired) || !std::isfinite(in.measured) || !std::isfinite(in.desiredNext)
        || !std::isfinite(in.desiredAfter) || !(in.period > 0.0) || !std::isfinite(in.period))
        return 0.0;

    const auto &g = m_gains;
    const bool feedForward = g.law == ControlLaw::FeedForwardPid;
    // With feed-forward, the error is taken against where the set-point will be when this command
    // acts (delay compensation); the paper's laws use the current set-point.
    const double T = in.period;
    double predicted = in.measured;
    const int d = std::clamp(g.delayCycles, 0, int(m_pending.size()));
    if (feedForward && in.horizon >= 0.0 && std::isfinite(in.horizon)) {
        predicted += in.horizon * m_pending[0];
    } else if (feedForward) {
        for (int j = 0; j < d; ++j)
            predicted += T * m_pending[std::size_t(j)];
    }
    const double error = (feedForward ? in.desiredNext : in.desired) - predicted;

    double derivative = 0.0;
    const bool usesD = g.law != ControlLaw::P && g.kd != 0.0;
    if (usesD && m_hasLast) {
        const double raw = (error - m_lastError) / T;
        if (g.law == ControlLaw::PdRaw) {
            derivative = raw;
        } else {
            m_derivative += (T / (g.derivativeTau + T)) * (raw - m_derivative);
            derivative = m_derivative;
        }
    }

    const double ff = feedForward ? (in.desiredAfter - in.desiredNext) / T : 0.0;
    const bool usesI = (g.law == ControlLaw::Pid || g.law == ControlLaw::FeedForwardPid) && g.ki != 0.0;
    double candidateIntegral = m_integral;
    if (usesI) {
        candidateIntegral += error * T;
        if (g.integralLimit > 0.0)
            candidateIntegral = std::clamp(candidateIntegral, -g.integralLimit, g.integralLimit);
    }
    double u = ff + g.kp * error + (usesI ? g.ki * candidateIntegral : 0.0) + (usesD ? g.kd * derivative : 0.0);
    if (g.maxVelocity > 0.0) {
        const double clamped = std::clamp(u, -g.maxVelocity, g.maxVelocity);
        // Anti-windup by conditional integration: keep the new integral only if it does not push
        // further into the saturation.
        const bool saturated = clamped != u;
        if (usesI && !(saturated && error * u > 0.0))
            m_integral = candidateIntegral;
        u = clamped;
    } else if (usesI) {
        m_integral = candidateIntegral;
    }
    m_lastError = error;
    m_hasLast = true;
    for (std::size_t j = m_pending.size() - 1; j > 0; --j)
        m_pending[j] = m_pending[j - 1];
    m_pending[0] = u;
    return u;
}

} // namespace deltapick::control
