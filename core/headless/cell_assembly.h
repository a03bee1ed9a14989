#pragma once
/// A whole pick-and-place cell, assembled: the drives (MotionThread), the IO board (SerialIoBoard), the
/// camera and vision threads, the calibration chain, the cell controller and the production database.
/// Two assemblies exist behind this one interface: VirtualCell (the embedded virtual rig, the default)
/// and HardwareCell (the drives, IO board and camera of the configuration). The operator window, the
/// headless run and the tests use the cell through it and cannot tell which devices are underneath,
/// except through isSimulated() and devicesDescription(), which every figure shown is labelled with.

#include "core/cell/cell_controller.h"
#include "core/control/fault_recorder.h"
#include "core/control/motion_thread.h"
#include "core/io/serial_io_board.h"
#include "core/production/production_db.h"
#include "core/rig/camera/rig_calibration.h"
#include "core/vision/capture_worker.h"
#include "core/vision/detector_settings.h"
#include "core/vision/vision_worker.h"

#include <QJsonObject>
#include <QObject>
#include <QString>

#include <memory>
#include <vector>

namespace deltapick::headless {

class CellAssembly : public QObject
{
    Q_OBJECT

public:
    using QObject::QObject;
    ~CellAssembly() override;

    /// Starts every device thread and builds the cell controller (not yet started). False with a
    /// reason when the cell cannot be built at all; nothing moves either way.
    virtual bool open(QString *error) = 0;
    /// Stops the cell and every thread, drives disabled, conveyor and valve off; bounded.
    virtual void close();

    /// true on the virtual rig: every figure is simulated.
    [[nodiscard]] virtual bool isSimulated() const = 0;
    /// "virtual rig (simulated)", or the ports of the drives, the IO board and the camera.
    [[nodiscard]] virtual QString devicesDescription() const = 0;
    /// Belt width [m] for the robot view.
    [[nodiscard]] virtual double beltWidth() const = 0;

    [[nodiscard]] cell::CellController *cell() const { return m_cell.get(); }
    [[nodiscard]] control::MotionThread *motion() const { return m_motion.get(); }
    [[nodiscard]] io::SerialIoBoard *ioBoard() const { return m_io.get(); }
    /// The capture and vision threads; null when the camera or the calibration is not there (then
    /// only manual operation is possible, and cell()->start() says why).
    [[nodiscard]] vision::CaptureWorker *capture() const { return m_capture.get(); }
    [[nodiscard]] vision::VisionWorker *vision() const { return m_vision.get(); }
    [[nodiscard]] production::ProductionDb *database() const { return m_db.get(); }
    /// The motion faults' flight recorder (recorded(path, reason) after each fault); null before open().
    [[nodiscard]] control::FaultRecorder *faultRecorder() const { return m_faultRecorder.get(); }
    [[nodiscard]] const std::shared_ptr<cell::ConveyorClock> &conveyorClock() const { return m_clock; }
    /// The detector's settings, shared with the vision thread (thread-safe; live colour tuning).
    [[nodiscard]] const std::shared_ptr<vision::DetectorSettings> &detectorSettings() const { return m_detector; }
    /// The colour classes the detector looks for, in class order.
    [[nodiscard]] std::vector<vision::ColourClass> colourClasses() const;
    /// The robot's kinematics and joint limits the cell plans with.
    [[nodiscard]] const control::MotionConfig &motionConfig() const { return m_motionConfig; }
    [[nodiscard]] qint64 runId() const { return m_runId; }
    [[nodiscard]] const rig::RigCalibrationResult &calibration() const { return m_calibration; }
    /// Whether the calibration was commissioned by this open() (else loaded from the store).
    [[nodiscard]] bool commissioned() const { return m_commissioned; }

protected:
    /// Opens the production database at `path` ("" = none), starts a run and records every decided
    /// part, alarm and state change of the cell into it.
    bool openDatabase(const QString &path, const QString &label, const QJsonObject &settings, QString *error);
    /// Records the motion controller's telemetry around each fault (its state Fault or EStop) into `directory` ("" =
    /// files::userDataDirectory()/fault-recordings) and tells the operator where, in an info alarm of
    /// the cell (control/fault_recorder.h). Call once the motion thread and the cell exist.
    void startFaultRecorder(const QString &directory);
    /// Raises the motion thread's machine-stall reports (MotionController::machineStall) as warnings
    /// of the cell, source "motion". Call once the motion thread and the cell exist.
    void raiseMotionStalls();
    /// Everything but the database and what the derived class owns besides, in the safe order.
    void closeDevices();
    void closeDatabase();

    rig::RigCalibrationResult m_calibration;
    bool m_commissioned = false;
    std::shared_ptr<cell::ConveyorClock> m_clock;
    control::MotionConfig m_motionConfig;
    std::unique_ptr<control::MotionThread> m_motion;
    std::unique_ptr<io::SerialIoBoard> m_io;
    std::unique_ptr<vision::CaptureWorker> m_capture;
    std::shared_ptr<vision::DetectorSettings> m_detector;
    std::unique_ptr<vision::VisionWorker> m_vision;
    std::unique_ptr<cell::CellController> m_cell;
    std::unique_ptr<production::ProductionDb> m_db;
    std::unique_ptr<control::FaultRecorder> m_faultRecorder;
    qint64 m_runId = 0;

private:
    void recordToDatabase();
};

} // namespace deltapick::headless
