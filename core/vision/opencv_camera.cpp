#include "core/vision/opencv_camera.h"

#include <opencv2/imgproc.hpp>

#include <QFileInfo>

#include <cmath>

namespace deltapick::vision {

namespace {

QString kindName(OpenCvCameraSettings::Kind kind)
{
    switch (kind) {
    case OpenCvCameraSettings::Kind::Device: return QStringLiteral("camera");
    case OpenCvCameraSettings::Kind::File: return QStringLiteral("video file");
    case OpenCvCameraSettings::Kind::Url: return QStringLiteral("stream");
    }
    return {};
}

} // namespace

OpenCvCamera::OpenCvCamera(OpenCvCameraSettings settings) : m_settings(std::move(settings)) {}

OpenCvCamera::~OpenCvCamera() { close(); }

bool OpenCvCamera::openCapture()
{
    using Kind = OpenCvCameraSettings::Kind;
    const std::string location = m_settings.location.toStdString();
    try {
        switch (m_settings.kind) {
        case Kind::Device:
            if (location.empty())
                return m_capture.open(m_settings.deviceIndex, cv::CAP_V4L2);
            if (!QFileInfo::exists(m_settings.location)) {
                setError(QStringLiteral("camera %1 does not exist (unplugged, or wrong path)").arg(m_settings.location));
                return false;
            }
            return m_capture.open(location, cv::CAP_V4L2);
        case Kind::File:
            if (!QFileInfo(m_settings.location).isFile()) {
                setError(QStringLiteral("video file %1 does not exist").arg(m_settings.location));
                return false;
            }
            return m_capture.open(location, cv::CAP_ANY);
        case Kind::Url:
            return m_capture.open(location, cv::CAP_ANY);
        }
    } catch (const cv::Exception &e) {
        setError(QStringLiteral("%1 %2: OpenCV error: %3")
                     .arg(kindName(m_settings.kind), description(), QString::fromStdString(e.what())));
    }
    return false;
}

bool OpenCvCamera::applyDeviceSettings()
{
    if (m_settings.mjpeg)
        m_capture.set(cv::CAP_PROP_FOURCC, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'));
    if (m_settings.width > 0 && m_settings.height > 0) {
        m_capture.set(cv::CAP_PROP_FRAME_WIDTH, m_settings.width);
        m_capture.set(cv::CAP_PROP_FRAME_HEIGHT, m_settings.height);
    }
    if (m_settings.fps > 0)
        m_capture.set(cv::CAP_PROP_FPS, m_settings.fps);
    // V4L2 through OpenCV: CAP_PROP_AUTO_EXPOSURE 1 = manual, 3 = aperture priority (automatic).
    m_capture.set(cv::CAP_PROP_AUTO_EXPOSURE, m_settings.manualExposure ? 1 : 3);
    if (m_settings.manualExposure)
        m_capture.set(cv::CAP_PROP_EXPOSURE, m_settings.exposure);

    m_actualWidth = int(m_capture.get(cv::CAP_PROP_FRAME_WIDTH));
    m_actualHeight = int(m_capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    if (m_settings.width > 0 && m_settings.height > 0
        && (m_actualWidth != m_settings.width || m_actualHeight != m_settings.height)) {
        setError(QStringLiteral("camera %1 delivers %2×%3, %4×%5 was configured: pick a mode the camera supports")
                     .arg(description())
                     .arg(m_actualWidth)
                     .arg(m_actualHeight)
                     .arg(m_settings.width)
                     .arg(m_settings.height));
        return false;
    }
    return true;
}

bool OpenCvCamera::open()
{
    close();
    clearError();
    if (!openCapture() || !m_capture.isOpened()) {
        if (errorString().isEmpty())
            setError(QStringLiteral("cannot open %1 %2 (unplugged, busy, or no backend for it)")
                         .arg(kindName(m_settings.kind), description()));
        m_capture.release();
        return false;
    }
    if (m_settings.kind == OpenCvCameraSettings::Kind::Device && !applyDeviceSettings()) {
        m_capture.release();
        return false;
    }
    if (m_settings.kind != OpenCvCameraSettings::Kind::Device) {
        m_actualWidth = int(m_capture.get(cv::CAP_PROP_FRAME_WIDTH));
        m_actualHeight = int(m_capture.get(cv::CAP_PROP_FRAME_HEIGHT));
    }
    const double reported = m_capture.get(cv::CAP_PROP_FPS);
    m_actualFps = (m_settings.kind == OpenCvCameraSettings::Kind::File && m_settings.fps > 0) ? m_settings.fps
                  : (std::isfinite(reported) && reported > 0)                                   ? reported
                                                                                                 : m_settings.fps;
    return true;
}

void OpenCvCamera::close()
{
    if (m_capture.isOpened())
        m_capture.release();
}

bool OpenCvCamera::isOpen() const { return m_capture.isOpened(); }

GrabStatus OpenCvCamera::grab(Frame &frame)
{
    if (!m_capture.isOpened()) {
        setError(QStringLiteral("%1 is not open").arg(description()));
        return GrabStatus::Disconnected;
    }
    cv::Mat image; // fresh buffer: the previous frame may still be in use by a consumer
    bool ok = false;
    try {
        ok = m_capture.read(image);
        if (!ok && m_settings.kind == OpenCvCameraSettings::Kind::File && m_settings.loop) {
            m_capture.set(cv::CAP_PROP_POS_FRAMES, 0);
            ok = m_capture.read(image);
        }
    } catch (const cv::Exception &e) {
        setError(QStringLiteral("%1: OpenCV error while reading: %2").arg(description(), QString::fromStdString(e.what())));
        return GrabStatus::Disconnected;
    }
    frame.timestamp = steadyNow();
    if (!ok || image.empty()) {
        if (m_settings.kind == OpenCvCameraSettings::Kind::File) {
            setError(QStringLiteral("%1: end of file").arg(description()));
            return GrabStatus::EndOfStream;
        }
        setError(QStringLiteral("%1 stopped delivering frames (unplugged or stream closed)").arg(description()));
        return GrabStatus::Disconnected;
    }
    if (image.depth() != CV_8U) {
        setError(QStringLiteral("%1 delivers %2-bit samples; 8-bit BGR is needed").arg(description()).arg(image.elemSize1() * 8));
        return GrabStatus::BadFrame;
    }
    if (image.channels() == 1)
        cv::cvtColor(image, frame.bgr, cv::COLOR_GRAY2BGR);
    else if (image.channels() == 4)
        cv::cvtColor(image, frame.bgr, cv::COLOR_BGRA2BGR);
    else if (image.channels() == 3)
        frame.bgr = image;
    else {
        setError(QStringLiteral("%1 delivers %2-channel images").arg(description()).arg(image.channels()));
        return GrabStatus::BadFrame;
    }
    return GrabStatus::Ok;
}

bool OpenCvCamera::isDevicePaced() const { return m_settings.kind != OpenCvCameraSettings::Kind::File; }

double OpenCvCamera::frameRate() const { return m_actualFps > 0 ? m_actualFps : m_settings.fps; }

QString OpenCvCamera::description() const
{
    QString where = m_settings.location;
    if (where.isEmpty())
        where = QStringLiteral("/dev/video%1").arg(m_settings.deviceIndex);
    if (m_actualWidth > 0)
        return QStringLiteral("%1 %2×%3").arg(where).arg(m_actualWidth).arg(m_actualHeight);
    return where;
}

} // namespace deltapick::vision
