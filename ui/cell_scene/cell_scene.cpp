#include "ui/cell_scene/cell_scene.h"

#include "ui/robot_model/pose_bounds.h"

#include <algorithm>
#include <cmath>

namespace deltapick::ui {

using kinematics::Vec3;

namespace {

constexpr double kSampleStep = 0.01; // trajectory sample period [s]
constexpr int kMaxSamples = 400;
constexpr double kMargin = 0.04;     // world margin around the belt [m]

QString number(double v)
{
    return QString::number(v, 'g', 6);
}

} // namespace

void CellScene::setProblem(Input input, const QString &text)
{
    if (text.isEmpty())
        m_problems.erase(input);
    else
        m_problems[input] = text;
}

QStringList CellScene::problems() const
{
    QStringList out;
    for (const auto &[input, text] : m_problems)
        out << text;
    return out;
}

void CellScene::setRobot(const kinematics::DeltaKinematics &kinematics, const kinematics::WorkspaceEnvelope &envelope)
{
    m_kin.emplace(kinematics);
    m_robot.setWorkspace(*m_kin, envelope, kinematics::TestCube{}, PoseBounds::around(envelope, kinematics.geometry()));
    if (m_tool)
        setToolPose(*m_tool);
}

bool CellScene::setBelt(const Eigen::Isometry3d &robotFromBelt, double width, double xMin, double xMax)
{
    m_belt.reset();
    if (!robotFromBelt.matrix().allFinite()) {
        setProblem(Input::Belt, tr("belt robotFromBelt: not a finite transform; belt not drawn"));
        return false;
    }
    if (!std::isfinite(width) || width <= 0.0) {
        setProblem(Input::Belt, tr("belt width: %1 m is not a positive length; belt not drawn").arg(number(width)));
        return false;
    }
    if (!std::isfinite(xMin) || !std::isfinite(xMax) || xMin >= xMax) {
        setProblem(Input::Belt, tr("belt x range: %1 … %2 m is not a finite stretch with xMin < xMax; belt not drawn")
                                    .arg(number(xMin), number(xMax)));
        return false;
    }
    const double h = 0.5 * width;
    SceneBelt belt;
    belt.corners = {robotFromBelt * Vec3(xMin, -h, 0.0), robotFromBelt * Vec3(xMax, -h, 0.0),
                    robotFromBelt * Vec3(xMax, h, 0.0), robotFromBelt * Vec3(xMin, h, 0.0)};
    belt.upstream = robotFromBelt * Vec3(xMin, 0.0, 0.0);
    belt.downstream = robotFromBelt * Vec3(xMax, 0.0, 0.0);
    belt.width = width;
    m_belt = belt;
    setProblem(Input::Belt, {});
    return true;
}

bool CellScene::setPickWindow(const cell::PickWindow &window)
{
    m_window.reset();
    const double length = window.direction.norm();
    if (!window.direction.allFinite() || length < 1e-9) {
        setProblem(Input::Window, tr("pick window direction: (%1, %2) is not a finite, non-zero vector; window not drawn")
                                      .arg(number(window.direction.x()), number(window.direction.y())));
        return false;
    }
    if (!std::isfinite(window.begin) || !std::isfinite(window.end) || window.begin >= window.end) {
        setProblem(Input::Window, tr("pick window begin/end: %1 … %2 m is not a finite stretch with begin < end; window not drawn")
                                      .arg(number(window.begin), number(window.end)));
        return false;
    }
    cell::PickWindow w = window;
    w.direction /= length;
    m_window = w;
    setProblem(Input::Window, {});
    return true;
}

std::size_t CellScene::setParts(std::vector<ScenePart> parts)
{
    const auto bad = std::find_if(parts.begin(), parts.end(), [](const ScenePart &p) { return !p.isFinite(); });
    if (bad == parts.end()) {
        setProblem(Input::Parts, {});
    } else {
        const auto count = std::count_if(parts.begin(), parts.end(), [](const ScenePart &p) { return !p.isFinite(); });
        setProblem(Input::Parts, tr("parts: %n not drawn (track #%1 at (%2, %3, %4) m, φ %5 rad is not finite)", "", int(count))
                                     .arg(bad->trackId)
                                     .arg(number(bad->position.x()), number(bad->position.y()), number(bad->z), number(bad->phi)));
        parts.erase(std::remove_if(parts.begin(), parts.end(), [](const ScenePart &p) { return !p.isFinite(); }), parts.end());
    }
    m_parts = std::move(parts);
    return m_parts.size();
}

void CellScene::setTrajectory(const std::shared_ptr<const motion::Trajectory> &trajectory)
{
    m_trajectory.clear();
    if (!trajectory)
        return;
    const double duration = trajectory->duration();
    const bool timed = std::isfinite(duration) && duration > 0.0;
    const int samples = timed ? std::clamp(static_cast<int>(std::ceil(duration / kSampleStep)) + 1, 2, kMaxSamples) : 1;
    m_trajectory.reserve(std::size_t(samples));
    for (int i = 0; i < samples; ++i) {
        const double t = samples > 1 ? duration * double(i) / double(samples - 1) : 0.0;
        const kinematics::Pose pose = trajectory->sample(t).pose;
        if (pose.isFinite())
            m_trajectory.push_back(pose.position());
    }
}

bool CellScene::setToolPose(const kinematics::Pose &pose)
{
    if (!pose.isFinite()) {
        m_tool.reset();
        setProblem(Input::Tool, tr("tool pose: (%1, %2, %3) m, φ %4 rad is not finite; tool not drawn")
                                    .arg(number(pose.x), number(pose.y), number(pose.z), number(pose.phi)));
        if (m_kin) {
            RobotPoseState refused;
            refused.pose = pose;
            m_robot.setPose(*m_kin, refused); // keeps the last mechanism, greyed
        }
        return false;
    }
    m_tool = pose;
    setProblem(Input::Tool, {});
    if (m_kin) {
        const kinematics::IkResult ik = m_kin->inverse(pose);
        RobotPoseState state;
        state.pose = pose;
        state.joints = ik.joints;
        state.ok = ik.ok();
        state.message = QString::fromStdString(ik.message());
        state.severity = ik.ok() ? Severity::Ok : Severity::Error;
        state.faultArm = ik.arm;
        m_robot.setPose(*m_kin, state);
    }
    return true;
}

std::optional<double> CellScene::discHeight() const
{
    if (m_belt)
        return m_belt->upstream.z();
    if (m_tool)
        return m_tool->z;
    return std::nullopt;
}

SceneExtent CellScene::extent() const
{
    SceneExtent e;
    if (m_kin) {
        e.xMin = e.yMin = -m_robot.halfWidth;
        e.xMax = e.yMax = m_robot.halfWidth;
        e.zMin = m_robot.zBottom;
        e.zMax = m_robot.zTop;
    }
    if (m_belt) {
        const SceneExtent robot = e;
        for (const Vec3 &c : m_belt->corners) {
            e.xMin = std::min(e.xMin, std::max(c.x() - kMargin, robot.xMin - kMaxBeltBeyondRobot));
            e.xMax = std::max(e.xMax, std::min(c.x() + kMargin, robot.xMax + kMaxBeltBeyondRobot));
            e.yMin = std::min(e.yMin, std::max(c.y() - kMargin, robot.yMin - kMaxBeltBeyondRobot));
            e.yMax = std::max(e.yMax, std::min(c.y() + kMargin, robot.yMax + kMaxBeltBeyondRobot));
            e.zMin = std::min(e.zMin, std::max(c.z() - kBeltThickness - kMargin, robot.zMin - kMaxBeltBeyondRobot));
            e.zMax = std::max(e.zMax, std::min(c.z() + kMargin, robot.zMax + kMaxBeltBeyondRobot));
        }
    }
    return e;
}

} // namespace deltapick::ui
