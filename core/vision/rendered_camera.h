#pragma once
/// The virtual rig's camera as a CameraSource: each grab asks the scene provider what the belt looks
/// like at mid-exposure and renders it with SceneRenderer at the configured resolution and rate.
/// Faults can be injected (unplugged, frozen) so the capture path is exercised without hardware.

#include "core/vision/camera_source.h"
#include "core/vision/scene_renderer.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>

namespace deltapick::vision {

struct RenderedCameraSettings
{
    CameraModel camera = CameraModel::rigDefault({1280, 720});
    double fps = 30.0;            ///< [1/s]
    double exposure = 0.004;      ///< [s] exposure time (sets the motion-blur length)
    std::uint64_t seed = 1;       ///< sensor-noise seed; frame k uses seed + k
    bool simulatedTime = false;   ///< true: frame k is stamped t0 + k / fps instead of the wall clock
};

/// The scene at a steady-clock time [s] (the mid-exposure time of the frame being rendered). It sets
/// `conveyorPosition`, which the frame carries as its latched encoder count.
using SceneProvider = std::function<RenderScene(double time)>;

class RenderedCamera final : public CameraSource
{
public:
    enum class Fault { None, Unplugged, Frozen };

    RenderedCamera(RenderedCameraSettings settings, SceneProvider provider);

    [[nodiscard]] bool open() override;
    void close() override;
    [[nodiscard]] bool isOpen() const override;
    [[nodiscard]] GrabStatus grab(Frame &frame) override;
    [[nodiscard]] bool isDevicePaced() const override { return false; }
    [[nodiscard]] double frameRate() const override { return m_settings.fps; }
    [[nodiscard]] QString description() const override;

    /// Fault injection, callable from any thread: Unplugged makes open() and grab() fail as an unplugged
    /// USB camera does; Frozen repeats the last image byte for byte, as a hung driver does.
    void setFault(Fault fault) { m_fault.store(fault); }
    [[nodiscard]] const SceneRenderer &renderer() const { return *m_renderer; }

private:
    RenderedCameraSettings m_settings;
    SceneProvider m_provider;
    std::unique_ptr<SceneRenderer> m_renderer;
    std::atomic<Fault> m_fault{Fault::None};
    bool m_open = false;
    std::uint64_t m_count = 0;
    double m_startTime = 0.0;
    cv::Mat m_last;
};

} // namespace deltapick::vision
