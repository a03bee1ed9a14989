#include "core/motion/scurve.h"

#include <algorithm>
#include <cmath>

namespace deltapick::motion {

namespace {

struct AccelPhase
{
    double total = 0.0; ///< Ta
    double jerkTime = 0.0; ///< Tj
};

AccelPhase accelPhase(double vp, double a, double j)
{
    if (vp * j >= a * a)
        return {vp / a + a / j, a / j};
    const double tj = std::sqrt(vp / j);
    return {2.0 * tj, tj};
}

} // namespace

Result<SCurve> SCurve::plan(double distance, const AxisLimits &limits)
{
    if (auto e = requireNonNegative("distance", distance))
        return *e;
    if (auto e = requirePositive("maxVelocity", limits.maxVelocity))
        return *e;
    if (auto e = requirePositive("maxAcceleration", limits.maxAcceleration))
        return *e;
    if (auto e = requirePositive("maxJerk", limits.maxJerk))
        return *e;

    SCurve c;
    c.m_distance = distance;
    if (distance == 0.0)
        return c;

    const double L = distance, vmax = limits.maxVelocity, a = limits.maxAcceleration, j = limits.maxJerk;
    double vp = vmax;
    AccelPhase ph = accelPhase(vmax, a, j);
    double cruise = 0.0;
    if (L >= vmax * ph.total) {
        cruise = L / vmax - ph.total;
    } else if (L >= 2.0 * a * a * a / (j * j)) {
        vp = 0.5 * a * (std::sqrt(a * a / (j * j) + 4.0 * L / a) - a / j);
        ph = accelPhase(vp, a, j);
    } else {
        vp = std::cbrt(0.25 * L * L * j); // (L√j/2)^(2/3)
        ph = accelPhase(vp, a, j);
    }
    // Round-off can make the constant-acceleration part a hair negative at the case boundaries.
    const double constAccel = std::max(0.0, ph.total - 2.0 * ph.jerkTime);
    c.m_segment = {ph.jerkTime, constAccel, ph.jerkTime, cruise, ph.jerkTime, constAccel, ph.jerkTime};
    c.m_j = {j, 0.0, -j, 0.0, -j, 0.0, j};
    c.m_peakVelocity = vp;
    c.m_peakAcceleration = j * ph.jerkTime;
    c.m_jerk = j;

    double t = 0.0, p = 0.0, v = 0.0, acc = 0.0;
    for (std::size_t i = 0; i < 7; ++i) {
        c.m_start[i] = t;
        c.m_p0[i] = p;
        c.m_v0[i] = v;
        c.m_a0[i] = acc;
        const double d = c.m_segment[i], jk = c.m_j[i];
        p += v * d + 0.5 * acc * d * d + jk * d * d * d / 6.0;
        v += acc * d + 0.5 * jk * d * d;
        acc += jk * d;
        t += d;
    }
    c.m_duration = t;
    return c;
}

SCurveSample SCurve::sample(double t) const
{
    if (!(t > 0.0))
        return {};
    if (t >= m_duration)
        return {m_distance, 0.0, 0.0, 0.0};
    std::size_t i = 6;
    while (i > 0 && t < m_start[i])
        --i;
    const double d = t - m_start[i], jk = m_j[i], a0 = m_a0[i], v0 = m_v0[i];
    SCurveSample s;
    s.jerk = jk;
    s.acceleration = a0 + jk * d;
    s.velocity = v0 + a0 * d + 0.5 * jk * d * d;
    s.position = m_p0[i] + v0 * d + 0.5 * a0 * d * d + jk * d * d * d / 6.0;
    return s;
}

} // namespace deltapick::motion
