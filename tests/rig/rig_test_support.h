#pragma once
/// Helpers shared by the virtual-drive tests: synchronous Modbus calls over Qt's clients (with the
/// time each took), and a wait that pumps the Qt event loop.

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QModbusClient>
#include <QModbusDataUnit>
#include <QModbusReply>
#include <QModbusRtuSerialClient>
#include <QSerialPort>
#include <QTimer>
#include <QVariant>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <thread>

namespace deltapick::rig::test {

struct ModbusResult
{
    QModbusDevice::Error error = QModbusDevice::UnknownError;
    QModbusPdu::ExceptionCode exception = QModbusPdu::ExtendedException;
    QList<quint16> values;
    QList<QModbusDevice::IntermediateError> intermediateErrors;
    double elapsedMs = 0.0; ///< from send…Request() to finished()

    [[nodiscard]] bool ok() const { return error == QModbusDevice::NoError; }
};

/// Waits for `reply` to finish, pumping the event loop, at most `limitMs`.
inline ModbusResult finish(QModbusReply *reply, const QElapsedTimer &clock, int limitMs = 3000)
{
    ModbusResult result;
    if (reply == nullptr)
        return result;
    if (!reply->isFinished()) {
        QEventLoop loop;
        QTimer guard;
        guard.setSingleShot(true);
        QObject::connect(reply, &QModbusReply::finished, &loop, &QEventLoop::quit);
        QObject::connect(&guard, &QTimer::timeout, &loop, &QEventLoop::quit);
        guard.start(limitMs);
        loop.exec();
    }
    result.elapsedMs = static_cast<double>(clock.nsecsElapsed()) / 1e6;
    if (!reply->isFinished()) {
        result.error = QModbusDevice::TimeoutError;
        reply->deleteLater();
        return result;
    }
    result.error = reply->error();
    result.exception = reply->rawResult().exceptionCode();
    result.values = reply->result().values();
    result.intermediateErrors = reply->intermediateErrors();
    reply->deleteLater();
    return result;
}

inline ModbusResult readHolding(QModbusClient &client, int unit, quint16 start, quint16 count)
{
    QElapsedTimer clock;
    clock.start();
    return finish(client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, start, count), unit),
                  clock);
}

inline ModbusResult writeHolding(QModbusClient &client, int unit, quint16 start, const QList<quint16> &values)
{
    QElapsedTimer clock;
    clock.start();
    return finish(client.sendWriteRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, start, values), unit),
                  clock);
}

/// A connected RTU client on `port` (8N1 unless `parity`), `timeoutMs`, `retries`.
inline std::unique_ptr<QModbusRtuSerialClient> makeRtuClient(const std::string &port, int baud, int timeoutMs = 100,
                                                             int retries = 0,
                                                             QSerialPort::Parity parity = QSerialPort::NoParity)
{
    auto client = std::make_unique<QModbusRtuSerialClient>();
    client->setConnectionParameter(QModbusDevice::SerialPortNameParameter, QString::fromStdString(port));
    client->setConnectionParameter(QModbusDevice::SerialBaudRateParameter, baud);
    client->setConnectionParameter(QModbusDevice::SerialDataBitsParameter, QSerialPort::Data8);
    client->setConnectionParameter(QModbusDevice::SerialParityParameter, parity);
    client->setConnectionParameter(QModbusDevice::SerialStopBitsParameter, QSerialPort::OneStop);
    client->setTimeout(timeoutMs);
    client->setNumberOfRetries(retries);
    if (!client->connectDevice())
        return nullptr;
    QElapsedTimer clock;
    clock.start();
    while (client->state() != QModbusDevice::ConnectedState && clock.elapsed() < 2000)
        QCoreApplication::processEvents(QEventLoop::AllEvents, 10);
    if (client->state() != QModbusDevice::ConnectedState)
        return nullptr;
    return client;
}

/// Pumps events until `condition` holds or `limitMs` passed; returns the condition.
inline bool waitUntil(const std::function<bool()> &condition, int limitMs)
{
    QElapsedTimer clock;
    clock.start();
    while (!condition()) {
        if (clock.elapsed() > limitMs)
            return false;
        QCoreApplication::processEvents(QEventLoop::AllEvents, 5);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    return true;
}

/// Splits a 32-bit value into the two registers Kinco expects (low word first).
inline QList<quint16> lowWordFirst(qint32 value)
{
    const auto u = static_cast<quint32>(value);
    return {static_cast<quint16>(u & 0xFFFFu), static_cast<quint16>(u >> 16)};
}

inline qint32 fromLowWordFirst(const QList<quint16> &words)
{
    return static_cast<qint32>((static_cast<quint32>(words.value(1)) << 16) | words.value(0));
}

} // namespace deltapick::rig::test
