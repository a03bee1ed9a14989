#include "ui/jog/jog_command.h"

#include <QCoreApplication>

#include <cmath>
#include <numbers>

namespace deltapick::ui::jog {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

bool validAxis(int axis) { return axis >= 0 && axis <= 3; }

} // namespace

std::vector<JogStep> steps(control::JogMode mode)
{
    if (mode == control::JogMode::Joint)
        return {{}, {0.0, 0.1 * kDegree}, {0.0, 1.0 * kDegree}, {0.0, 5.0 * kDegree}};
    return {{}, {0.0001, 0.1 * kDegree}, {0.001, 1.0 * kDegree}, {0.010, 5.0 * kDegree}};
}

QStringList stepLabels(control::JogMode mode)
{
    if (mode == control::JogMode::Joint)
        return {QCoreApplication::translate("JogCommand", "continuous"), QCoreApplication::translate("JogCommand", "0.1°"),
                QCoreApplication::translate("JogCommand", "1°"), QCoreApplication::translate("JogCommand", "5°")};
    return {QCoreApplication::translate("JogCommand", "continuous"),
            QCoreApplication::translate("JogCommand", "0.1 mm / 0.1°"),
            QCoreApplication::translate("JogCommand", "1 mm / 1°"),
            QCoreApplication::translate("JogCommand", "10 mm / 5°")};
}

Eigen::Vector4d velocity(control::JogMode mode, int axis, int direction, double override, const JogSpeeds &speeds)
{
    Eigen::Vector4d v = Eigen::Vector4d::Zero();
    if (!validAxis(axis) || (direction != 1 && direction != -1) || !(override > 0.0 && override <= 1.0))
        return v;
    double top = speeds.joint;
    if (mode == control::JogMode::Cartesian)
        top = axis == 3 ? speeds.rotation : speeds.linear;
    if (!(std::isfinite(top) && top > 0.0))
        return v;
    v[axis] = direction * top * override;
    return v;
}

StepTarget stepTarget(control::JogMode mode, int axis, int direction, const JogStep &step,
                      const kinematics::Pose &pose, const kinematics::JointVector &q,
                      const kinematics::DeltaKinematics &kin)
{
    StepTarget t;
    if (!validAxis(axis) || (direction != 1 && direction != -1)) {
        t.error = QCoreApplication::translate("JogCommand", "step refused: axis %1, direction %2 is not a jog axis")
                      .arg(axis)
                      .arg(direction);
        return t;
    }
    const QString name = axisName(mode, axis);
    const bool angular = mode == control::JogMode::Joint || axis == 3;
    const double size = angular ? step.angular : step.linear;
    if (!(std::isfinite(size) && size > 0.0)) {
        t.error = QCoreApplication::translate("JogCommand", "step refused: step %1 for %2 must be positive")
                      .arg(size)
                      .arg(name);
        return t;
    }
    if (!pose.isFinite()) {
        t.error = QCoreApplication::translate("JogCommand", "step refused: the measured pose is not a number");
        return t;
    }
    if (mode == control::JogMode::Cartesian) {
        Eigen::Vector4d v = pose.vector();
        v[axis] += direction * size;
        t.pose = kinematics::Pose::fromVector(v);
        t.ok = true;
        return t;
    }
    if (!q.allFinite()) {
        t.error = QCoreApplication::translate("JogCommand", "step refused: the measured joint angles are not numbers");
        return t;
    }
    kinematics::JointVector next = q;
    next[axis] += direction * size;
    const kinematics::FkResult fk = kin.forward(next, pose);
    if (!fk.ok()) {
        t.error = QCoreApplication::translate("JogCommand", "step refused: %1 at %2° has no pose (%3)")
                      .arg(name)
                      .arg(next[axis] / kDegree, 0, 'f', 1)
                      .arg(QString::fromStdString(fk.message()));
        return t;
    }
    t.pose = fk.pose;
    t.ok = true;
    return t;
}

QString axisName(control::JogMode mode, int axis)
{
    if (!validAxis(axis))
        return QStringLiteral("?");
    if (mode == control::JogMode::Joint)
        return QStringLiteral("q%1").arg(axis + 1);
    static const char *const names[] = {"X", "Y", "Z", "\u03c6"};
    return QString::fromUtf8(names[axis]);
}

} // namespace deltapick::ui::jog
