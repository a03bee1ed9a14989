#include "core/drivebus/drive_bus.h"

#include "core/drivebus/reply_match.h"
#include "core/drivebus/serial_ports.h"

#include <QLoggingCategory>
#include <QModbusRtuSerialClient>
#include <QModbusTcpClient>
#include <QSerialPort>
#include <QTimer>
#include <QVariant>

#include <chrono>

Q_LOGGING_CATEGORY(lcDriveBus, "deltapick.drivebus")

namespace deltapick::drivebus {

const char *transactionErrorName(TransactionError error)
{
    switch (error) {
    case TransactionError::None: return "ok";
    case TransactionError::Timeout: return "no answer";
    case TransactionError::Exception: return "exception";
    case TransactionError::Protocol: return "protocol error";
    case TransactionError::Connection: return "connection lost";
    case TransactionError::Other: return "error";
    }
    return "error";
}

namespace {

std::int64_t nowNs()
{
    return std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

QSerialPort::Parity parityOf(char p)
{
    switch (p) {
    case 'E': return QSerialPort::EvenParity;
    case 'O': return QSerialPort::OddParity;
    default: return QSerialPort::NoParity;
    }
}

} // namespace

DriveBus::DriveBus(const DriveBusConfig &config, QObject *parent)
    : QObject(parent)
    , m_config(config)
    , m_guard(new QTimer(this))
{
    m_guard->setSingleShot(true);
    connect(m_guard, &QTimer::timeout, this, &DriveBus::onGuardExpired);
}

DriveBus::~DriveBus()
{
    close();
}

bool DriveBus::open()
{
    close();
    return createClient();
}

bool DriveBus::createClient()
{
    if (m_config.transport == BusTransport::RtuSerial) {
        auto *client = new QModbusRtuSerialClient(this);
        client->setConnectionParameter(QModbusDevice::SerialPortNameParameter, m_config.portName);
        client->setConnectionParameter(QModbusDevice::SerialBaudRateParameter, m_config.baud);
        client->setConnectionParameter(QModbusDevice::SerialParityParameter, parityOf(m_config.parity));
        client->setConnectionParameter(QModbusDevice::SerialDataBitsParameter, m_config.dataBits);
        client->setConnectionParameter(QModbusDevice::SerialStopBitsParameter, m_config.stopBits);
        m_client = client;
    } else {
        auto *client = new QModbusTcpClient(this);
        client->setConnectionParameter(QModbusDevice::NetworkAddressParameter, m_config.host);
        client->setConnectionParameter(QModbusDevice::NetworkPortParameter, m_config.tcpPort);
        m_client = client;
    }
    m_client->setTimeout(m_config.timeoutMs);
    m_client->setNumberOfRetries(m_config.retries);
    connect(m_client, &QModbusDevice::stateChanged, this, [this](QModbusDevice::State state) {
        if (state == QModbusDevice::ConnectedState) {
            m_wasConnected = true;
            emit connected();
        } else if (state == QModbusDevice::UnconnectedState && m_wasConnected) {
            m_wasConnected = false;
            emit connectionLost(m_client ? m_client->errorString() : QString());
        }
    });
    connect(m_client, &QModbusDevice::errorOccurred, this, [this](QModbusDevice::Error error) {
        if (error == QModbusDevice::ConnectionError && m_client) {
            qCWarning(lcDriveBus) << m_config.name << "connection error:" << m_client->errorString();
            // The serial port reports a pulled cable as a connection error; close so that the state
            // change tells the controller and a later open() can retry.
            if (m_client->state() == QModbusDevice::ConnectedState)
                m_client->disconnectDevice();
        }
    });
    QPointer<QModbusClient> client = m_client;
    if (!client->connectDevice() || !client || m_client != client) {
        if (!client || m_client != client) { // torn down from a signal handler while connecting
            m_lastError = QStringLiteral("%1: closed while connecting").arg(m_config.name);
            return false;
        }
        m_lastError = QStringLiteral("%1: cannot open %2: %3")
                          .arg(m_config.name,
                               m_config.transport == BusTransport::RtuSerial
                                   ? m_config.portName
                                   : QStringLiteral("%1:%2").arg(m_config.host).arg(m_config.tcpPort),
                               m_client->errorString());
        m_client->deleteLater();
        m_client = nullptr;
        return false;
    }
    m_lastError.clear();
    if (const int fd = serialDescriptor(); fd >= 0)
        emit descriptorOpened(fd);
    return true;
}

void DriveBus::close()
{
    if (!m_client)
        return;
    m_wasConnected = false;
    m_pending = 0;
    m_batch.clear();
    m_inFlight = 0;
    m_guard->stop();
    destroyClient();
}

void DriveBus::destroyClient()
{
    if (!m_client)
        return;
    if (const int fd = serialDescriptor(); fd >= 0)
        emit descriptorClosing(fd);
    m_wasConnected = false; // its going away is not a lost connection
    ++m_generation;
    QModbusClient *client = m_client;
    m_client = nullptr;
    client->disconnect(this);
    client->disconnectDevice();
    client->deleteLater();
    // Outstanding replies of the old client finish as errors through their own connections.
}

bool DriveBus::isOpen() const
{
    return m_client && m_client->state() == QModbusDevice::ConnectedState;
}

bool DriveBus::submit(const TransactionBatch &batch, quint64 token)
{
    if (m_pending > 0 || !isOpen())
        return false;
    m_token = token;
    m_results = TransactionResults(batch.size());
    m_pending = int(batch.size());
    if (batch.isEmpty()) {
        emit batchFinished(token, m_results);
        return true;
    }
    for (qsizetype i = 0; i < batch.size(); ++i) {
        TransactionResult &r = m_results[i];
        r.drive = batch[i].drive;
        r.kind = batch[i].kind;
        r.requestAddress = batch[i].unit.startAddress();
    }
    m_batch = batch;
    m_next = 0;
    sendNext(m_generation);
    return true;
}

void DriveBus::sendNext(quint64 generation)
{
    if (generation != m_generation || m_next >= m_batch.size())
        return;
    const int index = m_next++;
    const Transaction &t = m_batch[index];
    QModbusReply *reply = nullptr;
    if (isOpen()) {
        const int server = m_config.drives.value(t.drive).slaveId;
        reply = t.kind == Transaction::Kind::Read ? m_client->sendReadRequest(t.unit, server) : m_client->sendWriteRequest(t.unit, server);
    }
    if (!reply) {
        TransactionResult failed = m_results.value(index);
        failed.error = TransactionError::Connection;
        failed.message = m_client ? m_client->errorString() : QStringLiteral("port closed");
        failed.replyTimeNs = nowNs();
        finishOne(index, failed);
        sendNext(generation);
        return;
    }
    const quint64 transaction = ++m_lastTransaction;
    m_inFlight = transaction;
    m_inFlightIndex = index;
    m_guardStage = GuardStage::First;
    m_guard->start(transactionGuardMs());
    if (reply->isFinished()) { // broadcast
        handleReply(reply, index, generation, transaction);
        return;
    }
    connect(reply, &QModbusReply::finished, this, [this, reply, index, generation, transaction] { handleReply(reply, index, generation, transaction); });
    if (m_config.transport == BusTransport::RtuSerial) {
        // Qt discards an answer that fails its CRC and waits out the whole timeout for another one
        // that never comes: a cycle without commands to the drives in the middle of a move. The answer
        // has arrived, so no late reply can follow; end the transaction now (outside Qt's handler).
        connect(reply, &QModbusReply::intermediateErrorOccurred, this, [this, index, generation, transaction](QModbusDevice::IntermediateError e) {
            if (e == QModbusDevice::ResponseCrcError)
                QMetaObject::invokeMethod(this, [this, index, generation, transaction] { endCorrupted(index, generation, transaction); }, Qt::QueuedConnection);
        });
    }
}

void DriveBus::endCorrupted(int index, quint64 generation, quint64 transaction)
{
    if (generation != m_generation || transaction != m_inFlight || !m_client)
        return; // ended or replaced meanwhile
    m_guard->stop(); // Qt has seen the answer; what follows is this bus's own timer
    TransactionResult r = m_results.value(index);
    r.replyTimeNs = nowNs();
    r.crcErrors += 1;
    r.error = TransactionError::Protocol;
    r.message = QStringLiteral("the answer failed its CRC");
    // A fresh client (the old one still waits for its answer) and an empty input buffer, then the rest
    // of the batch after a guard of a few character times: the tail of a frame whose length byte was
    // damaged may still be on the wire.
    destroyClient();
    if (!replaceClient())
        return;
    QTimer::singleShot(2, this, [this, index, r, transaction] {
        if (transaction != m_inFlight || !m_client)
            return; // ended by the guard, or closed
        if (auto *port = m_client->findChild<QSerialPort *>())
            port->clear(QSerialPort::Input);
        complete(transaction, index, r);
    });
}

void DriveBus::handleReply(QModbusReply *reply, int index, quint64 generation, quint64 transaction)
{
    if (generation != m_generation || transaction != m_inFlight) {
        reply->deleteLater(); // a replaced client's, or a transaction already ended another way
        return;
    }
    m_guard->stop(); // Qt has reported; what follows is this bus's own timer
    TransactionResult r = m_results.value(index);
    r.replyTimeNs = nowNs();
    for (const auto e : reply->intermediateErrors()) {
        if (e == QModbusDevice::ResponseCrcError)
            ++r.crcErrors;
        else
            ++r.mismatches;
    }
    bool lateAnswer = false; // the answer to an earlier request, not to this one
    switch (reply->error()) {
    case QModbusDevice::NoError: {
        const QString mismatch = replyMismatch(m_batch.value(index), reply->result());
        if (mismatch.isEmpty()) {
            r.error = TransactionError::None;
            r.unit = reply->result();
            break;
        }
        lateAnswer = true;
        ++r.mismatches;
        r.error = TransactionError::Protocol;
        r.message = QStringLiteral("the answer does not fit the request (%1): a late answer to an earlier request").arg(mismatch);
        qCWarning(lcDriveBus).noquote() << m_config.name << "drive" << m_config.drives.value(m_batch.value(index).drive).slaveId << r.message;
        break;
    }
    case QModbusDevice::ProtocolError:
        r.error = TransactionError::Exception;
        r.exceptionCode = int(reply->rawResult().exceptionCode());
        r.message = QStringLiteral("Modbus exception 0x%1: %2").arg(r.exceptionCode, 2, 16, QLatin1Char('0')).arg(reply->errorString());
        break;
    case QModbusDevice::TimeoutError:
        r.error = TransactionError::Timeout;
        r.message = r.mismatches > 0 ? QStringLiteral("no matching answer (the drive may have sent a non-standard exception)")
                                     : QStringLiteral("no answer within %1 ms").arg(m_config.timeoutMs);
        break;
    case QModbusDevice::InvalidResponseError:
        r.error = TransactionError::Protocol;
        r.message = reply->errorString();
        break;
    case QModbusDevice::ConnectionError:
    case QModbusDevice::ReplyAbortedError:
        r.error = TransactionError::Connection;
        r.message = reply->errorString();
        break;
    default:
        r.error = TransactionError::Other;
        r.message = reply->errorString();
        break;
    }
    reply->deleteLater();
    const bool answeredCorrupted = r.crcErrors > 0 && r.mismatches == 0;
    if (r.error == TransactionError::Timeout && answeredCorrupted && m_config.transport == BusTransport::RtuSerial && m_client) {
        // The drive did answer, but its answer failed the CRC: no late reply is coming. Drop whatever
        // is left of the corrupted frame and go on; replacing the client here would cost another
        // timeout without a command to the drives, in the middle of a move.
        if (auto *port = m_client->findChild<QSerialPort *>())
            port->clear(QSerialPort::Input);
    } else if ((r.error == TransactionError::Timeout || lateAnswer) && m_config.transport == BusTransport::RtuSerial && m_client) {
        // A late reply may still come, and Qt would take it for the next answer. Drop the client at
        // once (it buffers what it reads), wait one more timeout for the reply to land, then open a
        // fresh client and flush the port's input before anything else is sent. After a late answer
        // the same: this request's own answer may be on its way, and it must not answer the next.
        destroyClient();
        QTimer::singleShot(m_config.timeoutMs, this, [this, index, r, transaction] {
            if (transaction == m_inFlight && replaceClient()) // else closed, or ended by the guard
                complete(transaction, index, r);
        });
        return;
    }
    complete(transaction, index, r);
}

void DriveBus::complete(quint64 transaction, int index, TransactionResult result)
{
    if (transaction != m_inFlight)
        return;
    m_inFlight = 0;
    m_inFlightIndex = -1;
    m_guard->stop();
    const bool more = m_pending > 1; // else finishOne() ends the batch (and a new one may start in it)
    finishOne(index, std::move(result));
    if (more)
        sendNext(m_generation);
}

void DriveBus::onGuardExpired()
{
    if (m_inFlight == 0)
        return;
    // A thread held up past the guard (a loaded PC) looks the same from here; the port tells them
    // apart. Request sent: Qt's timer runs, give it one more guard time. Bytes still queued: look
    // again shortly; if they have gone meanwhile the port sends (the thread was late), else it is hung.
    auto *port = m_client ? m_client->findChild<QSerialPort *>() : nullptr;
    if (port && m_guardStage == GuardStage::First) {
        if (port->bytesToWrite() == 0) {
            m_guardStage = GuardStage::Extended;
            m_guard->start(transactionGuardMs());
        } else {
            m_guardStage = GuardStage::Probing;
            m_probeBytes = port->bytesToWrite();
            m_guard->start(20);
        }
        return;
    }
    if (port && m_guardStage == GuardStage::Probing && port->bytesToWrite() < m_probeBytes) {
        m_guardStage = GuardStage::Extended;
        m_guard->start(transactionGuardMs());
        return;
    }
    // Qt has not reported the request at all. Its response timer starts only once the request is
    // written, so most likely the port does not send; either way the bus cannot be trusted with the
    // next request. That is a broken port, as an unplugged one is.
    const QString why = QStringLiteral("no result for a request within %1 ms: the port does not send (adapter or its driver hung) "
                                       "or the Modbus client lost the request")
                            .arg(transactionGuardMs());
    m_lastError = QStringLiteral("%1: %2").arg(m_config.name, why);
    qCWarning(lcDriveBus).noquote() << m_lastError;
    m_inFlight = 0;
    m_inFlightIndex = -1;
    m_pending = 0;
    m_batch.clear();
    destroyClient();
    emit connectionLost(why);
}

bool DriveBus::replaceClient()
{
    if (m_client)
        return true;
    if (!createClient()) {
        qCWarning(lcDriveBus).noquote() << m_lastError;
        m_pending = 0;
        m_batch.clear();
        m_inFlight = 0;
        m_guard->stop();
        emit connectionLost(m_lastError);
        return false;
    }
    if (auto *port = m_client->findChild<QSerialPort *>())
        port->clear(QSerialPort::Input);
    return true;
}

void DriveBus::finishOne(int index, TransactionResult result)
{
    if (index < 0 || index >= m_results.size() || m_pending <= 0)
        return;
    m_results[index] = std::move(result);
    if (--m_pending == 0)
        emit batchFinished(m_token, m_results);
}

int DriveBus::transactionGuardMs() const
{
    return m_config.timeoutMs * (m_config.retries + 2) + 100;
}

int DriveBus::serialDescriptor() const
{
    return m_client ? serialPortDescriptor(m_client) : -1;
}

} // namespace deltapick::drivebus
