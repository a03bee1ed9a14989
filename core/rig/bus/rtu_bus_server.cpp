#include "core/rig/bus/rtu_bus_server.h"

#include "core/modbus/rtu_frame.h"
#include "core/platform/thread_cpu_clock.h"
#include "core/platform/thread_scheduling.h"

#include <array>
#include <cerrno>
#include <optional>
#include <poll.h>
#include <stdexcept>
#include <sys/eventfd.h>
#include <sys/prctl.h>
#include <system_error>
#include <unistd.h>

namespace deltapick::rig {

namespace {

using Clock = std::chrono::steady_clock;

/// Deadlines closer than this are waited for by spinning (at most this long per transaction).
constexpr std::chrono::microseconds kSpinMargin{150};

/// After this much silence the bytes that do not form a frame are final (a pty has no t3.5 of its own).
std::chrono::nanoseconds silenceWindow(const RtuBusConfig &config)
{
    return std::max<std::chrono::nanoseconds>(modbus::t35(config.line), std::chrono::milliseconds(2));
}

timespec toTimespec(std::chrono::nanoseconds d)
{
    if (d < std::chrono::nanoseconds::zero())
        d = std::chrono::nanoseconds::zero();
    timespec ts{};
    ts.tv_sec = static_cast<time_t>(d.count() / 1'000'000'000);
    ts.tv_nsec = static_cast<long>(d.count() % 1'000'000'000);
    return ts;
}

void drain(int fd)
{
    std::uint64_t value = 0;
    while (::read(fd, &value, sizeof value) > 0) {
    }
}

} // namespace

RtuBusServer::RtuBusServer(RtuBusConfig config)
    : m_config(std::move(config))
    , m_pty(m_config.linkPath)
    , m_random(m_config.seed)
{
    if (m_config.line.baud <= 0 || m_config.line.bitsPerChar < 7 || m_config.line.bitsPerChar > 12)
        throw std::invalid_argument("RtuBusConfig: line.baud must be > 0 and line.bitsPerChar in 7..12");
    m_wakeFd = eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
    if (m_wakeFd < 0)
        throw std::system_error(errno, std::generic_category(), "eventfd");
}

RtuBusServer::~RtuBusServer()
{
    stop();
    if (m_wakeFd >= 0)
        ::close(m_wakeFd);
}

void RtuBusServer::addDevice(std::shared_ptr<modbus::SlaveDevice> device)
{
    if (!device)
        throw std::invalid_argument("RtuBusServer::addDevice: no device");
    if (isRunning())
        throw std::logic_error("RtuBusServer::addDevice while running");
    const std::uint8_t unit = device->unitId();
    if (unit < 1 || unit > modbus::kMaxUnitId)
        throw std::invalid_argument("RtuBusServer::addDevice: unit id " + std::to_string(unit) + " not in 1..247");
    if (!m_devices.emplace(unit, std::move(device)).second)
        throw std::invalid_argument("RtuBusServer::addDevice: unit id " + std::to_string(unit) + " used twice");
}

void RtuBusServer::start()
{
    if (isRunning() || !m_pty.isOpen())
        return;
    drain(m_wakeFd);
    m_stop = false;
    m_thread = std::thread([this] { threadMain(); });
}

void RtuBusServer::stop()
{
    if (!isRunning())
        return;
    m_stop = true;
    const std::uint64_t one = 1;
    (void)!::write(m_wakeFd, &one, sizeof one);
    m_thread.join();
}

void RtuBusServer::hangUp()
{
    stop();
    m_pty.close();
}

void RtuBusServer::reopen()
{
    stop();
    m_pty.reopen();
    start();
}

void RtuBusServer::setAdapterHung(bool hung)
{
    m_pty.setClientOutputSuspended(hung);
}

void RtuBusServer::setFaults(const BusFaults &faults)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults = faults;
}

BusFaults RtuBusServer::faults() const
{
    const std::lock_guard lock(m_mutex);
    return m_config.faults;
}

void RtuBusServer::setUnitSilent(std::uint8_t unit, bool silent)
{
    const std::lock_guard lock(m_mutex);
    if (silent)
        m_config.faults.silentUnits.insert(unit);
    else
        m_config.faults.silentUnits.erase(unit);
}

void RtuBusServer::setCrcCorruptionProbability(double probability)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults.crcCorruptionProbability = probability;
}

void RtuBusServer::setLatencySpikes(double probability, std::chrono::nanoseconds extra)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults.latencySpikeProbability = probability;
    m_config.faults.latencySpike = extra;
}

