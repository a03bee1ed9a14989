#pragma once
/// The pick "goal post": up from the pick pose, across, down to the place pose (benchmarks.md:
/// 25 mm up, 305 mm across, 25 mm down, 90° tool rotation on the way), with blended corners.
///
/// In normalised time τ ∈ [0, 1] three rest-to-rest laws run, each inside its own window:
///   lift     [0, τ1]:          z += hu · sv(τ / τ1)                        hu = zTop − z_start
///   stroke   [τ2, τ3]:         (x, y, φ) += Δ · sh((τ − τ2) / (τ3 − τ2))
///   descent  [τ4, 1]:          z −= hd · sv((τ − τ4) / (1 − τ4))           hd = zTop − z_end
/// with zTop = max(z_start, z_end) + liftHeight. The stroke starts before the lift ends and ends after
/// the descent starts: `overlap` is the fraction of the lift (and of the descent) shared with the
/// stroke, which rounds the corners and shortens the cycle. Because every law is monotonic and the
/// lift ends before the descent starts, z never drops below z_start before the descent nor below
/// z_end after it: the tool never dips under the pick or place plane. Each component is C² (the
/// laws have zero velocity and acceleration at their ends), so position, velocity and acceleration
/// are continuous.
///
/// Phase lengths follow "equal peak acceleration per phase": a phase of distance d along a law with
/// peak coefficient Ca gets a weight √(Ca d) (the duration that gives unit peak acceleration). The
/// stroke's distance is max(horizontal distance, rotationRadius · |Δφ|). With weights Tu, Th, Td
/// the cycle is (1 − o)(Tu + Td) + Th, normalised to 1. The overlap is capped at Th / (Tu + Td) so
/// the descent never starts before the lift has ended (effectiveOverlap()). A lift or descent below
/// a micrometre (round-off between two poses at one height) gets no window: it is stepped at τ = 0
/// (or τ = 1), which keeps a level move as fast as an exactly level one.

#include "core/motion/motion_law.h"
#include "core/motion/result.h"
#include "core/motion/trajectory.h"

#include <numbers>

namespace deltapick::motion {

struct GoalPostSpec
{
    kinematics::Pose start;      ///< pick pose [m, rad]
    kinematics::Pose end;        ///< place pose; the tool turns by Δφ = end.φ − start.φ during the stroke
    double liftHeight = 0.025;   ///< height of the stroke above the higher of the two poses [m]
    double overlap = 0.5;        ///< [0, 1]: 0 = stop at the corners, 1 = stroke starts with the lift
    MotionLaw verticalLaw = MotionLaw::Polynomial345;
    MotionLaw horizontalLaw = MotionLaw::Polynomial345;
    double rotationRadius = 0.05; ///< [m], counts the tool rotation as a distance when sharing time

    /// The benchmark cycle: from `pick`, 25 mm up, 305 mm across along azimuth `direction` [rad],
    /// 25 mm down, turning the tool by `rotation` [rad] (90° by default).
    [[nodiscard]] static GoalPostSpec benchmark(const kinematics::Pose &pick, double direction = 0.0,
                                                double rotation = std::numbers::pi / 2);
};

/// Window boundaries in τ (see the file comment).
struct GoalPostPhases
{
    double liftEnd = 0.0;      ///< τ1
    double strokeStart = 0.0;  ///< τ2
    double strokeEnd = 0.0;    ///< τ3
    double descentStart = 0.0; ///< τ4
};

class GoalPostShape final : public MotionShape
{
public:
    /// Refuses non-finite poses, a negative or non-finite lift, an overlap outside [0, 1] and a
    /// rotation radius that is not finite and > 0.
    [[nodiscard]] static Result<GoalPostShape> create(const GoalPostSpec &spec);

    [[nodiscard]] ShapeSample sampleShape(double tau) const override;
    [[nodiscard]] const GoalPostSpec &spec() const { return m_spec; }
    [[nodiscard]] const GoalPostPhases &phases() const { return m_phases; }
    [[nodiscard]] double topHeight() const { return m_zTop; } ///< zTop [m]
    [[nodiscard]] double effectiveOverlap() const { return m_overlap; }

private:
    explicit GoalPostShape(const GoalPostSpec &spec);

    GoalPostSpec m_spec;
    GoalPostPhases m_phases;
    double m_zTop = 0.0;
    double m_overlap = 0.0;
};

/// The goal post played in a fixed duration T [s].
class GoalPostTrajectory final : public Trajectory
{
public:
    /// Refuses what GoalPostShape::create() refuses and a duration that is not finite and > 0.
    [[nodiscard]] static Result<GoalPostTrajectory> create(const GoalPostSpec &spec, double duration);

    [[nodiscard]] double duration() const override { return m_duration; }
    [[nodiscard]] TrajectorySample sample(double t) const override;
    [[nodiscard]] const GoalPostShape &shape() const { return m_shape; }

private:
    GoalPostTrajectory(GoalPostShape shape, double duration);
    GoalPostShape m_shape;
    double m_duration;
};

} // namespace deltapick::motion
