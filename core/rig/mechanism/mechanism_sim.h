#pragma once
/// The simulated delta mechanism: integrates the four joints under the motor torques the drives apply.
///
/// Each step of length h (default 1 ms) holds the motor torques constant (zero-order hold) and advances
/// (q, q̇) with classic fourth-order Runge-Kutta on DeltaDynamics::forwardDynamics. Fixed step, no
/// randomness, no threads: the same initial state, parameters and torque sequence give bit-identical
/// states. The tool pose comes from FK warm-started from the last pose.
///
/// Joint stops: beyond [jointMin, jointMax] (±rotaryJointLimit for the rotary axis) a spring-damper
///     τ_stop = −k δ − c q̇,  c = 2 ζ √(k I_i),  clamped so it only ever pushes out of the stop,
/// with δ the penetration and I_i the joint's own-axis inertia, so an unpowered arm comes to rest on its
/// stop instead of diverging. ω = √(k / I_i) stays below 0.5 / h for the default parameters.
///
/// Failures (no assembly, singular pose, non-finite result) never leak NaN: the state is put back to the
/// last good one with zero velocity, fault() says why, and stepping may continue (time still advances).
///
/// Not thread-safe: one thread steps it (manually, or through PacedRunner); others read a copy of
/// groundTruth() taken under their own lock.
///
/// Ground truth (groundTruth()) is for tests and benchmarks. The product's control path sees only what a
/// drive would measure: motorAngle() / motorVelocity().

#include "core/rig/mechanism/delta_dynamics.h"

#include <array>
#include <cstdint>
#include <string>

namespace deltapick::rig {

struct JointStopParams
{
    double stiffness = 2000.0; ///< k [N·m/rad] (assumption: rubber buffer on a steel stop)
    double dampingRatio = 0.7; ///< ζ relative to the joint's own-axis inertia
};

struct MechanismSimConfig
{
    double step = 1.0e-3; ///< h: fixed integration step [s]; values outside [1e-5, 1e-2] are clamped
    JointStopParams stops;
};

enum class MechanismFault {
    None,
    NonFiniteCommand, ///< a motor torque command was NaN or infinite (it was replaced by 0)
    NoAssembly,       ///< the joints reached a position with no assembled pose
    Singular,         ///< the mechanism reached a serial or parallel singularity
    NonFiniteState,   ///< the integrator produced NaN or infinity
};

[[nodiscard]] const char *mechanismFaultName(MechanismFault fault);

/// Ground truth of the mechanism after the last step.
struct MechanismState
{
    double time = 0.0;                                            ///< [s]
    std::uint64_t steps = 0;
    kinematics::JointVector q = kinematics::JointVector::Zero();  ///< joint angles [rad]
    JointRateVector qd = JointRateVector::Zero();                 ///< [rad/s]
    JointRateVector qdd = JointRateVector::Zero();                ///< [rad/s²]
    kinematics::Pose pose;                                        ///< tool pose [m, rad]
    Eigen::Vector4d toolVelocity = Eigen::Vector4d::Zero();       ///< (ẋ, ẏ, ż, φ̇) [m/s, rad/s]
    /// Motor side [N·m]: as commanded, or τ_joint / (N η) (η where the load drives) for joint-side commands.
    JointTorque motorTorque = JointTorque::Zero();
    JointTorque driveTorque = JointTorque::Zero();                ///< delivered through the gearbox, joint side [N·m]
    /// Torque in the gearbox output shaft, joint side: driveTorque − N² (J_m + J_g) q̈ [N·m]. What the
    /// arm demands; the paper's "torque comparison" quantity.
    JointTorque loadTorque = JointTorque::Zero();
    JointTorque gravityTorque = JointTorque::Zero();              ///< g(q), positive pushes θ down [N·m]
    JointTorque frictionTorque = JointTorque::Zero();             ///< f(q̇), opposes q̇ [N·m]
    JointTorque stopTorque = JointTorque::Zero();                 ///< from the joint stops [N·m]
    double kineticEnergy = 0.0;                                   ///< [J]
    double potentialEnergy = 0.0;                                 ///< relative to the base plane [J]
    bool onStop = false;                                          ///< a joint is inside its stop
};

class MechanismSim
{
public:
    explicit MechanismSim(const kinematics::DeltaKinematics &kinematics, const MechanismParams &params = {},
                          const MechanismSimConfig &config = {});

