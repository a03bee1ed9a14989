#pragma once
/// The one interface every image source implements: a V4L2/UVC camera, a video file or stream
/// (OpenCvCamera), a folder of images (ImageFolderCamera) and the virtual rig's camera (RenderedCamera).
///
/// A source is a plain object driven from one thread at a time (the CaptureWorker's); it does not pace
/// itself unless isDevicePaced() says the driver blocks until the next frame. Errors never throw: open()
/// and grab() return a status and errorString() says what happened in words an operator can act on.

#include "core/vision/frame.h"

#include <QString>

namespace deltapick::vision {

enum class GrabStatus {
    Ok,           ///< a new frame was written
    Timeout,      ///< the source is alive but no frame arrived in time
    BadFrame,     ///< a frame arrived but is unusable (corrupt file, wrong size); the source stays open
    Disconnected, ///< the device or stream is gone; close() and open() again to recover
    EndOfStream,  ///< a file or folder has no more frames (and looping is off)
};

[[nodiscard]] const char *grabStatusName(GrabStatus status);

class CameraSource
{
public:
    virtual ~CameraSource();
    CameraSource() = default;
    CameraSource(const CameraSource &) = delete;
    CameraSource &operator=(const CameraSource &) = delete;

    /// Opens the device / file / folder and checks that it delivers what was configured. Returns false
    /// and sets errorString() when it cannot.
    [[nodiscard]] virtual bool open() = 0;
    virtual void close() = 0;
    [[nodiscard]] virtual bool isOpen() const = 0;

    /// Fills `frame.bgr` (a freshly allocated CV_8UC3 image), `frame.timestamp` and, when the source
    /// knows it (the rendered camera), `frame.exposureMid` and `frame.conveyorPosition`. The caller sets
    /// `sequence`.
    [[nodiscard]] virtual GrabStatus grab(Frame &frame) = 0;

    /// True when grab() blocks until the driver has the next frame (live cameras, streams); false when
    /// frames are available at once and the caller must pace them (files, folders, the rendered camera).
    [[nodiscard]] virtual bool isDevicePaced() const = 0;

    /// Nominal frame rate [1/s] (configured, or read from the device / file).
    [[nodiscard]] virtual double frameRate() const = 0;

    /// What this source is, for logs and the status bar: "V4L2 /dev/video0 1280×720 @ 30 fps".
    [[nodiscard]] virtual QString description() const = 0;

    [[nodiscard]] QString errorString() const { return m_error; }

protected:
    void setError(const QString &message) { m_error = message; }
    void clearError() { m_error.clear(); }

private:
    QString m_error;
};

} // namespace deltapick::vision
