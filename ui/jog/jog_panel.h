#pragma once
/// The operator's jog panel for manual operation of the cell.
///
/// Cartesian (x, y, z, φ) or joint (q1..q4) jog, a "−" and a "+" button per axis. Continuous: while a
/// button is held the panel sends CellController::jog() every 100 ms (the controller stops a jog that
/// is not refreshed within 0.25 s) and a zero jog the moment it is released, the panel or its window
/// loses focus or is deactivated, the panel is hidden, the cell leaves Manual or the panel is detached.
/// Step (0.1 / 1 / 10 mm, joints 0.1 / 1 / 5°): a click is one checked moveToPose() from the measured
/// pose (joint steps through forward kinematics). A speed override scales 100 mm/s, 0.5 rad/s (φ) and
/// 0.5 rad/s (joints) from 1 to 100 %.
///
/// Every axis shows where it stands inside its limits (JogLimits; joint soft limits, or the workspace
/// envelope along the axis), amber near a limit, red at it, and the button towards a reached limit is
/// disabled. Enter manual, the vacuum valve and the conveyor are here too. Everything is disabled
/// unless the cell is in Manual (Enter manual: in Stopped or Paused), with a line saying why; the
/// cell's jogLimited and manualRefused messages show in a status line.
///
/// The panel never polls the cell: the window feeds setMeasured() (about 10 Hz).

#include "core/cell/cell_types.h"
#include "core/control/joint_limiter.h"
#include "core/control/motion_controller.h"
#include "core/kinematics/delta_kinematics.h"
#include "core/kinematics/workspace.h"
#include "ui/jog/jog_limits.h"

#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <array>
#include <optional>

class QComboBox;
class QLabel;
class QPushButton;
class QSlider;

namespace deltapick::cell {
class CellController;
}

namespace deltapick::ui {

class JogAxisRow;
class LimitBar;
class ManualIoControls;

class JogPanel : public QWidget
{
    Q_OBJECT

public:
    /// How often a held jog is repeated [ms]; well inside the controller's 250 ms jog timeout.
    static constexpr int kRefreshInterval = 100;

    explicit JogPanel(QWidget *parent = nullptr);
    ~JogPanel() override;

    /// Jogs `cell` (not owned; a destroyed cell detaches the panel). `kin`, `softLimits` and `envelope`
    /// are the ones the motion controller works with (MotionConfig::geometry, limiterConfig(), and
    /// WorkspaceEnvelope::compute(kin)).
    void attach(cell::CellController *cell, const kinematics::DeltaKinematics &kin,
                const control::JointLimiterConfig &softLimits, const kinematics::WorkspaceEnvelope &envelope);
    /// The cell is gone: any jog stopped, everything disabled, `why` (if given) shown as the reason.
    void detach(const QString &why = QString());
    [[nodiscard]] bool attached() const { return !m_cell.isNull(); }

    [[nodiscard]] control::JogMode mode() const { return m_mode; }
    /// Switches between Cartesian and joint jog (stops a held jog).
    void setMode(control::JogMode mode);
    /// The speed override in [0.01, 1].
    [[nodiscard]] double speedOverride() const;
    /// Whether a button is held and its jog is being refreshed.
    [[nodiscard]] bool jogging() const { return m_held.has_value(); }
    /// Jog commands (non-zero) sent since construction.
    [[nodiscard]] int jogCommandsSent() const { return m_jogCommands; }

    /// axis 0..3; direction −1 ("−") or +1 ("+").
    [[nodiscard]] QPushButton *jogButton(int axis, int direction) const;
    [[nodiscard]] LimitBar *limitBar(int axis) const;
    /// The axis's position inside its limits as last shown (not valid before setMeasured()).
    [[nodiscard]] const AxisLimit &axisLimit(int axis) const;
    [[nodiscard]] QString reasonText() const;
    [[nodiscard]] QString statusText() const;
    [[nodiscard]] QPushButton *enterManualButton() const { return m_enterManual; }
    [[nodiscard]] ManualIoControls *manualIo() const { return m_io; }
    [[nodiscard]] QComboBox *modeBox() const { return m_modeBox; }
    [[nodiscard]] QComboBox *stepBox() const { return m_stepBox; }
    [[nodiscard]] QSlider *speedSlider() const { return m_speed; }

public slots:
    /// The measured tool pose [m, rad] and joint angles [rad]; updates the limit display.
    void setMeasured(const deltapick::kinematics::Pose &pose, const deltapick::kinematics::JointVector &q);
    /// Stops a held jog at once (a zero jog to the cell); nothing when no jog is held.
    void stopJog();

protected:
    bool event(QEvent *event) override;
    void changeEvent(QEvent *event) override;
    void hideEvent(QHideEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    struct Held
    {
        int axis = 0;
        int direction = 1;
        control::JogMode mode = control::JogMode::Cartesian;
    };

    void buildLayout();
    void onPressed(int axis, int direction);
    void onReleased(int axis, int direction);
    void onClicked(int axis, int direction);
    void onStateChanged(cell::CellState state, const QString &reason);
    void onMoveFinished(bool completed, const QString &message);
    void sendJog();
    void rebuildSteps();
    void updateLimits();
    /// The one place that decides what is enabled and what the reason line says.
    void updateControls();
    void showStatus(const QString &text, Severity severity);
    void updateSpeedLabel();
    [[nodiscard]] QString stateName(cell::CellState state) const;

    QPointer<cell::CellController> m_cell;
    std::optional<kinematics::DeltaKinematics> m_kin;
    control::JointLimiterConfig m_softLimits;
    kinematics::WorkspaceEnvelope m_envelope;
    JogLimits m_limits;
    QString m_unavailable;
    QString m_stateReason;

    control::JogMode m_mode = control::JogMode::Cartesian;
    bool m_hasMeasurement = false;
    kinematics::Pose m_pose;
    kinematics::JointVector m_q = kinematics::JointVector::Zero();
    std::optional<Held> m_held;
    QTimer m_refresh;
    bool m_stepRunning = false;
    int m_jogCommands = 0;

    QPushButton *m_enterManual = nullptr;
    QComboBox *m_modeBox = nullptr;
    QComboBox *m_stepBox = nullptr;
    QSlider *m_speed = nullptr;
    QLabel *m_speedLabel = nullptr;
    std::array<JogAxisRow *, 4> m_rows{};
    ManualIoControls *m_io = nullptr;
    QLabel *m_reason = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace deltapick::ui
