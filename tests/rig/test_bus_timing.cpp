// Wire timing of the emulated RS485 bus: the transaction scheduler against the formula with a
// synthetic clock, then measured transaction times over the pseudo-terminal, with a plain-fd master
// and with Qt's QModbusRtuSerialClient, at 19200 and 115200 baud, against
//     T = (request + reply bytes) × bits/char / baud + t3.5 + latency            (within 10 %)

#include "rig_test_support.h"

#include "core/drives/kinco_registers.h"
#include "core/modbus/pdu.h"
#include "core/modbus/rtu_frame.h"
#include "core/modbus/wire_timing.h"
#include "core/rig/bus/rtu_bus_server.h"
#include "core/rig/bus/serial_transaction_queue.h"
#include "core/rig/drive/simulated_kinco_drive.h"

#include <QTest>

#include <algorithm>
#include <cerrno>
#include <fcntl.h>
#include <mutex>
#include <poll.h>
#include <termios.h>
#include <unistd.h>
#include <vector>

using namespace deltapick;
using namespace deltapick::rig;
using namespace deltapick::rig::test;
using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

constexpr int kSamples = 25;
constexpr auto kLatency = 1ms;

double ms(std::chrono::nanoseconds d)
{
    return std::chrono::duration<double, std::milli>(d).count();
}

double median(std::vector<double> values)
{
    std::sort(values.begin(), values.end());
    return values[values.size() / 2];
}

/// The server never releases a reply early; scheduling on a loaded machine only ever adds delay. So
/// the fastest sample is the estimate of the emulated transaction time, and the median is reported.
double fastest(const std::vector<double> &values)
{
    return *std::min_element(values.begin(), values.end());
}

/// A master on a plain file descriptor: write the request, read until the reply is complete.
class FdMaster
{
public:
    explicit FdMaster(const std::string &path)
        : m_fd(::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC))
    {
        if (m_fd < 0)
            return;
        termios t{};
        tcgetattr(m_fd, &t);
        cfmakeraw(&t);
        tcsetattr(m_fd, TCSANOW, &t);
        tcflush(m_fd, TCIOFLUSH);
    }
    ~FdMaster()
    {
        if (m_fd >= 0)
            ::close(m_fd);
    }
    [[nodiscard]] bool isOpen() const { return m_fd >= 0; }

    /// Transaction time [ms] from write() to the last reply byte, or < 0 on failure.
    double transact(const modbus::Bytes &request, std::uint8_t function)
    {
        const auto start = Clock::now();
        if (::write(m_fd, request.data(), request.size()) != static_cast<ssize_t>(request.size()))
            return -1.0;
        modbus::Bytes reply;
        std::uint8_t buffer[256];
        while (true) {
            const auto length = modbus::responseAduLength(reply, function);
            if (length.status == modbus::FrameLength::Status::Known && reply.size() >= length.bytes)
                break;
            pollfd p{m_fd, POLLIN, 0};
            if (::poll(&p, 1, 500) <= 0)
                return -1.0;
            const ssize_t n = ::read(m_fd, buffer, sizeof buffer);
            if (n > 0)
                reply.insert(reply.end(), buffer, buffer + n);
        }
        const auto end = Clock::now();
        return modbus::hasValidRtuCrc(reply) ? ms(end - start) : -1.0;
    }

private:
    int m_fd;
};

struct Case
{
    const char *name;
    std::uint8_t function;
    std::size_t requestBytes;
    std::size_t replyBytes;
};

const Case kRead{"FC03 read 2 registers", modbus::fc::ReadHoldingRegisters, 8, 9};
const Case kWrite{"FC10 write 2 registers", modbus::fc::WriteMultipleRegisters, 13, 8};

modbus::Bytes requestFor(const Case &c)
{
    const auto pdu = c.function == modbus::fc::ReadHoldingRegisters
                         ? modbus::encodeRequestPdu(modbus::ReadHoldingRegistersRequest{0x3700, 2})
                         : modbus::encodeRequestPdu(modbus::WriteMultipleRegistersRequest{0x6F00, {0x4E82, 0x001B}});
    return modbus::encodeRtuAdu(1, pdu);
}

