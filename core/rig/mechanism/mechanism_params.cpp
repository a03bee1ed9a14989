#include "core/rig/mechanism/mechanism_params.h"

#include <cmath>

namespace deltapick::rig {

JointDriveParams JointDriveParams::bonmetDirect()
{
    JointDriveParams d;
    d.gearRatio = 1.0;
    d.efficiency = 1.0;
    d.motorInertia = 1.26e-3;
    d.gearboxInertia = 0.0;
    d.ratedTorque = 6.0;
    d.peakTorque = 18.0;
    return d;
}

MechanismParams MechanismParams::autonoxRl5()
{
    constexpr double L1 = 0.420;
    MechanismParams p;
    p.upperArmMass = 3.696;
    p.upperArmCentreOfMass = L1 / 2.0;                // not published: uniform bar
    p.upperArmInertia = p.upperArmMass * L1 * L1 / 3.0; // not published: uniform bar about its end
    p.elbowMass = 0.226;
    p.forearmMass = 2.0 * 0.525;
    p.platformMass = 2.916;
    p.toolInertia = 5.0e-3;                           // not published
    p.rotaryAxisInertia = 2.0e-3;                     // not published
    p.drive.gearRatio = 55.0;
    p.drive.gearboxInertia = 2.07e-4;
    p.drive.motorInertia = 1.0e-4;                    // not published
    p.drive.ratedTorque = 0.0;                        // not published
    p.drive.peakTorque = 0.0;
    return p;
}

kinematics::DeltaGeometry autonoxRl5Geometry()
{
    kinematics::DeltaGeometry g = kinematics::DeltaGeometry::defaultFor(kinematics::PlatformKind::ThreeArmsRotary);
    g.baseRadius = 0.330;
    g.platformRadius = 0.125;
    g.upperArm = 0.420;
    g.forearm = 1.055;
    return g;
}

namespace {

using kinematics::ValidationError;

std::optional<ValidationError> check(const char *field, double v, double min, bool minInclusive, double max,
                                     const char *reason)
{
    const bool aboveMin = minInclusive ? v >= min : v > min;
    if (!std::isfinite(v) || !aboveMin || v > max)
        return ValidationError{field, v, reason};
    return std::nullopt;
}

} // namespace

std::optional<ValidationError> validate(const MechanismParams &p)
{
    constexpr bool incl = true, excl = false;
    const std::optional<ValidationError> checks[] = {
        check("mechanism.upperArmMass", p.upperArmMass, 0.0, incl, 100.0, "must be a mass in [0, 100] kg"),
        check("mechanism.upperArmCentreOfMass", p.upperArmCentreOfMass, -2.0, incl, 2.0, "must be a distance within ±2 m"),
        check("mechanism.upperArmInertia", p.upperArmInertia, 0.0, incl, 100.0, "must be an inertia in [0, 100] kg·m²"),
        check("mechanism.elbowMass", p.elbowMass, 0.0, incl, 100.0, "must be a mass in [0, 100] kg"),
        check("mechanism.forearmMass", p.forearmMass, 0.0, incl, 100.0, "must be a mass in [0, 100] kg"),
        check("mechanism.forearmSplit", p.forearmSplit, 0.0, incl, 1.0, "must be a fraction in [0, 1]"),
        check("mechanism.platformMass", p.platformMass, 0.0, excl, 100.0, "must be a mass in (0, 100] kg"),
        check("mechanism.payloadMass", p.payloadMass, 0.0, incl, 100.0, "must be a mass in [0, 100] kg"),
        check("mechanism.toolInertia", p.toolInertia, 0.0, excl, 10.0, "must be an inertia in (0, 10] kg·m²"),
        check("mechanism.rotaryAxisInertia", p.rotaryAxisInertia, 0.0, incl, 10.0, "must be an inertia in [0, 10] kg·m²"),
        check("mechanism.viscousFriction", p.viscousFriction, 0.0, incl, 1e4, "must be ≥ 0 N·m·s/rad"),
        check("mechanism.coulombFriction", p.coulombFriction, 0.0, incl, 1e4, "must be ≥ 0 N·m"),
        check("mechanism.coulombSmoothingVelocity", p.coulombSmoothingVelocity, 0.0, excl, 10.0, "must be in (0, 10] rad/s"),
        check("mechanism.gravity", p.gravity, 0.0, incl, 100.0, "must be in [0, 100] m/s²"),
        check("drive.gearRatio", p.drive.gearRatio, 0.0, excl, 1e4, "must be > 0"),
        check("drive.efficiency", p.drive.efficiency, 0.0, excl, 1.0, "must be in (0, 1]"),
        check("drive.motorInertia", p.drive.motorInertia, 0.0, incl, 1.0, "must be an inertia in [0, 1] kg·m²"),
        check("drive.gearboxInertia", p.drive.gearboxInertia, 0.0, incl, 1.0, "must be an inertia in [0, 1] kg·m²"),
        check("drive.ratedTorque", p.drive.ratedTorque, 0.0, incl, 1e4, "must be ≥ 0 N·m (0 = not known)"),
        check("drive.peakTorque", p.drive.peakTorque, 0.0, incl, 1e4, "must be ≥ 0 N·m (0 = not known)"),
    };
    for (const auto &c : checks) {
        if (c)
            return c;
    }
    // Every joint needs inertia on its own axis, or M(q) loses definiteness when Jx has a null row.
    if (p.upperArmInertia + p.drive.reflectedInertia() <= 0.0)
        return ValidationError{"mechanism.upperArmInertia", p.upperArmInertia,
                               "upper-arm plus reflected drive inertia must be positive"};
    if (p.rotaryAxisInertia + p.drive.reflectedInertia() <= 0.0)
        return ValidationError{"mechanism.rotaryAxisInertia", p.rotaryAxisInertia,
                               "rotary-axis plus reflected drive inertia must be positive"};
    return std::nullopt;
}

} // namespace deltapick::rig
