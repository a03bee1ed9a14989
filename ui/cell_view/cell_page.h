#pragma once
/// The "Cell" page of the main window: the live cell at a glance. It owns the cell (CellAssembly): with
/// no hardware configured a VirtualCell, the whole cell on the in-process virtual rig (simulated drives,
/// IO board, conveyor and camera); with "devices": "hardware" a HardwareCell on the configured drives,
/// IO board and camera. It is opened the first time the page is shown; the robot moves only when the
/// operator presses Start (or jogs in manual operation). The page shows the newest camera frame with the detected parts, their class
/// and track ID; one status line per device; the measured pose, joints and speeds; the conveyor
/// speeds; the production counters; the last alarm.
///
/// Threads: the CellController lives in the GUI thread (so its tracker is read here directly); the
/// devices run in their own threads. Nothing here waits on them: vision results arrive queued and are
/// drawn at most ~15 times a second (coalesced by a single-shot timer, newest frame wins); telemetry
/// comes from the lock-free ring, the IO board and camera from their thread-safe snapshots, polled at
/// 10 Hz. Opening: the slow first-run commissioning of the calibration runs in a worker thread
/// (calibration_preparation.h); VirtualCell::open() itself (rig, firmware, device threads, ~0.7 s)
/// must run here, where the CellController is to live, and does so after the page has been painted
/// with "connecting" on screen. HardwareCell::open() only starts the device threads (fast).

#include "ui/cell_view/production_counters.h"
#include "ui/cell_view/robot_readout.h"

#include "core/cell/cell_types.h"
#include "core/control/motion_types.h"
#include "core/headless/hardware_cell.h"
#include "core/headless/virtual_cell.h"

#include <QElapsedTimer>
#include <QTimer>
#include <QWidget>

#include <deque>
#include <memory>
#include <optional>
#include <thread>
#include <vector>

class QLabel;

namespace deltapick::ui {

class CameraView;
class CellSceneView;
class CellStatusPanel;

class CellPage : public QWidget
{
    Q_OBJECT

public:
    struct Options
    {
        /// The virtual cell to run (keepImages is always on: the page shows the frames).
        headless::VirtualCellOptions cell;
        /// Set: run on this hardware instead of the virtual rig ("devices": "hardware").
        std::optional<headless::HardwareCellOptions> hardware;
        /// Open the cell the first time the page is shown (else only through openCell()).
        bool openWhenShown = true;
    };

    /// The shortest interval between two frames drawn [ms] (~15 Hz).
    static constexpr int kFrameIntervalMs = 66;
    /// The readouts' refresh interval [ms] (10 Hz).
    static constexpr int kReadoutIntervalMs = 100;

    explicit CellPage(Options options, QWidget *parent = nullptr);
    ~CellPage() override;

    /// Opens the virtual cell in the background: the calibration is prepared in a worker thread, then
    /// the cell is opened in this one (cellStateChanged once it is, cellUnavailable if it fails).
    void beginOpen();
    /// Opens the virtual cell now, waiting for everything (up to ~5 s on the first run); false with the
    /// reason (shown on the page as well). True at once when it is open.
    bool openCell();
    /// Stops the cell and every device thread (drives disabled, conveyor and valve off); bounded.
    void closeCell();
    [[nodiscard]] bool isOpen() const { return m_vc != nullptr; }
    /// Why the cell could not be opened; empty when it is open or was never tried.
    [[nodiscard]] QString openError() const { return m_openError; }

    /// The open cell (virtual or hardware); null when closed.
    [[nodiscard]] headless::CellAssembly *assembly() const { return m_vc.get(); }
    [[nodiscard]] cell::CellController *cellController() const;
    [[nodiscard]] std::optional<cell::CellState> cellState() const;
    [[nodiscard]] CameraView *cameraView() const { return m_camera; }
    /// Top and side view of the robot, its envelope, the belt, the pick window, the parts and the
    /// trajectory it is running.
    [[nodiscard]] CellSceneView *sceneView() const { return m_scene; }
    [[nodiscard]] CellStatusPanel *statusPanel() const { return m_panel; }
    [[nodiscard]] const ProductionCounters &counters() const { return m_counters; }
    [[nodiscard]] const RobotReadout &robotReadout() const { return m_robot; }
    /// The last alarm line (source, severity, message); empty when none.
    [[nodiscard]] QString lastAlarm() const;

public slots:
    void start();
    void pause();
    void resume();
    void stop();
    void recover();
    /// The e-stop, at once, in every state. Without a cell there is nothing to stop.
    void emergencyStop();

signals:
    /// The cell changed state (also emitted once when it opens: stopped).
    void cellStateChanged(deltapick::cell::CellState state, const QString &reason);
    /// There is no cell to command: connecting, closed, or opening failed (`why`).
    void cellUnavailable(const QString &why);
    /// The virtual cell is open and wired (the other panels attach to it now) …
    void cellOpened(deltapick::headless::CellAssembly *cell);
    /// … and is about to close (detach now; the pointer dies after this returns).
    void cellClosing();
    /// The newest measured tool pose and joints, at the readout rate (~10 Hz), for the jog and teach
    /// panels.
    void robotMeasured(const deltapick::kinematics::Pose &pose, const deltapick::kinematics::JointVector &joints);

protected:
    void showEvent(QShowEvent *event) override;

private:
    void finishOpen(const QString &preparationError);
    void joinPreparation();
    void wire();
    void onResult(const std::shared_ptr<const vision::VisionResult> &result);
    void showNewestFrame();
    void refreshReadouts();
    void refreshScene();
    void showAlarm(const QString &source, const QString &severity, const QString &message);

    Options m_options;
    std::unique_ptr<headless::CellAssembly> m_vc;
    QString m_openError;
    bool m_openTried = false;
    std::thread m_preparation; ///< commissions the calibration ahead of open()
    bool m_awaitingPreparation = false; ///< beginOpen() is waiting for m_preparation to open the cell

    CameraView *m_camera = nullptr;
    CellSceneView *m_scene = nullptr;
    CellStatusPanel *m_panel = nullptr;
    QLabel *m_banner = nullptr;
    QLabel *m_alarm = nullptr;

    QTimer m_frameTimer;    ///< single shot: draws the newest pending frame
    QTimer m_readoutTimer;  ///< periodic: telemetry, devices, counters
    QElapsedTimer m_sinceFrame;
    std::shared_ptr<const vision::VisionResult> m_pending;
    std::deque<double> m_resultTimes; ///< arrival of recent results [s], for the frame rate

    std::uint64_t m_telemetryNext = 0;
    std::vector<control::TelemetrySample> m_samples;
    RobotReadout m_robot;
    control::MotionState m_motionState = control::MotionState::Disconnected;
    QString m_motionReason;
    QString m_ioError;
    ProductionCounters m_counters;
};

} // namespace deltapick::ui