/// One drive behind a bus at `baud`; collects the bus's transaction traces.
struct TimedBus
{
    TimedBus(int baud, bool emulate)
    {
        RtuBusConfig config;
        config.line = {baud, 10};
        config.responseLatency = emulate ? std::chrono::nanoseconds(kLatency) : std::chrono::nanoseconds(0);
        config.emulateWireTiming = emulate;
        bus = std::make_unique<RtuBusServer>(config);
        bus->addDevice(std::make_shared<SimulatedKincoDrive>());
        bus->setTraceCallback([this](const RtuBusServer::TransactionTrace &t) {
            const std::lock_guard lock(mutex);
            traces.push_back(t);
        });
        bus->start();
    }
    std::size_t traceCount()
    {
        const std::lock_guard lock(mutex);
        return traces.size();
    }
    RtuBusServer::TransactionTrace lastTrace()
    {
        const std::lock_guard lock(mutex);
        return traces.back();
    }

    // Declared before `bus`, so they outlive its thread (members are destroyed in reverse order).
    std::mutex mutex;
    std::vector<RtuBusServer::TransactionTrace> traces;
    std::unique_ptr<RtuBusServer> bus;
};

QModbusReply *send(QModbusClient &client, const Case &c)
{
    if (c.function == modbus::fc::ReadHoldingRegisters)
        return client.sendReadRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 0x3700, 2), 1);
    return client.sendWriteRequest(QModbusDataUnit(QModbusDataUnit::HoldingRegisters, 0x6F00, {0x4E82, 0x001B}), 1);
}

} // namespace

class TestBusTiming : public QObject
{
    Q_OBJECT

private slots:
    void queue_schedulesExecutionAndReplyAsOnTheWire()
    {
        SerialTransactionQueue queue;
        const SerialTransactionQueue::Timing timing{{19200, 10}, true};
        const Clock::time_point t0{std::chrono::seconds(10)};
        Clock::time_point executedAt{};
        Clock::time_point deliveredAt{};
        Clock::time_point now = t0;
        queue.push({t0, t0, 8, [&]() -> std::optional<SerialTransactionQueue::Reply> {
                        executedAt = now;
                        return SerialTransactionQueue::Reply{9, 1ms, [&] { deliveredAt = now; }};
                    }});
        const auto execute = queue.advance(now, timing);
        QVERIFY(execute);
        QCOMPARE(*execute, t0 + modbus::frameTime(8, timing.line) + modbus::t35(timing.line));
        now = *execute - 1us;
        QCOMPARE(queue.advance(now, timing), execute); // not yet
        QCOMPARE(executedAt, Clock::time_point{});
        now = *execute;
        const auto release = queue.advance(now, timing);
        QCOMPARE(executedAt, *execute);
        QVERIFY(release);
        QCOMPARE(*release, t0 + modbus::transactionTime(8, 9, timing.line, 1ms));
        now = *release;
        QVERIFY(!queue.advance(now, timing));
        QCOMPARE(deliveredAt, *release);
        QCOMPARE(queue.lineFreeAt(), *release);
    }

    void queue_serialisesTransactions_andSilenceFreesTheLineEarly()
    {
        SerialTransactionQueue queue;
        const SerialTransactionQueue::Timing timing{{115200, 11}, true};
        const Clock::time_point t0{std::chrono::seconds(10)};
        std::vector<Clock::time_point> delivered;
        Clock::time_point now = t0;
        // First request: nobody answers. Second, sent at once behind it: waits for the line.
        queue.push({t0, t0, 8, [] { return std::optional<SerialTransactionQueue::Reply>{}; }});
        queue.push({t0, t0, 13, [&]() -> std::optional<SerialTransactionQueue::Reply> {
                        return SerialTransactionQueue::Reply{8, 0ms, [&] { delivered.push_back(now); }};
                    }});
        while (const auto next = queue.advance(now, timing))
            now = *next;
        QCOMPARE(delivered.size(), std::size_t{1});
        const auto firstEnd = t0 + modbus::frameTime(8, timing.line);
        QCOMPARE(delivered[0], firstEnd + modbus::frameTime(13, timing.line) + modbus::t35(timing.line)
                                   + modbus::frameTime(8, timing.line));
        QVERIFY(queue.idle());

        SerialTransactionQueue immediate;
        bool ran = false;
        immediate.push({t0, t0, 8, [&]() -> std::optional<SerialTransactionQueue::Reply> {
                            ran = true;
                            return SerialTransactionQueue::Reply{9, 0ms, [] {}};
                        }});
        QVERIFY(!immediate.advance(t0, {{19200, 10}, false}));
        QVERIFY(ran);
    }

