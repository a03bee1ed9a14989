#include "core/vision/image_folder_camera.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include <QDir>
#include <QFileInfo>

namespace deltapick::vision {

ImageFolderCamera::ImageFolderCamera(ImageFolderSettings settings) : m_settings(std::move(settings)) {}

bool ImageFolderCamera::open()
{
    close();
    clearError();
    const QDir dir(m_settings.folder);
    if (m_settings.folder.isEmpty() || !dir.exists()) {
        setError(QStringLiteral("image folder %1 does not exist").arg(m_settings.folder));
        return false;
    }
    const QStringList patterns{QStringLiteral("*.png"),  QStringLiteral("*.jpg"), QStringLiteral("*.jpeg"),
                               QStringLiteral("*.bmp"),  QStringLiteral("*.tif"), QStringLiteral("*.tiff"),
                               QStringLiteral("*.ppm")};
    const QStringList names = dir.entryList(patterns, QDir::Files | QDir::Readable, QDir::Name);
    m_files.clear();
    for (const QString &name : names)
        m_files.push_back(dir.absoluteFilePath(name));
    if (m_files.isEmpty()) {
        setError(QStringLiteral("image folder %1 holds no PNG/JPEG/BMP/TIFF/PPM images").arg(m_settings.folder));
        return false;
    }
    m_next = 0;
    m_open = true;
    return true;
}

void ImageFolderCamera::close()
{
    m_open = false;
    m_files.clear();
}

bool ImageFolderCamera::isOpen() const { return m_open; }

GrabStatus ImageFolderCamera::grab(Frame &frame)
{
    if (!m_open) {
        setError(QStringLiteral("image folder %1 is not open").arg(m_settings.folder));
        return GrabStatus::Disconnected;
    }
    if (m_next >= m_files.size()) {
        if (!m_settings.loop) {
            setError(QStringLiteral("image folder %1: last image reached").arg(m_settings.folder));
            return GrabStatus::EndOfStream;
        }
        m_next = 0;
    }
    const QString path = m_files.at(m_next++);
    frame.timestamp = steadyNow();
    if (!QFileInfo::exists(path)) {
        setError(QStringLiteral("image %1 disappeared from the folder").arg(path));
        return GrabStatus::Disconnected;
    }
    cv::Mat image = cv::imread(path.toStdString(), cv::IMREAD_COLOR);
    if (image.empty()) {
        setError(QStringLiteral("image %1 cannot be decoded (corrupt or not an image)").arg(path));
        return GrabStatus::BadFrame;
    }
    frame.bgr = image;
    return GrabStatus::Ok;
}

QString ImageFolderCamera::description() const
{
    return QStringLiteral("image folder %1 (%2 images)").arg(m_settings.folder).arg(m_files.size());
}

} // namespace deltapick::vision
