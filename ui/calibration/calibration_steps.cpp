#include "ui/calibration/calibration_steps.h"

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/calibration/calibration_store.h"
#include "core/vision/calibration/chessboard.h"
#include "core/vision/calibration/virtual_calibration.h"
#include "core/vision/scene_renderer.h"

#include <QDir>
#include <QTemporaryDir>

namespace deltapick::ui {

namespace {

StepRun failed(StepRun run, const QString &error)
{
    run.passed = false;
    run.error = error;
    return run;
}

StepRun runIntrinsics(const CalibrationSetup &setup, StepRun run, std::uint64_t seed, const StepControl &control)
{
    CalibrationChain &c = run.chain;
    c.plan = rig::planCommissioning(setup.cell, setup.camera, setup.settings);
    if (!c.plan.ok)
        return failed(std::move(run), c.plan.error);
    const vision::ChessboardSpec &board = c.plan.boards.handBoard;
    const vision::SceneRenderer renderer(setup.camera.camera);
    const std::vector<vision::CalibrationView> views =
        vision::planCalibrationViews(setup.camera.camera, board, c.plan.boards.views, seed);
    c.viewsPlanned = int(views.size());
    std::vector<std::vector<cv::Point2f>> corners;
    cv::Size imageSize;
    for (std::size_t i = 0; i < views.size(); ++i) {
        if (control.cancelled()) {
            run.cancelled = true;
            return run;
        }
        // One frame from the camera with the board held up, its corners found.
        const cv::Mat frame = vision::renderCalibrationView(renderer, views[i]);
        if (imageSize.area() == 0)
            imageSize = frame.size();
        const vision::CornerDetection found = vision::findChessboard(frame, board);
        if (found.found)
            corners.push_back(found.corners);
        else
            run.warnings << QStringLiteral("view %1: %2").arg(i).arg(found.error);
        control.progress(int(i) + 1, int(views.size()));
    }
    c.viewsFound = int(corners.size());
    c.intrinsics = vision::calibrateIntrinsics(corners, board, imageSize);
    run.warnings << c.intrinsics.warnings;
    if (!c.intrinsics.ok)
        return failed(std::move(run), c.intrinsics.error);
    run.passed = true;
    return run;
}

/// One frame of the belt board at shot `shot`, its corners found.
vision::CornerDetection beltShot(const CalibrationSetup &setup, const CalibrationChain &c, std::uint64_t seed, int shot)
{
    const vision::SceneRenderer renderer(setup.camera.camera);
    return vision::findChessboard(vision::renderBeltShot(renderer, seed, c.plan.boards, shot), c.plan.boards.beltBoard);
}

StepRun runBeltPlane(const CalibrationSetup &setup, StepRun run, std::uint64_t seed, const StepControl &control)
{
    CalibrationChain &c = run.chain;
    if (!c.intrinsics.ok)
        return failed(std::move(run), QStringLiteral("belt plane: the intrinsics step has not passed"));
    control.progress(0, 2);
    const vision::CornerDetection found = beltShot(setup, c, seed, 0);
    control.progress(1, 2);
    if (!found.found)
        return failed(std::move(run), QStringLiteral("belt plane: %1").arg(found.error));
    c.plane = vision::calibrateBeltPlane(c.intrinsics.calibration, found.corners, c.plan.boards.beltBoard, 0.0,
                                         kBeltPlaneLimit);
    control.progress(2, 2);
    if (!c.plane.ok)
        return failed(std::move(run), c.plane.error);
    run.passed = true;
    return run;
}

StepRun runBeltMotion(const CalibrationSetup &setup, StepRun run, std::uint64_t seed, const StepControl &control)
{
    CalibrationChain &c = run.chain;
    if (!c.plane.ok)
        return failed(std::move(run), QStringLiteral("belt motion: the belt-plane step has not passed"));
    control.progress(0, 2);
    const vision::CornerDetection found = beltShot(setup, c, seed, 1);
    control.progress(1, 2);
    if (!found.found)
        return failed(std::move(run), QStringLiteral("belt motion: %1").arg(found.error));
    const vision::VirtualCalibrationSettings &boards = c.plan.boards;
    c.motion = vision::calibrateBeltMotion(c.intrinsics.calibration, c.plane.calibration,
                                           {{vision::beltShotCounts(boards, 0), c.plane.calibration.imagePoints},
                                            {vision::beltShotCounts(boards, 1), found.corners}});
    control.progress(2, 2);
    run.warnings << c.motion.warnings;
    const rig::ConveyorParams &conveyor = setup.cell.conveyor;
    c.nominalFullSpeed = conveyor.mmPerSecondPerVolt * conveyor.setPointFullScale * 1e-3;
    c.measuredFullSpeed = c.motion.calibration.scale * c.nominalFullSpeed * conveyor.encoder.countsPerMetre;
    if (!c.motion.ok)
        return failed(std::move(run), c.motion.error);
    run.passed = true;
    return run;
}

StepRun runRegistration(const CalibrationSetup &setup, StepRun run, std::uint64_t seed, const StepControl &control)
{
    CalibrationChain &c = run.chain;
    if (!c.motion.ok)
        return failed(std::move(run), QStringLiteral("registration: the belt-motion step has not passed"));
    control.progress(0, 2);
    const vision::BeltMapping mapping(c.intrinsics.calibration, c.plane.calibration, c.motion.calibration);
    const rig::RegistrationTouches touches = rig::simulateRegistrationTouches(
        setup.cell, setup.camera, c.plan.boards, c.plane.calibration, mapping, seed, setup.settings);
    control.progress(1, 2);
    if (!touches.ok)
        return failed(std::move(run), QStringLiteral("registration: %1").arg(touches.error));
    c.registration = vision::registerBeltToRobot(touches.fit, touches.validation, setup.settings.maxRegistrationResidual);
    control.progress(2, 2);
    if (!c.registration.ok)
        return failed(std::move(run), QStringLiteral("registration: %1").arg(c.registration.error));
    run.passed = true;
    return run;
}

StepRun runEndToEnd(const CalibrationSetup &setup, StepRun run, std::uint64_t seed, const StepControl &control)
{
    CalibrationChain &c = run.chain;
    if (!c.registration.ok)
        return failed(std::move(run), QStringLiteral("end-to-end check: the registration step has not passed"));
    control.progress(0, 1);
    const vision::BeltMapping mapping(c.intrinsics.calibration, c.plane.calibration, c.motion.calibration);
    c.endToEnd = rig::checkEndToEnd(setup.cell, setup.camera, mapping, c.registration.calibration, seed,
                                    setup.settings, setup.maxEndToEndError);
    control.progress(1, 1);
    if (!c.endToEnd.ok)
        return failed(std::move(run), QStringLiteral("end-to-end check: %1").arg(c.endToEnd.error));
    run.passed = true;
    return run;
}

} // namespace

StepRun runWizardStep(WizardStep step, const CalibrationSetup &setup, CalibrationChain chain, std::uint64_t seed,
                      const StepControl &control)
{
    StepRun run;
    run.chain = std::move(chain);
    switch (step) {
    case WizardStep::Intrinsics:
        return runIntrinsics(setup, std::move(run), seed, control);
    case WizardStep::BeltPlane:
        return runBeltPlane(setup, std::move(run), seed, control);
    case WizardStep::BeltMotion:
        return runBeltMotion(setup, std::move(run), seed, control);
    case WizardStep::Registration:
        return runRegistration(setup, std::move(run), seed, control);
    case WizardStep::EndToEnd:
        return runEndToEnd(setup, std::move(run), seed, control);
    }
    return failed(std::move(run), QStringLiteral("step %1 is not a calibration step").arg(int(step)));
}

namespace {

QString saveInto(const QString &directory, const CalibrationChain &chain, const QString &configHash)
{
    // In chain order, stopping at the first failure: each step records its upstream step's digest.
    vision::CalibrationStore store(directory);
    QString e = store.save(chain.intrinsics.calibration, configHash);
    if (e.isEmpty())
        e = store.save(chain.plane.calibration, configHash);
    if (e.isEmpty())
        e = store.save(chain.motion.calibration, configHash);
    if (e.isEmpty())
        e = store.save(chain.registration.calibration, configHash);
    return e;
}

} // namespace

QString saveCalibrationChain(const CalibrationSetup &setup, const CalibrationChain &chain, const QString &directory)
{
    if (!chain.intrinsics.ok || !chain.plane.ok || !chain.motion.ok || !chain.registration.ok || !chain.endToEnd.ok)
        return QStringLiteral("the calibration is not saved: not every step has passed");
    if (directory.isEmpty())
        return QStringLiteral("storeDirectory is empty");
    if (!QDir().mkpath(directory))
        return QStringLiteral("storeDirectory %1 cannot be created").arg(directory);
    const QString configHash = rig::cameraConfigHash(setup.camera);
    QTemporaryDir staging(directory + QStringLiteral("/.staging-XXXXXX"));
    if (!staging.isValid())
        return QStringLiteral("cannot create a staging directory in %1: %2").arg(directory, staging.errorString());
    if (const QString e = saveInto(staging.path(), chain, configHash); !e.isEmpty())
        return QStringLiteral("staging: %1").arg(e);
    if (const rig::RigCalibrationResult loaded = rig::loadCellCalibration(staging.path(), configHash); !loaded.ok)
        return QStringLiteral("staging: %1").arg(loaded.error);
    return saveInto(directory, chain, configHash);
}

} // namespace deltapick::ui
