#include "ui/jog/jog_panel.h"

#include "core/cell/cell_controller.h"
#include "ui/jog/jog_axis_row.h"
#include "ui/jog/jog_command.h"
#include "ui/jog/limit_bar.h"
#include "ui/jog/manual_io_controls.h"

#include <QComboBox>
#include <QEvent>
#include <QGridLayout>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSlider>
#include <QVBoxLayout>

#include <algorithm>

namespace deltapick::ui {

using cell::CellState;

JogPanel::JogPanel(QWidget *parent)
    : QWidget(parent)
{
    setObjectName(QStringLiteral("jogPanel"));
    m_refresh.setInterval(kRefreshInterval);
    m_refresh.setTimerType(Qt::PreciseTimer);
    connect(&m_refresh, &QTimer::timeout, this, &JogPanel::sendJog);
    // Another application taking the focus stops a jog as surely as another window of ours does.
    connect(qGuiApp, &QGuiApplication::applicationStateChanged, this, [this](Qt::ApplicationState state) {
        if (state != Qt::ApplicationActive)
            stopJog();
    });
    buildLayout();
    rebuildSteps();
    updateLimits();
    updateControls();
}

JogPanel::~JogPanel() { stopJog(); }

void JogPanel::buildLayout()
{
    m_enterManual = new QPushButton(tr("Enter manual"), this);
    m_enterManual->setObjectName(QStringLiteral("enterManualButton"));
    m_enterManual->setToolTip(tr("Bring the drives and the IO board up for manual operation (cell stopped or paused)"));

    m_modeBox = new QComboBox(this);
    m_modeBox->setObjectName(QStringLiteral("jogModeBox"));
    m_modeBox->addItem(tr("Cartesian (x, y, z, φ)"), static_cast<int>(control::JogMode::Cartesian));
    m_modeBox->addItem(tr("Joint (q1 … q4)"), static_cast<int>(control::JogMode::Joint));
    m_modeBox->setToolTip(tr("Jog the tool along the base frame's axes, or each joint on its own"));

    m_stepBox = new QComboBox(this);
    m_stepBox->setObjectName(QStringLiteral("jogStepBox"));
    m_stepBox->setToolTip(tr("Continuous: move while a button is held. A step: one click moves by that much"));

    m_speed = new QSlider(Qt::Horizontal, this);
    m_speed->setObjectName(QStringLiteral("jogSpeedSlider"));
    m_speed->setRange(1, 100);
    m_speed->setValue(25);
    m_speed->setToolTip(tr("Speed override: 100 % is 100 mm/s along x, y, z, 0.5 rad/s for φ and for joints"));
    m_speedLabel = new QLabel(this);
    m_speedLabel->setObjectName(QStringLiteral("jogSpeedLabel"));
    m_speedLabel->setMinimumWidth(m_speedLabel->fontMetrics().horizontalAdvance(QStringLiteral("100 %  (100 mm/s, φ 0.500 rad/s)")));
    m_speedLabel->setToolTip(m_speed->toolTip());

    auto *top = new QHBoxLayout;
    top->addWidget(m_enterManual);
    top->addSpacing(12);
    auto *modeLabel = new QLabel(tr("Mode:"), this);
    modeLabel->setToolTip(m_modeBox->toolTip());
    top->addWidget(modeLabel);
    top->addWidget(m_modeBox);
    auto *stepLabel = new QLabel(tr("Step:"), this);
    stepLabel->setToolTip(m_stepBox->toolTip());
    top->addWidget(stepLabel);
    top->addWidget(m_stepBox);
    top->addStretch(1);

    auto *speedRow = new QHBoxLayout;
    auto *speedName = new QLabel(tr("Speed:"), this);
    speedName->setToolTip(m_speed->toolTip());
    speedRow->addWidget(speedName);
    speedRow->addWidget(m_speed, 1);
    speedRow->addWidget(m_speedLabel);

    auto *grid = new QGridLayout;
    grid->setColumnStretch(2, 1);
    for (int a = 0; a < 4; ++a) {
        auto *row = new JogAxisRow(a, grid, a, this);
        m_rows[static_cast<std::size_t>(a)] = row;
        connect(row, &JogAxisRow::pressed, this, &JogPanel::onPressed);
        connect(row, &JogAxisRow::released, this, &JogPanel::onReleased);
        connect(row, &JogAxisRow::clicked, this, &JogPanel::onClicked);
        row->button(-1)->installEventFilter(this);
        row->button(+1)->installEventFilter(this);
    }

    m_io = new ManualIoControls(this);
    m_io->setObjectName(QStringLiteral("manualIoControls"));

    m_reason = new QLabel(this);
    m_reason->setObjectName(QStringLiteral("jogReasonLabel"));
    m_reason->setWordWrap(true);
    m_reason->setToolTip(tr("Why the jog controls are enabled or not"));
    m_status = new QLabel(this);
    m_status->setObjectName(QStringLiteral("jogStatusLabel"));
    m_status->setWordWrap(true);
    m_status->setToolTip(tr("The cell's last answer to a manual command: limits reached, refusals, step results"));

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(top);
    layout->addLayout(speedRow);
    layout->addLayout(grid);
    layout->addWidget(m_io);
    layout->addWidget(m_reason);
    layout->addWidget(m_status);
    layout->addStretch(1);

    connect(m_modeBox, &QComboBox::currentIndexChanged, this, [this](int index) {
        setMode(static_cast<control::JogMode>(m_modeBox->itemData(index).toInt()));
    });
    connect(m_stepBox, &QComboBox::currentIndexChanged, this, [this] { stopJog(); });
    connect(m_speed, &QSlider::valueChanged, this, [this] { updateSpeedLabel(); });
    connect(m_enterManual, &QPushButton::clicked, this, [this] {
        if (cell::CellController *c = m_cell.data())
            c->enterManual();
    });
    connect(m_io, &ManualIoControls::valveRequested, this, [this](bool open) {
        if (cell::CellController *c = m_cell.data())
            c->setManualValve(open);
    });
    connect(m_io, &ManualIoControls::conveyorRequested, this, [this](double speed) {
        if (cell::CellController *c = m_cell.data())
            c->setManualConveyor(speed);
    });
    updateSpeedLabel();
}

void JogPanel::attach(cell::CellController *cell, const kinematics::DeltaKinematics &kin,
                      const control::JointLimiterConfig &softLimits, const kinematics::WorkspaceEnvelope &envelope)
{
    if (m_cell)
        detach();
    m_cell = cell;
    m_kin.emplace(kin);
    m_softLimits = softLimits;
    m_envelope = envelope;
    m_unavailable.clear();
    m_hasMeasurement = false;
    m_stepRunning = false;
    if (!cell) {
        detach();
        return;
    }
    m_stateReason = cell->stateReason();
    m_io->setMaximumConveyorSpeed(cell->config().fullScaleBeltSpeed);
    m_io->showValve(false);
    connect(cell, &cell::CellController::stateChanged, this, &JogPanel::onStateChanged);
    connect(cell, &cell::CellController::jogLimited, this, [this](const QString &m) { showStatus(m, Severity::Warning); });
    connect(cell, &cell::CellController::manualRefused, this, [this](const QString &m) { showStatus(m, Severity::Error); });
    connect(cell, &cell::CellController::manualMoveFinished, this, &JogPanel::onMoveFinished);
    connect(cell, &QObject::destroyed, this, [this] { detach(tr("the cell was closed")); });
    showStatus(QString(), Severity::Ok);
    updateLimits();
    updateControls();
}

void JogPanel::detach(const QString &why)
{
    stopJog();
    if (m_cell)
        disconnect(m_cell, nullptr, this, nullptr);
    m_cell = nullptr;
    m_kin.reset();
    m_hasMeasurement = false;
    m_stepRunning = false;
    m_unavailable = why;
    m_io->showValve(false);
    updateLimits();
    updateControls();
}

void JogPanel::setMode(control::JogMode mode)
{
    stopJog();
    m_mode = mode;
    {
        const QSignalBlocker block(m_modeBox);
        m_modeBox->setCurrentIndex(m_modeBox->findData(static_cast<int>(mode)));
    }
    for (JogAxisRow *row : m_rows)
        row->setMode(mode);
    rebuildSteps();
    updateSpeedLabel();
    updateLimits();
    updateControls();
}

double JogPanel::speedOverride() const { return m_speed->value() / 100.0; }

QPushButton *JogPanel::jogButton(int axis, int direction) const
{
    return axis >= 0 && axis < 4 ? m_rows[static_cast<std::size_t>(axis)]->button(direction) : nullptr;
}

LimitBar *JogPanel::limitBar(int axis) const
{
    return axis >= 0 && axis < 4 ? m_rows[static_cast<std::size_t>(axis)]->bar() : nullptr;
}

const AxisLimit &JogPanel::axisLimit(int axis) const
{
    static const AxisLimit none;
    return axis >= 0 && axis < 4 ? m_rows[static_cast<std::size_t>(axis)]->limit() : none;
}

QString JogPanel::reasonText() const { return m_reason->text(); }

QString JogPanel::statusText() const { return m_status->text(); }

void JogPanel::setMeasured(const kinematics::Pose &pose, const kinematics::JointVector &q)
{
    m_pose = pose;
    m_q = q;
    const bool had = m_hasMeasurement;
    m_hasMeasurement = pose.isFinite() && q.allFinite();
    updateLimits();
    if (had != m_hasMeasurement)
        updateControls();
}

void JogPanel::stopJog()
{
    if (!m_held)
        return;
    const control::JogMode mode = m_held->mode;
    m_held.reset();
    m_refresh.stop();
    if (cell::CellController *c = m_cell.data())
        c->jog(mode, Eigen::Vector4d::Zero());
}

void JogPanel::onPressed(int axis, int direction)
{
    const cell::CellController *c = m_cell.data();
    if (!c || c->state() != CellState::Manual || m_stepRunning)
        return;
    if (!jog::steps(m_mode).at(static_cast<std::size_t>(std::max(0, m_stepBox->currentIndex()))).continuous())
        return; // a step: the click does it
    m_held = Held{axis, direction, m_mode};
    sendJog();
    m_refresh.start();
}

void JogPanel::onReleased(int axis, int direction)
{
    if (m_held && m_held->axis == axis && m_held->direction == direction)
        stopJog();
}

void JogPanel::onClicked(int axis, int direction)
{
    const std::vector<JogStep> steps = jog::steps(m_mode);
    const int index = m_stepBox->currentIndex();
    if (index < 0 || index >= static_cast<int>(steps.size()) || steps[static_cast<std::size_t>(index)].continuous())
        return;
    cell::CellController *c = m_cell.data();
    if (!c || !m_kin || c->state() != CellState::Manual || m_stepRunning || !m_hasMeasurement)
        return;
    const StepTarget target = jog::stepTarget(m_mode, axis, direction, steps[static_cast<std::size_t>(index)], m_pose, m_q, *m_kin);
    if (!target.ok) {
        showStatus(target.error, Severity::Error);
        return;
    }
    m_stepRunning = true;
    updateControls();
    showStatus(tr("Step %1%2 (%3)").arg(direction < 0 ? QStringLiteral("\u2212") : QStringLiteral("+"),
                                        jog::axisName(m_mode, axis), m_stepBox->currentText()),
               Severity::Ok);
    c->moveToPose(target.pose, speedOverride()); // a refusal ends it through manualMoveFinished
}

void JogPanel::onMoveFinished(bool completed, const QString &message)
{
    if (!m_stepRunning)
        return;
    m_stepRunning = false;
    if (!completed)
        showStatus(message, Severity::Error);
    updateControls();
}

void JogPanel::onStateChanged(CellState state, const QString &reason)
{
    m_stateReason = reason;
    if (state != CellState::Manual) {
        stopJog();
        m_stepRunning = false;
        m_io->showValve(false); // leaving Manual closes the valve
    }
    updateControls();
}

void JogPanel::sendJog()
{
    cell::CellController *c = m_cell.data();
    if (!m_held || !c) {
        stopJog();
        return;
    }
    c->jog(m_held->mode, jog::velocity(m_held->mode, m_held->axis, m_held->direction, speedOverride()));
    ++m_jogCommands;
}

void JogPanel::rebuildSteps()
{
    const int previous = std::max(0, m_stepBox->currentIndex());
    const QSignalBlocker block(m_stepBox);
    m_stepBox->clear();
    m_stepBox->addItems(jog::stepLabels(m_mode));
    m_stepBox->setCurrentIndex(std::min(previous, m_stepBox->count() - 1));
}

void JogPanel::updateLimits()
{
    for (std::size_t a = 0; a < m_rows.size(); ++a) {
        if (!m_hasMeasurement || !m_kin) {
            m_rows[a]->clearLimit();
            continue;
        }
        const int axis = static_cast<int>(a);
        const AxisLimit limit = m_mode == control::JogMode::Joint
                                    ? m_limits.joint(m_q[axis], m_softLimits.positionMin[a], m_softLimits.positionMax[a])
                                    : m_limits.cartesian(m_pose, axis, m_envelope);
        // A held button towards a limit just reached is disabled here, which releases it: the jog stops.
        m_rows[a]->setLimit(limit, m_limits.settings().warningFraction);
    }
}

QString JogPanel::stateName(CellState state) const
{
    switch (state) {
    case CellState::Stopped: return tr("stopped");
    case CellState::Starting: return tr("starting");
    case CellState::Running: return tr("running");
    case CellState::Pausing: return tr("pausing");
    case CellState::Paused: return tr("paused");
    case CellState::Stopping: return tr("stopping");
    case CellState::Fault: return tr("in fault");
    case CellState::EStop: return tr("emergency-stopped");
    case CellState::Manual: return tr("in manual operation");
    }
    return QString();
}

void JogPanel::updateControls()
{
    const cell::CellController *c = m_cell.data();
    const bool hasCell = c != nullptr;
    const CellState state = c ? c->state() : CellState::Stopped;
    const bool manual = hasCell && state == CellState::Manual;
    const bool canJog = manual && !m_stepRunning && m_hasMeasurement;
    if (!manual)
        stopJog();

    m_enterManual->setEnabled(hasCell && (state == CellState::Stopped || state == CellState::Paused));
    m_modeBox->setEnabled(manual);
    m_stepBox->setEnabled(manual);
    m_speed->setEnabled(manual);
    for (JogAxisRow *row : m_rows)
        row->setJogEnabled(canJog);
    m_io->setControlsEnabled(manual);

    QString why;
    Severity severity = Severity::Warning;
    if (!hasCell) {
        why = m_unavailable.isEmpty() ? tr("No cell: jog and manual controls need an open cell")
                                      : tr("No cell (%1): jog and manual controls need an open cell").arg(m_unavailable);
        severity = Severity::Error;
    } else if (state == CellState::Starting) {
        why = tr("The cell is starting (%1); jog waits for manual operation").arg(m_stateReason);
    } else if (state == CellState::Stopped || state == CellState::Paused) {
        why = tr("Jog needs manual operation; the cell is %1: press Enter manual").arg(stateName(state));
    } else if (!manual) {
        why = tr("Jog needs manual operation; the cell is %1: stop or pause it, then press Enter manual").arg(stateName(state));
    } else if (m_stepRunning) {
        why = tr("A step move is running");
    } else if (!m_hasMeasurement) {
        why = tr("Waiting for the robot's measured position");
    } else {
        why = tr("Manual operation: hold a button to jog, or choose a step and click");
        severity = Severity::Ok;
    }
    m_reason->setText(why);
    m_reason->setStyleSheet(colors::statusStyleSheet(severity));
}

void JogPanel::showStatus(const QString &text, Severity severity)
{
    m_status->setText(text);
    m_status->setStyleSheet(text.isEmpty() ? QString() : colors::statusStyleSheet(severity));
}

void JogPanel::updateSpeedLabel()
{
    const JogSpeeds top;
    const double f = speedOverride();
    m_speedLabel->setText(m_mode == control::JogMode::Joint
                              ? tr("%1 %  (%2 rad/s)").arg(m_speed->value()).arg(f * top.joint, 0, 'f', 3)
                              : tr("%1 %  (%2 mm/s, φ %3 rad/s)")
                                    .arg(m_speed->value())
                                    .arg(f * top.linear * 1e3, 0, 'f', 0)
                                    .arg(f * top.rotation, 0, 'f', 3));
}

bool JogPanel::event(QEvent *event)
{
    if (event->type() == QEvent::WindowDeactivate || event->type() == QEvent::FocusOut)
        stopJog();
    return QWidget::event(event);
}

void JogPanel::changeEvent(QEvent *event)
{
    if (event->type() == QEvent::ActivationChange && !isActiveWindow())
        stopJog();
    QWidget::changeEvent(event);
}

void JogPanel::hideEvent(QHideEvent *event)
{
    stopJog();
    QWidget::hideEvent(event);
}

bool JogPanel::eventFilter(QObject *watched, QEvent *event)
{
    // A jog button that loses the focus (a dialog, another window, the keyboard) stops its jog.
    if (event->type() == QEvent::FocusOut || event->type() == QEvent::Hide)
        stopJog();
    return QWidget::eventFilter(watched, event);
}

} // namespace deltapick::ui
