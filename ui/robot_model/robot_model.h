#pragma once
/// The robot as the user interface sees it: one DeltaKinematics instance (shared with every view),
/// its workspace envelope and test cube, and the current target pose with its inverse kinematics,
/// Jacobian and assessment. The kinematics explorer edits the target; later the operator GUI feeds
/// it commanded or measured poses. Units are the core's: metres and radians.

#include "core/kinematics/workspace.h"
#include "ui/robot_model/pose_assessment.h"
#include "ui/robot_model/pose_bounds.h"

#include <QObject>

#include <map>
#include <memory>

namespace deltapick::ui {

class RobotModel : public QObject
{
    Q_OBJECT

public:
    /// `configured` is the geometry from the configuration file. It must pass kinematics::validate();
    /// an invalid one is replaced by the defaults of its platform (see DeltaKinematics).
    explicit RobotModel(const kinematics::DeltaGeometry &configured, QObject *parent = nullptr);

    /// The one solver of this model. Views keep the pointer; it is replaced (not mutated) when the
    /// platform model changes, and kinematicsChanged() is emitted.
    [[nodiscard]] std::shared_ptr<const kinematics::DeltaKinematics> kinematics() const { return m_current.kin; }
    [[nodiscard]] const kinematics::WorkspaceEnvelope &envelope() const { return m_current.envelope; }
    [[nodiscard]] const kinematics::TestCube &testCube() const { return m_current.cube; }
    [[nodiscard]] const kinematics::WorkspaceSpec &workspaceSpec() const { return m_spec; }
    /// The range of poses the explorer offers (larger than the usable workspace).
    [[nodiscard]] const PoseBounds &bounds() const { return m_current.bounds; }
    [[nodiscard]] kinematics::PlatformKind platform() const { return m_current.kin->geometry().platform; }

    [[nodiscard]] const kinematics::Pose &target() const { return m_target; }
    /// inverseChecked() of target(): joints [rad] when ok(), else the reason.
    [[nodiscard]] const kinematics::IkResult &ik() const { return m_ik; }
    /// Jacobian at target(); zero (ok == false) when the target is refused.
    [[nodiscard]] const kinematics::JacobianResult &jacobian() const { return m_jacobian; }
    [[nodiscard]] const PoseAssessment &assessment() const { return m_assessment; }

public slots:
    /// Switches the platform model. Link lengths and limits stay those of the configuration; arm
    /// azimuths are the configured ones for the configured platform, else that platform's defaults.
    /// The target is kept (clamped to the new bounds) and re-evaluated.
    void setPlatform(deltapick::kinematics::PlatformKind kind);
    /// Sets the target pose [m, rad] and recomputes IK. A pose with NaN or infinity is refused
    /// (the target stays as it was) and false is returned.
    bool setTarget(const deltapick::kinematics::Pose &pose);
    /// Moves the target to the home pose of the current kinematics.
    void goHome();

signals:
    /// kinematics(), envelope(), testCube() and bounds() were replaced. targetChanged() follows.
    void kinematicsChanged();
    /// target(), ik(), jacobian() or assessment() changed.
    void targetChanged();

private:
    struct Solver
    {
        std::shared_ptr<const kinematics::DeltaKinematics> kin;
        kinematics::WorkspaceEnvelope envelope;
        kinematics::TestCube cube;
        PoseBounds bounds;
    };

    [[nodiscard]] Solver buildSolver(kinematics::PlatformKind kind) const;
    void evaluate();

    kinematics::DeltaGeometry m_configured;
    kinematics::WorkspaceSpec m_spec;
    std::map<kinematics::PlatformKind, Solver> m_cache; ///< envelopes take ~0.25 s: compute each once
    Solver m_current;
    kinematics::Pose m_target;
    kinematics::IkResult m_ik;
    kinematics::JacobianResult m_jacobian;
    PoseAssessment m_assessment;
};

} // namespace deltapick::ui
