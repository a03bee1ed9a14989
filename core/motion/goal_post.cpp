#include "core/motion/goal_post.h"

#include <algorithm>
#include <cmath>
#include <utility>

namespace deltapick::motion {

using kinematics::Pose;

GoalPostSpec GoalPostSpec::benchmark(const Pose &pick, double direction, double rotation)
{
    constexpr double kAcross = 0.305; // benchmarks.md "Pick cycle"
    GoalPostSpec s;
    s.start = pick;
    s.end = Pose{pick.x + kAcross * std::cos(direction), pick.y + kAcross * std::sin(direction), pick.z,
                 pick.phi + rotation};
    s.liftHeight = 0.025;
    return s;
}

GoalPostShape::GoalPostShape(const GoalPostSpec &spec)
    : m_spec(spec)
{
    const Pose &a = spec.start, &b = spec.end;
    m_zTop = std::max(a.z, b.z) + spec.liftHeight;
    // A vertical phase shorter than kRoundOffHeight gets no window of its own: its window would be
    // ~√h wide, so its jerk would grow as h^(-1/2) and a move between two poses whose heights differ
    // by round-off (1e-13 m) would be timed at seconds. The tool then starts (or ends) that height
    // step at once: below a micrometre, less than one encoder count of any arm.
    constexpr double kRoundOffHeight = 1e-6;
    const double hu = m_zTop - a.z >= kRoundOffHeight ? m_zTop - a.z : 0.0;
    const double hd = m_zTop - b.z >= kRoundOffHeight ? m_zTop - b.z : 0.0;
    const double across = std::max(std::hypot(b.x - a.x, b.y - a.y), spec.rotationRadius * std::abs(b.phi - a.phi));
    const double cv = lawPeaks(spec.verticalLaw).acceleration, ch = lawPeaks(spec.horizontalLaw).acceleration;
    const double tu = std::sqrt(cv * hu), td = std::sqrt(cv * hd), th = std::sqrt(ch * across);
    m_overlap = tu + td > 0.0 ? std::min(spec.overlap, th / (tu + td)) : 0.0;
    const double total = (1.0 - m_overlap) * (tu + td) + th;
    if (total <= 0.0) { // start == end and no lift: the shape stands still
        m_phases = {0.0, 0.0, 0.0, 1.0};
        return;
    }
    m_phases.liftEnd = tu / total;
    m_phases.strokeStart = (1.0 - m_overlap) * tu / total;
    m_phases.strokeEnd = ((1.0 - m_overlap) * tu + th) / total;
    m_phases.descentStart = 1.0 - td / total;
    // The cap on the overlap guarantees descentStart ≥ liftEnd up to round-off; make it exact so the
    // lift and the descent can never overlap.
    m_phases.descentStart = std::max(m_phases.descentStart, m_phases.liftEnd);
}

Result<GoalPostShape> GoalPostShape::create(const GoalPostSpec &spec)
{
    const std::pair<const char *, double> finite[] = {
        {"start.x", spec.start.x}, {"start.y", spec.start.y}, {"start.z", spec.start.z}, {"start.phi", spec.start.phi},
        {"end.x", spec.end.x},     {"end.y", spec.end.y},     {"end.z", spec.end.z},     {"end.phi", spec.end.phi}};
    for (const auto &[name, value] : finite)
        if (auto e = requireFinite(name, value))
            return *e;
    if (auto e = requireNonNegative("liftHeight", spec.liftHeight))
        return *e;
    if (!(spec.overlap >= 0.0 && spec.overlap <= 1.0))
        return MotionError{"overlap", spec.overlap, "must be within [0, 1]"};
    if (auto e = requirePositive("rotationRadius", spec.rotationRadius))
        return *e;
    return GoalPostShape(spec);
}

namespace {

/// Adds the τ-derivatives of `distance` · law((τ − begin) / width) to component `i`; returns law's s.
double addPhase(ShapeSample &out, Eigen::Index i, MotionLaw law, double tau, double begin, double width,
                double distance)
{
    if (width <= 0.0)
        return tau >= begin ? 1.0 : 0.0;
    const LawSample l = sampleLaw(law, (tau - begin) / width);
    const double inv = 1.0 / width;
    out.d1[i] += distance * l.ds * inv;
    out.d2[i] += distance * l.dds * inv * inv;
    out.d3[i] += distance * l.ddds * inv * inv * inv;
    return l.s;
}

} // namespace

ShapeSample GoalPostShape::sampleShape(double tau) const
{
    const double t = tau > 0.0 ? std::min(tau, 1.0) : 0.0; // NaN → 0
    const Pose &a = m_spec.start, &b = m_spec.end;
    const GoalPostPhases &p = m_phases;
    ShapeSample s;
    if (t >= 1.0) {
        s.pose = b; // exact end pose, whatever the round-off of the sums
        return s;
    }
    const double hu = m_zTop - a.z, hd = m_zTop - b.z;
    const double up = addPhase(s, 2, m_spec.verticalLaw, t, 0.0, p.liftEnd, hu);
    const double down = addPhase(s, 2, m_spec.verticalLaw, t, p.descentStart, 1.0 - p.descentStart, -hd);
    // z from the nearer plane upwards: a.z + (≥ 0) can never round below a.z, and the lift and the
    // descent never overlap, so the tool never dips under the pick or place plane, not even by an ulp.
    double z = m_zTop;
    if (t < p.liftEnd)
        z = a.z + hu * up;
    else if (t > p.descentStart)
        z = b.z + hd * (1.0 - down);
    const double width = p.strokeEnd - p.strokeStart;
    const double sx = addPhase(s, 0, m_spec.horizontalLaw, t, p.strokeStart, width, b.x - a.x);
    addPhase(s, 1, m_spec.horizontalLaw, t, p.strokeStart, width, b.y - a.y);
    addPhase(s, 3, m_spec.horizontalLaw, t, p.strokeStart, width, b.phi - a.phi);
    s.pose = Pose{a.x + (b.x - a.x) * sx, a.y + (b.y - a.y) * sx, z, a.phi + (b.phi - a.phi) * sx};
    return s;
}

GoalPostTrajectory::GoalPostTrajectory(GoalPostShape shape, double duration)
    : m_shape(std::move(shape))
    , m_duration(duration)
{
}

Result<GoalPostTrajectory> GoalPostTrajectory::create(const GoalPostSpec &spec, double duration)
{
    auto shape = GoalPostShape::create(spec);
    if (!shape)
        return shape.error();
    if (auto e = requirePositive("duration", duration))
        return *e;
    return GoalPostTrajectory(*shape, duration);
}

TrajectorySample GoalPostTrajectory::sample(double t) const { return sampleScaled(m_shape, m_duration, t); }

} // namespace deltapick::motion
