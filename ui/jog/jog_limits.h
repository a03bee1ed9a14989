#pragma once
/// Where each jog axis stands inside its limits, so the jog panel can show a limit before it is hit.
///
/// Joint axes: the soft limits of the joint limiter, [positionMin, positionMax] per joint [rad].
/// Cartesian axes (x, y, z [m], φ [rad]): the workspace envelope's boundary along that axis through
/// the current pose, found by stepping the pose with WorkspaceEnvelope::contains() (coarse steps,
/// then bisection), both ways. The envelope is the same one the motion controller stops a jog at.
///
/// Each axis gets a severity: red (Error) at a limit (closer than the tolerance) or outside, amber
/// (Warning) within warningFraction of the axis range of a limit, green otherwise; and whether a jog
/// towards each side is still allowed (never towards a limit that is reached; always back out of it).
/// Pure: no widgets, no cell.

#include "core/control/joint_limiter.h"
#include "core/kinematics/types.h"
#include "core/kinematics/workspace.h"
#include "ui/common/status_colors.h"

#include <array>

namespace deltapick::ui {

struct JogLimitSettings
{
    double warningFraction = 0.10;   ///< amber within this fraction of the axis range of a limit [1]
    /// At a Cartesian limit when closer than this [m]: the controller stops a jog one control cycle
    /// (≤ 1.4 mm at 100 mm/s and 14 ms) before the boundary.
    double linearTolerance = 0.002;
    /// At a joint or φ limit when closer than this [rad]: the controller holds a joint 5 mrad plus at
    /// most one cycle's motion (7 mrad at 0.5 rad/s) short of its soft limit.
    double angularTolerance = 0.015;
    double linearSearchStep = 0.005;  ///< coarse step along x, y, z before bisection [m]
    double angularSearchStep = 0.02;  ///< coarse step along φ before bisection [rad]
    double linearSearchRange = 2.0;   ///< a boundary farther than this along x, y, z counts as this far [m]
    double angularSearchRange = 6.3;  ///< the same along φ [rad]
    double linearResolution = 1e-4;   ///< bisection stops at this interval [m]
    double angularResolution = 1e-4;  ///< [rad]
};

/// One axis inside its limits. Lengths in m (x, y, z), angles in rad (φ, joints).
struct AxisLimit
{
    bool valid = false;  ///< false: no limits known, or the position or a limit is not a number
    bool inside = false; ///< the position lies within [lower, upper]
    double position = 0.0;
    double lower = 0.0;  ///< the limit on the minus side
    double upper = 0.0;  ///< the limit on the plus side
    Severity severity = Severity::Error;
    bool minusAllowed = false; ///< a jog in −direction may start
    bool plusAllowed = false;  ///< a jog in +direction may start

    [[nodiscard]] double toLower() const { return position - lower; } ///< distance to the minus limit
    [[nodiscard]] double toUpper() const { return upper - position; } ///< distance to the plus limit
    /// (position − lower) / (upper − lower) clamped to [0, 1]; 0.5 when not valid or the range is empty.
    [[nodiscard]] double fraction() const;
};

using AxisLimits = std::array<AxisLimit, 4>;

class JogLimits
{
public:
    explicit JogLimits(JogLimitSettings settings = {}) : m_settings(settings) {}

    [[nodiscard]] const JogLimitSettings &settings() const { return m_settings; }

    /// A joint at `position` with soft limits [minimum, maximum] [rad].
    [[nodiscard]] AxisLimit joint(double position, double minimum, double maximum) const;
    /// All four joints against the limiter's soft limits.
    [[nodiscard]] AxisLimits joints(const kinematics::JointVector &q, const control::JointLimiterConfig &limits) const;

    /// Tool axis `axis` (0 x, 1 y, 2 z, 3 φ) through `pose` against `envelope`. Outside the envelope
    /// both directions stay allowed (the controller refuses what leads further out) and it is red.
    [[nodiscard]] AxisLimit cartesian(const kinematics::Pose &pose, int axis,
                                      const kinematics::WorkspaceEnvelope &envelope) const;
    [[nodiscard]] AxisLimits cartesianAxes(const kinematics::Pose &pose, const kinematics::WorkspaceEnvelope &envelope) const;

    /// How far `pose` can move along `axis` in `direction` (+1 or −1) and stay inside `envelope`
    /// [m or rad]: 0 when the pose is outside, at most the search range, negative for bad arguments.
    [[nodiscard]] double distanceToBoundary(const kinematics::Pose &pose, int axis, int direction,
                                            const kinematics::WorkspaceEnvelope &envelope) const;

private:
    [[nodiscard]] AxisLimit classify(double position, double lower, double upper, double tolerance) const;

    JogLimitSettings m_settings;
};

} // namespace deltapick::ui
