#include "core/rig/bus/modbus_tcp_server.h"

#include "core/modbus/rtu_frame.h"

#include <algorithm>
#include <arpa/inet.h>
#include <cerrno>
#include <netinet/in.h>
#include <netinet/tcp.h>
#include <poll.h>
#include <stdexcept>
#include <string>
#include <sys/eventfd.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <system_error>
#include <unistd.h>
#include <vector>

namespace deltapick::rig {

namespace {

using Clock = std::chrono::steady_clock;

[[noreturn]] void throwErrno(const std::string &what)
{
    throw std::system_error(errno, std::generic_category(), what);
}

} // namespace

struct ModbusTcpServer::Connection
{
    int fd = -1;
    modbus::MbapStreamParser parser;
    modbus::Bytes outgoing;
    ~Connection()
    {
        if (fd >= 0)
            ::close(fd);
    }
};

ModbusTcpServer::ModbusTcpServer(ModbusTcpServerConfig config)
    : m_config(std::move(config))
    , m_random(m_config.seed)
{
    m_listenFd = ::socket(AF_INET, SOCK_STREAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
    if (m_listenFd < 0)
        throwErrno("socket");
    const int yes = 1;
    ::setsockopt(m_listenFd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(m_config.port);
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::bind(m_listenFd, reinterpret_cast<const sockaddr *>(&address), sizeof address) != 0
        || ::listen(m_listenFd, 8) != 0) {
        const int error = errno;
        ::close(m_listenFd);
        errno = error;
        throwErrno("bind/listen 127.0.0.1:" + std::to_string(m_config.port));
    }
    socklen_t length = sizeof address;
    ::getsockname(m_listenFd, reinterpret_cast<sockaddr *>(&address), &length);
    m_port = ntohs(address.sin_port);
    m_wakeFd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (m_wakeFd < 0) {
        ::close(m_listenFd);
        throwErrno("eventfd");
    }
}

ModbusTcpServer::~ModbusTcpServer()
{
    stop();
    m_connections.clear();
    ::close(m_listenFd);
    ::close(m_wakeFd);
}

void ModbusTcpServer::addDevice(std::shared_ptr<modbus::SlaveDevice> device)
{
    if (!device)
        throw std::invalid_argument("ModbusTcpServer::addDevice: no device");
    if (isRunning())
        throw std::logic_error("ModbusTcpServer::addDevice while running");
    const std::uint8_t unit = device->unitId();
    if (!m_devices.emplace(unit, std::move(device)).second)
        throw std::invalid_argument("ModbusTcpServer::addDevice: unit id " + std::to_string(unit) + " used twice");
}

void ModbusTcpServer::start()
{
    if (isRunning())
        return;
    m_stop = false;
    m_thread = std::thread([this] { threadMain(); });
}

void ModbusTcpServer::stop()
{
    if (!isRunning())
        return;
    m_stop = true;
    const std::uint64_t one = 1;
    (void)!::write(m_wakeFd, &one, sizeof one);
    m_thread.join();
    m_connections.clear();
}

void ModbusTcpServer::setFaults(const BusFaults &faults)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults = faults;
}

void ModbusTcpServer::setUnitSilent(std::uint8_t unit, bool silent)
{
    const std::lock_guard lock(m_mutex);
    if (silent)
        m_config.faults.silentUnits.insert(unit);
    else
        m_config.faults.silentUnits.erase(unit);
}

void ModbusTcpServer::setUnplugged(bool unplugged)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults.unplugged = unplugged;
}

ModbusTcpServer::Statistics ModbusTcpServer::statistics() const
{
    const std::lock_guard lock(m_mutex);
    return m_stats;
}

std::optional<SerialTransactionQueue::Reply> ModbusTcpServer::execute(std::uint64_t connectionId,
                                                                      std::uint16_t transaction,
                                                                      std::uint8_t unit, const modbus::Bytes &pdu)
{
    bool swallow = false;
    bool answerFailure = false;
    {
        const std::lock_guard lock(m_mutex);
        if (m_config.faults.unplugged) {
            swallow = true;
        } else if (m_config.faults.silentUnits.contains(unit)) {
            swallow = !m_config.gatewayExceptions;
            answerFailure = m_config.gatewayExceptions;
        }
        if (swallow)
            ++m_stats.swallowed;
    }
    if (swallow)
        return std::nullopt;

    std::optional<modbus::Bytes> replyPdu;
    if (unit == modbus::kBroadcastUnit) {
        for (auto &[id, device] : m_devices)
            (void)device->handleRequestPdu(pdu, true);
        return std::nullopt;
    }
    const auto it = m_devices.find(unit);
    if (answerFailure || it == m_devices.end()) {
        if (!m_config.gatewayExceptions || pdu.empty())
            return std::nullopt;
        replyPdu = modbus::encodeExceptionPdu(pdu[0], modbus::ExceptionCode::GatewayTargetFailedToRespond);
    } else {
        replyPdu = it->second->handleRequestPdu(pdu, false);
    }
    if (!replyPdu)
        return std::nullopt;

    SerialTransactionQueue::Reply reply;
    reply.wireBytes = replyPdu->size() + 3; // as the RTU frame on the gateway's serial side
    {
        const std::lock_guard lock(m_mutex);
        reply.latency = m_config.responseLatency;
        if (m_random.chance(m_config.faults.latencySpikeProbability))
            reply.latency += m_config.faults.latencySpike;
        // Same three draws per reply as the RTU server (TCP has no CRC to damage).
        (void)m_random.chance(m_config.faults.crcCorruptionProbability);
        (void)m_random.next();
    }
    modbus::Bytes frame = modbus::encodeMbapAdu(transaction, unit, *replyPdu);
    reply.deliver = [this, connectionId, frame = std::move(frame)] {
        const auto c = m_connections.find(connectionId);
        if (c == m_connections.end())
            return; // the client went away meanwhile
        c->second->outgoing.insert(c->second->outgoing.end(), frame.begin(), frame.end());
        const std::lock_guard lock(m_mutex);
        ++m_stats.replies;
    };
    return reply;
}

