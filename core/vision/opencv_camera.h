#pragma once
/// A camera, video file or network stream read through OpenCV's VideoCapture.
///
/// - Device: a V4L2/UVC camera by index (0 = /dev/video0) or by path (/dev/video2,
///   /dev/v4l/by-id/...); resolution, frame rate and exposure are requested and then read back, and
///   open() fails when the camera does not deliver the requested resolution (so a wrong mode is caught
///   at start-up, not as a mis-scaled calibration later).
/// - File: any container/codec OpenCV's FFmpeg backend reads; optionally loops.
/// - Url: rtsp://, http:// (MJPEG) ... through FFmpeg (or GStreamer when OpenCV was built with it).

#include "core/vision/camera_source.h"

#include <opencv2/videoio.hpp>

namespace deltapick::vision {

struct OpenCvCameraSettings
{
    enum class Kind { Device, File, Url };
    Kind kind = Kind::Device;
    int deviceIndex = 0;       ///< used when kind == Device and `location` is empty
    QString location;          ///< device path, file path or stream URL
    int width = 1280;          ///< [px] requested (Device); 0 = leave the driver's default
    int height = 720;          ///< [px]
    double fps = 30.0;         ///< [1/s] requested (Device); for files the pace at which frames are replayed
    bool manualExposure = false;
    double exposure = 0.0;     ///< driver units of CAP_PROP_EXPOSURE (V4L2: 100 µs steps), when manualExposure
    bool mjpeg = true;         ///< ask a UVC camera for MJPEG (needed for 720p at 30 fps over USB 2)
    bool loop = false;         ///< File: restart at the end instead of reporting EndOfStream
};

class OpenCvCamera final : public CameraSource
{
public:
    explicit OpenCvCamera(OpenCvCameraSettings settings);
    ~OpenCvCamera() override;

    [[nodiscard]] bool open() override;
    void close() override;
    [[nodiscard]] bool isOpen() const override;
    [[nodiscard]] GrabStatus grab(Frame &frame) override;
    [[nodiscard]] bool isDevicePaced() const override;
    [[nodiscard]] double frameRate() const override;
    [[nodiscard]] QString description() const override;

    [[nodiscard]] const OpenCvCameraSettings &settings() const { return m_settings; }

private:
    [[nodiscard]] bool openCapture();
    [[nodiscard]] bool applyDeviceSettings();

    OpenCvCameraSettings m_settings;
    cv::VideoCapture m_capture;
    double m_actualFps = 0.0;
    int m_actualWidth = 0;
    int m_actualHeight = 0;
};

} // namespace deltapick::vision
