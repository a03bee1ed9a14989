#include "ui/calibration/calibration_step_text.h"

#include "core/vision/calibration/intrinsics.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace deltapick::ui {

namespace {

QString number(double value, int decimals)
{
    return std::isfinite(value) ? QString::number(value, 'f', decimals) : QStringLiteral("—");
}

} // namespace

QString CalibrationStepText::title(WizardStep step)
{
    switch (step) {
    case WizardStep::Intrinsics:
        return tr("1. Camera intrinsics");
    case WizardStep::BeltPlane:
        return tr("2. Belt plane");
    case WizardStep::BeltMotion:
        return tr("3. Belt motion scale");
    case WizardStep::Registration:
        return tr("4. Camera → robot registration");
    case WizardStep::EndToEnd:
        return tr("5. End-to-end check and save");
    }
    return {};
}

QString CalibrationStepText::instructions(WizardStep step, const CalibrationSetup &setup)
{
    const rig::CommissioningSettings &s = setup.settings;
    switch (step) {
    case WizardStep::Intrinsics:
        return tr("Hold the %1×%2 chessboard (%3 mm squares) in front of the camera, %4 times: tilted, at "
                  "different distances, and into every part of the image. The camera finds the corners in each view "
                  "and fits the lens (focal length, centre, distortion).")
            .arg(s.handBoard.innerCorners.width).arg(s.handBoard.innerCorners.height)
            .arg(s.handBoard.squareSize * 1e3, 0, 'f', 1).arg(s.intrinsicsViews);
    case WizardStep::BeltPlane:
        return tr("Lay the %1×%2 chessboard (%3 mm squares) flat on the belt under the camera and stop the belt. "
                  "One frame gives the camera's pose over the belt.")
            .arg(s.beltBoard.innerCorners.width).arg(s.beltBoard.innerCorners.height)
            .arg(s.beltBoard.squareSize * 1e3, 0, 'f', 1);
    case WizardStep::BeltMotion:
        return tr("Leave the board where it lies and let the belt carry it about %1 mm downstream, then stop the "
                  "belt. The encoder counts between the two frames give the belt's direction and its scale "
                  "(metres per count).")
            .arg(s.travel * 1e3, 0, 'f', 0);
    case WizardStep::Registration:
        return tr("Let the belt carry the board into the robot's reach and touch eight of its corners with the tool "
                  "tip, at two belt stops %1 mm up- and downstream of the robot's axis. Five touches are fitted, "
                  "three validate the fit.")
            .arg(s.stopOffset * 1e3, 0, 'f', 0);
    case WizardStep::EndToEnd:
        return tr("Lay the board somewhere new under the camera. Its corners are located by the camera, carried by "
                  "the encoder to the robot's axis and compared with where the robot finds them. Then save the "
                  "calibration for production.");
    }
    return {};
}

QString CalibrationStepText::simulated(WizardStep step, const CalibrationSetup &setup)
{
    switch (step) {
    case WizardStep::Intrinsics:
        return tr("Simulated: on the virtual rig the wizard holds the board up itself (%1 views) and grabs the "
                  "rendered camera's frames.")
            .arg(setup.settings.intrinsicsViews);
    case WizardStep::BeltPlane:
        return tr("Simulated: the wizard lays the board on the virtual belt and grabs a rendered frame.");
    case WizardStep::BeltMotion:
        return tr("Simulated: the virtual belt carries the board; the encoder counts are the rig's.");
    case WizardStep::Registration:
        return tr("Simulated: the wizard touches the corners with the virtual tool (touch error %1 mm per axis).")
            .arg(setup.settings.touchNoise * 1e3, 0, 'f', 2);
    case WizardStep::EndToEnd:
        return tr("Simulated: the board's true position on the virtual rig is the reference.");
    }
    return {};
}

QString CalibrationStepText::threshold(WizardStep step, const CalibrationSetup &setup)
{
    const vision::IntrinsicsOptions intrinsics;
    switch (step) {
    case WizardStep::Intrinsics:
        return tr("Pass: at least %1 views with the board found and a reprojection RMS ≤ %2 px.")
            .arg(intrinsics.minViews).arg(intrinsics.acceptRms, 0, 'f', 2);
    case WizardStep::BeltPlane:
        return tr("Pass: held-out corners mapped onto the belt with an RMS error ≤ %1 mm.").arg(kBeltPlaneLimit * 1e3, 0, 'f', 2);
    case WizardStep::BeltMotion:
        return tr("Pass: the corners' displacements agree to ≤ %1 mm RMS.").arg(kBeltMotionLimit * 1e3, 0, 'f', 2);
    case WizardStep::Registration:
        return tr("Pass: fit and validation RMS ≤ %1 mm.").arg(setup.settings.maxRegistrationResidual * 1e3, 0, 'f', 2);
    case WizardStep::EndToEnd:
        return tr("Pass: every corner within %1 mm at the robot's axis.").arg(setup.maxEndToEndError * 1e3, 0, 'f', 2);
    }
    return {};
}

