#include "core/headless/cell_assembly.h"

#include "core/files/atomic_file.h"

#include <QDateTime>

namespace deltapick::headless {
namespace {

/// Steady-clock seconds → Unix seconds, with the offset between the two clocks taken once.
double unixTime(double steady)
{
    static const double offset = double(QDateTime::currentMSecsSinceEpoch()) * 1e-3 - vision::steadyNow();
    return steady + offset;
}

} // namespace

CellAssembly::~CellAssembly() = default;

void CellAssembly::close()
{
    closeDevices();
    closeDatabase();
}

std::vector<vision::ColourClass> CellAssembly::colourClasses() const
{
    if (!m_detector)
        return {};
    const vision::ParamsSnapshot s = m_detector->snapshot();
    return s.params ? s.params->classes : std::vector<vision::ColourClass>{};
}

void CellAssembly::startFaultRecorder(const QString &directory)
{
    if (!m_motion || !m_cell)
        return;
    control::FaultRecorder::Options o;
    o.directory = directory.isEmpty() ? files::userDataDirectory() + QStringLiteral("/fault-recordings") : directory;
    m_faultRecorder = std::make_unique<control::FaultRecorder>(m_motion->telemetry(), o);
    // The state, not faultRaised(): that also carries refused commands ("enable needs connected ..."),
    // which are no faults and moved nothing.
    if (auto *controller = m_motion->controller())
        connect(controller, &control::MotionController::stateChanged, m_faultRecorder.get(),
                [recorder = m_faultRecorder.get()](control::MotionState state, const QString &reason) {
                    if (state == control::MotionState::Fault || state == control::MotionState::EStop)
                        recorder->onFault(reason);
                });
    auto *cell = m_cell.get();
    connect(m_faultRecorder.get(), &control::FaultRecorder::recorded, cell, [cell](const QString &path, const QString &reason) {
        emit cell->alarm(QStringLiteral("motion"), QStringLiteral("info"),
                         QStringLiteral("the joints' telemetry around \"%1\" is recorded in %2").arg(reason, path));
    });
    connect(m_faultRecorder.get(), &control::FaultRecorder::failed, cell, [cell](const QString &error) {
        emit cell->alarm(QStringLiteral("motion"), QStringLiteral("warning"), QStringLiteral("fault recording: %1").arg(error));
    });
}

void CellAssembly::raiseMotionStalls()
{
    if (!m_motion || !m_cell)
        return;
    if (auto *controller = m_motion->controller())
        connect(controller, &control::MotionController::machineStall, m_cell.get(), [cell = m_cell.get()](const QString &message) {
            emit cell->alarm(QStringLiteral("motion"), QStringLiteral("warning"), message);
        });
}

void CellAssembly::closeDevices()
{
    if (m_faultRecorder)
        m_faultRecorder->flush(); // a fault just before closing is recorded too
    m_faultRecorder.reset();
    m_cell.reset();
    if (m_vision)
        m_vision->stop();
    if (m_capture)
        m_capture->stop();
    m_vision.reset();
    m_capture.reset();
    if (m_io) {
        m_io->setValve(false);
        m_io->setConveyorSetpoint(0.0);
    }
    if (m_motion)
        m_motion->stop();
    m_motion.reset();
    m_io.reset();
}

void CellAssembly::closeDatabase()
{
    if (m_db && m_runId > 0)
        m_db->finishRun(m_runId, QStringLiteral("closed"));
    m_db.reset();
    m_runId = 0;
}

bool CellAssembly::openDatabase(const QString &path, const QString &label, const QJsonObject &settings, QString *error)
{
    if (path.isEmpty())
        return true;
    m_db = std::make_unique<production::ProductionDb>();
    QString dbError;
    if (!m_db->open(path, &dbError)) {
        if (error)
            *error = QStringLiteral("production database: %1").arg(dbError);
        m_db.reset();
        return false;
    }
    m_runId = m_db->startRun(label, settings);
    recordToDatabase();
    return true;
}

void CellAssembly::recordToDatabase()
{
    auto *db = m_db.get();
    const qint64 run = m_runId;
    connect(m_cell.get(), &cell::CellController::partDecided, this, [this, db, run](const cell::PartEvent &e) {
        production::PartRecord r;
        r.runId = run;
        r.trackId = e.trackId;
        r.partClass = e.className;
        r.seenAt = unixTime(e.firstSeen);
        r.decidedAt = unixTime(e.decidedAt);
        r.outcome = e.picked ? production::PartOutcome::Picked : production::PartOutcome::Missed;
        r.reason = e.reason;
        r.cycleTime = e.cycleTime;
        r.latency = e.latency;
        r.bin = e.bin;
        // A record the database refuses (a field out of range) is lost: say so, never silently. A
        // failing write (full disk) has already raised its alarm through the error handler.
        if (!db->recordPart(r) && db->healthy())
            QMetaObject::invokeMethod(this, [this, message = db->lastError()] {
                if (m_cell)
                    emit m_cell->alarm(QStringLiteral("database"), QStringLiteral("warning"), message);
            }, Qt::QueuedConnection);
    });
    connect(m_cell.get(), &cell::CellController::alarm, this, [db, run](const QString &source, const QString &severity, const QString &message) {
        db->recordAlarm(run, unixTime(vision::steadyNow()), severity, source, message);
    });
    auto last = std::make_shared<QString>(QLatin1String(cell::cellStateName(cell::CellState::Stopped)));
    connect(m_cell.get(), &cell::CellController::stateChanged, this, [db, run, last](cell::CellState s, const QString &reason) {
        const QString to = QLatin1String(cell::cellStateName(s));
        db->recordStateChange(run, unixTime(vision::steadyNow()), *last, to, reason);
        *last = to;
    });
    // A failing database (full disk) is an alarm for the operator, not a reason to stop picking; it
    // is raised from the event loop, not from inside the failed write.
    db->setErrorHandler([this](const QString &message) {
        QMetaObject::invokeMethod(this, [this, message] {
            if (m_cell)
                emit m_cell->alarm(QStringLiteral("database"), QStringLiteral("alarm"), QStringLiteral("production database: %1").arg(message));
        }, Qt::QueuedConnection);
    });
}

} // namespace deltapick::headless
