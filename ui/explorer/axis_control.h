#pragma once
/// One axis of the explorer: a slider and a spin box that always show the same value, in display
/// units (mm or degrees). Emits valueChanged() once per user change, never for setValue().

#include <QObject>

class QDoubleSpinBox;
class QSlider;
class QWidget;

namespace deltapick::ui {

class AxisControl : public QObject
{
    Q_OBJECT

public:
    /// `axis` names the widgets ("x" gives objectNames "xSlider" and "xSpinBox"); `unit` is the
    /// spin box suffix (e.g. " mm"); `step` is the spin box step in display units. Both widgets are
    /// created as children of `parent`, which owns them and this control.
    AxisControl(const QString &axis, const QString &unit, double step, QWidget *parent);

    [[nodiscard]] QSlider *slider() const { return m_slider; }
    [[nodiscard]] QDoubleSpinBox *spinBox() const { return m_spin; }

    /// Sets the range [display units]; the value is clamped into it without emitting valueChanged().
    void setRange(double minimum, double maximum);
    /// Shows a value [display units] without emitting valueChanged(). Non-finite values are ignored.
    void setValue(double value);
    [[nodiscard]] double value() const;

signals:
    void valueChanged(double value);

private:
    void onSpinChanged(double value);
    void onSliderMoved(int ticks);
    [[nodiscard]] int ticks(double value) const;

    QSlider *m_slider = nullptr;
    QDoubleSpinBox *m_spin = nullptr;
};

} // namespace deltapick::ui
