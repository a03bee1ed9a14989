// The driver's stop-and-wait command transport (core/io/io_command_link.h): sequence numbers,
// timeouts, retransmissions, NAK handling and coalescing, on a simulated clock.

#include "core/io/io_command_link.h"

#include <QtTest>

using namespace deltapick::io;
using namespace std::chrono_literals;
using Clock = IoCommandLink::Clock;

namespace {

std::uint8_t seqOf(const std::string &frame)
{
    return static_cast<std::uint8_t>(std::stoi(frame.substr(0, frame.find(' '))));
}

AckFrame ackFor(const std::string &frame)
{
    AckFrame ack;
    ack.seq = seqOf(frame);
    const std::size_t start = frame.find(' ') + 1;
    ack.command = frame.substr(start, frame.find_first_of(" *", start) - start);
    return ack;
}

} // namespace

class TestIoCommandLink : public QObject
{
    Q_OBJECT

private slots:
    void oneInFlight_nextAfterAck()
    {
        IoCommandLink link;
        const Clock::time_point t0{};
        link.submit("PING", false, false);
        link.submit("VALVE 1", false, false);
        const auto first = link.transmission(t0);
        QVERIFY(first);
        QVERIFY(!link.transmission(t0)); // stop and wait
        const auto result = link.onAck(ackFor(*first), t0 + 3ms);
        QVERIFY(result && result->ok);
        QCOMPARE(result->command, std::string("PING"));
        QCOMPARE(result->attempts, 1);
        QCOMPARE(std::chrono::duration_cast<std::chrono::milliseconds>(result->latency), 3ms);
        const auto second = link.transmission(t0 + 3ms);
        QVERIFY(second && second->find("VALVE 1") != std::string::npos);
        QCOMPARE(seqOf(*second), std::uint8_t(seqOf(*first) + 1));
    }

    void timeout_retransmitsSameSeq_thenFails()
    {
        IoCommandLink::Settings settings;
        settings.timeout = 100ms;
        settings.maxRetries = 2;
        IoCommandLink link(settings);
        const Clock::time_point t0{};
        link.submit("SPEED 400", false, true);
        const auto frame = link.transmission(t0);
        QVERIFY(!link.checkTimeout(t0 + 99ms));
        QVERIFY(!link.checkTimeout(t0 + 100ms)); // first timeout: retransmission due
        const auto again = link.transmission(t0 + 101ms);
        QCOMPARE(*again, *frame);
        QVERIFY(!link.checkTimeout(t0 + 201ms));
        QVERIFY(link.transmission(t0 + 202ms));
        const auto failed = link.checkTimeout(t0 + 302ms);
        QVERIFY(failed && !failed->ok);
        QCOMPARE(failed->reason, std::string("TIMEOUT"));
        QCOMPARE(failed->attempts, 3);
        QCOMPARE(link.stats().retries, std::uint64_t{2});
        QCOMPARE(link.stats().timeouts, std::uint64_t{3});
        QVERIFY(link.idle());
    }

    void lateAckOfFirstAttempt_completes()
    {
        IoCommandLink link;
        const Clock::time_point t0{};
        link.submit("VALVE 1", false, true);
        const auto frame = link.transmission(t0);
        QVERIFY(!link.checkTimeout(t0 + 200ms));
        QVERIFY(link.transmission(t0 + 200ms));
        const auto result = link.onAck(ackFor(*frame), t0 + 210ms);
        QVERIFY(result && result->ok);
        QCOMPARE(result->attempts, 2);
        QVERIFY(!link.onAck(ackFor(*frame), t0 + 215ms)); // the second attempt's ack is stale
        QCOMPARE(link.stats().staleReplies, std::uint64_t{1});
    }

    void transportNak_retransmitsAtOnce_semanticNakFails()
    {
        IoCommandLink link;
        const Clock::time_point t0{};
        link.submit("SPEED 100", false, true);
        const auto frame = link.transmission(t0);
        NakFrame crc;
        crc.reason = NakReason::Crc;
        crc.reasonText = "CRC";
        QVERIFY(!link.onNak(crc, t0 + 2ms));
        QCOMPARE(*link.transmission(t0 + 2ms), *frame);
        NakFrame tripped;
        tripped.seq = seqOf(*frame);
        tripped.reason = NakReason::Tripped;
        tripped.reasonText = "TRIPPED";
        const auto result = link.onNak(tripped, t0 + 4ms);
        QVERIFY(result && !result->ok);
        QCOMPARE(result->reason, std::string("TRIPPED"));
        QCOMPARE(link.stats().naks, std::uint64_t{2});
    }

    void coalescing_replacesQueuedOnly()
    {
        IoCommandLink link;
        const Clock::time_point t0{};
        link.submit("SPEED 100", false, true);
        const auto inFlight = link.transmission(t0);
        QCOMPARE(link.submit("SPEED 200", false, true), IoCommandLink::Submit::Queued);
        QCOMPARE(link.submit("SPEED 300", false, true), IoCommandLink::Submit::Coalesced);
        QCOMPARE(link.submit("CLEAR", false, false), IoCommandLink::Submit::Queued);
        QCOMPARE(link.queued(), std::size_t{2});
        QVERIFY(link.onAck(ackFor(*inFlight), t0 + 1ms));
        QVERIFY(link.transmission(t0 + 1ms)->find("SPEED 300") != std::string::npos);
    }

    void capacity_andAbortAll()
    {
        IoCommandLink::Settings settings;
        settings.capacity = 2;
        IoCommandLink link(settings);
        QCOMPARE(link.submit("PING", false, false), IoCommandLink::Submit::Queued);
        QCOMPARE(link.submit("PING", true, false), IoCommandLink::Submit::Queued);
        QCOMPARE(link.submit("PING", false, false), IoCommandLink::Submit::Full);
        QVERIFY(link.transmission(Clock::time_point{}));
        const auto aborted = link.abortAll("DISCONNECTED");
        QCOMPARE(aborted.size(), std::size_t{2});
        QCOMPARE(aborted[0].reason, std::string("DISCONNECTED"));
        QVERIFY(aborted[1].internal);
        QVERIFY(link.idle());
    }

    void sequenceWrapsAfter255()
    {
        IoCommandLink link;
        Clock::time_point t{};
        std::uint8_t last = 0;
        for (int i = 0; i < 300; ++i) {
            link.submit("PING", false, false);
            const auto frame = link.transmission(t);
            last = seqOf(*frame);
            QVERIFY(link.onAck(ackFor(*frame), t));
            t += 1ms;
        }
        QCOMPARE(last, std::uint8_t(300 % 256));
    }

    void ackForOtherCommand_isStale()
    {
        IoCommandLink link;
        link.submit("VALVE 1", false, false);
        const auto frame = link.transmission(Clock::time_point{});
        AckFrame wrong = ackFor(*frame);
        wrong.command = "SPEED";
        QVERIFY(!link.onAck(wrong, Clock::time_point{}));
        QVERIFY(link.inFlight());
    }
};

QTEST_GUILESS_MAIN(TestIoCommandLink)
#include "test_io_command_link.moc"
