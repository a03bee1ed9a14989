#pragma once
/// ProgramHost over the cell's manual mode: moveToPose, setManualValve, setManualConveyor,
/// stopManualMotion. Connect moveFinished to ProgramRunner::onMoveFinished and lost to
/// ProgramRunner::abort.

#include "core/teach/program_host.h"

#include "core/cell/cell_types.h"

#include <QObject>
#include <QPointer>

namespace deltapick::cell {
class CellController;
}

namespace deltapick::teach {

class CellProgramHost : public QObject, public ProgramHost
{
    Q_OBJECT

public:
    /// The cell is not owned; it must live in this object's thread.
    explicit CellProgramHost(cell::CellController *cell, QObject *parent = nullptr);

    void moveTo(const kinematics::Pose &target, double speed) override;
    QString setVacuum(bool on) override;
    QString setConveyor(double speed) override;
    void stopMotion() override;

signals:
    /// The cell's manualMoveFinished, forwarded.
    void moveFinished(bool completed, const QString &message);
    /// The cell left manual operation (fault, e-stop, start): why.
    void lost(const QString &reason);

private:
    /// The cell if it is in manual operation, else nullptr and why `what` is refused.
    [[nodiscard]] cell::CellController *manualCell(const QString &what, QString *why) const;

    QPointer<cell::CellController> m_cell;
};

} // namespace deltapick::teach
