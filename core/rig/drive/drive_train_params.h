#pragma once
/// Motor and gearbox parameters of one simulated axis, and the two presets of the paper's robot.
///
/// Every value is documented in docs/virtual-drives.md with its source; "assumption" marks values
/// that are not printed in a datasheet we could check.

#include <numbers>
#include <string>

namespace deltapick::rig {

struct MotorParams
{
    std::string model;
    double ratedTorque = 0.0;    ///< continuous torque [N·m]
    double peakTorque = 0.0;     ///< short-time torque [N·m]
    double ratedCurrent = 0.0;   ///< [A rms]
    double peakCurrent = 0.0;    ///< [A rms]
    double ratedSpeed = 0.0;     ///< [rpm]
    double maxSpeed = 0.0;       ///< [rpm]
    double ratedPower = 0.0;     ///< [W]
    double rotorInertia = 0.0;   ///< [kg·m²]
    double torqueConstant = 0.0; ///< Kt [N·m/A rms]
    int encoderResolution = 0;   ///< increments per motor turn (after quadrature)
};

struct GearParams
{
    std::string model;
    double ratio = 1.0;      ///< N: motor turns per joint turn (1 = direct drive)
    double efficiency = 1.0; ///< η in (0, 1]: output torque N η τ_m when the motor drives the load
    double backlash = 0.0;   ///< total play at the output [rad]; 0 = none
    double inertia = 0.0;    ///< gearbox inertia seen at the motor shaft [kg·m²]
};

struct DriveTrainParams
{
    std::string name;
    MotorParams motor;
    GearParams gear;

    /// Inertia turning with the motor shaft: rotor + gearbox [kg·m²].
    [[nodiscard]] double motorSideInertia() const { return motor.rotorInertia + gear.inertia; }
    /// The same, reflected to the joint: N² (J_rotor + J_gear) [kg·m²].
    [[nodiscard]] double reflectedInertia() const { return gear.ratio * gear.ratio * motorSideInertia(); }
};

/// Kinco SME80S-0075-30AAK-3LKH (750 W, 3000 rpm) through an Apex PEII 120 1:50: the paper's robot.
/// Backlash is off by default (set gear.backlash, typical 3-5 arcmin, to study it).
[[nodiscard]] DriveTrainParams kincoSme80sWithApex50();

/// The paper's first version (Table 2): Bonmet 6 N·m, 6 A, 2000 rpm, 1.2 kW, direct drive.
[[nodiscard]] DriveTrainParams bonmetDirectDrive();

/// 1 arcmin [rad].
inline constexpr double kArcMinute = std::numbers::pi / (180.0 * 60.0);

} // namespace deltapick::rig