void RtuBusServer::setUnplugged(bool unplugged)
{
    const std::lock_guard lock(m_mutex);
    m_config.faults.unplugged = unplugged;
}

void RtuBusServer::setResponseLatency(std::chrono::nanoseconds latency)
{
    const std::lock_guard lock(m_mutex);
    m_config.responseLatency = latency;
}

RtuBusServer::Statistics RtuBusServer::statistics() const
{
    const std::lock_guard lock(m_mutex);
    return m_stats;
}

std::optional<SerialTransactionQueue::Reply> RtuBusServer::execute(std::uint8_t unit, const modbus::Bytes &pdu,
                                                                   TransactionTrace trace)
{
    trace.executed = Clock::now();
    const auto unanswered = [&] {
        if (m_trace)
            m_trace(trace);
        return std::nullopt;
    };
    bool swallow = false;
    {
        const std::lock_guard lock(m_mutex);
        swallow = m_config.faults.unplugged || m_config.faults.silentUnits.contains(unit);
        if (swallow)
            ++m_stats.swallowed;
    }
    if (swallow)
        return unanswered();

    if (unit == modbus::kBroadcastUnit) {
        for (auto &[id, device] : m_devices)
            (void)device->handleRequestPdu(pdu, true);
        {
            const std::lock_guard lock(m_mutex);
            ++m_stats.broadcasts;
        }
        return unanswered();
    }
    const auto it = m_devices.find(unit);
    if (it == m_devices.end()) {
        {
            const std::lock_guard lock(m_mutex);
            ++m_stats.foreignUnits;
        }
        return unanswered();
    }
    const std::optional<modbus::Bytes> replyPdu = it->second->handleRequestPdu(pdu, false);
    if (!replyPdu)
        return unanswered();

    modbus::Bytes adu = modbus::encodeRtuAdu(unit, *replyPdu);
    SerialTransactionQueue::Reply reply;
    reply.wireBytes = adu.size();
    {
        const std::lock_guard lock(m_mutex);
        reply.latency = m_config.responseLatency;
        const bool spike = m_random.chance(m_config.faults.latencySpikeProbability);
        const bool corrupt = m_random.chance(m_config.faults.crcCorruptionProbability);
        const auto flip = static_cast<std::uint8_t>(m_random.next() | 1u);
        if (spike) {
            reply.latency += m_config.faults.latencySpike;
            ++m_stats.latencySpikes;
        }
        if (corrupt) {
            adu.back() ^= flip; // damage the CRC only, so the frame length stays right
            ++m_stats.corruptedReplies;
        }
    }
    trace.replyBytes = adu.size();
    reply.deliver = [this, adu = std::move(adu), trace]() mutable {
        if (!writeReply(adu))
            trace.replyBytes = 0;
        trace.replyWritten = Clock::now();
        if (m_trace)
            m_trace(trace);
    };
    return reply;
}

void RtuBusServer::onFrame(modbus::RtuFrameAssembler::Frame frame, SerialTransactionQueue &queue)
{
    {
        const std::lock_guard lock(m_mutex);
        ++m_stats.requests;
    }
    SerialTransactionQueue::Job job;
    job.firstByte = frame.firstByte;
    job.lastByte = frame.lastByte;
    job.requestWireBytes = frame.bytes.size();
    TransactionTrace trace;
    trace.unit = frame.bytes[0];
    trace.function = frame.bytes[1];
    trace.requestBytes = frame.bytes.size();
    trace.requestArrived = frame.firstByte;
    modbus::Bytes pdu(frame.bytes.begin() + 1, frame.bytes.end() - 2);
    job.execute = [this, trace, pdu = std::move(pdu)] { return execute(trace.unit, pdu, trace); };
    queue.push(std::move(job));
}

