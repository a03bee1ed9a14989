#pragma once
/// The pick-and-place cell: one state machine over the motion controller (its own thread), the IO
/// board (conveyor, vacuum valve, vacuum switch, trips), the camera and vision threads and the
/// tracker, which lives here.
///
///   stopped → starting → running ⇄ pausing → paused → (resume) → running
///   running / paused → stopping → stopped;  fault and e-stop from anywhere; recover() → paused.
///
/// Starting: IO board connected and untripped, drives connected, referenced at the home pose and
/// enabled, camera delivering, conveyor up to speed (measured by its encoder), robot at its wait pose.
/// Running: after every vision result and on a 10 ms tick the scheduler takes the most downstream
/// confirmed part whose intercept lies in the pick window (pick_planner.h), claims it and commands one
/// belt-synchronous pick cycle anchored to a steady-clock start; the valve opens valveLead before
/// touchdown and closes at arrival; the vacuum switch confirms the pick (or timing, when no switch is
/// fitted, reported as such). A part that cannot be reached is left and counted with its reason.
/// Fault: drives, IO board, camera, conveyor or repeated failed picks → zero conveyor, valve closed,
/// quick stop, the claimed part recorded as aborted, the cause kept. recover() resets the drives and
/// the board, lifts the tool to a safe height and leaves the cell paused; resume() runs again.
/// Every transition is logged with its reason (stateChanged).
///
/// Lives in the thread that owns it (the GUI or the headless runner's main thread); every slot must
/// be called there. Devices are not owned.

#include "core/cell/cell_types.h"
#include "core/cell/conveyor_clock.h"
#include "core/control/motion_types.h"
#include "core/io/io_types.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/motion/trajectory.h"
#include "core/vision/capture_worker.h"
#include "core/vision/vision_worker.h"

#include <QHash>
#include <QObject>
#include <QThreadPool>
#include <QTimer>

#include <map>
#include <memory>
#include <optional>

namespace deltapick::control {
class MotionThread;
}
namespace deltapick::io {
class IoBoard;
}

namespace deltapick::cell {

struct CellDevices
{
    control::MotionThread *motion = nullptr;
    io::IoBoard *io = nullptr;
    vision::CaptureWorker *capture = nullptr;
    vision::VisionWorker *vision = nullptr;
    /// Fed by the controller from the board's status; the capture worker latches frames with it.
    std::shared_ptr<ConveyorClock> clock;
    /// Why a device above is missing, for the operator ("the calibration is not ready: …"). Production
    /// needs every device; manual operation only the drives and the IO board.
    QString missingReason;
};

struct CellCounters
{
    std::uint64_t confirmed = 0;  ///< parts the tracker confirmed
    std::uint64_t commanded = 0;  ///< pick cycles commanded
    std::uint64_t picked = 0;
    std::map<QString, std::uint64_t> misses; ///< by reason
    std::uint64_t visionResults = 0;
};

class CellController : public QObject
{
    Q_OBJECT

public:
    CellController(CellConfig config, CellDevices devices, const kinematics::DeltaKinematics &kinematics,
                   motion::JointLimits limits, QObject *parent = nullptr);
    ~CellController() override;

