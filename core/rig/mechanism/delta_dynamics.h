#pragma once
/// Codourey-style simplified rigid-body dynamics of the delta mechanism, in joint space, for every
/// platform model of the kinematics core.
///
///     M(q) q̈ + c(q, q̇) − g(q) + f(q̇) = τ                                    τ: joint-side torques [N·m]
///     M(q)   = diag(I_arm,i + N² (J_m + J_g)) + Jxᵀ M_p Jx                    [kg·m²]
///     c      = Jxᵀ M_p (J̇x q̇)                                                velocity-product torques
///     g(q)   = g κ cos θ_i (arm joints) + Jxᵀ M_p (0, 0, −g, 0)               gravity torques (push)
///     f(q̇)   = b q̇ + τ_c tanh(q̇ / v_ε)                                       joint friction
/// with ẋ = Jx q̇, Jx = A⁻¹ B the inverse of the kinematics' J = B⁻¹ A (q̇ = J ẋ), M_p = diag(m_nt, m_nt,
/// m_nt, I_φ), κ = m_ua l_cg + (m_elbow + r m_fa) L1, I_arm = I_ua + (m_elbow + r m_fa) L1².
///
/// Signs (DeltaPick convention): θ = 0 upper arm horizontal outwards, positive θ moves the elbow down,
/// so gravity torques on the arms are positive and a holding torque is negative. For ThreeArmsRotary
/// the 4th joint is the rotary axis: no gravity, inertia rotaryAxisInertia + N² (J_m + J_g) + I_φ.
///
/// The velocity term is analytic: differentiating the constraints A ẋ = B q̇ once more gives
/// A ẍ = B q̈ − γ, γ_i = |ė_i|² + (e_i·∂²B_i/∂φ²) φ̇² − (e_i·∂²E_i/∂θ_i²) θ̇_i², ė_i = ṗ + ∂B_i/∂φ φ̇ − ∂E_i/∂θ_i θ̇_i,
/// so J̇x q̇ = −A⁻¹ γ. ∂²E/∂θ² = −(E − A_i); ∂²B/∂φ² is a central difference of the kinematics' ∂B/∂φ.

#include "core/kinematics/delta_kinematics.h"
#include "core/rig/mechanism/mechanism_params.h"

#include <Eigen/Core>

#include <optional>

namespace deltapick::rig {

using JointTorque = Eigen::Vector4d;     ///< per joint [N·m]
using JointRateVector = Eigen::Vector4d; ///< per joint [rad/s] or [rad/s²]

/// Why a configuration could not be evaluated.
enum class ConfigurationStatus {
    Ok,
    NonFinite,        ///< joints or guess contain NaN / infinity
    NoAssembly,       ///< forward kinematics found no pose for these joints
    SerialSingular,   ///< an upper arm and its forearm are aligned (det B ≈ 0)
    ParallelSingular, ///< the plate gains a free motion (det A ≈ 0)
};

[[nodiscard]] const char *configurationStatusName(ConfigurationStatus status);

/// Everything the dynamics needs about one joint position: the assembled pose and the Jacobians.
struct DynamicsConfiguration
{
    ConfigurationStatus status = ConfigurationStatus::NonFinite;
    kinematics::JointVector q = kinematics::JointVector::Zero(); ///< [rad]
    kinematics::Pose pose;                                       ///< tool pose from FK [m, rad]
    kinematics::JacobianResult jacobian;                         ///< A, B, J = B⁻¹ A at (pose, q)
    Eigen::Matrix4d Jx = Eigen::Matrix4d::Zero();                ///< A⁻¹ B: ẋ = Jx q̇

    [[nodiscard]] bool ok() const { return status == ConfigurationStatus::Ok; }
};

class DeltaDynamics
{
public:
    /// Invalid parameters are replaced by MechanismParams::deltaPickDefault() and valid() is false.
    explicit DeltaDynamics(const kinematics::DeltaKinematics &kinematics, const MechanismParams &params = {});

    [[nodiscard]] const kinematics::DeltaKinematics &kinematics() const { return m_kin; }
    [[nodiscard]] const MechanismParams &params() const { return m_params; }
    [[nodiscard]] bool valid() const { return m_valid; }

    /// Payload carried by the plate [kg] (negative values are taken as 0).
    void setPayloadMass(double kg);

    /// FK warm-started from `guess` (the last pose), Jacobian and Jx. Never returns NaN: status says why.
    [[nodiscard]] DynamicsConfiguration configure(const kinematics::JointVector &q,
                                                  const kinematics::Pose &guess) const;
    [[nodiscard]] DynamicsConfiguration configure(const kinematics::JointVector &q) const;

