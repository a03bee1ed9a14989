#pragma once
/// Mass, inertia, friction and drive-train parameters of the simulated delta mechanism.
///
/// Model (Codourey-style simplification, see docs/virtual-rig-mechanism.md): each upper arm is a rigid
/// body turning about its motor axis; each forearm pair's mass is split, a fraction r at the elbow and
/// 1 − r at the travelling plate; the forearms' rotational inertia is neglected; the travelling plate
/// (whatever its platform model) is one body of mass m_nt that translates and turns about z with I_φ.
///
/// Frames and signs are those of the kinematics core (core/kinematics/types.h): base frame z up,
/// θ = 0 upper arm horizontal pointing outwards, positive θ moves the elbow down. Units: kg, m, s, rad.
///
/// DeltaPick's lab robot was never weighed: every default below is an ASSUMPTION sized for the default
/// geometry (R1 0.2, R2 0.05, L1 0.3, L2 0.7 m) by scaling the published Autonox RL5 set (kept as the
/// autonoxRl5() preset) to DeltaPick's link lengths, unless a source is named. Replace them with
/// measured values (weigh the parts, swing the arm) before trusting absolute torques.

#include "core/kinematics/geometry.h"

#include <optional>

namespace deltapick::rig {

/// Motor + gearbox of one joint, as far as the mechanism needs them. The mechanism sees the motor
/// torque through the gearbox: τ_joint = N η τ_motor while the motor drives the load, N τ_motor / η
/// while the load drives the motor. The drive model (core/rig/drive) keeps the full motor and gearbox
/// data in rig::DriveTrainParams; jointDriveFrom() takes the subset from it. The presets below use the
/// same values as that model's kincoSme80sWithApex50() / bonmetDirectDrive().
struct JointDriveParams
{
    double gearRatio = 50.0;        ///< N: motor turns per joint turn (Apex PEII 120 1:50, paper section 2)
    double efficiency = 0.92;       ///< η of the gearbox (assumption: two-stage planetary, ≥ 92 % in catalogues)
    double motorInertia = 1.8e-4;   ///< J_m rotor [kg·m²] (assumption: 1.8 kg·cm², usual for 750 W 80-flange motors)
    double gearboxInertia = 0.6e-4; ///< J_g gearbox, referred to its input [kg·m²] (assumption)
    double ratedTorque = 2.39;      ///< motor continuous torque [N·m] (750 W at 3000 rpm)
    double peakTorque = 7.1;        ///< motor peak torque [N·m] (assumption: 3 × rated)

    /// Inertia of rotor + gearbox felt at the joint, N² (J_m + J_g) [kg·m²].
    [[nodiscard]] double reflectedInertia() const { return gearRatio * gearRatio * (motorInertia + gearboxInertia); }

