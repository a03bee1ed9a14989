#include "ui/jog/jog_axis_row.h"

#include "ui/jog/jog_command.h"
#include "ui/jog/limit_bar.h"

#include <QGridLayout>
#include <QLabel>
#include <QPushButton>

#include <numbers>

namespace deltapick::ui {

namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

QPushButton *jogButton(const QString &objectName, QWidget *parent)
{
    auto *b = new QPushButton(parent);
    b->setObjectName(objectName);
    b->setAutoRepeat(false); // the panel refreshes the jog itself while the button is held
    b->setMinimumWidth(b->fontMetrics().horizontalAdvance(QStringLiteral("+q4")) + 24);
    return b;
}

} // namespace

JogAxisRow::JogAxisRow(int axis, QGridLayout *grid, int row, QWidget *parent)
    : QObject(parent)
    , m_axis(axis)
    , m_name(new QLabel(parent))
    , m_minus(jogButton(QStringLiteral("jogMinus%1").arg(axis), parent))
    , m_plus(jogButton(QStringLiteral("jogPlus%1").arg(axis), parent))
    , m_bar(new LimitBar(parent))
    , m_readout(new QLabel(parent))
{
    m_bar->setObjectName(QStringLiteral("jogLimitBar%1").arg(axis));
    m_readout->setObjectName(QStringLiteral("jogReadout%1").arg(axis));
    m_readout->setMinimumWidth(m_readout->fontMetrics().horizontalAdvance(QStringLiteral("-0000.0 mm  (0000.0 / 0000.0)")));
    grid->addWidget(m_name, row, 0);
    grid->addWidget(m_minus, row, 1);
    grid->addWidget(m_bar, row, 2);
    grid->addWidget(m_plus, row, 3);
    grid->addWidget(m_readout, row, 4);
    connect(m_minus, &QPushButton::pressed, this, [this] { emit pressed(m_axis, -1); });
    connect(m_minus, &QPushButton::released, this, [this] { emit released(m_axis, -1); });
    connect(m_minus, &QPushButton::clicked, this, [this] { emit clicked(m_axis, -1); });
    connect(m_plus, &QPushButton::pressed, this, [this] { emit pressed(m_axis, +1); });
    connect(m_plus, &QPushButton::released, this, [this] { emit released(m_axis, +1); });
    connect(m_plus, &QPushButton::clicked, this, [this] { emit clicked(m_axis, +1); });
    setMode(control::JogMode::Cartesian);
}

QPushButton *JogAxisRow::button(int direction) const { return direction < 0 ? m_minus : m_plus; }

void JogAxisRow::setMode(control::JogMode mode)
{
    m_mode = mode;
    const QString name = jog::axisName(mode, m_axis);
    m_name->setText(name);
    m_minus->setText(QStringLiteral("\u2212") + name);
    m_plus->setText(QStringLiteral("+") + name);
    const bool joint = mode == control::JogMode::Joint;
    m_minus->setToolTip(joint ? tr("Hold to turn joint %1 negative; in step mode, one click is one step").arg(name)
                              : tr("Hold to move the tool in −%1; in step mode, one click is one step").arg(name));
    m_plus->setToolTip(joint ? tr("Hold to turn joint %1 positive; in step mode, one click is one step").arg(name)
                             : tr("Hold to move the tool in +%1; in step mode, one click is one step").arg(name));
    m_bar->setToolTip(joint ? tr("Joint %1 between its soft limits: amber near a limit, red at it").arg(name)
                            : tr("The tool along %1 between the workspace boundaries: amber near one, red at it").arg(name));
    m_readout->setToolTip(tr("Position, then the distance to the lower and to the upper limit"));
    m_name->setToolTip(m_bar->toolTip());
    clearLimit();
}

QString JogAxisRow::format(double value) const
{
    if (m_mode == control::JogMode::Cartesian && m_axis < 3)
        return tr("%1 mm").arg(value * 1e3, 0, 'f', 1);
    return tr("%1°").arg(value / kDegree, 0, 'f', 1);
}

void JogAxisRow::setLimit(const AxisLimit &limit, double warningFraction)
{
    m_limit = limit;
    if (!limit.valid) {
        m_bar->clear();
        m_readout->setText(tr("—"));
    } else {
        m_bar->setLimit(limit, warningFraction);
        m_readout->setText(limit.inside ? tr("%1  (%2 / %3)").arg(format(limit.position), format(limit.toLower()), format(limit.toUpper()))
                                        : tr("%1  outside the limits").arg(format(limit.position)));
    }
    applyEnabled();
}

void JogAxisRow::clearLimit() { setLimit(AxisLimit{}, 0.0); }

void JogAxisRow::setJogEnabled(bool enabled)
{
    m_jogEnabled = enabled;
    applyEnabled();
}

void JogAxisRow::applyEnabled()
{
    m_minus->setEnabled(m_jogEnabled && m_limit.valid && m_limit.minusAllowed);
    m_plus->setEnabled(m_jogEnabled && m_limit.valid && m_limit.plusAllowed);
}

} // namespace deltapick::ui
