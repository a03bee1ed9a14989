#include "ui/explorer/axis_control.h"

#include <QDoubleSpinBox>
#include <QSignalBlocker>
#include <QSlider>

#include <cmath>

namespace deltapick::ui {

namespace {
constexpr int kDecimals = 1;
constexpr double kTicksPerUnit = 10.0; // slider resolution: 0.1 mm or 0.1°
} // namespace

AxisControl::AxisControl(const QString &axis, const QString &unit, double step, QWidget *parent)
    : QObject(parent)
    , m_slider(new QSlider(Qt::Horizontal, parent))
    , m_spin(new QDoubleSpinBox(parent))
{
    m_slider->setObjectName(axis + QStringLiteral("Slider"));
    m_spin->setObjectName(axis + QStringLiteral("SpinBox"));
    m_spin->setDecimals(kDecimals);
    m_spin->setSingleStep(step);
    m_spin->setSuffix(unit);
    m_spin->setAlignment(Qt::AlignRight);
    m_spin->setAccelerated(true);
    m_spin->setCorrectionMode(QAbstractSpinBox::CorrectToNearestValue);
    m_spin->setMinimumWidth(m_spin->fontMetrics().horizontalAdvance(QStringLiteral("-0000.0") + unit) + 36);
    m_slider->setSingleStep(static_cast<int>(std::lround(step * kTicksPerUnit)));
    m_slider->setPageStep(static_cast<int>(std::lround(step * kTicksPerUnit * 10.0)));
    m_slider->setMinimumWidth(120);

    connect(m_spin, &QDoubleSpinBox::valueChanged, this, &AxisControl::onSpinChanged);
    connect(m_slider, &QSlider::valueChanged, this, &AxisControl::onSliderMoved);
}

int AxisControl::ticks(double value) const
{
    return static_cast<int>(std::lround(value * kTicksPerUnit));
}

void AxisControl::setRange(double minimum, double maximum)
{
    const QSignalBlocker spinBlock(m_spin);
    const QSignalBlocker sliderBlock(m_slider);
    m_spin->setRange(minimum, maximum);
    m_slider->setRange(ticks(minimum), ticks(maximum));
    m_slider->setValue(ticks(m_spin->value()));
}

void AxisControl::setValue(double value)
{
    if (!std::isfinite(value))
        return;
    const QSignalBlocker spinBlock(m_spin);
    const QSignalBlocker sliderBlock(m_slider);
    m_spin->setValue(value);
    m_slider->setValue(ticks(m_spin->value()));
}

double AxisControl::value() const
{
    return m_spin->value();
}

void AxisControl::onSpinChanged(double value)
{
    if (!std::isfinite(value))
        return;
    {
        const QSignalBlocker sliderBlock(m_slider);
        m_slider->setValue(ticks(value));
    }
    emit valueChanged(value);
}

void AxisControl::onSliderMoved(int position)
{
    // The spin box rounds to its decimals and emits, which updates the model once.
    m_spin->setValue(double(position) / kTicksPerUnit);
}

} // namespace deltapick::ui
