#pragma once
/// The optional sections of configuration format version 2 that the settings dialog edits besides the
/// mechanism and the drive buses: "controller" (the joint controller's gains), "camera" (which camera,
/// at which resolution and frame rate) and "vision" (the file holding the detector's colour classes).
/// A file without them loads with the defaults below, so every version-2 file written before they
/// existed stays valid; see docs/configuration.md for the table of fields.

#include "core/control/joint_controller.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

#include <optional>

namespace deltapick::config {

class FieldReader;

/// The camera the vision thread opens (vision::OpenCvCameraSettings, kind Device).
struct CameraConfig
{
    int deviceIndex = 0;  ///< V4L2 index (0 = /dev/video0), used when devicePath is empty; 0..63
    QString devicePath;   ///< device path (/dev/video2, /dev/v4l/by-id/…); "" = use deviceIndex
    int width = 1280;     ///< requested width [px]; 0 together with height 0 = the driver's default
    int height = 720;     ///< requested height [px]
    double fps = 30.0;    ///< requested frame rate [1/s], (0, 1000]
};

/// The file name of the colour classes when the configuration names none: "detector-params.json",
/// next to the configuration file.
[[nodiscard]] QString defaultDetectorParamsFile();

/// JSON key of a control law: "p", "pd-raw", "pd-filtered", "pid", "ff-pid".
[[nodiscard]] QString controlLawKey(control::ControlLaw law);
[[nodiscard]] std::optional<control::ControlLaw> controlLawFromKey(const QString &key);

/// Reads "controller" into `gains`, recording "controller.kp = -1: must be …" for each bad field.
void readControllerSection(FieldReader &root, control::ControllerGains &gains, QStringList &errors, QStringList &warnings);
void readCameraSection(FieldReader &root, CameraConfig &camera, QStringList &errors, QStringList &warnings);
/// Reads "vision" ("detectorParams": the colour-class file, relative to the configuration's folder).
void readVisionSection(FieldReader &root, QString &detectorParamsFile, QStringList &errors, QStringList &warnings);

[[nodiscard]] QJsonObject controllerToJson(const control::ControllerGains &gains);
[[nodiscard]] QJsonObject cameraToJson(const CameraConfig &camera);
[[nodiscard]] QJsonObject visionToJson(const QString &detectorParamsFile);

/// The absolute path of the colour-class file: `file` itself when absolute, else relative to the folder
/// of `configPath` (the working directory when `configPath` is empty).
[[nodiscard]] QString resolveDetectorParamsPath(const QString &configPath, const QString &file);

} // namespace deltapick::config
