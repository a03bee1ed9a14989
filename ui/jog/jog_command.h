#pragma once
/// What a jog button asks of the cell: the hold-to-jog velocity for an axis, a direction and the speed
/// override, and the target of one step (Cartesian: the pose plus the step; joint: the forward
/// kinematics of q plus the step). Pure: no widgets, no cell.

#include "core/control/motion_controller.h"
#include "core/kinematics/delta_kinematics.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace deltapick::ui {

/// Jog speeds at a 100 % override.
struct JogSpeeds
{
    double linear = 0.10;  ///< x, y, z [m/s]
    double rotation = 0.5; ///< φ [rad/s]
    double joint = 0.5;    ///< each joint [rad/s]
};

/// One entry of the step choice. Both zero: continuous (hold-to-jog).
struct JogStep
{
    double linear = 0.0;  ///< x, y, z step [m]
    double angular = 0.0; ///< φ or joint step [rad]

    [[nodiscard]] bool continuous() const { return linear <= 0.0 && angular <= 0.0; }
};

/// The target of one step, or why there is none.
struct StepTarget
{
    bool ok = false;
    kinematics::Pose pose;
    QString error; ///< operator-readable, names the axis and the value
};

namespace jog {

/// The choices of the step box for a mode, "continuous" first: Cartesian 0.1 / 1 / 10 mm (φ 0.1 / 1 / 5°),
/// joint 0.1 / 1 / 5°.
[[nodiscard]] std::vector<JogStep> steps(control::JogMode mode);
/// The labels of steps(mode), translated.
[[nodiscard]] QStringList stepLabels(control::JogMode mode);

/// The velocity of a held button: axis 0..3, direction +1 or −1, override in (0, 1]. Zero for any
/// argument out of range (a jog that is not understood does not move).
[[nodiscard]] Eigen::Vector4d velocity(control::JogMode mode, int axis, int direction, double override,
                                       const JogSpeeds &speeds = {});

/// The pose one step along `axis` in `direction` from the measured `pose` (Cartesian) or from the
/// measured joints `q` through forward kinematics warm-started at `pose` (joint).
[[nodiscard]] StepTarget stepTarget(control::JogMode mode, int axis, int direction, const JogStep &step,
                                    const kinematics::Pose &pose, const kinematics::JointVector &q,
                                    const kinematics::DeltaKinematics &kin);

/// The operator's name of an axis: "X", "Y", "Z", "φ" or "q1".."q4".
[[nodiscard]] QString axisName(control::JogMode mode, int axis);

} // namespace jog
} // namespace deltapick::ui
