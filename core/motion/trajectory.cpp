#include "core/motion/trajectory.h"

#include <utility>

namespace deltapick::motion {

TrajectorySample sampleScaled(const MotionShape &shape, double duration, double t)
{
    TrajectorySample r;
    if (!(t > 0.0)) {
        r.pose = shape.sampleShape(0.0).pose;
        return r;
    }
    if (!(t < duration)) {
        r.pose = shape.sampleShape(1.0).pose;
        return r;
    }
    const ShapeSample s = shape.sampleShape(t / duration);
    const double inv = 1.0 / duration;
    r.pose = s.pose;
    r.velocity = s.d1 * inv;
    r.acceleration = s.d2 * (inv * inv);
    return r;
}

ScaledTrajectory::ScaledTrajectory(std::shared_ptr<const MotionShape> shape, double duration)
    : m_shape(std::move(shape))
    , m_duration(duration)
{
}

Result<ScaledTrajectory> ScaledTrajectory::create(std::shared_ptr<const MotionShape> shape, double duration)
{
    if (!shape)
        return MotionError{"shape", 0.0, "must not be null"};
    if (auto e = requirePositive("duration", duration))
        return *e;
    return ScaledTrajectory(std::move(shape), duration);
}

TrajectorySample ScaledTrajectory::sample(double t) const { return sampleScaled(*m_shape, m_duration, t); }

} // namespace deltapick::motion