    void fdMaster_transactionTimes_matchTheFormula_data()
    {
        QTest::addColumn<int>("baud");
        QTest::addColumn<int>("caseIndex");
        QTest::newRow("19200 FC03") << 19200 << 0;
        QTest::newRow("19200 FC10") << 19200 << 1;
        QTest::newRow("115200 FC03") << 115200 << 0;
        QTest::newRow("115200 FC10") << 115200 << 1;
    }
    void fdMaster_transactionTimes_matchTheFormula()
    {
        QFETCH(int, baud);
        QFETCH(int, caseIndex);
        const Case &c = caseIndex == 0 ? kRead : kWrite;
        TimedBus timed(baud, true);
        FdMaster master(timed.bus->devicePath());
        QVERIFY(master.isOpen());
        std::vector<double> samples;
        for (int i = 0; i < kSamples; ++i) {
            const double t = master.transact(requestFor(c), c.function);
            QVERIFY(t > 0.0);
            samples.push_back(t);
            std::this_thread::sleep_for(2ms); // the master's own t3.5 before the next request
        }
        const double expected = ms(modbus::transactionTime(c.requestBytes, c.replyBytes, {baud, 10}, kLatency));
        const double measured = fastest(samples);
        qInfo("fd master  %6d baud %-24s measured %7.3f ms (median %7.3f)  formula %7.3f ms  (%+.1f %%)", baud,
              c.name, measured, median(samples), expected, 100.0 * (measured - expected) / expected);
        QVERIFY2(std::abs(measured - expected) < 0.10 * expected,
                 qPrintable(QStringLiteral("measured %1 ms, formula %2 ms").arg(measured).arg(expected)));
    }

    void qtClient_transactionTimes_matchTheFormula_data() { fdMaster_transactionTimes_matchTheFormula_data(); }
    void qtClient_transactionTimes_matchTheFormula()
    {
        // Qt waits its inter-frame delay (≥ 2 ms) BEFORE writing every request, so the time from
        // sendReadRequest() includes it. The transaction itself is measured from the moment the request
        // reached the line (the bus's trace, same CLOCK_MONOTONIC) to QModbusReply::finished.
        QFETCH(int, baud);
        QFETCH(int, caseIndex);
        const Case &c = caseIndex == 0 ? kRead : kWrite;
        TimedBus timed(baud, true);
        auto client = makeRtuClient(timed.bus->devicePath(), baud, 200, 0);
        QVERIFY(client);
        std::vector<double> transaction;
        std::vector<double> roundTrip;
        for (int i = 0; i < kSamples; ++i) {
            const std::size_t traces = timed.traceCount();
            Clock::time_point finishedAt{};
            const Clock::time_point sentAt = Clock::now();
            QModbusReply *reply = send(*client, c);
            QVERIFY(reply);
            QEventLoop loop;
            QObject::connect(reply, &QModbusReply::finished, &loop, [&] {
                finishedAt = Clock::now();
                loop.quit();
            });
            QTimer::singleShot(1000, &loop, &QEventLoop::quit);
            if (!reply->isFinished())
                loop.exec();
            QCOMPARE(reply->error(), QModbusDevice::NoError);
            reply->deleteLater();
            QVERIFY(waitUntil([&] { return timed.traceCount() > traces; }, 500));
            transaction.push_back(ms(finishedAt - timed.lastTrace().requestArrived));
            roundTrip.push_back(ms(finishedAt - sentAt));
        }
        const double expected = ms(modbus::transactionTime(c.requestBytes, c.replyBytes, {baud, 10}, kLatency));
        const double measured = fastest(transaction);
        qInfo("Qt client  %6d baud %-24s measured %7.3f ms (median %7.3f)  formula %7.3f ms  (%+.1f %%); "
              "sendRequest→finished median %7.3f ms (Qt inter-frame delay %d µs)",
              baud, c.name, measured, median(transaction), expected, 100.0 * (measured - expected) / expected,
              median(roundTrip), client->interFrameDelay());
        QVERIFY2(std::abs(measured - expected) < 0.10 * expected,
                 qPrintable(QStringLiteral("measured %1 ms, formula %2 ms").arg(measured).arg(expected)));
        // The round trip adds Qt's ≥ 2 ms inter-frame delay: never faster than the wire.
        QVERIFY(fastest(roundTrip) > expected + 1.5);
    }

    void withoutWireEmulation_repliesComeAtOnce()
    {
        TimedBus timed(19200, false);
        FdMaster master(timed.bus->devicePath());
        QVERIFY(master.isOpen());
        std::vector<double> samples;
        for (int i = 0; i < 10; ++i)
            samples.push_back(master.transact(requestFor(kRead), kRead.function));
        QVERIFY2(fastest(samples) < 1.0, qPrintable(QString::number(fastest(samples))));
    }
};

QTEST_GUILESS_MAIN(TestBusTiming)
#include "test_bus_timing.moc"
