#include "ui/explorer/explorer_panel.h"

#include "ui/common/status_colors.h"
#include "ui/explorer/axis_control.h"
#include "ui/explorer/platform_text.h"
#include "ui/robot_model/robot_model.h"

#include <Eigen/SVD>

#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGridLayout>
#include <QGroupBox>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <cmath>
#include <limits>
#include <numbers>

namespace deltapick::ui {

using namespace kinematics;

namespace {

constexpr double kToDeg = 180.0 / std::numbers::pi;
constexpr double kToMm = 1000.0;

QLabel *caption(const QString &text, QWidget *parent)
{
    auto *label = new QLabel(text, parent);
    label->setWordWrap(true);
    QPalette p = label->palette();
    p.setColor(QPalette::WindowText, colors::annotation());
    label->setPalette(p);
    QFont f = label->font();
    f.setPointSizeF(f.pointSizeF() * 0.9);
    label->setFont(f);
    return label;
}

QLabel *valueLabel(const QString &objectName, QWidget *parent)
{
    auto *label = new QLabel(parent);
    label->setObjectName(objectName);
    label->setAlignment(Qt::AlignRight | Qt::AlignVCenter);
    label->setTextInteractionFlags(Qt::TextSelectableByMouse);
    QFont f = label->font();
    f.setFamily(QStringLiteral("monospace"));
    f.setStyleHint(QFont::Monospace);
    label->setFont(f);
    label->setMinimumWidth(label->fontMetrics().horizontalAdvance(QStringLiteral("-000.00°")) + 8);
    return label;
}

void setSeverityColour(QLabel *label, Severity s)
{
    label->setStyleSheet(s == Severity::Ok ? QString() : QStringLiteral("QLabel { color: %1; font-weight: bold; }")
                                                             .arg(colors::severity(s).name()));
}

} // namespace

ExplorerPanel::ExplorerPanel(RobotModel *model, QWidget *parent)
    : QWidget(parent)
    , m_model(model)
{
    setObjectName(QStringLiteral("explorerPanel"));
    buildUi();
    applyRanges();
    connect(m_model, &RobotModel::kinematicsChanged, this, &ExplorerPanel::applyRanges);
    connect(m_model, &RobotModel::targetChanged, this, &ExplorerPanel::refresh);
    // Start from the model's target, rounded to what the controls can show, so the readouts always
    // belong to the displayed pose.
    setTarget(m_model->target());
}

void ExplorerPanel::buildUi()
{
    auto *layout = new QVBoxLayout(this);
    layout->setContentsMargins(10, 10, 10, 10);
    layout->setSpacing(10);

    auto *platformBox = new QGroupBox(tr("Platform model"), this);
    auto *platformLayout = new QVBoxLayout(platformBox);
    m_platform = new QComboBox(platformBox);
    m_platform->setObjectName(QStringLiteral("platformCombo"));
    for (std::size_t i = 0; i < PlatformText::kOrder.size(); ++i) {
        const PlatformKind kind = PlatformText::kOrder[i];
        m_platform->addItem(PlatformText::name(kind), static_cast<int>(kind));
        m_platform->setItemData(static_cast<int>(i), PlatformText::toolTip(kind), Qt::ToolTipRole);
    }
    platformLayout->addWidget(m_platform);
    layout->addWidget(platformBox);
    connect(m_platform, &QComboBox::currentIndexChanged, this, &ExplorerPanel::onPlatformChosen);

    layout->addWidget(buildPoseGroup());
    layout->addWidget(buildJointGroup());
    layout->addWidget(buildJacobianGroup());

    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("statusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_status->setMinimumHeight(m_status->fontMetrics().height() * 3);
    m_status->setAlignment(Qt::AlignLeft | Qt::AlignVCenter);
    layout->addWidget(m_status);
    layout->addStretch(1);
}

QWidget *ExplorerPanel::buildPoseGroup()
{
    auto *box = new QGroupBox(tr("Target pose"), this);
    auto *grid = new QGridLayout(box);
    grid->setColumnStretch(1, 1);
    struct Row
    {
        const char *name;
        QString label;
        QString unit;
        double step;
    };
    const std::array<Row, 4> rows{{
        {"x", tr("x"), tr(" mm"), 1.0},
        {"y", tr("y"), tr(" mm"), 1.0},
        {"z", tr("z"), tr(" mm"), 1.0},
        {"phi", tr("φ"), tr("°"), 1.0},
    }};
    for (std::size_t i = 0; i < rows.size(); ++i) {
        auto *control = new AxisControl(QString::fromLatin1(rows[i].name), rows[i].unit, rows[i].step, box);
        m_axes[i] = control;
        const int row = static_cast<int>(i);
        auto *label = new QLabel(rows[i].label, box);
        label->setBuddy(control->spinBox());
        grid->addWidget(label, row, 0);
        grid->addWidget(control->slider(), row, 1);
        grid->addWidget(control->spinBox(), row, 2);
        connect(control, &AxisControl::valueChanged, this, &ExplorerPanel::applyControls);
    }
    m_axes[0]->spinBox()->setToolTip(tr("Tool centre point x in the base frame [mm]; x points towards arm 1"));
    m_axes[1]->spinBox()->setToolTip(tr("Tool centre point y in the base frame [mm]"));
    m_axes[2]->spinBox()->setToolTip(tr("Tool centre point z in the base frame [mm]; z is up, so working poses are negative"));
    m_axes[3]->spinBox()->setToolTip(tr("Tool rotation φ about z [deg], counter-clockwise seen from above"));

    m_home = new QPushButton(tr("Home pose"), box);
    m_home->setObjectName(QStringLiteral("homeButton"));
    m_home->setToolTip(tr("x = y = φ = 0, z in the middle of the reachable stretch of the z axis"));
    connect(m_home, &QPushButton::clicked, this, [this] { setTarget(m_model->kinematics()->homePose()); });
    grid->addWidget(caption(tr("Base frame: origin at the centre of the motor plane, z up."), box), 4, 0, 1, 2);
    grid->addWidget(m_home, 4, 2);
    return box;
}

QWidget *ExplorerPanel::buildJointGroup()
{
    auto *box = new QGroupBox(tr("Joint angles"), this);
    auto *grid = new QGridLayout(box);
    grid->setColumnStretch(2, 1);
    for (int i = 0; i < 4; ++i) {
        const auto ui = std::size_t(i);
        m_jointName[ui] = new QLabel(tr("θ%1").arg(i + 1), box);
        m_jointValue[ui] = valueLabel(QStringLiteral("theta%1Value").arg(i + 1), box);
        m_jointRange[ui] = caption(QString(), box);
        m_jointRange[ui]->setWordWrap(false);
        grid->addWidget(m_jointName[ui], i, 0);
        grid->addWidget(m_jointValue[ui], i, 1);
        grid->addWidget(m_jointRange[ui], i, 2);
    }
    grid->addWidget(caption(tr("0° = upper arm horizontal, pointing outwards; positive = elbow down."), box), 4, 0, 1, 3);
    return box;
}

QWidget *ExplorerPanel::buildJacobianGroup()
{
    auto *box = new QGroupBox(tr("Jacobian"), this);
    auto *form = new QFormLayout(box);
    m_serial = valueLabel(QStringLiteral("serialMeasureValue"), box);
    m_parallel = valueLabel(QStringLiteral("parallelMeasureValue"), box);
    m_gain = valueLabel(QStringLiteral("velocityGainValue"), box);
    m_serial->setToolTip(tr("Sine of the smallest upper-arm/forearm angle. 0 = serial singularity: an arm "
                            "stretched or folded, the edge of the workspace."));
    m_parallel->setToolTip(tr("|det| of the normalised constraint matrix A. 0 = parallel singularity: the "
                              "platform gains a free motion the motors cannot hold."));
    m_gain->setToolTip(tr("Largest joint rate per tool speed over all directions of motion, from J = B⁻¹A."));
    form->addRow(tr("Serial measure (0 = arm stretched/folded)"), m_serial);
    form->addRow(tr("Parallel measure (0 = platform free)"), m_parallel);
    form->addRow(tr("Velocity gain [rad/m]"), m_gain);
    return box;
}

Pose ExplorerPanel::controlPose() const
{
    return {m_axes[0]->value() / kToMm, m_axes[1]->value() / kToMm, m_axes[2]->value() / kToMm,
            m_axes[3]->value() / kToDeg};
}

bool ExplorerPanel::setTarget(const Pose &pose)
{
    if (!pose.isFinite())
        return false;
    m_axes[0]->setValue(pose.x * kToMm);
    m_axes[1]->setValue(pose.y * kToMm);
    m_axes[2]->setValue(pose.z * kToMm);
    m_axes[3]->setValue(pose.phi * kToDeg);
    applyControls();
    return true;
}

void ExplorerPanel::applyControls()
{
    m_model->setTarget(controlPose());
}

void ExplorerPanel::applyRanges()
{
    const PoseBounds &b = m_model->bounds();
    m_axes[0]->setRange(b.xMin * kToMm, b.xMax * kToMm);
    m_axes[1]->setRange(b.yMin * kToMm, b.yMax * kToMm);
    m_axes[2]->setRange(b.zMin * kToMm, b.zMax * kToMm);
    m_axes[3]->setRange(-b.phiMax * kToDeg, b.phiMax * kToDeg);

    const int index = m_platform->findData(static_cast<int>(m_model->platform()));
    {
        const QSignalBlocker block(m_platform);
        m_platform->setCurrentIndex(index);
    }
    m_platform->setToolTip(PlatformText::toolTip(m_model->platform()));

    const DeltaGeometry &g = m_model->kinematics()->geometry();
    const bool rotary = m_model->kinematics()->motorArms() == 3;
    for (std::size_t i = 0; i < 4; ++i) {
        const bool rotaryAxis = rotary && i == 3;
        m_jointName[i]->setText(rotaryAxis ? tr("θ4 (rotary)") : tr("θ%1").arg(i + 1));
        const double lo = rotaryAxis ? -g.rotaryJointLimit : g.jointMin[i];
        const double hi = rotaryAxis ? g.rotaryJointLimit : g.jointMax[i];
        m_jointRange[i]->setText(tr("limits %1° … %2°").arg(lo * kToDeg, 0, 'f', 1).arg(hi * kToDeg, 0, 'f', 1));
    }
}

void ExplorerPanel::onPlatformChosen(int index)
{
    if (index < 0)
        return;
    const auto kind = static_cast<PlatformKind>(m_platform->itemData(index).toInt());
    setCursor(Qt::WaitCursor);
    m_model->setPlatform(kind);
    unsetCursor();
    // The model kept the target (clamped to the new ranges); show exactly what is evaluated.
    setTarget(m_model->target());
}

void ExplorerPanel::refresh()
{
    // Someone else moved the target (e.g. a clamp on a platform change): follow it.
    const Pose t = m_model->target();
    const Pose shown = controlPose();
    if (std::abs(t.x - shown.x) > 5e-5 || std::abs(t.y - shown.y) > 5e-5 || std::abs(t.z - shown.z) > 5e-5
        || std::abs(t.phi - shown.phi) > 1e-3) {
        m_axes[0]->setValue(t.x * kToMm);
        m_axes[1]->setValue(t.y * kToMm);
        m_axes[2]->setValue(t.z * kToMm);
        m_axes[3]->setValue(t.phi * kToDeg);
    }

    const IkResult &ik = m_model->ik();
    const PoseAssessment &a = m_model->assessment();
    const DeltaGeometry &g = m_model->kinematics()->geometry();
    const bool rotary = m_model->kinematics()->motorArms() == 3;
    for (std::size_t i = 0; i < 4; ++i) {
        QLabel *value = m_jointValue[i];
        if (!ik.ok()) {
            m_jointShown[i] = std::numeric_limits<double>::quiet_NaN();
            value->setText(QStringLiteral("—"));
            setSeverityColour(value, a.arm == int(i) ? Severity::Error : Severity::Ok);
            continue;
        }
        const double q = ik.joints[Eigen::Index(i)];
        m_jointShown[i] = q * kToDeg;
        value->setText(QStringLiteral("%1°").arg(q * kToDeg, 0, 'f', 2));
        const bool rotaryAxis = rotary && i == 3;
        const double room = rotaryAxis ? g.rotaryJointLimit - std::abs(q) : std::min(q - g.jointMin[i], g.jointMax[i] - q);
        setSeverityColour(value, room < PoseAssessment::kJointWarning ? Severity::Warning : Severity::Ok);
    }

    const JacobianResult &j = m_model->jacobian();
    const WorkspaceSpec &spec = m_model->workspaceSpec();
    if (ik.ok()) {
        m_serial->setText(QString::number(j.serialMeasure, 'f', 3));
        m_parallel->setText(QString::number(j.parallelMeasure, 'g', 3));
        setSeverityColour(m_serial, j.serialMeasure < spec.minSerialMeasure ? Severity::Warning : Severity::Ok);
        setSeverityColour(m_parallel, j.parallelMeasure < spec.minParallelMeasure ? Severity::Warning : Severity::Ok);
        if (j.ok) {
            const Eigen::Matrix<double, 4, 3> translation = j.J.leftCols<3>();
            const Eigen::JacobiSVD<Eigen::Matrix<double, 4, 3>> svd(translation);
            m_gain->setText(QString::number(svd.singularValues()[0], 'f', 2));
        } else {
            m_gain->setText(QStringLiteral("∞"));
        }
    } else {
        for (QLabel *l : {m_serial, m_parallel, m_gain}) {
            l->setText(QStringLiteral("—"));
            setSeverityColour(l, Severity::Ok);
        }
    }

    m_status->setText(a.text);
    m_status->setStyleSheet(colors::statusStyleSheet(a.severity));
    m_status->setProperty("severity", static_cast<int>(a.severity));
}

double ExplorerPanel::displayedJoint(int i) const
{
    return m_jointShown[std::size_t(i)];
}

QString ExplorerPanel::statusText() const
{
    return m_status->text();
}

} // namespace deltapick::ui
