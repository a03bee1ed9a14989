#include "ui/jog/manual_io_controls.h"

#include <QDoubleSpinBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>

#include <cmath>

namespace deltapick::ui {

ManualIoControls::ManualIoControls(QWidget *parent)
    : QWidget(parent)
    , m_valve(new QPushButton(tr("Vacuum valve"), this))
    , m_speed(new QDoubleSpinBox(this))
    , m_apply(new QPushButton(tr("Apply"), this))
    , m_stop(new QPushButton(tr("Stop conveyor"), this))
{
    m_valve->setObjectName(QStringLiteral("valveButton"));
    m_valve->setCheckable(true);
    m_valve->setToolTip(tr("Open or close the suction cup's vacuum valve"));
    m_speed->setObjectName(QStringLiteral("conveyorSpeed"));
    m_speed->setSuffix(tr(" mm/s"));
    m_speed->setDecimals(0);
    m_speed->setSingleStep(10.0);
    m_speed->setRange(0.0, 300.0);
    m_speed->setValue(100.0);
    m_speed->setToolTip(tr("Conveyor belt speed to apply [mm/s]"));
    m_apply->setObjectName(QStringLiteral("applyConveyorButton"));
    m_apply->setToolTip(tr("Run the conveyor at the speed on the left"));
    m_stop->setObjectName(QStringLiteral("stopConveyorButton"));
    m_stop->setToolTip(tr("Stop the conveyor"));

    auto *layout = new QHBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    layout->addWidget(m_valve);
    layout->addSpacing(12);
    auto *label = new QLabel(tr("Conveyor:"), this);
    label->setToolTip(m_speed->toolTip());
    layout->addWidget(label);
    layout->addWidget(m_speed);
    layout->addWidget(m_apply);
    layout->addWidget(m_stop);
    layout->addStretch(1);

    connect(m_valve, &QPushButton::toggled, this, &ManualIoControls::valveRequested);
    connect(m_apply, &QPushButton::clicked, this, [this] { emit conveyorRequested(m_speed->value() / 1e3); });
    connect(m_stop, &QPushButton::clicked, this, [this] { emit conveyorRequested(0.0); });
}

void ManualIoControls::setMaximumConveyorSpeed(double speed)
{
    if (std::isfinite(speed) && speed > 0.0)
        m_speed->setMaximum(speed * 1e3);
}

void ManualIoControls::showValve(bool open)
{
    const QSignalBlocker block(m_valve);
    m_valve->setChecked(open);
}

void ManualIoControls::setControlsEnabled(bool enabled)
{
    m_valve->setEnabled(enabled);
    m_speed->setEnabled(enabled);
    m_apply->setEnabled(enabled);
    m_stop->setEnabled(enabled);
}

} // namespace deltapick::ui
