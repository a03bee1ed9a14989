#include "core/teach/cell_program_host.h"

#include "core/cell/cell_controller.h"

#include <cmath>

namespace deltapick::teach {

CellProgramHost::CellProgramHost(cell::CellController *cell, QObject *parent)
    : QObject(parent)
    , m_cell(cell)
{
    if (!cell)
        return;
    connect(cell, &cell::CellController::manualMoveFinished, this, &CellProgramHost::moveFinished);
    connect(cell, &cell::CellController::stateChanged, this, [this](cell::CellState state, const QString &reason) {
        if (state != cell::CellState::Manual)
            emit lost(QStringLiteral("the cell left manual operation: %1 (%2)").arg(QLatin1String(cell::cellStateName(state)), reason));
    });
}

cell::CellController *CellProgramHost::manualCell(const QString &what, QString *why) const
{
    cell::CellController *c = m_cell.data();
    if (!c) {
        *why = QStringLiteral("%1 refused: no cell").arg(what);
        return nullptr;
    }
    if (c->state() != cell::CellState::Manual) {
        *why = QStringLiteral("%1 refused: the cell is not in manual operation (now %2)")
                   .arg(what, QLatin1String(cell::cellStateName(c->state())));
        return nullptr;
    }
    return c;
}

void CellProgramHost::moveTo(const kinematics::Pose &target, double speed)
{
    cell::CellController *c = m_cell.data();
    if (!c) {
        emit moveFinished(false, QStringLiteral("move refused: no cell"));
        return;
    }
    c->moveToPose(target, speed); // refusals end with manualMoveFinished(false, why) as well
}

QString CellProgramHost::setVacuum(bool on)
{
    QString why;
    cell::CellController *c = manualCell(QStringLiteral("vacuum"), &why);
    if (!c)
        return why;
    c->setManualValve(on);
    return {};
}

QString CellProgramHost::setConveyor(double speed)
{
    QString why;
    cell::CellController *c = manualCell(QStringLiteral("conveyor"), &why);
    if (!c)
        return why;
    const double max = c->config().fullScaleBeltSpeed;
    if (!(std::isfinite(speed) && speed >= 0.0 && speed <= max))
        return QStringLiteral("conveyor refused: %1 m/s must lie in [0, %2]").arg(speed).arg(max);
    c->setManualConveyor(speed);
    return {};
}

void CellProgramHost::stopMotion()
{
    if (cell::CellController *c = m_cell.data())
        c->stopManualMotion();
}

} // namespace deltapick::teach
