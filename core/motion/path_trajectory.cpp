#include "core/motion/path_trajectory.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace deltapick::motion {

ShapeSample composePath(const PathSample &p, double s1, double s2, double s3)
{
    ShapeSample r;
    r.pose = p.pose;
    r.d1 = p.d1 * s1;
    r.d2 = p.d2 * (s1 * s1) + p.d1 * s2;
    r.d3 = p.d3 * (s1 * s1 * s1) + p.d2 * (3.0 * s1 * s2) + p.d1 * s3;
    return r;
}

PathShape::PathShape(std::shared_ptr<const Path> path, MotionLaw law)
    : m_path(std::move(path))
    , m_law(law)
{
}

ShapeSample PathShape::sampleShape(double tau) const
{
    const LawSample l = sampleLaw(m_law, tau);
    return composePath(m_path->sample(l.s), l.ds, l.dds, l.ddds);
}

PathTrajectory::PathTrajectory(std::shared_ptr<const Path> path, Timing timing, MotionLaw law, double duration,
                               SCurve profile)
    : m_path(std::move(path))
    , m_timing(timing)
    , m_law(law)
    , m_duration(duration)
    , m_profile(profile)
{
}

Result<PathTrajectory> PathTrajectory::withLaw(std::shared_ptr<const Path> path, MotionLaw law, double duration)
{
    if (!path)
        return MotionError{"path", 0.0, "must not be null"};
    if (auto e = requirePositive("duration", duration))
        return *e;
    return PathTrajectory(std::move(path), Timing::Law, law, duration, SCurve());
}

Result<PathTrajectory> PathTrajectory::withSCurve(std::shared_ptr<const Path> path, const AxisLimits &linear,
                                                  const AxisLimits &angular)
{
    if (!path)
        return MotionError{"path", 0.0, "must not be null"};
    const std::pair<const char *, double> checks[] = {
        {"maxVelocity", linear.maxVelocity},          {"maxAcceleration", linear.maxAcceleration},
        {"maxJerk", linear.maxJerk},                  {"maxAngularVelocity", angular.maxVelocity},
        {"maxAngularAcceleration", angular.maxAcceleration}, {"maxAngularJerk", angular.maxJerk}};
    for (const auto &[name, value] : checks)
        if (auto e = requirePositive(name, value))
            return *e;
    const double L = path->length(), R = path->rotation();
    if (auto e = requireNonNegative("path.length", L))
        return *e;
    if (auto e = requireNonNegative("path.rotation", R))
        return *e;

    constexpr double inf = std::numeric_limits<double>::infinity();
    AxisLimits unit{inf, inf, inf};
    auto tighten = [&unit](double distance, const AxisLimits &l) {
        if (distance <= 0.0)
            return;
        unit.maxVelocity = std::min(unit.maxVelocity, l.maxVelocity / distance);
        unit.maxAcceleration = std::min(unit.maxAcceleration, l.maxAcceleration / distance);
        unit.maxJerk = std::min(unit.maxJerk, l.maxJerk / distance);
    };
    tighten(L, linear);
    tighten(R, angular);
    if (std::isinf(unit.maxVelocity)) // the path does not move: a zero-duration trajectory
        return PathTrajectory(std::move(path), Timing::SCurve, MotionLaw::Polynomial345, 0.0, SCurve());
    auto profile = SCurve::plan(1.0, unit);
    if (!profile)
        return MotionError{"path.length", L, "too short to plan: " + profile.message()};
    const double T = profile->duration();
    return PathTrajectory(std::move(path), Timing::SCurve, MotionLaw::Polynomial345, T, *profile);
}

SCurveSample PathTrajectory::parameter(double t) const
{
    if (m_timing == Timing::SCurve)
        return m_profile.sample(t);
    if (!(t > 0.0))
        return {};
    if (!(t < m_duration))
        return {1.0, 0.0, 0.0, 0.0};
    const LawSample l = sampleLaw(m_law, t / m_duration);
    const double inv = 1.0 / m_duration;
    return {l.s, l.ds * inv, l.dds * inv * inv, l.ddds * inv * inv * inv};
}

TrajectorySample PathTrajectory::sample(double t) const
{
    const SCurveSample u = parameter(t);
    const PathSample p = m_path->sample(u.position);
    TrajectorySample r;
    r.pose = p.pose;
    r.velocity = p.d1 * u.velocity;
    r.acceleration = p.d2 * (u.velocity * u.velocity) + p.d1 * u.acceleration;
    return r;
}

} // namespace deltapick::motion
