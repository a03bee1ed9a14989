#pragma once
/// One simulated RS485 bus with Modbus RTU slaves behind a pseudo-terminal.
///
/// A Modbus RTU master (QModbusRtuSerialClient, mbpoll, libmodbus) opens devicePath() like a serial
/// port. Every request reaches every slave on the bus (multi-drop): the slave whose unit id matches
/// answers, the others stay silent; unit 0 is a broadcast write, executed by all, answered by none.
///
/// Wire timing is emulated (serial_transaction_queue.h): the request is executed t3.5 after its last
/// byte would have arrived at the configured baud and character size, and the reply is released when
/// its last byte would have left: arrival + request wire time + t3.5 + latency + reply wire time.
///
/// Threading: the server runs its own std::thread around ppoll() with nanosecond timeouts and a 1 µs
/// timer slack (≈ 0.1 ms release precision; no Qt event loop, so it does not depend on any GUI or
/// client thread). Control calls (addDevice, start, stop, hangUp, reopen) come from one owner thread;
/// fault setters and statistics() may be called from any thread. The destructor stops the thread and
/// closes the pseudo-terminal (and removes its symlink).

#include "core/modbus/rtu_frame_assembler.h"
#include "core/modbus/slave_device.h"
#include "core/modbus/wire_timing.h"
#include "core/platform/priority_inheritance_mutex.h"
#include "core/rig/bus/bus_faults.h"
#include "core/rig/bus/pseudo_terminal.h"
#include "core/rig/bus/serial_transaction_queue.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace deltapick::rig {

struct RtuBusConfig
{
    modbus::SerialLine line{19200, 10};               ///< baud and bits per character (10 = 8N1, 11 = 8E1/8N2)
    std::chrono::nanoseconds responseLatency{std::chrono::milliseconds(1)}; ///< slave processing time [U]
    bool emulateWireTiming = true;                    ///< false: answer as fast as possible (+ latency)
    std::string linkPath;                             ///< optional stable symlink to the pty
    std::uint64_t seed = 1;                           ///< fault random source
    BusFaults faults;
    /// SCHED_FIFO priority [1, 99] of the serving thread (platform/thread_scheduling.h); 0 = normal.
    int realTimePriority = 0;
};

class RtuBusServer
{
public:
    explicit RtuBusServer(RtuBusConfig config = {});
    ~RtuBusServer();
    RtuBusServer(const RtuBusServer &) = delete;
    RtuBusServer &operator=(const RtuBusServer &) = delete;

    /// Puts a slave on the bus (before start()); throws std::invalid_argument on a duplicate unit id.
    void addDevice(std::shared_ptr<modbus::SlaveDevice> device);
    void start();
    /// Stops serving; queued requests and unsent replies are dropped.
    void stop();
    [[nodiscard]] bool isRunning() const { return m_thread.joinable(); }
    /// Whether the serving thread got SCHED_FIFO, as the kernel reported it (false before start()).
    [[nodiscard]] bool realTime() const { return m_realTime.load(); }
    /// Times this PC held the serving thread off, ready to run, for more than kHoldOffThreshold
    /// (platform::ThreadCpuClock): a reply due meanwhile went late, as no real drive's would. Under
    /// SCHED_FIFO only threads of the same or a higher priority (the rig's others) or the kernel do that.
    [[nodiscard]] std::uint64_t holdOffs() const { return m_holdOffs.load(std::memory_order_acquire); }
    /// [s] the wait for a CPU of the latest hold-off.
    [[nodiscard]] double lastHoldOff() const { return double(m_lastHoldOffNs.load(std::memory_order_relaxed)) * 1e-9; }
    static constexpr std::chrono::nanoseconds kHoldOffThreshold{25'000'000};