void ModbusTcpServer::threadMain()
{
    prctl(PR_SET_TIMERSLACK, 1000UL);
    SerialTransactionQueue queue;
    const SerialTransactionQueue::Timing timing{m_config.rs485.value_or(modbus::SerialLine{}),
                                                m_config.rs485.has_value()};
    std::vector<std::uint8_t> buffer(4096);

    while (!m_stop.load()) {
        const std::optional<Clock::time_point> deadline = queue.advance(Clock::now(), timing);

        // Flush what advance() delivered.
        for (auto it = m_connections.begin(); it != m_connections.end();) {
            Connection &c = *it->second;
            bool dead = false;
            while (!c.outgoing.empty()) {
                const ssize_t n = ::send(c.fd, c.outgoing.data(), c.outgoing.size(), MSG_NOSIGNAL);
                if (n > 0) {
                    c.outgoing.erase(c.outgoing.begin(), c.outgoing.begin() + n);
                } else {
                    dead = n < 0 && errno != EAGAIN && errno != EINTR;
                    break;
                }
            }
            it = dead ? m_connections.erase(it) : std::next(it);
        }

        std::vector<pollfd> fds;
        std::vector<std::uint64_t> ids;
        fds.push_back({m_wakeFd, POLLIN, 0});
        fds.push_back({m_listenFd, POLLIN, 0});
        for (const auto &[id, c] : m_connections) {
            fds.push_back({c->fd, static_cast<short>(POLLIN | (c->outgoing.empty() ? 0 : POLLOUT)), 0});
            ids.push_back(id);
        }
        timespec ts{};
        const timespec *timeout = nullptr;
        if (deadline) {
            const auto left = std::max<std::chrono::nanoseconds>(*deadline - Clock::now(), std::chrono::nanoseconds{0});
            ts.tv_sec = static_cast<time_t>(left.count() / 1'000'000'000);
            ts.tv_nsec = static_cast<long>(left.count() % 1'000'000'000);
            timeout = &ts;
        }
        if (::ppoll(fds.data(), fds.size(), timeout, nullptr) < 0 && errno != EINTR)
            break;

        if ((fds[0].revents & POLLIN) != 0) {
            std::uint64_t value = 0;
            while (::read(m_wakeFd, &value, sizeof value) > 0) {
            }
        }
        if ((fds[1].revents & POLLIN) != 0) {
            for (;;) {
                const int fd = ::accept4(m_listenFd, nullptr, nullptr, SOCK_NONBLOCK | SOCK_CLOEXEC);
                if (fd < 0)
                    break;
                if (m_connections.size() >= m_config.maxConnections) {
                    ::close(fd);
                    continue;
                }
                const int yes = 1;
                ::setsockopt(fd, IPPROTO_TCP, TCP_NODELAY, &yes, sizeof yes);
                auto c = std::make_unique<Connection>();
                c->fd = fd;
                m_connections.emplace(m_nextConnectionId++, std::move(c));
                const std::lock_guard lock(m_mutex);
                ++m_stats.connections;
            }
        }
        for (std::size_t i = 0; i < ids.size(); ++i) {
            const pollfd &p = fds[i + 2];
            const auto it = m_connections.find(ids[i]);
            if (it == m_connections.end() || p.revents == 0)
                continue;
            Connection &c = *it->second;
            bool closed = (p.revents & (POLLERR | POLLNVAL)) != 0;
            if ((p.revents & (POLLIN | POLLHUP)) != 0) {
                const ssize_t n = ::recv(c.fd, buffer.data(), buffer.size(), 0);
                if (n == 0 || (n < 0 && errno != EAGAIN && errno != EINTR))
                    closed = true;
                else if (n > 0)
                    c.parser.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)));
            }
            const Clock::time_point now = Clock::now();
            while (auto adu = c.parser.next()) {
                {
                    const std::lock_guard lock(m_mutex);
                    ++m_stats.requests;
                }
                SerialTransactionQueue::Job job;
                job.firstByte = now;
                job.lastByte = now;
                job.requestWireBytes = adu->pdu.size() + 3;
                const std::uint64_t id = ids[i];
                job.execute = [this, id, tid = adu->transactionId, unit = adu->unit, pdu = std::move(adu->pdu)] {
                    return execute(id, tid, unit, pdu);
                };
                queue.push(std::move(job));
            }
            if (c.parser.failed()) {
                closed = true;
                const std::lock_guard lock(m_mutex);
                ++m_stats.protocolErrors;
            }
            if (closed)
                m_connections.erase(it);
        }
    }
}

} // namespace deltapick::rig