    [[nodiscard]] CellState state() const { return m_state; }
    [[nodiscard]] QString stateReason() const { return m_reason; }
    /// Why production cannot start for lack of a device (CellDevices::missingReason); empty otherwise.
    [[nodiscard]] QString missingReason() const { return m_dev.missingReason; }
    [[nodiscard]] const CellConfig &config() const { return m_config; }
    [[nodiscard]] const CellCounters &counters() const { return m_counters; }
    [[nodiscard]] const vision::Tracker &tracker() const { return m_tracker; }
    [[nodiscard]] bool busy() const { return m_active.has_value(); }
    /// Whether jog, manual moves, the manual valve and conveyor are accepted now (state Manual, no
    /// move of the cell's own under way).
    [[nodiscard]] bool manualAllowed() const;
    /// The trajectory the robot is running for the cell (pick cycle, set-up or manual move), with its
    /// steady-clock start [s]; null when none (the robot view draws it).
    [[nodiscard]] std::shared_ptr<const motion::Trajectory> currentTrajectory() const { return m_currentTrajectory; }
    [[nodiscard]] double currentTrajectoryStart() const { return m_currentTrajectoryStart; }
    /// The track being picked, if a pick is under way.
    [[nodiscard]] std::optional<int> activeTrackId() const
    {
        return m_active ? std::optional<int>(m_active->trackId) : std::nullopt;
    }
    /// The last measured tool pose (asks the motion thread; blocks for at most one event loop turn).
    [[nodiscard]] kinematics::Pose currentPose() const { return measuredPose(); }

public slots:
    void start();
    void pause();
    void resume();
    void stop();
    void emergencyStop(const QString &reason);
    void recover();

    /// Manual operation (cell_manual.cpp). From Stopped: IO board and drives are brought up (connected,
    /// referenced, enabled; no camera, conveyor off) and the cell enters Manual; from Paused it enters
    /// Manual at once. Refused with manualRefused() from every other state.
    void enterManual();
    /// Hold-to-jog in Manual, forwarded to the motion controller (which stops the jog unless it is
    /// repeated within its jog timeout, and at soft and workspace limits: jogLimited()). A zero velocity
    /// stops at once. Refused with manualRefused() outside Manual or while a manual move runs.
    void jog(deltapick::control::JogMode mode, const Eigen::Vector4d &velocity);
    /// A goal-post move (lift 0 when speedFraction's path is straight) to `target` at `speedFraction` of
    /// the robot's limits (0 < f ≤ 1). Checked for reach before anything moves; ends with
    /// manualMoveFinished().
    void moveToPose(const deltapick::kinematics::Pose &target, double speedFraction);
    /// Stops a manual move or jog along its path.
    void stopManualMotion();
    /// Valve and conveyor by hand, Manual only [m/s].
    void setManualValve(bool open);
    void setManualConveyor(double speed);

signals:
    /// A manual move ended: completed, or why not.
    void manualMoveFinished(bool completed, const QString &message);
    /// A manual command was not carried out, and why.
    void manualRefused(const QString &message);
    /// A jog was held at a soft or workspace limit (from the motion controller).
    void jogLimited(const QString &message);
    void stateChanged(deltapick::cell::CellState state, const QString &reason);
    void partDecided(const deltapick::cell::PartEvent &event);
    void pickCommanded(const deltapick::cell::PickCommand &command);
    /// severity: "info", "warning", "alarm"; source: "drives", "io", "camera", "cell" (the assemblies add
    /// "database" and "virtual rig").
    void alarm(const QString &source, const QString &severity, const QString &message);
    /// Mid-exposure → in the tracker, per processed frame [s].
    void frameLatency(double seconds);

private:
    struct ActivePick
    {
        int trackId = 0;
        int classIndex = -1;
        double firstSeen = 0.0;
        double claimedAt = 0.0;
        double startAt = 0.0;
        double touchdownAt = 0.0, liftOffAt = 0.0, arrivalAt = 0.0, endAt = 0.0;
        double latency = 0.0;
        QString bin;
        bool vacuumSeen = false;
        bool vacuumLost = false;
        int reportsInWindow = 0;    ///< IO status reports received between touchdown + confirmDelay and arrival
        double lastReportAt = 0.0;  ///< when the last IO status report arrived (steady clock)
    };
    enum class Motion { None, Pick, Move, Manual };