    /// The pty slave, e.g. "/dev/pts/7"; the symlink if one was configured.
    [[nodiscard]] std::string devicePath() const { return m_pty.slavePath(); }
    [[nodiscard]] std::string clientPath() const { return m_pty.clientPath(); }
    [[nodiscard]] const modbus::SerialLine &line() const { return m_config.line; }

    // Fault injection, any thread.
    void setFaults(const BusFaults &faults);
    [[nodiscard]] BusFaults faults() const;
    void setUnitSilent(std::uint8_t unit, bool silent);
    void setCrcCorruptionProbability(double probability);
    void setLatencySpikes(double probability, std::chrono::nanoseconds extra);
    /// Pulls (true) or plugs back (false) the cable: requests are swallowed, the port stays open.
    void setUnplugged(bool unplugged);
    void setResponseLatency(std::chrono::nanoseconds latency);
    /// Closes the pseudo-terminal: the client's port fails, as when a USB adapter is pulled.
    void hangUp();
    /// A new pseudo-terminal (new devicePath(); the symlink follows) and serving again.
    void reopen();
    /// The adapter hangs (true): the client's writes stall without an error, nothing reaches the bus;
    /// false lets them through again. Not while another thread calls hangUp() / reopen().
    void setAdapterHung(bool hung);

    struct Statistics
    {
        std::uint64_t requests = 0;        ///< frames with a valid CRC
        std::uint64_t replies = 0;         ///< replies written
        std::uint64_t broadcasts = 0;
        std::uint64_t foreignUnits = 0;    ///< requests for unit ids nobody on this bus has
        std::uint64_t swallowed = 0;       ///< dropped by a silent unit or an unplugged bus
        std::uint64_t corruptedReplies = 0;
        std::uint64_t latencySpikes = 0;
        std::uint64_t crcErrors = 0;       ///< request candidates with a wrong CRC (resyncs)
        std::uint64_t discardedBytes = 0;  ///< bytes dropped while resynchronising
    };
    [[nodiscard]] Statistics statistics() const;

    /// One transaction as it went over the emulated line (steady_clock = CLOCK_MONOTONIC).
    struct TransactionTrace
    {
        std::uint8_t unit = 0;
        std::uint8_t function = 0;
        std::size_t requestBytes = 0;
        std::size_t replyBytes = 0;                          ///< 0 when nobody answered
        std::chrono::steady_clock::time_point requestArrived; ///< first request byte read from the pty
        std::chrono::steady_clock::time_point executed;       ///< the slave ran the request
        std::chrono::steady_clock::time_point replyWritten;   ///< the reply went into the pty
    };
    /// Called on the bus thread after each transaction (keep it short); empty to switch off. Set it
    /// while stopped.
    void setTraceCallback(std::function<void(const TransactionTrace &)> callback) { m_trace = std::move(callback); }

private:
    void threadMain();
    void onFrame(modbus::RtuFrameAssembler::Frame frame, SerialTransactionQueue &queue);
    std::optional<SerialTransactionQueue::Reply> execute(std::uint8_t unit, const modbus::Bytes &pdu,
                                                         TransactionTrace trace);
    bool writeReply(const modbus::Bytes &adu);

    RtuBusConfig m_config;
    PseudoTerminal m_pty;
    std::map<std::uint8_t, std::shared_ptr<modbus::SlaveDevice>> m_devices;

    /// Guards m_config.faults, m_config.responseLatency, m_stats, m_random; priority-inheriting, as the bus
    /// thread runs real-time and fault injection and statistics come from normal threads.
    mutable platform::PriorityInheritanceMutex m_mutex;
    Statistics m_stats;
    FaultRandom m_random;

    std::function<void(const TransactionTrace &)> m_trace;
    int m_wakeFd = -1;
    std::atomic<bool> m_stop{false};
    std::atomic<bool> m_realTime{false};
    std::atomic<std::uint64_t> m_holdOffs{0};
    std::atomic<std::int64_t> m_lastHoldOffNs{0};
    std::thread m_thread;
};

} // namespace deltapick::rig
