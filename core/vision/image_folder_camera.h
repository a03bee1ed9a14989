#pragma once
/// A folder of still images (PNG, JPEG, BMP, TIFF, PPM) replayed in file-name order as a camera: for
/// re-running detection on saved frames, and for demonstrations without hardware.

#include "core/vision/camera_source.h"

#include <QStringList>

namespace deltapick::vision {

struct ImageFolderSettings
{
    QString folder;
    double fps = 10.0;  ///< [1/s] replay pace (the CaptureWorker paces; the folder itself does not block)
    bool loop = true;   ///< restart with the first image after the last
};

class ImageFolderCamera final : public CameraSource
{
public:
    explicit ImageFolderCamera(ImageFolderSettings settings);

    [[nodiscard]] bool open() override;
    void close() override;
    [[nodiscard]] bool isOpen() const override;
    [[nodiscard]] GrabStatus grab(Frame &frame) override;
    [[nodiscard]] bool isDevicePaced() const override { return false; }
    [[nodiscard]] double frameRate() const override { return m_settings.fps; }
    [[nodiscard]] QString description() const override;

    [[nodiscard]] const QStringList &files() const { return m_files; }

private:
    ImageFolderSettings m_settings;
    QStringList m_files;
    qsizetype m_next = 0;
    bool m_open = false;
};

} // namespace deltapick::vision
