#pragma once
/// Inverse and forward kinematics, Jacobian and limit checks of a 4-DOF delta robot, for every
/// platform model of PlatformKind. Geometry is a parameter of the object, never a global: the control
/// worker and the UI preview each own one built from the same configuration.
///
/// All platform models share one per-arm solver (arm_solver.h); they differ only in where the
/// forearm attachment points B_i sit for a pose (x, y, z, φ):
/// - PaperRigid:       B_i = P + Rot_z(φ) R2 (cos(α_i+β), sin(α_i+β), 0)
/// - ArticulatedPlate: B_i = P + σ_i (ℓ/2) u(ψ) + c_i, ψ = ψ0 + φ/k, u(ψ) = (cos ψ, sin ψ, 0);
///                     arms 1-2 ride bar A (σ = −1), arms 3-4 bar B (σ = +1); at φ = 0 the attachment
///                     points are R2 (cos α_i, sin α_i, 0) from the tool centre.
/// - ThreeArmsRotary:  B_i = P + R2 (cos α_i, sin α_i, 0) for arms 1-3, θ4 = φ + rotaryOffset.

#include "core/kinematics/arm_solver.h"
#include "core/kinematics/geometry.h"

#include <Eigen/Core>

#include <array>
#include <string>

namespace deltapick::kinematics {

enum class IkStatus {
    Ok,
    NonFinitePose,     ///< NaN or infinite input
    Unreachable,       ///< an arm cannot reach its attachment point (arm, margin)
    JointLimit,        ///< a joint angle is outside [jointMin, jointMax] (arm, margin = excess [rad])
    ToolRotationLimit, ///< |φ| exceeds toolRotationLimit (margin = excess [rad])
    BallJointLimit,    ///< a forearm leaves its ball-joint cone (arm, margin = excess [rad])
};

struct IkResult
{
    IkStatus status = IkStatus::Ok;
    int arm = -1;        ///< 0-based index of the offending arm, −1 if none
    double margin = 0.0; ///< see IkStatus
    JointVector joints = JointVector::Zero();

    [[nodiscard]] bool ok() const { return status == IkStatus::Ok; }
    /// Operator-readable text, e.g. "unreachable: arm 3, out of reach by 12.0 mm".
    [[nodiscard]] std::string message() const;
};

enum class FkStatus { Ok, NonFiniteJoints, NoConvergence, NoSolution };

struct FkResult
{
    FkStatus status = FkStatus::Ok;
    Pose pose;
    int iterations = 0;
    double residual = 0.0; ///< max |‖B_i − E_i‖ − L2| [m]

    [[nodiscard]] bool ok() const { return status == FkStatus::Ok; }
    [[nodiscard]] std::string message() const;
};

/// Velocity relation A ẋ = B q̇ with ẋ = (ẋ, ẏ, ż, φ̇); q̇ = J ẋ with J = B⁻¹ A.
struct JacobianResult
{
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d B = Eigen::Vector4d::Zero(); ///< diagonal of B
    Eigen::Matrix4d J = Eigen::Matrix4d::Zero(); ///< joint rates per tool rates
    /// min_i |B_ii| / (L1 ‖e_i‖) ∈ [0, 1]: sine of the smallest upper-arm/forearm angle. 0 = serial
    /// singularity (arm stretched or folded, the workspace boundary).
    double serialMeasure = 0.0;
    /// |det Â| of A with unit rows and the φ column scaled by R2 ∈ [0, ~1]. 0 = parallel singularity.
    double parallelMeasure = 0.0;
    bool ok = false; ///< false when B is singular (J undefined)
};

/// Positions of the mechanism for drawing and for the simulator.
struct MechanismPoints
{
    int arms = 4;
    std::array<Vec3, 4> motor{};    ///< A_i
    std::array<Vec3, 4> elbow{};    ///< E_i
    std::array<Vec3, 4> attach{};   ///< B_i
};

class DeltaKinematics
{
public:
    /// The geometry must pass validate(); an invalid one is replaced by defaultFor(platform) and
    /// valid() returns false (so a broken configuration can never produce a broken solver).
    explicit DeltaKinematics(const DeltaGeometry &geometry = {});

    [[nodiscard]] const DeltaGeometry &geometry() const { return m_geometry; }
    [[nodiscard]] bool valid() const { return m_valid; }
    [[nodiscard]] int motorArms() const { return m_arms; }
    [[nodiscard]] const ArmFrame &arm(int i) const { return m_frames[static_cast<std::size_t>(i)]; }

    /// Inverse kinematics with joint and tool-rotation limits. `previous`, if given, selects each
    /// arm's branch by continuity. Never returns NaN joints: status says why a pose is refused.
    [[nodiscard]] IkResult inverse(const Pose &pose, const JointVector *previous = nullptr) const;

    /// inverse() plus the ball-joint cone check (for trajectory checks and the workspace map).
    [[nodiscard]] IkResult inverseChecked(const Pose &pose, const JointVector *previous = nullptr) const;

    /// Forward kinematics. 4-arm plates: damped Newton on the four constraints warm-started from
    /// `guess` (the last pose). ThreeArmsRotary: exact closed form (three spheres), guess unused.
    [[nodiscard]] FkResult forward(const JointVector &joints, const Pose &guess) const;
    [[nodiscard]] FkResult forward(const JointVector &joints) const { return forward(joints, homePose()); }

    /// Jacobian at a pose whose joints are known (from inverse()).
    [[nodiscard]] JacobianResult jacobian(const Pose &pose, const JointVector &joints) const;

    /// Forearm attachment points B_i and ∂B_i/∂φ for a pose.
    void attachmentPoints(const Pose &pose, std::array<Vec3, 4> &B, std::array<Vec3, 4> &dBdPhi) const;

    [[nodiscard]] MechanismPoints mechanism(const Pose &pose, const JointVector &joints) const;

    /// A central, comfortably reachable pose (x = y = φ = 0, z at mid-reach).
    [[nodiscard]] Pose homePose() const { return m_home; }

private:
    void buildFrames();
    void buildPlate();
    [[nodiscard]] FkResult forwardNewton(const JointVector &joints, const Pose &guess) const;
    [[nodiscard]] FkResult forwardThreeArms(const JointVector &joints) const;

    DeltaGeometry m_geometry;
    bool m_valid = true;
    int m_arms = 4;
    std::array<ArmFrame, 4> m_frames{};
    std::array<Vec3, 4> m_plateOffset{}; ///< p_i (rigid), c_i (articulated, bars) or c_i (3 arms)
    std::array<double, 4> m_barSign{};   ///< σ_i for the articulated plate
    double m_barHalfLength = 0.0;        ///< ℓ/2
    double m_psi0 = 0.0;
    Pose m_home;
};

} // namespace deltapick::kinematics
