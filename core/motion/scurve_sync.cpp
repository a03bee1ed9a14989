#include "core/motion/scurve_sync.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace deltapick::motion {

namespace {

std::string indexed(const char *name, std::size_t i)
{
    return std::string(name) + "[" + std::to_string(i) + "]";
}

} // namespace

Result<SyncedSCurves> SyncedSCurves::plan(std::span<const double> distances, std::span<const AxisLimits> limits,
                                          SyncMethod method)
{
    const std::size_t n = distances.size();
    if (limits.size() != n && limits.size() != 1)
        return MotionError{"limits.size", static_cast<double>(limits.size()),
                           "must be 1 or the number of axes (" + std::to_string(n) + ")"};
    for (std::size_t i = 0; i < n; ++i) {
        const AxisLimits &l = limits[limits.size() == 1 ? 0 : i];
        if (auto e = requireFinite(indexed("distance", i), distances[i]))
            return *e;
        if (auto e = requirePositive(indexed("maxVelocity", i), l.maxVelocity))
            return *e;
        if (auto e = requirePositive(indexed("maxAcceleration", i), l.maxAcceleration))
            return *e;
        if (auto e = requirePositive(indexed("maxJerk", i), l.maxJerk))
            return *e;
    }

    SyncedSCurves s;
    s.m_method = method;
    s.m_distance.assign(distances.begin(), distances.end());
    if (method == SyncMethod::Proportional) {
        constexpr double inf = std::numeric_limits<double>::infinity();
        AxisLimits unit{inf, inf, inf};
        for (std::size_t i = 0; i < n; ++i) {
            const double L = std::abs(distances[i]);
            if (L == 0.0)
                continue;
            const AxisLimits &l = limits[limits.size() == 1 ? 0 : i];
            unit.maxVelocity = std::min(unit.maxVelocity, l.maxVelocity / L);
            unit.maxAcceleration = std::min(unit.maxAcceleration, l.maxAcceleration / L);
            unit.maxJerk = std::min(unit.maxJerk, l.maxJerk / L);
        }
        if (std::isinf(unit.maxVelocity))
            return s; // nothing moves
        // A normalised limit can overflow to infinity only for sub-denormal distances; such an axis
        // is at rest for every practical purpose, but the planner needs finite limits.
        auto r = SCurve::plan(1.0, unit);
        if (!r)
            return MotionError{"distance", 0.0, "too small to plan: " + r.message()};
        s.m_unit = *r;
        s.m_duration = s.m_unit.duration();
        return s;
    }

    s.m_axis.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        auto r = SCurve::plan(std::abs(distances[i]), limits[limits.size() == 1 ? 0 : i]);
        if (!r) // cannot happen after the checks above; kept so no path returns an unplanned axis
            return r.error();
        s.m_duration = std::max(s.m_duration, r->duration());
        s.m_axis.push_back(*r);
    }
    s.m_stretch.resize(n, 1.0);
    for (std::size_t i = 0; i < n; ++i)
        s.m_stretch[i] = s.m_duration > 0.0 ? s.m_axis[i].duration() / s.m_duration : 1.0;
    return s;
}

SCurveSample SyncedSCurves::sample(std::size_t axis, double t) const
{
    if (axis >= m_distance.size() || !(t > 0.0)) // NaN counts as 0, like SCurve::sample()
        return {};
    const double L = m_distance[axis];
    if (t >= m_duration)
        return {L, 0.0, 0.0, 0.0}; // exact end point
    if (m_method == SyncMethod::Proportional) {
        const SCurveSample u = m_unit.sample(t);
        return {L * u.position, L * u.velocity, L * u.acceleration, L * u.jerk};
    }
    const double k = m_stretch[axis];
    const SCurveSample p = m_axis[axis].sample(t * k);
    const double sign = L < 0.0 ? -1.0 : 1.0;
    return {sign * p.position, sign * k * p.velocity, sign * k * k * p.acceleration, sign * k * k * k * p.jerk};
}

} // namespace deltapick::motion
