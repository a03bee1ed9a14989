#pragma once
/// The optional sections of configuration format version 2 that say which devices the cell runs on
/// and where the robot works: "devices" ("virtual": the embedded virtual rig, the default; "hardware":
/// the drives of "driveBuses", the IO board of "ioBoard" and the camera of "camera"), "ioBoard" (its
/// serial port) and "cell" (production belt speed, the conveyor's full-scale speed, the wait pose, the
/// bins, the vacuum switch, the calibration store). A file without them loads with the defaults below,
/// so every version-2 file stays valid; docs/configuration.md has the table of fields.

#include <QJsonObject>
#include <QString>
#include <QStringList>
#include <QVector>

#include <array>
#include <optional>

namespace deltapick::config {

class FieldReader;

enum class DeviceMode { Virtual, Hardware };

[[nodiscard]] QString deviceModeKey(DeviceMode mode); ///< "virtual", "hardware"
[[nodiscard]] std::optional<DeviceMode> deviceModeFromKey(const QString &key);

/// The IO board's serial link (io::SerialIoBoardSettings).
struct IoBoardConfig
{
    QString portName = QStringLiteral("/dev/ttyACM0"); ///< device path or name ("ttyACM0", a udev symlink)
    int baud = 115200;                                  ///< the firmware's rate
    int statusPeriodMs = 20;                            ///< the board's status frames (belt clock), 20..5000 ms
};

/// A place bin in the robot frame [m, rad]; one per colour class, in class order.
struct BinConfig
{
    QString name;
    std::array<double, 4> pose{0.0, 0.0, -0.6, 0.0}; ///< x, y, z, φ
};

/// Where the robot works on the real cell. The virtual rig uses its own layout instead.
struct CellSiteConfig
{
    double beltSpeed = 0.15;           ///< production set-point [m/s], (0, fullScaleBeltSpeed]
    double fullScaleBeltSpeed = 0.30;  ///< belt speed at the IO board's full-scale set-point [m/s]
    bool vacuumSwitchFitted = true;    ///< false: picks are confirmed by timing only
    double beltWidth = 0.30;           ///< belt width [m], for the robot view only (planning uses the calibration)
    /// Where the robot waits at the start [m, rad]: above the belt, upstream of the pick window.
    std::array<double, 4> waitPose{-0.15, 0.0, -0.74, 0.0};
    /// The defaults are the virtual cell's (belt surface at z = −0.80 m): measure them on a real one.
    QVector<BinConfig> bins{{QStringLiteral("bin A"), {-0.08, 0.22, -0.755, 0.0}},
                            {QStringLiteral("bin B"), {0.08, 0.22, -0.755, 0.0}}};
    /// The calibration store (intrinsics, belt plane, belt motion, registration); "" = the user's data
    /// folder ($XDG_DATA_HOME/deltapick/calibration).
    QString calibrationDirectory;
};

/// Reads the top-level "devices" key, recording "config.devices = …: must be …" when it is not a mode.
void readDeviceMode(FieldReader &root, DeviceMode &mode, QStringList &errors);
void readIoBoardSection(FieldReader &root, IoBoardConfig &io, QStringList &errors, QStringList &warnings);
void readCellSection(FieldReader &root, CellSiteConfig &cell, QStringList &errors, QStringList &warnings);

[[nodiscard]] QJsonObject ioBoardToJson(const IoBoardConfig &io);
[[nodiscard]] QJsonObject cellToJson(const CellSiteConfig &cell);

} // namespace deltapick::config