QString CalibrationStepText::progress(WizardStep step, int done, int total)
{
    if (step == WizardStep::Intrinsics)
        return tr("%1 of %2 views").arg(done).arg(total);
    return tr("%1 of %2 stages (frame, corners, solve)").arg(done).arg(total);
}

QList<CalibrationStepText::Reading> CalibrationStepText::readings(WizardStep step, const CalibrationChain &c)
{
    const QString none = QStringLiteral("—");
    QList<Reading> r;
    switch (step) {
    case WizardStep::Intrinsics: {
        const vision::IntrinsicsCalibration &k = c.intrinsics.calibration;
        const bool solved = k.rms > 0.0;
        const double worst = k.perViewRms.empty() ? 0.0 : *std::max_element(k.perViewRms.begin(), k.perViewRms.end());
        r << Reading{tr("Views with the board found"), tr("%1 of %2").arg(c.viewsFound).arg(c.viewsPlanned)}
          << Reading{tr("Reprojection RMS"), solved ? tr("%1 px").arg(number(k.rms, 3)) : none}
          << Reading{tr("Worst view RMS"), solved ? tr("%1 px").arg(number(worst, 3)) : none}
          << Reading{tr("Image covered by corners"), solved ? tr("%1 %").arg(number(100.0 * k.coverage, 0)) : none}
          << Reading{tr("Focal length"), solved ? tr("%1 px").arg(number(k.cameraMatrix(0, 0), 1)) : none};
        break;
    }
    case WizardStep::BeltPlane: {
        const vision::BeltPlaneCalibration &p = c.plane.calibration;
        const bool solved = c.plane.ok || p.heldOut.count > 0;
        r << Reading{tr("Held-out corners RMS"), solved ? tr("%1 mm").arg(number(p.heldOut.rms * 1e3, 3)) : none}
          << Reading{tr("Held-out corners max"), solved ? tr("%1 mm").arg(number(p.heldOut.max * 1e3, 3)) : none}
          << Reading{tr("Reprojection RMS"), solved ? tr("%1 px").arg(number(p.reprojectionRms, 3)) : none}
          << Reading{tr("Camera above the belt"),
                     solved ? tr("%1 mm").arg(number(std::abs(p.translation.dot(p.upNormal)) * 1e3, 1)) : none};
        break;
    }
    case WizardStep::BeltMotion: {
        const vision::BeltMotionCalibration &m = c.motion.calibration;
        const bool solved = m.scale > 0.0;
        r << Reading{tr("Conveyor scale"), solved ? tr("%1 µm/count (%2 counts/m)").arg(number(m.scale * 1e6, 4),
                                                                                         number(1.0 / m.scale, 1))
                                                  : none}
          << Reading{tr("Displacement residual"), solved ? tr("%1 mm").arg(number(m.residual * 1e3, 3)) : none}
          << Reading{tr("Board rotation between frames"),
                     solved ? tr("%1°").arg(number(m.rotation * 180.0 / std::numbers::pi, 3)) : none}
          << Reading{tr("Measured belt speed at full set-point"),
                     solved ? tr("%1 m/s (rated %2 m/s)").arg(number(c.measuredFullSpeed, 4), number(c.nominalFullSpeed, 3))
                            : none};
        break;
    }
    case WizardStep::Registration: {
        const vision::RegistrationCalibration &g = c.registration.calibration;
        const bool solved = g.residual.count > 0;
        r << Reading{tr("Fit RMS"), solved ? tr("%1 mm (%2 points)").arg(number(g.residual.rms * 1e3, 3)).arg(g.residual.count) : none}
          << Reading{tr("Leave-one-out RMS"), solved ? tr("%1 mm").arg(number(g.leaveOneOut.rms * 1e3, 3)) : none}
          << Reading{tr("Validation RMS"),
                     solved ? tr("%1 mm (%2 points)").arg(number(g.validation.rms * 1e3, 3)).arg(g.validation.count) : none}
          << Reading{tr("Validation max"), solved ? tr("%1 mm").arg(number(g.validation.max * 1e3, 3)) : none};
        break;
    }
    case WizardStep::EndToEnd: {
        const rig::EndToEndCheck &e = c.endToEnd;
        const bool solved = e.points > 0;
        r << Reading{tr("Corners checked"), solved ? QString::number(e.points) : none}
          << Reading{tr("Carried to the robot's axis"), solved ? tr("%1 counts").arg(number(e.deltaCounts, 0)) : none}
          << Reading{tr("Error at the robot's axis, RMS"), solved ? tr("%1 mm").arg(number(e.rmsMm, 3)) : none}
          << Reading{tr("Error at the robot's axis, max"), solved ? tr("%1 mm").arg(number(e.maxMm, 3)) : none};
        break;
    }
    }
    return r;
}

} // namespace deltapick::ui
