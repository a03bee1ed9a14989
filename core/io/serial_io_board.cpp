#include "core/io/serial_io_board.h"

#include "core/io/io_logging.h"
#include "core/io/serial_io_worker.h"

#include <QDeadlineTimer>
#include <QThread>

#include <algorithm>
#include <cmath>

namespace deltapick::io {

namespace {
constexpr int kShutdownTimeoutMs = 3000;
} // namespace

SerialIoBoard::SerialIoBoard(const SerialIoBoardSettings &settings, QObject *parent)
    : IoBoard(parent)
    , m_settings(settings)
    , m_shared(std::make_shared<SerialIoShared>())
{
    qRegisterMetaType<IoStatus>();
    qRegisterMetaType<IoCounters>();
    qRegisterMetaType<IoCommandResult>();
    qRegisterMetaType<TripCause>();
    qRegisterMetaType<ResetCause>();

    m_thread = new QThread;
    m_thread->setObjectName(QStringLiteral("io-board"));
    m_worker = new SerialIoWorker(m_settings, m_shared);
    m_worker->moveToThread(m_thread);
    connect(m_thread, &QThread::started, m_worker, &SerialIoWorker::initialize);
    connect(m_thread, &QThread::finished, m_worker, &QObject::deleteLater);
    connect(m_worker, &SerialIoWorker::connected, this, &IoBoard::connected);
    connect(m_worker, &SerialIoWorker::disconnected, this, &IoBoard::disconnected);
    connect(m_worker, &SerialIoWorker::errorOccurred, this, &IoBoard::errorOccurred);
    connect(m_worker, &SerialIoWorker::statusChanged, this, &IoBoard::statusChanged);
    connect(m_worker, &SerialIoWorker::tripChanged, this, &IoBoard::tripChanged);
    connect(m_worker, &SerialIoWorker::boardReset, this, &IoBoard::boardReset);
    connect(m_worker, &SerialIoWorker::commandFinished, this, &IoBoard::commandFinished);
    m_thread->start();
}

SerialIoBoard::~SerialIoBoard()
{
    SerialIoWorker *worker = m_worker;
    QMetaObject::invokeMethod(worker, [worker] {
        worker->shutdown();
        worker->thread()->quit();
    });
    if (m_thread->wait(QDeadlineTimer(kShutdownTimeoutMs))) {
        delete m_thread;
        return;
    }
    // Never terminate() a thread that may hold the port: leave it (and its worker) behind instead.
    qCCritical(lcIoBoard) << "IO-board thread did not stop within" << kShutdownTimeoutMs << "ms; leaking it";
}

void SerialIoBoard::open()
{
    QMetaObject::invokeMethod(m_worker, &SerialIoWorker::openLink);
}

void SerialIoBoard::close()
{
    QMetaObject::invokeMethod(m_worker, &SerialIoWorker::closeLink);
}

bool SerialIoBoard::isConnected() const
{
    std::lock_guard lock(m_shared->mutex);
    return m_shared->connected;
}

void SerialIoBoard::submit(const QString &body, bool coalesce)
{
    SerialIoWorker *worker = m_worker;
    QMetaObject::invokeMethod(worker, [worker, body, coalesce] { worker->submitCommand(body, coalesce); });
}

void SerialIoBoard::setConveyorSetpoint(double fraction)
{
    const double clamped = std::isfinite(fraction) ? std::clamp(fraction, 0.0, 1.0) : 0.0;
    submit(QString::fromStdString(commands::speed(static_cast<int>(std::lround(clamped * 1000.0)))), true);
}

void SerialIoBoard::setValve(bool on)
{
    submit(QString::fromStdString(commands::valve(on)), true);
}

void SerialIoBoard::setLamp(bool on)
{
    submit(QString::fromStdString(commands::lamp(on)), true);
}

void SerialIoBoard::clearTrip()
{
    submit(QString::fromStdString(commands::clear()), false);
}

void SerialIoBoard::requestStatus()
{
    submit(QString::fromStdString(commands::status()), true);
}

void SerialIoBoard::testHardwareWatchdog()
{
    submit(QString::fromStdString(commands::testWatchdog()), false);
}

void SerialIoBoard::setLinkSilent(bool silent)
{
    SerialIoWorker *worker = m_worker;
    QMetaObject::invokeMethod(worker, [worker, silent] { worker->setSuspended(silent); });
}

IoStatus SerialIoBoard::status() const
{
    std::lock_guard lock(m_shared->mutex);
    return m_shared->status;
}

IoCounters SerialIoBoard::counters() const
{
    std::lock_guard lock(m_shared->mutex);
    return m_shared->counters;
}

} // namespace deltapick::io