bool RtuBusServer::writeReply(const modbus::Bytes &adu)
{
    std::size_t written = 0;
    while (written < adu.size()) {
        const ssize_t n = ::write(m_pty.masterFd(), adu.data() + written, adu.size() - written);
        if (n > 0) {
            written += static_cast<std::size_t>(n);
            continue;
        }
        if (n < 0 && errno == EINTR)
            continue;
        if (n < 0 && errno == EAGAIN) {
            // Nobody reads the port and its buffer is full: wait briefly, else give the reply up.
            pollfd out{m_pty.masterFd(), POLLOUT, 0};
            if (::poll(&out, 1, 10) > 0)
                continue;
        }
        return false;
    }
    const std::lock_guard lock(m_mutex);
    ++m_stats.replies;
    return true;
}

void RtuBusServer::threadMain()
{
    prctl(PR_SET_TIMERSLACK, 1000UL); // 1 µs slack, and the last 150 µs spun: releases within ~10 µs
    if (m_config.realTimePriority != 0)
        m_realTime = platform::requestRealTimeScheduling(m_config.realTimePriority).realTime;
    modbus::RtuFrameAssembler assembler;
    SerialTransactionQueue queue;
    const SerialTransactionQueue::Timing timing{m_config.line, m_config.emulateWireTiming};
    const std::chrono::nanoseconds silence = silenceWindow(m_config);
    std::array<std::uint8_t, 512> buffer{};
    modbus::RtuFrameAssembler::Stats reported{};
    const platform::ThreadCpuClock cpu; // this thread's time ready but not run: hold-offs
    std::optional<platform::ThreadCpuTimes> cpuBefore = cpu.read();
    const auto countHoldOff = [&] {
        const std::optional<platform::ThreadCpuTimes> now = cpu.read();
        if (now && cpuBefore && now->waitNs - cpuBefore->waitNs > kHoldOffThreshold.count()) {
            m_lastHoldOffNs.store(now->waitNs - cpuBefore->waitNs, std::memory_order_relaxed);
            m_holdOffs.fetch_add(1, std::memory_order_release);
        }
        cpuBefore = now;
    };

    const auto publishAssemblerStats = [&] {
        const auto &s = assembler.stats();
        const std::lock_guard lock(m_mutex);
        m_stats.crcErrors += s.crcErrors - reported.crcErrors;
        m_stats.discardedBytes += s.discardedBytes - reported.discardedBytes;
        reported = s;
    };

    while (!m_stop.load()) {
        std::optional<Clock::time_point> deadline = queue.advance(Clock::now(), timing);
        if (!assembler.empty()) {
            const Clock::time_point flushAt = assembler.lastArrival() + silence;
            deadline = deadline ? std::min(*deadline, flushAt) : flushAt;
        }
        std::array<pollfd, 2> fds{{{m_pty.masterFd(), POLLIN, 0}, {m_wakeFd, POLLIN, 0}}};
        timespec ts{};
        if (deadline) {
            const auto left = *deadline - Clock::now();
            if (left <= kSpinMargin) {
                // The last stretch is spun, not slept: poll wake-ups come 50-150 µs late.
                while (Clock::now() < *deadline) {
                }
                continue;
            }
            ts = toTimespec(left - kSpinMargin);
        }
        const int ready = ::ppoll(fds.data(), fds.size(), deadline ? &ts : nullptr, nullptr);
        if (ready < 0 && errno != EINTR)
            break;
        countHoldOff();
        if ((fds[1].revents & POLLIN) != 0)
            drain(m_wakeFd);
        if ((fds[0].revents & POLLIN) != 0) {
            for (;;) {
                const ssize_t n = ::read(m_pty.masterFd(), buffer.data(), buffer.size());
                if (n <= 0)
                    break;
                assembler.feed(std::span<const std::uint8_t>(buffer.data(), static_cast<std::size_t>(n)),
                               Clock::now());
            }
        }
        while (auto frame = assembler.next(false))
            onFrame(std::move(*frame), queue);
        if (!assembler.empty() && Clock::now() >= assembler.lastArrival() + silence) {
            while (auto frame = assembler.next(true))
                onFrame(std::move(*frame), queue);
        }
        publishAssemblerStats();
    }
}

} // namespace deltapick::rig
