#include "ui/jog/jog_limits.h"

#include <algorithm>
#include <cmath>

namespace deltapick::ui {

namespace {

kinematics::Pose moved(const kinematics::Pose &pose, int axis, double delta)
{
    Eigen::Vector4d v = pose.vector();
    v[axis] += delta;
    return kinematics::Pose::fromVector(v);
}

} // namespace

double AxisLimit::fraction() const
{
    const double range = upper - lower;
    if (!valid || !(range > 0.0))
        return 0.5;
    return std::clamp((position - lower) / range, 0.0, 1.0);
}

AxisLimit JogLimits::classify(double position, double lower, double upper, double tolerance) const
{
    AxisLimit a;
    a.position = position;
    a.lower = lower;
    a.upper = upper;
    if (!(std::isfinite(position) && std::isfinite(lower) && std::isfinite(upper) && lower < upper))
        return a; // not valid: red, nothing allowed
    a.valid = true;
    a.inside = position >= lower && position <= upper;
    // Towards a limit only while it is farther than the tolerance; away from it always.
    a.minusAllowed = a.toLower() > tolerance;
    a.plusAllowed = a.toUpper() > tolerance;
    const double nearest = std::min(a.toLower(), a.toUpper());
    if (!a.inside || nearest <= tolerance)
        a.severity = Severity::Error;
    else if (nearest <= m_settings.warningFraction * (upper - lower))
        a.severity = Severity::Warning;
    else
        a.severity = Severity::Ok;
    return a;
}

AxisLimit JogLimits::joint(double position, double minimum, double maximum) const
{
    return classify(position, minimum, maximum, m_settings.angularTolerance);
}

AxisLimits JogLimits::joints(const kinematics::JointVector &q, const control::JointLimiterConfig &limits) const
{
    AxisLimits out;
    for (std::size_t j = 0; j < 4; ++j)
        out[j] = joint(q[static_cast<Eigen::Index>(j)], limits.positionMin[j], limits.positionMax[j]);
    return out;
}

double JogLimits::distanceToBoundary(const kinematics::Pose &pose, int axis, int direction,
                                     const kinematics::WorkspaceEnvelope &envelope) const
{
    if (axis < 0 || axis > 3 || (direction != 1 && direction != -1) || !pose.isFinite() || envelope.empty())
        return -1.0;
    if (!envelope.contains(pose))
        return 0.0;
    const bool angular = axis == 3;
    const double step = angular ? m_settings.angularSearchStep : m_settings.linearSearchStep;
    const double range = angular ? m_settings.angularSearchRange : m_settings.linearSearchRange;
    const double resolution = angular ? m_settings.angularResolution : m_settings.linearResolution;
    if (!(step > 0.0 && range > 0.0 && resolution > 0.0))
        return -1.0;
    // Coarse steps until the first pose outside, then bisect between the last inside and it.
    double inside = 0.0;
    double outside = -1.0;
    for (double d = std::min(step, range); outside < 0.0; d = std::min(d + step, range)) {
        if (!envelope.contains(moved(pose, axis, direction * d))) {
            outside = d;
        } else {
            inside = d;
            if (d >= range)
                return range;
        }
    }
    while (outside - inside > resolution) {
        const double mid = 0.5 * (inside + outside);
        if (envelope.contains(moved(pose, axis, direction * mid)))
            inside = mid;
        else
            outside = mid;
    }
    return inside;
}

AxisLimit JogLimits::cartesian(const kinematics::Pose &pose, int axis, const kinematics::WorkspaceEnvelope &envelope) const
{
    const double tolerance = axis == 3 ? m_settings.angularTolerance : m_settings.linearTolerance;
    if (axis < 0 || axis > 3 || !pose.isFinite() || envelope.empty()) {
        AxisLimit invalid;
        if (axis >= 0 && axis <= 3)
            invalid.position = pose.vector()[axis];
        return invalid;
    }
    const double position = pose.vector()[axis];
    if (!envelope.contains(pose)) {
        AxisLimit outside = classify(position, position - tolerance, position + tolerance, tolerance);
        outside.inside = false;
        outside.severity = Severity::Error;
        outside.minusAllowed = true;
        outside.plusAllowed = true;
        return outside;
    }
    const double minus = distanceToBoundary(pose, axis, -1, envelope);
    const double plus = distanceToBoundary(pose, axis, +1, envelope);
    return classify(position, position - minus, position + plus, tolerance);
}

AxisLimits JogLimits::cartesianAxes(const kinematics::Pose &pose, const kinematics::WorkspaceEnvelope &envelope) const
{
    AxisLimits out;
    for (int a = 0; a < 4; ++a)
        out[static_cast<std::size_t>(a)] = cartesian(pose, a, envelope);
    return out;
}

} // namespace deltapick::ui
