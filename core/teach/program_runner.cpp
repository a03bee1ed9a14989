#include "core/teach/program_runner.h"

#include <QLoggingCategory>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcTeach, "deltapick.teach")

namespace deltapick::teach {

ProgramRunner::ProgramRunner(ProgramHost *host, QObject *parent)
    : QObject(parent)
    , m_host(host)
{
    m_wait.setSingleShot(true);
    m_wait.setTimerType(Qt::PreciseTimer);
    connect(&m_wait, &QTimer::timeout, this, &ProgramRunner::stepDone);
}

bool ProgramRunner::prepare(const TeachDocument &document, const QString &program, QString *why)
{
    auto refuse = [why](const QString &reason) {
        if (why)
            *why = reason;
        return false;
    };
    if (!m_host)
        return refuse(QStringLiteral("no host to run programs on"));
    if (m_active)
        return refuse(QStringLiteral("program \"%1\" is still active").arg(m_program.name));
    if (m_settling)
        return refuse(QStringLiteral("the robot is still stopping the last move"));
    const TeachProgram *p = document.program(program);
    if (!p)
        return refuse(QStringLiteral("no program \"%1\"").arg(program));
    if (p->steps.empty())
        return refuse(QStringLiteral("program \"%1\" has no steps").arg(program));
    if (const QStringList errors = validateTeach(document); !errors.isEmpty())
        return refuse(QStringLiteral("program \"%1\" not run: %2").arg(program, errors.join(QStringLiteral("; "))));
    m_program = *p;
    m_targets.assign(m_program.steps.size(), kinematics::Pose{});
    for (std::size_t i = 0; i < m_program.steps.size(); ++i)
        if (m_program.steps[i].kind == ProgramStep::Move)
            m_targets[i] = document.point(m_program.steps[i].point)->pose;
    m_index = 0;
    m_stepBudget = 0;
    m_busy = false;
    m_active = true;
    return true;
}

bool ProgramRunner::run(const TeachDocument &document, const QString &program, QString *why)
{
    if (!prepare(document, program, why))
        return false;
    qCInfo(lcTeach).noquote() << QStringLiteral("running program \"%1\" (%2 steps)").arg(m_program.name).arg(m_program.steps.size());
    m_continuous = true;
    advance();
    return true;
}

bool ProgramRunner::load(const TeachDocument &document, const QString &program, QString *why)
{
    if (!prepare(document, program, why))
        return false;
    m_continuous = false;
    emit paused(0);
    return true;
}

void ProgramRunner::step()
{
    if (!m_active)
        return;
    if (m_continuous) { // running: pause after the step under way
        m_continuous = false;
        m_stepBudget = 0;
        return;
    }
    if (m_busy)
        return;
    m_stepBudget = 1;
    advance();
}

void ProgramRunner::resume()
{
    if (!m_active || m_continuous)
        return;
    m_continuous = true;
    if (!m_busy)
        advance();
}

void ProgramRunner::advance()
{
    m_inAdvance = true;
    while (m_active && !m_busy) {
        if (m_index >= int(m_program.steps.size())) {
            end(true, QStringLiteral("program \"%1\" completed: %2 steps").arg(m_program.name).arg(m_program.steps.size()));
            break;
        }
        if (!m_continuous) {
            if (m_stepBudget <= 0) {
                emit paused(m_index);
                break;
            }
            --m_stepBudget;
        }
        startStep();
    }
    m_inAdvance = false;
}

void ProgramRunner::startStep()
{
    const ProgramStep &s = m_program.steps[std::size_t(m_index)];
    const QString description = describeStep(s);
    emit stepStarted(m_index, description);
    auto refused = [this, &description](const QString &why) {
        end(false, QStringLiteral("step %1 (%2): %3").arg(m_index + 1).arg(description, why));
    };
    switch (s.kind) {
    case ProgramStep::Move:
        m_busy = true;
        m_moveOutstanding = true;
        m_host->moveTo(m_targets[std::size_t(m_index)], s.speed); // may report at once
        return;
    case ProgramStep::Vacuum:
        if (const QString why = m_host->setVacuum(s.on); !why.isEmpty())
            return refused(why);
        ++m_index;
        return;
    case ProgramStep::Conveyor:
        if (const QString why = m_host->setConveyor(s.conveyorSpeed); !why.isEmpty())
            return refused(why);
        ++m_index;
        return;
    case ProgramStep::Wait:
        m_busy = true;
        m_wait.start(int(std::lround(s.seconds * 1000.0)));
        return;
    }
}

void ProgramRunner::stepDone()
{
    if (!m_active)
        return;
    m_busy = false;
    ++m_index;
    if (!m_inAdvance)
        advance();
}

void ProgramRunner::onMoveFinished(bool ok, const QString &message)
{
    if (!m_moveOutstanding)
        return; // a move this runner did not command (the panel's go-to)
    m_moveOutstanding = false;
    if (m_settling) {
        m_settling = false;
        return;
    }
    if (!m_active)
        return;
    if (!ok) {
        const ProgramStep &s = m_program.steps[std::size_t(m_index)];
        m_busy = false;
        end(false, QStringLiteral("step %1 (%2): %3").arg(m_index + 1).arg(describeStep(s), message));
        return;
    }
    stepDone();
}

void ProgramRunner::stop()
{
    if (!m_active)
        return;
    abort(QStringLiteral("stopped by the operator at step %1 (%2)")
              .arg(std::min(m_index, int(m_program.steps.size()) - 1) + 1)
              .arg(describeStep(m_program.steps[std::size_t(std::min(m_index, int(m_program.steps.size()) - 1))])));
}

void ProgramRunner::abort(const QString &reason)
{
    if (!m_active)
        return;
    m_wait.stop();
    if (m_moveOutstanding) {
        m_settling = true;
        m_host->stopMotion();
    }
    m_busy = false;
    end(false, reason);
}

void ProgramRunner::end(bool completed, const QString &message)
{
    m_active = false;
    m_continuous = false;
    m_busy = false;
    m_wait.stop();
    if (completed)
        qCInfo(lcTeach).noquote() << message;
    else
        qCWarning(lcTeach).noquote() << message;
    emit finished(completed, message);
}

} // namespace deltapick::teach
