#include "ui/robot_model/pose_assessment.h"

#include <QStringList>

#include <cmath>
#include <numbers>

namespace deltapick::ui {

using namespace kinematics;

PoseAssessment PoseAssessment::assess(const DeltaKinematics &kin, const WorkspaceEnvelope &envelope,
                                      const WorkspaceSpec &spec, const Pose &pose, const IkResult &ik,
                                      const JacobianResult &jacobian)
{
    PoseAssessment a;
    if (!ik.ok()) {
        a.severity = Severity::Error;
        a.text = QString::fromStdString(ik.message());
        a.arm = ik.arm;
        return a;
    }

    const DeltaGeometry &g = kin.geometry();
    QStringList warnings;
    if (envelope.empty()) {
        warnings << tr("this platform model has no usable workspace");
    } else if (const double margin = envelope.margin(pose); margin < 0.0) {
        warnings << tr("outside the usable workspace by %1 mm").arg(-margin * 1000.0, 0, 'f', 1);
    }
    for (int i = 0; i < kin.motorArms(); ++i) {
        const auto ui = std::size_t(i);
        const double q = ik.joints[i];
        const double room = std::min(q - g.jointMin[ui], g.jointMax[ui] - q);
        if (room < kJointWarning) {
            warnings << tr("θ%1 %2° from its limit").arg(i + 1).arg(room * 180.0 / std::numbers::pi, 0, 'f', 1);
            if (a.arm < 0)
                a.arm = i;
        }
    }
    if (kin.motorArms() == 3) {
        const double room = g.rotaryJointLimit - std::abs(ik.joints[3]);
        if (room < kJointWarning)
            warnings << tr("θ4 %1° from its limit").arg(room * 180.0 / std::numbers::pi, 0, 'f', 1);
    }
    if (!jacobian.ok || jacobian.serialMeasure < spec.minSerialMeasure)
        warnings << tr("near a serial singularity (an arm almost stretched or folded)");
    if (jacobian.parallelMeasure < spec.minParallelMeasure)
        warnings << tr("near a parallel singularity (the platform gains a free motion)");

    if (warnings.isEmpty()) {
        a.severity = Severity::Ok;
        a.text = tr("reachable, %1 mm inside the usable workspace").arg(envelope.margin(pose) * 1000.0, 0, 'f', 0);
    } else {
        a.severity = Severity::Warning;
        a.text = tr("reachable, limit near: %1").arg(warnings.join(QStringLiteral("; ")));
    }
    return a;
}

} // namespace deltapick::ui
