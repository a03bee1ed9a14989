#pragma once
/// One drive bus: a QModbusClient (RTU on a serial port, or TCP through a gateway) and the drives
/// on it. It runs batches of transactions — e.g. "read the position of every drive" — and reports
/// when the whole batch has completed. Qt's RTU client keeps one transaction on the wire at a time, so
/// a batch on one bus is serial; several DriveBus objects run in parallel.
///
/// Lives in the control worker's thread (it needs that thread's event loop). Timeouts and retries are
/// set for cyclic traffic (DriveBusConfig: 30 ms, 0 retries by default), not Qt's 1 s × 3.
///
/// Late replies. Modbus RTU has no transaction id, so a reply that arrives after its timeout looks
/// like the answer to the next request to that drive (two one-register reads are indistinguishable),
/// and Qt's RTU client keeps such bytes and parses them as the next answer. Requests therefore go out
/// one at a time, and after a timeout the RTU client is replaced by a fresh one on the same port
/// before the next request: whatever the old one had buffered is gone with it. An answer later still
/// (after that wait) is caught by its shape where it can be (reply_match.h: a read's register count, a
/// write's echo), ends its transaction as a Protocol error and gets the same treatment
/// (tests/integration/test_drive_bus_late_replies.cpp).
///
/// Every transaction ends. Each one has a sequence number that every way of ending it (Qt's reply,
/// the CRC shortcut, the wait after a timeout) must present, so a notice that comes late cannot end
/// another one. And a guard timer watches Qt: it starts its response timer only once the request has
/// been written, so on a port whose writes stall (an adapter or driver that hangs) the request would
/// never end and the controller would wait for the batch forever. When Qt has not reported a
/// request after transactionGuardMs() and the port has not taken a byte of it 20 ms later (or after
/// twice that when it has: a thread held up on a loaded PC), the bus drops the batch and reports
/// connectionLost(), as for an unplugged port (tests/integration/test_drive_bus_stalls.cpp).

#include "core/drivebus/bus_config.h"
#include "core/drivebus/transaction.h"

#include <QObject>
#include <QPointer>

class QTimer;

class QModbusClient;
class QModbusReply;

namespace deltapick::drivebus {

class DriveBus : public QObject
{
    Q_OBJECT

public:
    explicit DriveBus(const DriveBusConfig &config, QObject *parent = nullptr);
    ~DriveBus() override;

    [[nodiscard]] const DriveBusConfig &config() const { return m_config; }
    /// Replaces the drives' channel data (zero offsets after referencing); the port settings stay.
    void setDrives(const QVector<DriveChannelConfig> &drives) { m_config.drives = drives; }

    /// Opens the port / starts connecting. Serial ports open at once; TCP reports through connected().
    /// Returns false with lastError() when the device cannot be opened.
    bool open();
    void close();
    /// File descriptor of the open serial port (RTU), or −1 (closed, TCP): for the crash-time frames.
    [[nodiscard]] int serialDescriptor() const;
    [[nodiscard]] bool isOpen() const;
    [[nodiscard]] QString lastError() const { return m_lastError; }

    /// Starts a batch; batchFinished(token, results) follows once every transaction has completed.
    /// Returns false (and does nothing) while another batch is in flight or the bus is closed.
    bool submit(const TransactionBatch &batch, quint64 token);
    [[nodiscard]] bool busy() const { return m_pending > 0; }
    /// How long Qt may take to report a request [ms]: its timeout for every try and a margin. Past it
    /// the port is taken for broken (connectionLost).
    [[nodiscard]] int transactionGuardMs() const;
    /// Transactions in the batch in flight (0 when idle).
    [[nodiscard]] int batchSize() const { return m_pending > 0 ? int(m_batch.size()) : 0; }

signals:
    void connected();
    void batchFinished(quint64 token, const deltapick::drivebus::TransactionResults &results);
    /// The port or socket went away (unplugged, closed by the system).
    void connectionLost(const QString &reason);
    /// The serial port's file descriptor is about to be closed / was opened (after a timeout the
    /// client is replaced; see above). Connect directly: the crash-time frames follow the descriptor.
    void descriptorClosing(int fd);
    void descriptorOpened(int fd);

private:
    /// Creates and connects the Modbus client; false with m_lastError on failure.
    bool createClient();
    /// Tears the client down (its outstanding replies are ignored from then on).
    void destroyClient();
    /// Sends request m_next of the batch.
    void sendNext(quint64 generation);
    void endCorrupted(int index, quint64 generation, quint64 transaction);
    void handleReply(QModbusReply *reply, int index, quint64 generation, quint64 transaction);
    /// Ends the transaction in flight if it is still `transaction`, then sends the next request.
    void complete(quint64 transaction, int index, TransactionResult result);
    void onGuardExpired();
    /// A fresh client with an empty input buffer; false (and connectionLost) when the port is gone.
    bool replaceClient();
    void finishOne(int index, TransactionResult result);

    DriveBusConfig m_config;
    QModbusClient *m_client = nullptr;
    QString m_lastError;
    TransactionResults m_results;
    int m_pending = 0;
    quint64 m_token = 0;
    bool m_wasConnected = false;
    quint64 m_generation = 0; ///< bumped when a client goes: replies of an older client are ignored
    TransactionBatch m_batch;  ///< the batch being sent, one request at a time
    int m_next = 0;            ///< index of the next request to send
    quint64 m_lastTransaction = 0; ///< sequence number of the last request sent
    quint64 m_inFlight = 0;        ///< sequence number of the transaction not yet ended (0: none)
    int m_inFlightIndex = -1;
    enum class GuardStage { First, Probing, Extended };
    GuardStage m_guardStage = GuardStage::First; ///< how far the guard of the transaction in flight has run
    qint64 m_probeBytes = 0;       ///< bytes queued at the port when the guard first ran out
    QTimer *m_guard = nullptr;
};

} // namespace deltapick::drivebus
