#pragma once
/// Pre-check of a whole trajectory before it is sent to the drives: every sample must be reachable
/// within the joint, tool-rotation and ball-joint limits, stay on its elbow branch, and move the
/// joints within JointLimits.
///
/// Sampling: n = ⌈T / dt⌉ equal intervals of h = T / n ≤ dt, so the end point t = T is always a
/// sample. Each sample is solved with DeltaKinematics::inverseChecked(), passing the previous joints
/// so each arm keeps its branch. Rates are finite differences of consecutive IK solutions:
///   velocity      (q_k − q_{k−1}) / h                                   from sample 1
///   acceleration  (q_k − 2 q_{k−1} + q_{k−2}) / h²                      from sample 2
///   jerk          (q_k − 3 q_{k−1} + 3 q_{k−2} − q_{k−3}) / h³          from sample 3
/// Each is a weighted mean of the true rate over the last h, 2h or 3h, so it never exceeds the true
/// peak and approaches it as O(h²) on smooth motion; a trajectory scaled by time_scaling.h passes.
/// A branch jump is a change of sign of B_ii = e_i·∂E_i/∂θ_i (positive = elbow out, see
/// arm_solver.h): the arm went through, or jumped over, its serial singularity.
/// The first failure stops the check. The per-sample loop does not allocate; message() formats text
/// only when asked.

#include "core/kinematics/delta_kinematics.h"
#include "core/motion/limits.h"
#include "core/motion/trajectory.h"

#include <optional>
#include <string>

namespace deltapick::motion {

enum class CheckFailure {
    None,
    InvalidArgument,   ///< sampleDt or duration not finite / not positive, or too many samples
    NonFinite,         ///< the trajectory produced NaN or infinity
    Unreachable,       ///< IkStatus::Unreachable (arm, margin [m] < 0)
    JointLimit,        ///< IkStatus::JointLimit (arm, margin = excess [rad])
    ToolRotationLimit, ///< IkStatus::ToolRotationLimit (margin = excess [rad])
    BallJointLimit,    ///< IkStatus::BallJointLimit (arm, margin = excess [rad])
    BranchJump,        ///< an arm changed elbow branch (arm)
    JointVelocity,     ///< |q̇| over maxVelocity (joint, value, limit) [rad/s]
    JointAcceleration, ///< |q̈| over maxAcceleration [rad/s²]
    JointJerk,         ///< |q⃛| over maxJerk [rad/s³]
};

[[nodiscard]] const char *checkFailureName(CheckFailure failure);

struct TrajectoryCheck
{
    CheckFailure failure = CheckFailure::None;
    int sample = -1;       ///< index of the first failing sample (time = sample · step)
    double time = 0.0;     ///< [s]
    kinematics::Pose pose; ///< commanded pose at the failing sample
    int arm = -1;          ///< 0-based arm (IK reasons, BranchJump) or joint (rate reasons); −1 if none
    double margin = 0.0;   ///< IkResult margin (IK reasons)
    double value = 0.0;    ///< measured |rate| (rate reasons)
    double limit = 0.0;    ///< the limit it exceeded (rate reasons)
    std::string detail;    ///< InvalidArgument only: which argument (set outside the sample loop)

    int samples = 0;       ///< samples checked (up to and including the failing one)
    double step = 0.0;     ///< h [s]
    /// Largest finite-difference |rate| per joint over the samples checked.
    kinematics::JointVector peakVelocity = kinematics::JointVector::Zero();     ///< [rad/s]
    kinematics::JointVector peakAcceleration = kinematics::JointVector::Zero(); ///< [rad/s²]
    kinematics::JointVector peakJerk = kinematics::JointVector::Zero();         ///< [rad/s³]
    kinematics::JointVector finalJoints = kinematics::JointVector::Zero();      ///< IK of the last good sample

    [[nodiscard]] bool ok() const { return failure == CheckFailure::None; }
    /// Operator text, e.g. "t = 0.412 s, sample 103: unreachable: arm 3, out of reach by 12.0 mm" or
    /// "t = 0.120 s, sample 30: joint 2 speed 7.10 rad/s exceeds the limit 6.28 rad/s". Arms and
    /// joints are numbered from 1 in text.
    [[nodiscard]] std::string message() const;
};

struct CheckOptions
{
    bool checkRates = true; ///< false: IK, limits and branches only (no finite differences)
    /// Joints the robot is at when the trajectory starts: the first sample keeps their branches.
    std::optional<kinematics::JointVector> initialJoints;
    /// A rate may exceed its limit by this fraction before it fails (absorbs round-off at a limit
    /// that a time-scaled trajectory meets exactly).
    double tolerance = 1e-9;
    int maxSamples = 10'000'000; ///< refuses absurd dt / T combinations instead of looping for hours
};

/// Checks `trajectory` every ≤ sampleDt [s] (see the file comment). A limit of 0 is not checked.
[[nodiscard]] TrajectoryCheck checkTrajectory(const Trajectory &trajectory, const kinematics::DeltaKinematics &kin,
                                              const JointLimits &limits, double sampleDt,
                                              const CheckOptions &options = {});

/// The cheaper variant: IK, joint/tool/ball-joint limits and branch continuity, no rate checks.
[[nodiscard]] TrajectoryCheck checkReachability(const Trajectory &trajectory, const kinematics::DeltaKinematics &kin,
                                                double sampleDt);

} // namespace deltapick::motion
