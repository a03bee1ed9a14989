#include "core/vision/rendered_camera.h"

namespace deltapick::vision {

RenderedCamera::RenderedCamera(RenderedCameraSettings settings, SceneProvider provider)
    : m_settings(std::move(settings)), m_provider(std::move(provider)),
      m_renderer(std::make_unique<SceneRenderer>(m_settings.camera))
{
}

bool RenderedCamera::open()
{
    clearError();
    if (m_fault.load() == Fault::Unplugged) {
        setError(QStringLiteral("rendered camera: device not present (unplugged)"));
        m_open = false;
        return false;
    }
    if (!m_provider) {
        setError(QStringLiteral("rendered camera: no scene provider"));
        return false;
    }
    m_open = true;
    m_startTime = steadyNow();
    return true;
}

void RenderedCamera::close() { m_open = false; }

bool RenderedCamera::isOpen() const { return m_open; }

GrabStatus RenderedCamera::grab(Frame &frame)
{
    if (!m_open) {
        setError(QStringLiteral("rendered camera is not open"));
        return GrabStatus::Disconnected;
    }
    const Fault fault = m_fault.load();
    if (fault == Fault::Unplugged) {
        m_open = false;
        setError(QStringLiteral("rendered camera: device removed (unplugged)"));
        return GrabStatus::Disconnected;
    }
    const double now = m_settings.simulatedTime ? m_startTime + double(m_count) / m_settings.fps : steadyNow();
    frame.timestamp = now;
    if (fault == Fault::Frozen && !m_last.empty()) {
        frame.bgr = m_last.clone(); // a hung driver hands out the same buffer again
        return GrabStatus::Ok;
    }
    const double mid = now - 0.5 * m_settings.exposure;
    RenderScene scene = m_provider(mid);
    scene.exposure = m_settings.exposure;
    frame.bgr = m_renderer->render(scene, m_settings.seed + m_count);
    frame.exposureMid = mid;
    frame.conveyorPosition = scene.conveyorPosition;
    m_last = frame.bgr;
    ++m_count;
    return GrabStatus::Ok;
}

QString RenderedCamera::description() const
{
    return QStringLiteral("rendered camera %1×%2 @ %3 fps")
        .arg(m_settings.camera.imageSize.width)
        .arg(m_settings.camera.imageSize.height)
        .arg(m_settings.fps);
}

} // namespace deltapick::vision
