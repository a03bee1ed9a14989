#pragma once
/// Everything the robot view draws, computed from the kinematics and kept in metres: the mechanism
/// at the displayed pose, the workspace envelope, the test cube, the target and its state. Built here,
/// drawn by RobotPainter, so the drawing code never does kinematics and the math never paints.

#include "core/kinematics/workspace.h"
#include "ui/common/status_colors.h"
#include "ui/robot_model/pose_bounds.h"

#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

namespace deltapick::ui {

/// What the view is told about a pose. A refused pose (ok == false) keeps the last valid mechanism
/// on screen, greyed, and marks the target with a red cross.
struct RobotPoseState
{
    kinematics::Pose pose;                                        ///< target [m, rad]
    kinematics::JointVector joints = kinematics::JointVector::Zero(); ///< θ1..θ4 [rad], used when ok
    bool ok = false;
    QString message;                    ///< e.g. "unreachable: arm 3, out of reach by 12.0 mm"
    Severity severity = Severity::Error; ///< Ok / Warning (limit near) / Error (refused)
    int faultArm = -1;                  ///< 0-based arm to highlight, −1 if none
};

/// What the view shows at any moment.
enum class RobotViewState {
    Empty,       ///< no pose yet: base and workspace only
    Reachable,   ///< the mechanism is drawn at the target
    NearLimit,   ///< reachable, drawn, with an amber warning
    Unreachable, ///< refused: target as a red cross, last valid mechanism greyed (if any)
};

struct RobotScene
{
    // The robot
    int arms = 4;
    kinematics::PlatformKind platform = kinematics::PlatformKind::ArticulatedPlate;
    double baseRadius = 0.2; ///< [m]
    std::array<kinematics::Vec3, 4> armRadial{};     ///< unit vector towards each arm
    std::array<kinematics::Vec3, 4> armTangential{}; ///< motor axis direction of each arm

    // The workspace
    std::vector<std::pair<double, double>> envelope; ///< (z, r(z)) [m] from the top slice down
    double envelopeMaxRadius = 0.0;                  ///< [m]
    kinematics::TestCube cube;

    // The visible world [m]: x and y in ±halfWidth, z in [zBottom, zTop]
    double halfWidth = 0.6;
    double zTop = 0.2;
    double zBottom = -1.1;

    // The state
    RobotViewState state = RobotViewState::Empty;
    RobotPoseState target;
    double radiusAtTarget = 0.0; ///< r(z) of the envelope at the target's z [m]; 0 outside it
    /// Forearm attachment points of the target even when refused (to show which arm misses) [m].
    std::array<kinematics::Vec3, 4> targetAttach{};
    /// The mechanism drawn: at the target when reachable, the last valid one (greyed) when not.
    std::optional<kinematics::MechanismPoints> mechanism;
    kinematics::Pose mechanismPose;
    bool mechanismCurrent = false; ///< false: it is the greyed last valid pose
    std::vector<kinematics::Pose> trajectory;

    /// Takes the robot, envelope and cube of new kinematics, sizes the visible world from `bounds`
    /// (and the mechanism's own extent), and forgets the previous pose and mechanism (they belong to
    /// other kinematics). A trajectory, being poses in the base frame, is kept.
    void setWorkspace(const kinematics::DeltaKinematics &kin, const kinematics::WorkspaceEnvelope &envelope,
                      const kinematics::TestCube &cube, const PoseBounds &bounds);
    /// r(z) of the envelope [m]: the lower of the two slices around z, 0 outside the envelope.
    [[nodiscard]] double radiusAt(double z) const;
    /// Applies a pose state: a reachable one replaces the mechanism, a refused one greys it.
    void setPose(const kinematics::DeltaKinematics &kin, const RobotPoseState &state);
};

} // namespace deltapick::ui
