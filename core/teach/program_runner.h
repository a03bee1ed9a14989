#pragma once
/// Plays a taught program through a ProgramHost, continuously (run) or one step at a time (step).
/// Moves end when the host reports them (onMoveFinished); waits run on a QTimer. A failed or refused
/// step ends the program with its reason; stop() stops the move at once and leaves the valve as is.
///
/// Lives in one thread with its host; the host is not owned and must outlive the runner.

#include "core/teach/program_host.h"
#include "core/teach/teach_types.h"

#include <QObject>
#include <QTimer>

namespace deltapick::teach {

class ProgramRunner : public QObject
{
    Q_OBJECT

public:
    explicit ProgramRunner(ProgramHost *host, QObject *parent = nullptr);

    /// Loads `program` of `document` (copied: later edits do not change the run) and runs it to the
    /// end. False with the reason (unknown program, invalid document, no steps, already active, the
    /// last stopped move not yet reported).
    bool run(const TeachDocument &document, const QString &program, QString *why);
    /// Loads like run() but waits at step 0 for step() or resume().
    bool load(const TeachDocument &document, const QString &program, QString *why);
    /// Paused: runs exactly the next step, then pauses again. Running: pauses after the current step.
    void step();
    /// Paused: continues to the end.
    void resume();

    /// A program is loaded (running, executing one step, or paused between steps).
    [[nodiscard]] bool isActive() const { return m_active; }
    /// Paused between steps (active, nothing under way).
    [[nodiscard]] bool isPaused() const { return m_active && !m_busy && !m_continuous; }
    /// A stopped move has not yet been reported by the host: run() and load() are refused.
    [[nodiscard]] bool isSettling() const { return m_settling; }
    /// The step under way or next to run (0-based); −1 when idle.
    [[nodiscard]] int currentStep() const { return m_active ? m_index : -1; }
    [[nodiscard]] QString programName() const { return m_program.name; }

public slots:
    /// Stops at once: the move is stopped (host->stopMotion), a wait is cancelled, the valve and the
    /// conveyor are left as they are; reports finished(false, …).
    void stop();
    /// Like stop() with the given reason (the host lost its cell).
    void abort(const QString &reason);
    /// The host's report of the move it was given.
    void onMoveFinished(bool ok, const QString &message);

signals:
    /// Step `index` (0-based) begins.
    void stepStarted(int index, const QString &description);
    /// Step mode: the program waits before step `nextIndex`.
    void paused(int nextIndex);
    /// The program ended: completed, or why not.
    void finished(bool completed, const QString &message);

private:
    bool prepare(const TeachDocument &document, const QString &program, QString *why);
    void advance();
    void startStep();
    void stepDone();
    void end(bool completed, const QString &message);

    ProgramHost *m_host;
    TeachProgram m_program;
    std::vector<kinematics::Pose> m_targets; ///< per step: the Move's pose
    QTimer m_wait;
    int m_index = 0;
    int m_stepBudget = 0;     ///< step mode: steps still to start before pausing
    bool m_active = false;
    bool m_continuous = false;
    bool m_busy = false;      ///< a move or a wait is under way
    bool m_moveOutstanding = false;
    bool m_settling = false;  ///< stopped move outstanding
    bool m_inAdvance = false;
};

} // namespace deltapick::teach
