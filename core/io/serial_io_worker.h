#pragma once
/// The thread-side half of SerialIoBoard: owns the QSerialPort and runs the link.
///
/// Link states
///   Closed          not wanted, or after close()
///   WaitingForBoot  port open; waiting for the identity frame of the reset-on-open (bootTimeout)
///   Handshaking     HELLO (name and protocol checked), CONFIG WDT/STATUS/SAFE/ENC, CLEAR of the
///                   BOOT trip when this open reset the board, STATUS
///   Ready           commands from the application, heartbeat PING when quiet
///   Reconnecting    port closed after an error or unplug; reopened every reconnectInterval
/// An identity frame or a fresh BOOT trip while Handshaking/Ready is an unexpected board reset:
/// queued commands fail ("RESET") and the handshake runs again, without clearing the trip.
///
/// Lives in the driver's QThread; created by SerialIoBoard and moved there, and builds its port
/// and timers in initialize() (connected to QThread::started). Its slots are called through queued
/// invocations only. Status and counters are published through a mutex-guarded shared block.

#include "core/io/io_command_link.h"
#include "core/io/io_line_framer.h"
#include "core/io/io_types.h"
#include "core/io/serial_io_board_settings.h"

#include <QObject>
#include <QSerialPort>

#include <chrono>
#include <memory>
#include <mutex>
#include <optional>

class QTimer;

namespace deltapick::io {

/// State shared between the worker (writer) and SerialIoBoard (reader).
struct SerialIoShared
{
    mutable std::mutex mutex;
    IoStatus status;
    IoCounters counters;
    bool connected = false;
};

class SerialIoWorker : public QObject
{
    Q_OBJECT
public:
    SerialIoWorker(const SerialIoBoardSettings &settings, std::shared_ptr<SerialIoShared> shared);
    ~SerialIoWorker() override;

    enum class LinkState { Closed, WaitingForBoot, Handshaking, Ready, Reconnecting };

    /// Builds the port and timers in the worker thread.
    void initialize();
    void openLink();
    void closeLink();
    /// Closes everything; called last, before the thread quits.
    void shutdown();
    /// Queues a command body from the application (fails at once when not connected).
    void submitCommand(const QString &body, bool coalesce);
    /// Test/commissioning hook: stop transmitting entirely (the PC "goes silent").
    void setSuspended(bool suspended);

signals:
    void connected();
    void disconnected();
    void errorOccurred(const QString &message);
    void statusChanged(const deltapick::io::IoStatus &status);
    void tripChanged(bool tripped, deltapick::io::TripCause cause);
    void boardReset(deltapick::io::ResetCause cause);
    void commandFinished(const deltapick::io::IoCommandResult &result);

private:
    using Clock = std::chrono::steady_clock;

    void tryOpen();
    void closePort(const QString &reason);
    void linkLost(const QString &message);
    void scheduleReconnect();
    void reportError(const QString &message);
    void startHandshake(bool clearBootTrip);
    void service();
    void transmit(Clock::time_point now);
    void onReadyRead();
    void onPortError(QSerialPort::SerialPortError error);
    void handleLine(const std::string &line);
    void onIdentity(const IdentityFrame &identity);
    void onStatus(const StatusFrame &frame);
    void onUnexpectedReset(ResetCause cause);
    void onResult(const IoCommandLink::Result &result);
    void onHandshakeResult(const IoCommandLink::Result &result);
    bool acceptIdentity(const QString &board, int protocol, const QString &firmware, ResetCause cause);
    void noteFrameSeq(std::uint8_t seq);
    void setConnected(bool on);
    void publishStatus();
    void publishCounters();
    void submitInternal(const std::string &body, std::uint64_t *id = nullptr);

    SerialIoBoardSettings m_settings;
    std::shared_ptr<SerialIoShared> m_shared;
    QSerialPort *m_port = nullptr;
    QTimer *m_serviceTimer = nullptr;
    QTimer *m_reconnectTimer = nullptr;
    IoLineFramer m_framer;
    std::unique_ptr<IoCommandLink> m_link;
    LinkState m_state = LinkState::Closed;
    bool m_wanted = false;
    bool m_suspended = false;
    bool m_connected = false;
    bool m_everConnected = false;
    bool m_errorReported = false; ///< the current outage has been reported already
    Clock::time_point m_bootDeadline;
    Clock::time_point m_lastTransmit;
    std::uint64_t m_handshakeLastId = 0;
    std::optional<std::uint8_t> m_lastFrameSeq;
    IoStatus m_status;
    IoCounters m_counters;            ///< driver-side part; link stats are added on publish
    IoCommandLink::Stats m_linkStatsBase; ///< stats of previous links (the link is rebuilt per open)
    std::uint64_t m_framerOverlongSeen = 0;
    int m_consecutiveFailures = 0;
};

} // namespace deltapick::io