    /// The production drive train: Kinco SME80S-0075 through an Apex PEII 120 1:50 (the defaults).
    [[nodiscard]] static JointDriveParams kincoSme80sGeared() { return {}; }
    /// The paper's first version: Bonmet 6 N·m / 6 A / 2000 rpm / 1.2 kW motor, direct drive (N = 1, η = 1).
    /// Rotor inertia 1.26e-3 kg·m² (assumption: usual for 130-frame 1.2 kW motors); peak torque assumed
    /// 3 × rated.
    [[nodiscard]] static JointDriveParams bonmetDirect();
};

/// The mechanism's view of a drive-model train (anything with motor.rotorInertia / ratedTorque /
/// peakTorque and gear.ratio / efficiency / inertia, i.e. rig::DriveTrainParams), without depending on
/// the drive library.
template<typename Train>
[[nodiscard]] JointDriveParams jointDriveFrom(const Train &train)
{
    return {train.gear.ratio, train.gear.efficiency, train.motor.rotorInertia, train.gear.inertia,
            train.motor.ratedTorque, train.motor.peakTorque};
}

struct MechanismParams
{
    // Scaling rule of the defaults (an ASSUMPTION): RL5 link masses × (L_DeltaPick / L_RL5)² for bodies
    // whose cross-section shrinks with the robot (upper arm, elbow pins, plate), × L ratio for the
    // forearm bars (same carbon tube, shorter). L1: 0.3 / 0.42, L2: 0.7 / 1.055.
    // --- Upper arm (per arm) --------------------------------------------------------------------------
    double upperArmMass = 1.89;         ///< m_ua [kg] (assumption: RL5 3.696 kg × (0.3 / 0.42)²)
    double upperArmCentreOfMass = 0.13; ///< l_cg: motor axis to the arm's centre of mass [m] (assumption: hub
                                        ///< and flange pull it inside L1 / 2)
    double upperArmInertia = 0.05;      ///< I_ua about the motor axis [kg·m²] (assumption: ≈ (2/3) m_ua l_cg L1)
    double elbowMass = 0.12;            ///< m_elbow: elbow pins and ball studs [kg] (assumption: RL5 0.226 × (0.3 / 0.42)²)
    // --- Forearm (per arm, both bars of the parallelogram) --------------------------------------------
    double forearmMass = 0.70;          ///< m_fa [kg] (assumption: RL5 bar 0.525 kg × 2 × 0.7 / 1.055)
    double forearmSplit = 2.0 / 3.0;    ///< r: fraction of m_fa lumped at the elbow (Codourey, r ≈ 2/3)
    // --- Travelling plate and tool ----------------------------------------------------------------------
    double platformMass = 1.5;          ///< m_platform: plate, tool shaft, suction cup [kg] (assumption: RL5
                                        ///< 2.916 kg × (0.3 / 0.42)² = 1.49 kg)
    double payloadMass = 0.0;           ///< m_payload: held part [kg]; set by the suction model at run time
    double toolInertia = 2.0e-3;        ///< I_φ of everything turning with φ about z [kg·m²] (assumption)
    /// ThreeArmsRotary: inertia of the rotary 4th axis' shaft (telescopic shaft, couplings) about its axis,
    /// without the tool (I_φ) and without the drive train [kg·m²] (assumption). Unused by the 4-arm models.
    double rotaryAxisInertia = 1.0e-3;
    // --- Joint friction (joint side, gearbox + bearings) --------------------------------------------------
    double viscousFriction = 0.2;       ///< b [N·m·s/rad] (assumption)
    double coulombFriction = 1.0;       ///< τ_c [N·m] (assumption: ≈ 0.02 N·m at the motor × N)
    /// Coulomb friction is smoothed as τ_c tanh(q̇ / v_ε) so the integrator sees a continuous force;
    /// below v_ε the joint creeps instead of sticking. The slope τ_c / v_ε must stay small against
    /// inertia / step (50 N·m·s/rad here: stable at 1 ms even for the 0.10 kg·m² direct-drive joint) [rad/s].
    double coulombSmoothingVelocity = 0.02;
    // --- Environment and drive train -------------------------------------------------------------------
    double gravity = 9.81;              ///< g along −z of the base frame [m/s²]
    JointDriveParams drive;             ///< the same motor and gearbox on every joint

    /// I_arm = I_ua + (m_elbow + r m_fa) L1² [kg·m²].
    [[nodiscard]] double armInertia(double upperArm) const
    {
        return upperArmInertia + (elbowMass + forearmSplit * forearmMass) * upperArm * upperArm;
    }
    /// m_ua l_cg + (m_elbow + r m_fa) L1 [kg·m]: gravity torque of one arm is g × this × cos θ.
    [[nodiscard]] double armMassMoment(double upperArm) const
    {
        return upperArmMass * upperArmCentreOfMass + (elbowMass + forearmSplit * forearmMass) * upperArm;
    }
    /// m_nt = m_platform + m_payload + n (1 − r) m_fa for n forearms [kg].
    [[nodiscard]] double travellingMass(int forearms) const
    {
        return platformMass + payloadMass + forearms * (1.0 - forearmSplit) * forearmMass;
    }

    /// DeltaPick's defaults (the values above).
    [[nodiscard]] static MechanismParams deltaPickDefault() { return {}; }
    /// The published Autonox24 RL5-1450-6kg set (Alikoc et al., see control-dynamics notes), a sanity
    /// reference to be used with autonoxRl5Geometry(). Not published, hence assumed: l_cg = L1/2,
    /// I_ua = m_ua L1²/3, motor inertia, I_φ, friction; efficiency 0.92.
    [[nodiscard]] static MechanismParams autonoxRl5();
};

/// Geometry of the Autonox RL5 (R1 0.330, R2 0.125, L1 0.420, L2 1.055 m), a 3-arm delta whose extra axes are
/// modelled here as the rotary 4th axis.
[[nodiscard]] kinematics::DeltaGeometry autonoxRl5Geometry();

/// Checks that every parameter is finite and physically meaningful (masses ≥ 0, inertias > 0 where the
/// integrator divides by them, 0 ≤ r ≤ 1, 0 < η ≤ 1, N > 0). Returns the first problem found.
[[nodiscard]] std::optional<kinematics::ValidationError> validate(const MechanismParams &p);

} // namespace deltapick::rig
