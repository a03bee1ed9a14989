#include "ui/robot_model/robot_model.h"

#include <QElapsedTimer>
#include <QLoggingCategory>

namespace deltapick::ui {

namespace {
Q_LOGGING_CATEGORY(lcModel, "deltapick.ui.model", QtInfoMsg)
} // namespace

using namespace kinematics;

RobotModel::RobotModel(const DeltaGeometry &configured, QObject *parent)
    : QObject(parent)
    , m_configured(configured)
{
    if (const auto problem = validate(m_configured)) {
        qCWarning(lcModel).noquote() << "geometry refused, using the defaults:"
                                     << QString::fromStdString(problem->message());
        m_configured = DeltaGeometry::defaultFor(configured.platform);
    }
    m_current = buildSolver(m_configured.platform);
    m_cache[m_configured.platform] = m_current;
    m_target = m_current.kin->homePose();
    evaluate();
}

RobotModel::Solver RobotModel::buildSolver(PlatformKind kind) const
{
    QElapsedTimer timer;
    timer.start();
    DeltaGeometry g = m_configured;
    if (kind != m_configured.platform) {
        g.platform = kind;
        g.armAzimuth = DeltaGeometry::defaultFor(kind).armAzimuth;
    }
    Solver s;
    s.kin = std::make_shared<const DeltaKinematics>(g);
    s.envelope = WorkspaceEnvelope::compute(*s.kin, m_spec);
    s.cube = largestTestCube(s.envelope);
    if (s.envelope.empty()) {
        // No pose passes every usability check (the paper's rigid plate: φ is never controllable).
        // The explorer's ranges then come from where the arms merely reach.
        WorkspaceSpec reach = m_spec;
        reach.phiSamples = {0.0};
        reach.minSerialMeasure = 0.0;
        reach.minParallelMeasure = 0.0;
        s.bounds = PoseBounds::around(WorkspaceEnvelope::compute(*s.kin, reach), g);
    } else {
        s.bounds = PoseBounds::around(s.envelope, g);
    }
    qCDebug(lcModel) << "solver for" << platformKindName(kind) << "built in" << timer.elapsed() << "ms;"
                     << "envelope" << (s.envelope.empty() ? "empty" : "ok") << "cube" << s.cube.side << "m";
    return s;
}

void RobotModel::setPlatform(PlatformKind kind)
{
    if (kind == platform())
        return;
    auto it = m_cache.find(kind);
    if (it == m_cache.end())
        it = m_cache.emplace(kind, buildSolver(kind)).first;
    m_current = it->second;
    m_target = m_current.bounds.clamp(m_target);
    emit kinematicsChanged();
    evaluate();
}

bool RobotModel::setTarget(const Pose &pose)
{
    if (!pose.isFinite()) {
        qCDebug(lcModel) << "non-finite target refused";
        return false;
    }
    m_target = pose;
    evaluate();
    return true;
}

void RobotModel::goHome()
{
    setTarget(m_current.kin->homePose());
}

void RobotModel::evaluate()
{
    const DeltaKinematics &kin = *m_current.kin;
    m_ik = kin.inverseChecked(m_target);
    m_jacobian = m_ik.ok() ? kin.jacobian(m_target, m_ik.joints) : JacobianResult{};
    m_assessment = PoseAssessment::assess(kin, m_current.envelope, m_spec, m_target, m_ik, m_jacobian);
    emit targetChanged();
}

} // namespace deltapick::ui
