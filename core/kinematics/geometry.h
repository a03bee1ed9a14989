#pragma once
/// Geometry and limits of a delta robot, and their validation.
///
/// Every default below is documented in docs/geometry.md with its source. The lab robot's dimensions
/// are not printed in the paper, so the link lengths are DeltaPick assumptions (the test geometry of
/// ../shared/reference/kinematics.md), to be replaced by measured values in the configuration file.

#include "core/kinematics/types.h"

#include <array>
#include <numbers>
#include <optional>
#include <string>

namespace deltapick::kinematics {

/// Which mechanism turns the four motor angles into (x, y, z, φ). See docs/kinematics.md.
enum class PlatformKind {
    /// The paper's model: one rigid plate, four single rods, φ a plate rotation (eqs. 1-7).
    /// Kept to reproduce the paper; it cannot make φ controllable on a real mechanism.
    PaperRigid,
    /// Par4-like articulated travelling plate: two translating bars joined by a parallelogram whose
    /// link angle ψ drives the tool through a gear ratio k: φ = k (ψ − ψ0). The default.
    ArticulatedPlate,
    /// Classic 3-arm delta for x, y, z plus a separate rotary 4th axis: θ4 = φ + rotaryOffset.
    ThreeArmsRotary,
};

[[nodiscard]] const char *platformKindName(PlatformKind kind);
[[nodiscard]] std::optional<PlatformKind> platformKindFromName(const std::string &name);

/// Which of the two closed-form solutions an arm takes when there is no previous solution.
enum class ElbowBranch { Out, In };

struct DeltaGeometry
{
    PlatformKind platform = PlatformKind::ArticulatedPlate;
    double baseRadius = 0.200;     ///< R1: base centre to motor axis [m] (assumption)
    double platformRadius = 0.050; ///< R2: tool centre to forearm attachment at φ = 0 [m] (assumption)
    double upperArm = 0.300;       ///< L1: motor axis to elbow [m] (assumption)
    double forearm = 0.700;        ///< L2: elbow to platform attachment [m] (assumption)
    /// Azimuth of each arm around z [rad]. ThreeArmsRotary uses the first three.
    std::array<double, 4> armAzimuth{0.0, std::numbers::pi / 2, std::numbers::pi, 3 * std::numbers::pi / 2};
    double paperAttachmentOffset = std::numbers::pi / 12; ///< β of the paper's eq. (3) [rad]
    double plateGearRatio = 3.0;   ///< k: tool rotation per parallelogram rotation (assumption, Par4 uses 2-4)
    double rotaryOffset = 0.0;     ///< ThreeArmsRotary: θ4 − φ [rad]
    ElbowBranch branch = ElbowBranch::Out;

    std::array<double, 4> jointMin{-0.60, -0.60, -0.60, -0.60}; ///< [rad] (assumption: 34° above horizontal)
    std::array<double, 4> jointMax{1.50, 1.50, 1.50, 1.50};     ///< [rad] (assumption: 86° below horizontal)
    double rotaryJointLimit = 2 * std::numbers::pi;             ///< ThreeArmsRotary |θ4| limit [rad]
    double toolRotationLimit = std::numbers::pi;                ///< |φ| limit [rad]
    /// Largest angle of a forearm out of its arm's vertical plane, set by the ball joints [rad] (assumption).
    double ballJointLimit = 0.70;

    [[nodiscard]] int motorArmCount() const { return platform == PlatformKind::ThreeArmsRotary ? 3 : 4; }
    /// Geometry with the azimuths the given platform expects by default (0/90/180/270° or 0/120/240°).
    [[nodiscard]] static DeltaGeometry defaultFor(PlatformKind kind);
};

/// A validation failure: which field, which value, and why it is refused.
struct ValidationError
{
    std::string field;
    double value = 0.0;
    std::string reason;
    [[nodiscard]] std::string message() const;
};

/// Checks that the geometry describes a buildable robot (finite, positive lengths, forearm long enough
/// to reach below the base, ordered limits). Returns the first problem found.
[[nodiscard]] std::optional<ValidationError> validate(const DeltaGeometry &g);

} // namespace deltapick::kinematics