    void setState(CellState state, const QString &reason);
    void fault(const QString &source, const QString &message, bool emergency = false);
    void tick();
    void advanceStart();
    void advanceRecovery();
    /// Referencing at the home pose (unless done since the drives connected), then enable.
    void requestReferenceAndEnable();
    /// Enter Manual once the IO board and the drives are up (called from tick while entering).
    void advanceManualEntry();
    /// Leaves Manual for Starting (start()): valve closed, conveyor stopped, tracker cleared.
    void leaveManual();
    void schedule();
    [[nodiscard]] double planLead() const; ///< [s] now to the start of the next pick: planLead or the planning time
    /// Starts planning a pick of `trackId` on the planning thread; false when the part cannot be
    /// predicted (then the next one is tried).
    bool planPick(int trackId, double now);
    /// The plan is back: command it if it is still wanted and in time.
    void onPlanned(int trackId, double now, double exposure, double startAt, const PickRequest &request, const PickPlan &plan, double planned,
                   std::uint64_t generation);
    void finishPick(bool motionCompleted, const QString &why);
    void decide(const vision::Track &track, bool picked, const QString &reason, double cycleTime, double latency,
                const QString &bin, bool bySwitch);
    void onVision(const std::shared_ptr<const vision::VisionResult> &result);
    void onStatus(const io::IoStatus &status);
    void onMotionState(control::MotionState state, const QString &reason);
    void onTrajectoryFinished(bool completed, const QString &message);
    void moveTo(const kinematics::Pose &target);
    void setValve(bool open);
    void setConveyor(double speed);
    [[nodiscard]] kinematics::Pose measuredPose() const;
    /// The motion controller's hold pose (where the next trajectory must start).
    [[nodiscard]] kinematics::Pose holdPose() const;
    [[nodiscard]] double beltSpeedMeasured() const;
    [[nodiscard]] Eigen::Vector3d beltVelocityRobot() const;
    [[nodiscard]] const Bin &binFor(int classIndex) const;

    CellConfig m_config;
    CellDevices m_dev;
    kinematics::DeltaKinematics m_kin;
    PickPlanner m_planner;
    vision::Tracker m_tracker;
    CellCounters m_counters;
    CellState m_state = CellState::Stopped;
    QString m_reason;
    QTimer m_tick;

    control::MotionState m_motionState = control::MotionState::Disconnected;
    bool m_referenced = false;
    bool m_startFromHold = false; ///< the next wait move starts at the drives' hold pose (not homePose)
    Motion m_motion = Motion::None;
    kinematics::Pose m_lastTarget;     ///< where the last commanded motion ends
    bool m_atWait = false;
    std::optional<ActivePick> m_active;
    std::uint64_t m_pickGeneration = 0; ///< invalidates the valve timers of an aborted pick
    QHash<int, QString> m_skipped;      ///< tracks left alone, and why
    double m_nextPlanAt = 0.0;          ///< earliest time a NotYet part is worth planning again
    bool m_planning = false;            ///< a plan is being made on m_planPool
    double m_planCost = 0.0;            ///< [s] recent worst planning time (decays); widens the plan lead
    double m_lastVision = 0.0;          ///< [s] newest result's arrival
    double m_lastExposure = 0.0;        ///< [s] newest result's mid-exposure
    double m_lastFrameLatency = 0.0;    ///< [s] its mid-exposure → arrival here
    double m_lastOversizeAlarm = 0.0;   ///< [s] the last "touching parts" notice (at most one in 10 s)
    int m_consecutiveFailures = 0;
    double m_phaseDeadline = 0.0;       ///< starting / recovering: give up after this
    int m_startStep = 0;
    bool m_conveyorCommanded = false;
    double m_lowSpeedSince = 0.0;
    double m_lastClear = 0.0;
    bool m_recovering = false;
    bool m_enteringManual = false;      ///< Starting on the way to Manual
    bool m_manualValve = false;
    double m_cameraBadSince = 0.0;      ///< the capture reported lost / frozen since then (0 = fine)
    QString m_cameraProblem;
    std::shared_ptr<const motion::Trajectory> m_currentTrajectory;
    double m_currentTrajectoryStart = 0.0;
    QThreadPool m_planPool;             ///< one planning thread; destroyed first (members in reverse)
};

} // namespace deltapick::cell