    /// Joint-space mass matrix M(q), symmetric positive definite [kg·m²].
    [[nodiscard]] Eigen::Matrix4d massMatrix(const DynamicsConfiguration &c) const;
    /// Velocity-product torques c = Jxᵀ M_p (J̇x q̇) [N·m].
    [[nodiscard]] JointTorque velocityTorque(const DynamicsConfiguration &c, const JointRateVector &qd) const;
    /// Gravity torques acting on the joints (positive pushes θ positive, i.e. down) [N·m].
    [[nodiscard]] JointTorque gravityTorque(const DynamicsConfiguration &c) const;
    /// Friction torques opposing q̇ (the torque the motor must add to overcome them) [N·m].
    [[nodiscard]] JointTorque frictionTorque(const JointRateVector &qd) const;

    /// Joint torque that produces q̈ at (q, q̇): M q̈ + c − g + f [N·m].
    [[nodiscard]] JointTorque inverseDynamics(const DynamicsConfiguration &c, const JointRateVector &qd,
                                              const JointRateVector &qdd) const;
    /// Joint accelerations under joint torques τ [rad/s²]: M⁻¹ (τ − c + g − f).
    [[nodiscard]] JointRateVector forwardDynamics(const DynamicsConfiguration &c, const JointRateVector &qd,
                                                  const JointTorque &tau) const;
    /// Joint torque that holds the mechanism still against gravity, −g(q) [N·m] (negative = lifting).
    [[nodiscard]] JointTorque staticHoldingTorque(const DynamicsConfiguration &c) const;

    /// Convenience forms that run FK from the home pose; std::nullopt when the configuration fails.
    [[nodiscard]] std::optional<JointTorque> inverseDynamics(const kinematics::JointVector &q,
                                                             const JointRateVector &qd,
                                                             const JointRateVector &qdd) const;
    [[nodiscard]] std::optional<JointRateVector> forwardDynamics(const kinematics::JointVector &q,
                                                                 const JointRateVector &qd,
                                                            const JointTorque &tau) const;
    [[nodiscard]] std::optional<JointTorque> staticHoldingTorque(const kinematics::JointVector &q) const;

    /// Tool velocity ẋ = Jx q̇ [m/s, rad/s] and acceleration ẍ = Jx q̈ + J̇x q̇ [m/s², rad/s²].
    [[nodiscard]] Eigen::Vector4d toolVelocity(const DynamicsConfiguration &c, const JointRateVector &qd) const;
    [[nodiscard]] Eigen::Vector4d toolAcceleration(const DynamicsConfiguration &c, const JointRateVector &qd,
                                                   const JointRateVector &qdd) const;

    /// Kinetic energy ½ q̇ᵀ M q̇ [J] and potential energy of arms and plate relative to the base plane [J].
    [[nodiscard]] double kineticEnergy(const DynamicsConfiguration &c, const JointRateVector &qd) const;
    [[nodiscard]] double potentialEnergy(const DynamicsConfiguration &c) const;

    /// Motor-side torque for a joint-side torque: τ / (N η) while the motor drives the load (τ q̇ ≥ 0,
    /// including standstill), τ η / N while the load drives the motor (τ q̇ < 0) [N·m].
    [[nodiscard]] JointTorque motorTorqueFromJoint(const JointTorque &tauJoint, const JointRateVector &qd) const;
    /// Joint-side torque delivered by a motor torque: N η τ_m while the motor drives, N τ_m / η while
    /// it is driven. The switch is smoothed over |q̇| < v_ε so the integrator sees a continuous torque.
    [[nodiscard]] JointTorque jointTorqueFromMotor(const JointTorque &tauMotor, const JointRateVector &qd) const;

    /// Inertia of joint i on its own axis, I_arm (or the rotary axis') + N² (J_m + J_g) [kg·m²].
    [[nodiscard]] double jointInertia(int joint) const { return m_jointInertia[joint]; }

private:
    [[nodiscard]] Eigen::Vector4d platformMassDiagonal() const;
    /// J̇x q̇ [m/s², rad/s²].
    [[nodiscard]] Eigen::Vector4d biasAcceleration(const DynamicsConfiguration &c, const JointRateVector &qd) const;
    void updateDerived();

    kinematics::DeltaKinematics m_kin;
    MechanismParams m_params;
    bool m_valid = true;
    int m_arms = 4;
    Eigen::Vector4d m_jointInertia = Eigen::Vector4d::Zero();
    Eigen::Vector4d m_gravityMoment = Eigen::Vector4d::Zero(); ///< g κ per joint (0 for the rotary axis)
    double m_travellingMass = 0.0;
};

} // namespace deltapick::rig
