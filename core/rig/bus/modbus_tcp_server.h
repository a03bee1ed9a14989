#pragma once
/// A Modbus TCP server on the loopback interface: the stand-in for an RS485-to-Ethernet gateway with
/// the same simulated drives behind it as the RTU buses.
///
/// Requests from all connections are executed one after the other (a gateway has one serial line).
/// By default there is no wire delay; with `rs485` set, each transaction takes as long as it would on
/// that RS485 line (request and reply timed as the RTU frames they become, + t3.5 + latency).
/// Unit 0 is a broadcast write (no reply). Unknown or silent units get no reply, or exception 0x0B
/// "gateway target device failed to respond" with `gatewayExceptions`. TCP has no CRC, so CRC
/// corruption does not apply; silent units, latency spikes and unplug do (unplug: requests are
/// swallowed, connections stay open).
///
/// Threading: own std::thread around poll() on plain sockets; same contract as RtuBusServer.

#include "core/modbus/mbap_frame.h"
#include "core/modbus/slave_device.h"
#include "core/modbus/wire_timing.h"
#include "core/rig/bus/bus_faults.h"
#include "core/rig/bus/serial_transaction_queue.h"

#include <atomic>
#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

namespace deltapick::rig {

struct ModbusTcpServerConfig
{
    std::uint16_t port = 0;                      ///< 0: the OS chooses (see port())
    std::optional<modbus::SerialLine> rs485;     ///< emulate the gateway's serial line, or none
    std::chrono::nanoseconds responseLatency{0}; ///< per transaction (the drive's, behind a gateway)
    bool gatewayExceptions = false;              ///< answer 0x0B for units that do not answer
    std::size_t maxConnections = 8;
    std::uint64_t seed = 1;
    BusFaults faults;
};

class ModbusTcpServer
{
public:
    /// Binds 127.0.0.1:port and listens; throws std::system_error.
    explicit ModbusTcpServer(ModbusTcpServerConfig config = {});
    ~ModbusTcpServer();
    ModbusTcpServer(const ModbusTcpServer &) = delete;
    ModbusTcpServer &operator=(const ModbusTcpServer &) = delete;

    void addDevice(std::shared_ptr<modbus::SlaveDevice> device);
    void start();
    void stop();
    [[nodiscard]] bool isRunning() const { return m_thread.joinable(); }
    /// The bound port on 127.0.0.1.
    [[nodiscard]] std::uint16_t port() const { return m_port; }

    void setFaults(const BusFaults &faults);
    void setUnitSilent(std::uint8_t unit, bool silent);
    void setUnplugged(bool unplugged);

    struct Statistics
    {
        std::uint64_t connections = 0;
        std::uint64_t requests = 0;
        std::uint64_t replies = 0;
        std::uint64_t swallowed = 0;
        std::uint64_t protocolErrors = 0; ///< connections closed for a bad MBAP header
    };
    [[nodiscard]] Statistics statistics() const;

private:
    struct Connection;
    void threadMain();
    std::optional<SerialTransactionQueue::Reply> execute(std::uint64_t connectionId, std::uint16_t transaction,
                                                         std::uint8_t unit, const modbus::Bytes &pdu);

    ModbusTcpServerConfig m_config;
    std::map<std::uint8_t, std::shared_ptr<modbus::SlaveDevice>> m_devices;
    int m_listenFd = -1;
    int m_wakeFd = -1;
    std::uint16_t m_port = 0;

    mutable std::mutex m_mutex; ///< guards m_config.faults, m_stats, m_random
    Statistics m_stats;
    FaultRandom m_random;

    std::map<std::uint64_t, std::unique_ptr<Connection>> m_connections; ///< bus thread only
    std::uint64_t m_nextConnectionId = 1;
    std::atomic<bool> m_stop{false};
    std::thread m_thread;
};

} // namespace deltapick::rig
