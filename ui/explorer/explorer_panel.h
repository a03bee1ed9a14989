#pragma once
/// The kinematics explorer: dial in a target pose (x, y, z [mm], φ [deg]) with sliders and spin boxes,
/// pick the platform model, and read the four joint angles θ1..θ4 [deg] (DeltaPick convention), the
/// Jacobian's singularity measures and the state of the pose, all computed live by the RobotModel's
/// one DeltaKinematics instance (the same one the robot view draws with).

#include "core/kinematics/types.h"

#include <QWidget>

#include <array>

class QComboBox;
class QLabel;
class QPushButton;

namespace deltapick::ui {

class AxisControl;
class RobotModel;

class ExplorerPanel : public QWidget
{
    Q_OBJECT

public:
    enum class Axis { X, Y, Z, Phi };

    /// `model` must outlive the panel.
    explicit ExplorerPanel(RobotModel *model, QWidget *parent = nullptr);

    [[nodiscard]] AxisControl *axis(Axis a) const { return m_axes[std::size_t(a)]; }
    [[nodiscard]] QComboBox *platformCombo() const { return m_platform; }

    /// Moves the controls to a pose [m, rad] (clamped to their ranges) and evaluates it. A pose with
    /// NaN or infinity is refused: nothing changes and false is returned.
    bool setTarget(const kinematics::Pose &pose);
    /// The pose the controls show [m, rad].
    [[nodiscard]] kinematics::Pose controlPose() const;

    /// The joint angle θi (0-based) as displayed [deg]; NaN while the pose is refused.
    [[nodiscard]] double displayedJoint(int i) const;
    /// The status line (the IK message or the limit warnings).
    [[nodiscard]] QString statusText() const;

private:
    void buildUi();
    [[nodiscard]] QWidget *buildPoseGroup();
    [[nodiscard]] QWidget *buildJointGroup();
    [[nodiscard]] QWidget *buildJacobianGroup();
    void applyControls();
    void applyRanges();
    void onPlatformChosen(int index);
    void refresh();

    RobotModel *m_model = nullptr;
    QComboBox *m_platform = nullptr;
    std::array<AxisControl *, 4> m_axes{};
    QPushButton *m_home = nullptr;
    std::array<QLabel *, 4> m_jointName{};
    std::array<QLabel *, 4> m_jointValue{};
    std::array<QLabel *, 4> m_jointRange{};
    std::array<double, 4> m_jointShown{};
    QLabel *m_serial = nullptr;
    QLabel *m_parallel = nullptr;
    QLabel *m_gain = nullptr;
    QLabel *m_status = nullptr;
};

} // namespace deltapick::ui