    /// Puts the mechanism at rest (or at qd) at joint angles q. Returns the configuration status; on
    /// failure nothing changes. The constructor starts at the home pose.
    ConfigurationStatus reset(const kinematics::JointVector &q, const JointRateVector &qd = JointRateVector::Zero());
    /// reset() at the joints of a tool pose (inverse kinematics); false when the pose is refused.
    bool resetToPose(const kinematics::Pose &pose);

    /// Motor-side torques [N·m], held until changed (zero-order hold over each step). The gearbox
    /// (N, η) is applied here.
    void setMotorTorques(const JointTorque &tauMotor);
    void setMotorTorque(int joint, double tauMotor);
    /// Or joint-side torques [N·m], for a drive model that applies the gearbox (and its backlash)
    /// itself, e.g. SimulatedKincoDrive::jointTorque(). Each joint uses whichever was set last.
    void setJointTorques(const JointTorque &tauJoint);
    void setJointTorque(int joint, double tauJoint);
    /// Payload on the plate [kg] (the held part); takes effect from the next step.
    void setPayloadMass(double kg);

    /// Advances one fixed step h. False when a failure occurred during this step (see fault()).
    bool step();
    /// Advances round(duration / h) steps; false when any of them failed.
    bool advance(double duration);

    [[nodiscard]] double stepSize() const { return m_h; }
    [[nodiscard]] const MechanismState &groundTruth() const { return m_state; }
    [[nodiscard]] const DeltaDynamics &dynamics() const { return m_dyn; }

    /// What a motor encoder measures: N q_i [rad] and N q̇_i [rad/s] of joint i (0-based).
    [[nodiscard]] double motorAngle(int joint) const;
    [[nodiscard]] double motorVelocity(int joint) const;

    /// The first fault since the last clearFault() (None if none), how many steps failed, and text.
    [[nodiscard]] MechanismFault fault() const { return m_fault; }
    [[nodiscard]] std::uint64_t failedSteps() const { return m_failedSteps; }
    [[nodiscard]] std::string faultMessage() const;
    void clearFault();

private:
    struct Derivative
    {
        bool ok = false;
        MechanismFault fault = MechanismFault::None;
        JointRateVector qdd = JointRateVector::Zero();
    };

    [[nodiscard]] Derivative evaluate(const DynamicsConfiguration &c, const JointRateVector &qd) const;
    /// Joint-side drive torque for the current commands at joint rates qd [N·m].
    [[nodiscard]] JointTorque driveTorque(const JointRateVector &qd) const;
    [[nodiscard]] double sanitised(double tau);
    [[nodiscard]] Derivative evaluateAt(const kinematics::JointVector &q, const JointRateVector &qd,
                                        DynamicsConfiguration &c) const;
    [[nodiscard]] JointTorque stopTorque(const kinematics::JointVector &q, const JointRateVector &qd) const;
    void updateState(const DynamicsConfiguration &c, const JointRateVector &qd, const JointRateVector &qdd);
    void failStep(MechanismFault fault);
    void updateStopDamping();

    DeltaDynamics m_dyn;
    MechanismSimConfig m_config;
    double m_h = 1.0e-3;
    Eigen::Vector4d m_lower = Eigen::Vector4d::Zero();  ///< stop positions [rad]
    Eigen::Vector4d m_upper = Eigen::Vector4d::Zero();
    Eigen::Vector4d m_stopDamping = Eigen::Vector4d::Zero();
    JointTorque m_command = JointTorque::Zero();        ///< as set, motor or joint side per m_jointSide
    std::array<bool, 4> m_jointSide{};
    DynamicsConfiguration m_current; ///< configuration at the current state
    MechanismState m_state;
    MechanismFault m_fault = MechanismFault::None;
    std::uint64_t m_failedSteps = 0;
};

} // namespace deltapick::rig
