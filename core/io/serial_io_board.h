#pragma once
/// IoBoard over a serial port: a real Arduino Uno running packaging/firmware/io-board, or the
/// virtual rig's SimulatedIoBoard through its pseudo-terminal (open it by path: QSerialPortInfo
/// does not list ptys). Same code path either way.
///
/// The port lives in a worker (SerialIoWorker) on this object's own QThread; every call here is
/// forwarded with a queued invocation and returns at once, and signals come back queued to the
/// thread that owns this object. Destruction is bounded: the worker closes the port and the thread
/// is joined (at most 3 s; never terminate()).

#include "core/io/io_board.h"
#include "core/io/serial_io_board_settings.h"

#include <memory>

class QThread;

namespace deltapick::io {

class SerialIoWorker;
struct SerialIoShared;

class SerialIoBoard final : public IoBoard
{
    Q_OBJECT
public:
    explicit SerialIoBoard(const SerialIoBoardSettings &settings, QObject *parent = nullptr);
    ~SerialIoBoard() override;

    void open() override;
    void close() override;
    [[nodiscard]] bool isConnected() const override;
    void setConveyorSetpoint(double fraction) override;
    void setValve(bool on) override;
    void setLamp(bool on) override;
    void clearTrip() override;
    [[nodiscard]] IoStatus status() const override;
    [[nodiscard]] IoCounters counters() const override;

    /// Asks for a status frame now (the board also sends them periodically and on change).
    void requestStatus();
    /// Commissioning check of the MCU watchdog: the board (only while tripped) stops feeding it and
    /// must come back with reset cause WDT within ~0.3 s; the driver re-handshakes.
    void testHardwareWatchdog();
    /// Test/commissioning hook: with `silent` the driver stops transmitting (heartbeat included),
    /// as a hung PC would; the board's link watchdog then trips it.
    void setLinkSilent(bool silent);

    [[nodiscard]] const SerialIoBoardSettings &settings() const { return m_settings; }

private:
    void submit(const QString &body, bool coalesce);

    SerialIoBoardSettings m_settings;
    std::shared_ptr<SerialIoShared> m_shared;
    QThread *m_thread = nullptr;
    SerialIoWorker *m_worker = nullptr;
};

} // namespace deltapick::io
