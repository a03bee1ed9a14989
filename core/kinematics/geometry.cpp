#include "core/kinematics/geometry.h"

#include <cmath>
#include <cstdio>

namespace deltapick::kinematics {

const char *platformKindName(PlatformKind kind)
{
    switch (kind) {
    case PlatformKind::PaperRigid: return "paper-rigid";
    case PlatformKind::ArticulatedPlate: return "articulated-plate";
    case PlatformKind::ThreeArmsRotary: return "three-arms-rotary";
    }
    return "unknown";
}

std::optional<PlatformKind> platformKindFromName(const std::string &name)
{
    for (auto kind : {PlatformKind::PaperRigid, PlatformKind::ArticulatedPlate, PlatformKind::ThreeArmsRotary}) {
        if (name == platformKindName(kind))
            return kind;
    }
    return std::nullopt;
}

DeltaGeometry DeltaGeometry::defaultFor(PlatformKind kind)
{
    DeltaGeometry g;
    g.platform = kind;
    if (kind == PlatformKind::ThreeArmsRotary) {
        constexpr double third = 2 * std::numbers::pi / 3;
        g.armAzimuth = {0.0, third, 2 * third, 0.0};
    }
    return g;
}

std::string ValidationError::message() const
{
    char value_text[64];
    std::snprintf(value_text, sizeof value_text, "%.6g", value);
    return field + " = " + value_text + ": " + reason;
}

namespace {

std::optional<ValidationError> positiveLength(const char *field, double v)
{
    if (!std::isfinite(v))
        return ValidationError{field, v, "must be a finite number"};
    if (v <= 0.0)
        return ValidationError{field, v, "must be a positive length in metres"};
    if (v > 10.0)
        return ValidationError{field, v, "is larger than 10 m; lengths are in metres"};
    return std::nullopt;
}

} // namespace

std::optional<ValidationError> validate(const DeltaGeometry &g)
{
    if (auto e = positiveLength("geometry.baseRadius", g.baseRadius)) return e;
    if (auto e = positiveLength("geometry.platformRadius", g.platformRadius)) return e;
    if (auto e = positiveLength("geometry.upperArm", g.upperArm)) return e;
    if (auto e = positiveLength("geometry.forearm", g.forearm)) return e;

    // The forearm must be able to hang the platform below the base plane: with the upper arm
    // horizontal-outwards the attachment must still be reachable from the elbow. A forearm shorter
    // than the radial gap (R1 − R2) + L1 cannot bring the platform under the motor plane at all.
    const double gap = std::abs(g.baseRadius - g.platformRadius);
    if (g.forearm <= gap)
        return ValidationError{"geometry.forearm", g.forearm,
                               "is too short: it must exceed |baseRadius - platformRadius| so the platform can hang below the base"};
    if (g.forearm <= g.upperArm * 0.5)
        return ValidationError{"geometry.forearm", g.forearm, "must be longer than half the upper arm"};

    for (std::size_t i = 0; i < g.armAzimuth.size(); ++i) {
        if (!std::isfinite(g.armAzimuth[i]))
            return ValidationError{"geometry.armAzimuth[" + std::to_string(i) + "]", g.armAzimuth[i], "must be finite"};
    }
    const int arms = g.motorArmCount();
    for (int i = 0; i < arms; ++i) {
        for (int j = i + 1; j < arms; ++j) {
            const double d = std::remainder(g.armAzimuth[std::size_t(i)] - g.armAzimuth[std::size_t(j)], 2 * std::numbers::pi);
            if (std::abs(d) < 0.2)
                return ValidationError{"geometry.armAzimuth[" + std::to_string(j) + "]", g.armAzimuth[std::size_t(j)],
                                       "is within 0.2 rad of arm " + std::to_string(i + 1) + "; arms must be spread around the base"};
        }
    }
    if (!std::isfinite(g.paperAttachmentOffset) || std::abs(g.paperAttachmentOffset) > std::numbers::pi / 2)
        return ValidationError{"geometry.paperAttachmentOffset", g.paperAttachmentOffset, "must be within ±π/2 rad"};
    if (!std::isfinite(g.plateGearRatio) || g.plateGearRatio < 0.5 || g.plateGearRatio > 10.0)
        return ValidationError{"geometry.plateGearRatio", g.plateGearRatio, "must be between 0.5 and 10"};
    if (!std::isfinite(g.rotaryOffset))
        return ValidationError{"geometry.rotaryOffset", g.rotaryOffset, "must be finite"};
    for (std::size_t i = 0; i < 4; ++i) {
        const std::string idx = "[" + std::to_string(i) + "]";
        if (!std::isfinite(g.jointMin[i]) || std::abs(g.jointMin[i]) > std::numbers::pi)
            return ValidationError{"limits.jointMin" + idx, g.jointMin[i], "must be within ±π rad"};
        if (!std::isfinite(g.jointMax[i]) || std::abs(g.jointMax[i]) > std::numbers::pi)
            return ValidationError{"limits.jointMax" + idx, g.jointMax[i], "must be within ±π rad"};
        if (g.jointMin[i] >= g.jointMax[i])
            return ValidationError{"limits.jointMax" + idx, g.jointMax[i], "must be greater than jointMin"};
    }
    if (!std::isfinite(g.rotaryJointLimit) || g.rotaryJointLimit <= 0.0 || g.rotaryJointLimit > 100.0)
        return ValidationError{"limits.rotaryJointLimit", g.rotaryJointLimit, "must be in (0, 100] rad"};
    if (!std::isfinite(g.toolRotationLimit) || g.toolRotationLimit <= 0.0 || g.toolRotationLimit > 100.0)
        return ValidationError{"limits.toolRotationLimit", g.toolRotationLimit, "must be in (0, 100] rad"};
    if (!std::isfinite(g.ballJointLimit) || g.ballJointLimit <= 0.0 || g.ballJointLimit > std::numbers::pi / 2)
        return ValidationError{"limits.ballJointLimit", g.ballJointLimit, "must be in (0, π/2] rad"};
    return std::nullopt;
}

} // namespace deltapick::kinematics
