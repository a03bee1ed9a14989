#pragma once
/// The IO board as the application sees it: conveyor speed set-point, vacuum valve, lamp, and the
/// board's inputs and safety state. One abstract role, two ways to reach it through the same
/// implementation (SerialIoBoard): a real Arduino Uno on /dev/ttyACM0, or the virtual rig's
/// SimulatedIoBoard (the real firmware in simavr) on its pseudo-terminal.
///
/// All functions are asynchronous and return at once; results arrive as signals on the thread
/// that owns the object. Commands given while not connected fail at once (commandFinished with
/// reason "DISCONNECTED"); nothing is replayed after a reconnect: after any (re)connect the board
/// is stopped, and the application decides what to command again.

#include "core/io/io_types.h"

#include <QObject>
#include <QString>

namespace deltapick::io {

class IoBoard : public QObject
{
    Q_OBJECT
public:
    using QObject::QObject;
    ~IoBoard() override;

    /// Opens the link and keeps it up (handshake, heartbeat, reconnect) until close().
    virtual void open() = 0;
    /// Closes the link; the board then trips on its link watchdog (conveyor stops).
    virtual void close() = 0;
    /// True between connected() and disconnected(): handshake done, commands accepted.
    [[nodiscard]] virtual bool isConnected() const = 0;

    /// Conveyor speed set-point as a fraction of the output's full scale, clamped to [0, 1]
    /// (0 → 0 V; 1 → 5 V behind the RC filter, 10 V behind the op-amp stage). Resolution 1/256.
    virtual void setConveyorSetpoint(double fraction) = 0;
    /// Vacuum valve relay: true = energised (suction on).
    virtual void setValve(bool on) = 0;
    /// Run lamp request; the board blinks it by itself while tripped.
    virtual void setLamp(bool on) = 0;
    /// Clears the board's trip latch (refused while the e-stop input is active).
    virtual void clearTrip() = 0;

    /// Latest status (thread-safe snapshot).
    [[nodiscard]] virtual IoStatus status() const = 0;
    /// Link counters (thread-safe snapshot).
    [[nodiscard]] virtual IoCounters counters() const = 0;

signals:
    void connected();
    void disconnected();
    /// Something went wrong on the link: open failure, unplug, no reply, unsupported firmware.
    /// Reported once per occurrence, not per retry.
    void errorOccurred(const QString &message);
    /// A status frame arrived.
    void statusChanged(const deltapick::io::IoStatus &status);
    /// The board's trip latch changed (tripped with its cause, or cleared).
    void tripChanged(bool tripped, deltapick::io::TripCause cause);
    /// The board restarted while connected (identity frame or a new BOOT trip): it is stopped and
    /// tripped again; the driver has re-run the handshake.
    void boardReset(deltapick::io::ResetCause cause);
    /// A command given through this interface finished.
    void commandFinished(const deltapick::io::IoCommandResult &result);
};

} // namespace deltapick::io
