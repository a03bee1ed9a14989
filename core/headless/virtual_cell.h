#pragma once
/// The whole pick-and-place cell assembled on the virtual rig, through exactly the paths real hardware
/// uses: the drives over Modbus RTU on the rig's pseudo-terminals (MotionThread), the IO board's real
/// firmware over its serial port (SerialIoBoard), the rendered camera through the capture and vision
/// threads, the calibration chain from the store (commissioned on first use), the cell controller and
/// the production database. The headless run, the benchmark, the tests and the GUI all start it the
/// same way.

#include "core/cell/cell_controller.h"
#include "core/control/motion_thread.h"
#include "core/io/serial_io_board.h"
#include "core/production/production_db.h"
#include "core/rig/assembly/virtual_rig.h"
#include "core/rig/camera/rig_calibration.h"
#include "core/rig/camera/rig_camera.h"
#include "core/vision/capture_worker.h"
#include "core/vision/vision_worker.h"

#include <QObject>
#include <QString>

#include <memory>

namespace deltapick::headless {

struct VirtualCellOptions
{
    double beltSpeed = 0.15;         ///< [m/s]
    double partRate = 0.5;           ///< mean arrivals [1/s]
    std::uint64_t parts = 0;         ///< stop spawning after this many (0 = endless)
    std::uint64_t seed = 1;
    /// One RS485 adapter per drive by default: 14 ms control cycles instead of 57 ms on one shared
    /// bus, which halves the touchdown error on a moving belt (docs/cell.md).
    rig::BusTopology topology = rig::BusTopology::BusPerDrive;
    QString calibrationDirectory;    ///< empty: AppDataLocation/virtual-cell-calibration
    QString databasePath;            ///< empty: no database
    bool keepImages = false;         ///< vision results carry their frame (the GUI's live view)
};

class VirtualCell : public QObject
{
    Q_OBJECT

public:
    explicit VirtualCell(VirtualCellOptions options, QObject *parent = nullptr);
    ~VirtualCell() override;

    /// Starts the rig and every device thread and builds the cell controller (not yet started).
    /// False with a reason on failure (no IO-board firmware in this build, a pty, the calibration).
    bool open(QString *error);
    /// Stops the cell and every thread, drives disabled, conveyor and valve off; bounded.
    void close();

    [[nodiscard]] cell::CellController *cell() const { return m_cell.get(); }
    [[nodiscard]] rig::VirtualRig *rig() const { return m_rig.get(); }
    [[nodiscard]] control::MotionThread *motion() const { return m_motion.get(); }
    [[nodiscard]] io::SerialIoBoard *ioBoard() const { return m_io.get(); }
    [[nodiscard]] vision::CaptureWorker *capture() const { return m_capture.get(); }
    [[nodiscard]] vision::VisionWorker *vision() const { return m_vision.get(); }
    [[nodiscard]] vision::RenderedCamera *camera() const { return m_camera; }
    [[nodiscard]] production::ProductionDb *database() const { return m_db.get(); }
    [[nodiscard]] const std::shared_ptr<cell::ConveyorClock> &conveyorClock() const { return m_clock; }
    /// The detector's settings, shared with the vision thread (thread-safe; live colour tuning).
    [[nodiscard]] const std::shared_ptr<vision::DetectorSettings> &detectorSettings() const { return m_detector; }
    /// The robot's kinematics and joint limits the cell plans with.
    [[nodiscard]] const control::MotionConfig &motionConfig() const { return m_motionConfig; }
    [[nodiscard]] qint64 runId() const { return m_runId; }
    [[nodiscard]] const rig::RigCalibrationResult &calibration() const { return m_calibration; }
    [[nodiscard]] const VirtualCellOptions &options() const { return m_options; }
    /// Whether the calibration was commissioned by this open() (else loaded from the store).
    [[nodiscard]] bool commissioned() const { return m_commissioned; }

private:
    [[nodiscard]] cell::CellConfig cellConfig() const;
    void recordToDatabase();

    VirtualCellOptions m_options;
    std::unique_ptr<rig::VirtualRig> m_rig;
    rig::RigCameraSettings m_cameraSettings;
    rig::RigCalibrationResult m_calibration;
    bool m_commissioned = false;
    std::shared_ptr<cell::ConveyorClock> m_clock;
    control::MotionConfig m_motionConfig;
    std::unique_ptr<control::MotionThread> m_motion;
    std::unique_ptr<io::SerialIoBoard> m_io;
    vision::RenderedCamera *m_camera = nullptr; ///< owned by m_capture
    std::unique_ptr<vision::CaptureWorker> m_capture;
    std::shared_ptr<vision::DetectorSettings> m_detector;
    std::unique_ptr<vision::VisionWorker> m_vision;
    std::unique_ptr<cell::CellController> m_cell;
    std::unique_ptr<production::ProductionDb> m_db;
    qint64 m_runId = 0;
    std::vector<QString> m_classNames;
};

} // namespace deltapick::headless
