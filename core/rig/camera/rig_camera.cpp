#include "core/rig/camera/rig_camera.h"

#include "core/rig/assembly/virtual_rig.h"
#include "core/vision/frame.h"

#include <algorithm>
#include <cmath>

namespace deltapick::rig {

namespace {

bool positiveFinite(double v) { return std::isfinite(v) && v > 0.0; }

} // namespace

QStringList validateRigCameraSettings(const RigCameraSettings &s)
{
    QStringList problems;
    const cv::Size size = s.camera.imageSize;
    if (size.width < 16 || size.height < 16 || size.width > 8192 || size.height > 8192)
        problems << QStringLiteral("camera.imageSize %1×%2 px: each side must be 16..8192").arg(size.width).arg(size.height);
    const double fx = s.camera.cameraMatrix(0, 0), fy = s.camera.cameraMatrix(1, 1);
    if (!positiveFinite(fx) || !positiveFinite(fy))
        problems << QStringLiteral("camera.cameraMatrix focal lengths fx = %1, fy = %2 px: must be finite and > 0").arg(fx).arg(fy);
    for (int i = 0; i < 5; ++i)
        if (!std::isfinite(s.camera.distortion[i]))
            problems << QStringLiteral("camera.distortion[%1] = %2: must be finite").arg(i).arg(s.camera.distortion[i]);
    const cv::Vec3d centre = s.camera.position();
    if (!std::isfinite(centre[2]) || centre[2] <= 0.05)
        problems << QStringLiteral("camera optical centre height %1 m: must be > 0.05 m above the belt").arg(centre[2]);
    if (!positiveFinite(s.fps) || s.fps > 1000.0)
        problems << QStringLiteral("fps = %1: must be in (0, 1000] 1/s").arg(s.fps);
    if (!positiveFinite(s.exposure) || (positiveFinite(s.fps) && s.exposure >= 1.0 / s.fps))
        problems << QStringLiteral("exposure = %1 s: must be > 0 and shorter than the frame period 1/fps").arg(s.exposure);
    if (!std::isfinite(s.style.noiseSigma) || s.style.noiseSigma < 0.0)
        problems << QStringLiteral("style.noiseSigma = %1 grey levels: must be ≥ 0").arg(s.style.noiseSigma);
    if (!std::isfinite(s.style.opticsBlurSigma) || s.style.opticsBlurSigma < 0.0)
        problems << QStringLiteral("style.opticsBlurSigma = %1 px: must be ≥ 0").arg(s.style.opticsBlurSigma);
    if (!positiveFinite(s.style.maxPartTop))
        problems << QStringLiteral("style.maxPartTop = %1 m: must be > 0").arg(s.style.maxPartTop);
    if (!std::isfinite(s.style.lighting.gain) || s.style.lighting.gain < 0.0)
        problems << QStringLiteral("style.lighting.gain = %1: must be ≥ 0").arg(s.style.lighting.gain);
    return problems;
}

vision::RenderedCameraSettings renderedCameraSettings(const RigCameraSettings &s)
{
    vision::RenderedCameraSettings r;
    r.camera = s.camera;
    r.fps = s.fps;
    r.exposure = s.exposure;
    r.seed = s.seed;
    r.simulatedTime = false;
    return r;
}

std::unique_ptr<vision::RenderedCamera> makeRigCamera(VirtualRig &rig, const RigCameraSettings &settings, QString *error)
{
    const QStringList problems = validateRigCameraSettings(settings);
    if (!problems.isEmpty()) {
        if (error)
            *error = QStringLiteral("rig camera: %1").arg(problems.join(QStringLiteral("; ")));
        return nullptr;
    }
    if (!rig.config().withCell) {
        if (error)
            *error = QStringLiteral("rig camera: the virtual rig has no cell (VirtualRigConfig::withCell is false)");
        return nullptr;
    }
    // A part lifted to within 5 cm of the lens is left out (it would be at or behind the optical centre).
    SceneStyle style = settings.style;
    style.maxPartTop = std::min(style.maxPartTop, settings.camera.position()[2] - 0.05);
    const double timeFactor = rig.config().freeRunning ? 0.0 : rig.config().realTimeFactor;
    VirtualRig *source = &rig;
    vision::SceneProvider provider = [source, style, timeFactor](double time) {
        vision::RenderScene scene;
        // From the time the world's state stands for, not from now: while the plant thread catches up
        // after a hold-off the world is behind the wall clock, and the frame (stamped with the encoder
        // position at `time`) would show the parts that far upstream.
        source->observeCell([&](const CellWorld &cell, double worldTime) {
            const double ahead = (time - worldTime) * timeFactor;
            scene = sceneFromCell(cell, style, ahead);
        });
        return scene;
    };
    return std::make_unique<vision::RenderedCamera>(renderedCameraSettings(settings), std::move(provider));
}

} // namespace deltapick::rig
