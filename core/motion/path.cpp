#include "core/motion/path.h"

#include <algorithm>
#include <cmath>

namespace deltapick::motion {

using kinematics::Pose;

namespace {

double clampUnit(double s)
{
    return s > 0.0 ? std::min(s, 1.0) : 0.0; // NaN → 0, like the motion laws
}

} // namespace

LinePath::LinePath(const Pose &start, const Pose &end)
    : m_start(start.vector())
    , m_delta(end.vector() - start.vector())
{
}

PathSample LinePath::sample(double s) const
{
    PathSample r;
    const double u = clampUnit(s);
    // Exactly the end pose at s = 1 (start + 1·delta could differ in the last bit).
    r.pose = Pose::fromVector(u >= 1.0 ? Eigen::Vector4d(m_start + m_delta) : Eigen::Vector4d(m_start + u * m_delta));
    r.d1 = m_delta;
    return r;
}

double LinePath::length() const { return m_delta.head<3>().norm(); }

double LinePath::rotation() const { return std::abs(m_delta[3]); }

LinePath zMovePath(const Pose &start, double dz)
{
    Pose end = start;
    end.z += dz;
    return {start, end};
}

ArcPath::ArcPath(const ArcSpec &spec)
    : m_spec(spec)
{
}

PathSample ArcPath::sample(double s) const
{
    const ArcSpec &a = m_spec;
    const double u = clampUnit(s);
    const double angle = a.startAngle + a.sweep * u;
    const double c = std::cos(angle), sn = std::sin(angle);
    const double r = a.radius, w = a.sweep;
    PathSample p;
    p.pose = Pose{a.centreX + r * c, a.centreY + r * sn, a.z + a.rise * u, a.phiStart + (a.phiEnd - a.phiStart) * u};
    p.d1 = Eigen::Vector4d(-r * w * sn, r * w * c, a.rise, a.phiEnd - a.phiStart);
    p.d2 = Eigen::Vector4d(-r * w * w * c, -r * w * w * sn, 0.0, 0.0);
    p.d3 = Eigen::Vector4d(r * w * w * w * sn, -r * w * w * w * c, 0.0, 0.0);
    return p;
}

double ArcPath::length() const { return std::hypot(m_spec.radius * m_spec.sweep, m_spec.rise); }

double ArcPath::rotation() const { return std::abs(m_spec.phiEnd - m_spec.phiStart); }

ArcPath circlePath(double centreX, double centreY, double z, double radius, double startAngle, double sweep)
{
    ArcSpec s;
    s.centreX = centreX;
    s.centreY = centreY;
    s.z = z;
    s.radius = radius;
    s.startAngle = startAngle;
    s.sweep = sweep;
    return ArcPath(s);
}

ArcPath helixPath(double centreX, double centreY, double z, double radius, double startAngle, double sweep,
                  double rise)
{
    ArcSpec s;
    s.centreX = centreX;
    s.centreY = centreY;
    s.z = z;
    s.radius = radius;
    s.startAngle = startAngle;
    s.sweep = sweep;
    s.rise = rise;
    return ArcPath(s);
}

} // namespace deltapick::motion
