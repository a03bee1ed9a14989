#pragma once
/// The valve and conveyor controls of manual operation: a vacuum valve toggle and a conveyor speed
/// [mm/s] with Apply and Stop. The widget knows no cell: it emits what the operator asked for (in SI
/// units) and shows what it is told.

#include <QWidget>

class QDoubleSpinBox;
class QPushButton;

namespace deltapick::ui {

class ManualIoControls : public QWidget
{
    Q_OBJECT

public:
    explicit ManualIoControls(QWidget *parent = nullptr);

    /// The largest belt speed the operator may ask for [m/s] (the IO board's full scale).
    void setMaximumConveyorSpeed(double speed);
    /// Shows the valve as open or closed without emitting valveRequested().
    void showValve(bool open);
    /// Enables or disables every control.
    void setControlsEnabled(bool enabled);

    [[nodiscard]] QPushButton *valveButton() const { return m_valve; }
    [[nodiscard]] QDoubleSpinBox *conveyorSpeed() const { return m_speed; }
    [[nodiscard]] QPushButton *applyConveyorButton() const { return m_apply; }
    [[nodiscard]] QPushButton *stopConveyorButton() const { return m_stop; }

signals:
    /// The operator toggled the vacuum valve.
    void valveRequested(bool open);
    /// The operator asked for a belt speed [m/s] (0 = stop).
    void conveyorRequested(double speed);

private:
    QPushButton *m_valve = nullptr;
    QDoubleSpinBox *m_speed = nullptr;
    QPushButton *m_apply = nullptr;
    QPushButton *m_stop = nullptr;
};

} // namespace deltapick::ui
