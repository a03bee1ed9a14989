#pragma once
/// The cell on real hardware, assembled from the configuration ("devices": "hardware"): the drives of
/// "driveBuses" over Modbus RTU (MotionThread), the IO board on "ioBoard.portName" (SerialIoBoard),
/// the camera of "camera" through OpenCV (a V4L2 device, a video file or a stream URL), the colour
/// classes of "vision.detectorParams", the calibration chain from the store of
/// "cell.calibrationDirectory", and the cell layout of "cell" (wait pose, bins, belt speeds).
///
/// The drives are referenced by their configured zero offsets (docs/control.md), never by assuming
/// the robot stands at a home pose. Without a camera-ready calibration or colour classes the cell
/// still opens for manual operation (jog, teach, referencing), and start() refuses production with
/// the reason. The same code runs on the virtual rig's pseudo-terminals (deltapick-rig), which is how
/// the tests drive it.

#include "core/config/app_config.h"
#include "core/headless/cell_assembly.h"

#include <QString>

namespace deltapick::headless {

struct HardwareCellOptions
{
    config::AppConfig config;
    QString configPath;     ///< the configuration file, for relative paths in it ("" = working directory)
    QString databasePath;   ///< "" = no production database
    bool keepImages = false; ///< vision results carry their frame (the GUI's live view)
};

/// The camera-configuration hash the calibration steps of a real camera are stored under: the
/// device (path, or index) and the requested resolution, e.g. "camera-/dev/video0-1280x720".
[[nodiscard]] QString hardwareCameraConfigHash(const config::CameraConfig &camera);

/// The calibration store a hardware cell reads: "cell.calibrationDirectory", else
/// $XDG_DATA_HOME/deltapick/calibration.
[[nodiscard]] QString hardwareCalibrationDirectory(const config::AppConfig &config);

class HardwareCell final : public CellAssembly
{
    Q_OBJECT

public:
    explicit HardwareCell(HardwareCellOptions options, QObject *parent = nullptr);
    ~HardwareCell() override;

    /// Fails only on a configuration that cannot drive a robot (no drive bus); a device that does
    /// not answer is reported by the cell when it starts, and production problems (camera,
    /// calibration, colour classes) by productionProblems() and start().
    bool open(QString *error) override;
    void close() override;

    [[nodiscard]] bool isSimulated() const override { return false; }
    [[nodiscard]] QString devicesDescription() const override;
    [[nodiscard]] double beltWidth() const override;

    /// Why production cannot start (empty when it can): calibration, colour classes, camera settings.
    [[nodiscard]] const QStringList &productionProblems() const { return m_problems; }
    [[nodiscard]] const HardwareCellOptions &options() const { return m_options; }

private:
    [[nodiscard]] cell::CellConfig cellConfig() const;

    HardwareCellOptions m_options;
    QStringList m_problems;
    std::vector<QString> m_classNames;
    cv::Size m_imageSize;
};

} // namespace deltapick::headless
