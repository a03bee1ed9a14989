#pragma once
/// User-visible names and explanations of the platform models (translated).

#include "core/kinematics/geometry.h"

#include <QCoreApplication>
#include <QString>

#include <array>

namespace deltapick::ui {

class PlatformText
{
    Q_DECLARE_TR_FUNCTIONS(PlatformText)

public:
    /// The models in the order the explorer offers them; the first is the default.
    static constexpr std::array<kinematics::PlatformKind, 3> kOrder{
        kinematics::PlatformKind::ArticulatedPlate,
        kinematics::PlatformKind::PaperRigid,
        kinematics::PlatformKind::ThreeArmsRotary,
    };

    [[nodiscard]] static QString name(kinematics::PlatformKind kind);    ///< short, for a combo box
    [[nodiscard]] static QString toolTip(kinematics::PlatformKind kind); ///< what it is, when to use it
};

} // namespace deltapick::ui
