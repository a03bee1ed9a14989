// The IO-board firmware's protocol and state logic (packaging/firmware/io-board/io_board_logic.*),
// compiled for the PC from the same sources avr-gcc builds. Commands are encoded and replies parsed
// with the desktop codec (core/io), so the two implementations are cross-checked on every frame.

#include "fw_crc16.h"
#include "io_board_logic.h"

#include "core/io/io_crc16.h"
#include "core/io/io_protocol.h"

#include <QtTest>

#include <random>
#include <string>
#include <variant>
#include <vector>

namespace io = deltapick::io;

namespace {

class RecordingSink final : public iofw::Sink
{
public:
    void write(const char *data, uint8_t length) override { m_bytes.append(data, length); }

    /// Complete lines written since the last call, without LF.
    std::vector<std::string> takeLines()
    {
        std::vector<std::string> lines;
        std::size_t start = 0;
        for (std::size_t lf = m_bytes.find('\n'); lf != std::string::npos; lf = m_bytes.find('\n', start)) {
            if (lf > start) // empty lines carry nothing (the firmware sends one at boot)
                lines.push_back(m_bytes.substr(start, lf - start));
            start = lf + 1;
        }
        m_bytes.erase(0, start);
        return lines;
    }

private:
    std::string m_bytes;
};

/// One board on a simulated clock.
class Bench
{
public:
    Bench() : logic(sink) {}

    void boot(iofw::ResetCause cause = iofw::ResetCause::External)
    {
        logic.begin(cause, now, inputs);
    }

    void bytes(const std::string &data)
    {
        for (const char c : data)
            logic.receive(static_cast<uint8_t>(c), now);
    }

    /// Sends `body` with sequence `seq` and returns the replies (acks, naks, status frames).
    std::vector<io::BoardFrame> command(std::uint8_t seq, const std::string &body)
    {
        bytes(io::encodeCommand(seq, body));
        return frames();
    }

    /// Advances the clock by `ms`, one update per millisecond, and returns the frames sent.
    std::vector<io::BoardFrame> advance(uint32_t ms)
    {
        for (uint32_t i = 0; i < ms; ++i) {
            ++now;
            logic.update(now, inputs);
        }
        return frames();
    }

    std::vector<io::BoardFrame> frames()
    {
        std::vector<io::BoardFrame> out;
        for (const std::string &line : sink.takeLines()) {
            const io::ParseResult parsed = io::parseBoardLine(line);
            if (!parsed.frame)
                qFatal("firmware sent a line the desktop parser rejects: %s", line.c_str());
            out.push_back(*parsed.frame);
        }
        return out;
    }

    /// Boots, clears the BOOT trip and drops the frames.
    void ready()
    {
        boot();
        frames();
        command(1, "CLEAR");
    }

    RecordingSink sink;
    iofw::BoardLogic logic;
    iofw::Inputs inputs;
    uint32_t now = 1000;
};

/// The first frame of type T (a copy: the vector is usually a temporary).
template<typename T>
std::optional<T> find(const std::vector<io::BoardFrame> &frames)
{
    for (const io::BoardFrame &f : frames) {
        if (const T *p = std::get_if<T>(&f))
            return *p;
    }
    return std::nullopt;
}

} // namespace

class TestFirmwareLogicHost : public QObject
{
    Q_OBJECT

private slots:
    void crc_firmwareAndDesktopAgree()
    {
        QCOMPARE(iofw::crc16Ccitt("123456789", 9), std::uint16_t{0x29B1});
        std::mt19937 rng(7u);
        std::uniform_int_distribution<int> byte(0, 255);
        for (int i = 0; i < 2000; ++i) {
            std::string s(static_cast<std::size_t>(i % 70), '\0');
            for (char &c : s)
                c = static_cast<char>(byte(rng));
            QCOMPARE(iofw::crc16Ccitt(s.data(), s.size()), io::ioCrc16(s));
        }
    }

    void boot_sendsIdentityThenTrippedStatus()
    {
        Bench b;
        b.boot(iofw::ResetCause::Watchdog);
        const auto frames = b.frames();
        QCOMPARE(frames.size(), std::size_t{2});
        const auto &id = std::get<io::IdentityFrame>(frames[0]);
        QCOMPARE(id.seq, std::uint8_t{0});
        QCOMPARE(id.board, std::string(io::kBoardName));
        QCOMPARE(id.protocolVersion, io::kProtocolVersion);
        QCOMPARE(id.resetCause, io::ResetCause::Watchdog);
        const auto &s = std::get<io::StatusFrame>(frames[1]);
        QVERIFY(s.tripped);
        QCOMPARE(s.tripCause, io::TripCause::Boot);
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
        QVERIFY(!b.logic.outputs().valve);
    }

    void hello_reportsIdentity()
    {
        Bench b;
        b.boot(iofw::ResetCause::PowerOn);
        b.frames();
        const auto ack = find<io::AckFrame>(b.command(5, "HELLO"));
        QVERIFY(ack);
        QCOMPARE(ack->seq, std::uint8_t{5});
        QCOMPARE(ack->values, (std::vector<std::string>{"DELTAPICK-IO", "1.0.0", "1", "POWER"}));
    }

    void speed_refusedWhileTripped_appliedAfterClear()
    {
        Bench b;
        b.boot();
        b.frames();
        const auto nak = find<io::NakFrame>(b.command(2, "SPEED 400"));
        QVERIFY(nak);
        QCOMPARE(nak->seq, std::optional<std::uint8_t>(2));
        QCOMPARE(nak->reason, io::NakReason::Tripped);
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});

        const auto cleared = b.command(3, "CLEAR");
        QVERIFY(find<io::AckFrame>(cleared));
        const auto status = find<io::StatusFrame>(cleared); // a trip change is reported at once
        QVERIFY(status && !status->tripped);

        const auto ack = find<io::AckFrame>(b.command(4, "SPEED 400"));
        QVERIFY(ack);
        QCOMPARE(ack->values, std::vector<std::string>{"400"});
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{102}); // 0.4 × 256 = 102.4
        b.command(5, "SPEED 1000");
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{256});
        b.command(6, "SPEED 0");
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
    }

    void refusedFrames_naked_andNotActedOn_data()
    {
        QTest::addColumn<QByteArray>("wire");
        QTest::addColumn<int>("seq"); // -1: "-"
        QTest::addColumn<int>("reason");
        const auto frame = [](const char *body) { return QByteArray::fromStdString(io::encodeCommand(9, body)); };
        QByteArray badCrc = frame("SPEED 700");
        badCrc[badCrc.size() - 2] = badCrc[badCrc.size() - 2] == '0' ? '1' : '0';
        QByteArray flipped = frame("SPEED 700");
        flipped[3] = 'T';
        QTest::newRow("bad crc") << badCrc << -1 << int(io::NakReason::Crc);
        QTest::newRow("bit error in body") << flipped << -1 << int(io::NakReason::Crc);
        QTest::newRow("no trailer") << QByteArray("9 SPEED 700\n") << -1 << int(io::NakReason::Frame);
        QTest::newRow("truncated trailer") << frame("SPEED 700").left(14).append('\n') << -1 << int(io::NakReason::Frame);
        QTest::newRow("lower-case hex ok, bad seq")
            << QByteArray::fromStdString(io::encodeFrame("256 SPEED 700")) << -1 << int(io::NakReason::Frame);
        QTest::newRow("no seq") << QByteArray::fromStdString(io::encodeFrame("SPEED 700")) << -1 << int(io::NakReason::Frame);
        QTest::newRow("overlong") << QByteArray(100, '7').append('\n') << -1 << int(io::NakReason::Long);
        QTest::newRow("unknown command") << frame("SPEEED 700") << 9 << int(io::NakReason::Cmd);
        QTest::newRow("missing arg") << frame("SPEED") << 9 << int(io::NakReason::Arg);
        QTest::newRow("arg out of range") << frame("SPEED 1001") << 9 << int(io::NakReason::Arg);
        QTest::newRow("arg not a number") << frame("SPEED 70x") << 9 << int(io::NakReason::Arg);
        QTest::newRow("double space") << frame("SPEED  700") << 9 << int(io::NakReason::Arg);
        QTest::newRow("too many args") << frame("SPEED 1 2 3 4") << 9 << int(io::NakReason::Arg);
        QTest::newRow("valve 2") << frame("VALVE 2") << 9 << int(io::NakReason::Arg);
        QTest::newRow("wdt too short") << frame("CONFIG WDT 99") << 9 << int(io::NakReason::Arg);
        QTest::newRow("status period 10") << frame("CONFIG STATUS 10") << 9 << int(io::NakReason::Arg);
        QTest::newRow("unknown config") << frame("CONFIG FOO 1") << 9 << int(io::NakReason::Arg);
        QTest::newRow("safe state") << frame("CONFIG SAFE ON") << 9 << int(io::NakReason::Arg);
        QTest::newRow("test what") << frame("TEST RAM") << 9 << int(io::NakReason::Arg);
        QTest::newRow("watchdog test while running") << frame("TEST WDT") << 9 << int(io::NakReason::State);
    }

    void refusedFrames_naked_andNotActedOn()
    {
        QFETCH(QByteArray, wire);
        QFETCH(int, seq);
        QFETCH(int, reason);
        Bench b;
        b.ready();
        b.command(2, "SPEED 250");
        b.frames();
        const uint16_t pwmBefore = b.logic.outputs().pwmCounts;
        b.bytes(wire.toStdString());
        const auto frames = b.frames();
        const auto nak = find<io::NakFrame>(frames);
        QVERIFY(nak);
        QVERIFY(!find<io::AckFrame>(frames));
        QCOMPARE(int(nak->reason), reason);
        QCOMPARE(nak->seq ? int(*nak->seq) : -1, seq);
        QCOMPARE(b.logic.outputs().pwmCounts, pwmBefore);
        QVERIFY(b.logic.feedHardwareWatchdog());
        QVERIFY(b.logic.rejectedFrames() >= 1);
    }

    void truncatedLine_nakedAfterSilence()
    {
        Bench b;
        b.ready();
        b.bytes("3 SPEED 9");
        QVERIFY(!find<io::NakFrame>(b.advance(iofw::LineReader::kIdleTimeoutMs - 1))); // not yet
        const auto frames = b.advance(2);
        const auto nak = find<io::NakFrame>(frames);
        QVERIFY(nak);
        QCOMPARE(nak->reason, io::NakReason::Trunc);
        QCOMPARE(b.logic.speedPermille(), std::uint16_t{0});
        // The link resynchronises: the next frame is understood.
        QVERIFY(find<io::AckFrame>(b.command(4, "SPEED 900")));
        QCOMPARE(b.logic.speedPermille(), std::uint16_t{900});
    }

    void linkWatchdog_tripsAtTimeout_andLatches()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG WDT 300");
        b.command(3, "SPEED 500");
        b.command(4, "VALVE 1");
        QVERIFY(b.logic.outputs().valve);
        QVERIFY(!b.advance(299).empty()); // periodic status frames only
        QVERIFY(!b.logic.tripped());
        const auto frames = b.advance(1);
        QVERIFY(b.logic.tripped());
        QCOMPARE(b.logic.tripCause(), iofw::TripCause::Link);
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
        QVERIFY(!b.logic.outputs().valve); // default safe state: valve off
        const auto status = find<io::StatusFrame>(frames);
        QVERIFY(status && status->tripped && status->tripCause == io::TripCause::Link);
        QCOMPARE(status->speedPermille, std::uint16_t{0});

        // The latch holds through new traffic until CLEAR.
        QCOMPARE(find<io::NakFrame>(b.command(5, "SPEED 500"))->reason, io::NakReason::Tripped);
        QCOMPARE(find<io::NakFrame>(b.command(6, "VALVE 1"))->reason, io::NakReason::Tripped);
        b.advance(1000);
        QVERIFY(b.logic.tripped());
        QVERIFY(find<io::AckFrame>(b.command(7, "CLEAR")));
        QVERIFY(!b.logic.tripped());
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0}); // clearing does not restart the belt
        QVERIFY(find<io::AckFrame>(b.command(8, "SPEED 500")));
    }

    void linkWatchdog_fedByAnyValidFrame_notByDamagedOnes()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG WDT 100");
        b.command(3, "SPEED 100");
        for (int i = 0; i < 10; ++i) {
            b.advance(60);
            b.command(static_cast<std::uint8_t>(10 + i), i % 2 ? "NOSUCH" : "PING"); // NAK CMD still feeds it
        }
        QVERIFY(!b.logic.tripped());
        for (int i = 0; i < 3; ++i) {
            b.advance(40);
            b.bytes("1 PING*0000\n"); // bad CRC: not a valid frame
        }
        QVERIFY(b.logic.tripped());
        QCOMPARE(b.logic.tripCause(), iofw::TripCause::Link);
    }

    void valveSafeKeep_holdsThePartOnTrip()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG SAFE KEEP");
        b.command(3, "CONFIG WDT 100");
        b.command(4, "VALVE 1");
        b.command(5, "SPEED 300");
        b.advance(100);
        QVERIFY(b.logic.tripped());
        QVERIFY(b.logic.outputs().valve);
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
    }

    void estop_tripsAtOnce_clearNeedsStableRelease()
    {
        Bench b;
        b.ready();
        b.command(2, "SPEED 800");
        b.inputs.estopActive = true;
        const auto frames = b.advance(1);
        QVERIFY(b.logic.tripped());
        QCOMPARE(b.logic.tripCause(), iofw::TripCause::EStop);
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
        const auto s = find<io::StatusFrame>(frames);
        QVERIFY(s && s->estopActive && s->tripCause == io::TripCause::EStop);
        QCOMPARE(find<io::NakFrame>(b.command(3, "CLEAR"))->reason, io::NakReason::EStop);
        b.inputs.estopActive = false;
        b.advance(iofw::BoardLogic::kEStopReleaseMs - 2);
        QCOMPARE(find<io::NakFrame>(b.command(4, "CLEAR"))->reason, io::NakReason::EStop);
        b.advance(3);
        QVERIFY(find<io::AckFrame>(b.command(5, "CLEAR")));
        QVERIFY(!b.logic.tripped());
    }

    void vacuumSwitch_debounced_andReportedAtOnce()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG STATUS 0"); // only event frames
        b.frames();
        b.inputs.vacuumPresent = true;
        QVERIFY(b.advance(iofw::BoardLogic::kVacuumDebounceMs - 1).empty());
        b.inputs.vacuumPresent = false; // a glitch shorter than the debounce time
        QVERIFY(b.advance(30).empty());
        b.inputs.vacuumPresent = true;
        const auto frames = b.advance(iofw::BoardLogic::kVacuumDebounceMs + 1); // change seen, then 10 ms
        const auto s = find<io::StatusFrame>(frames);
        QVERIFY(s && s->vacuumPresent);
    }

    void statusFrames_periodicAndCounted()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG STATUS 20");
        b.inputs.encoderCount = -123456;
        const auto frames = b.advance(200);
        int statusCount = 0;
        std::optional<std::uint8_t> last;
        for (const io::BoardFrame &f : frames) {
            if (const auto s = std::get_if<io::StatusFrame>(&f)) {
                ++statusCount;
                QCOMPARE(s->encoderCount, -123456);
                if (last)
                    QCOMPARE(s->seq, std::uint8_t(*last + 1));
                last = s->seq;
            }
        }
        QCOMPARE(statusCount, 10);
    }

    void lamp_followsRequest_blinksWhenTripped()
    {
        Bench b;
        b.ready();
        b.command(2, "LAMP 1");
        QVERIFY(b.logic.outputs().lamp);
        b.command(3, "CONFIG WDT 100");
        b.advance(100);
        QVERIFY(b.logic.tripped());
        int toggles = 0;
        bool previous = b.logic.outputs().lamp;
        for (int i = 0; i < 2000; ++i) {
            b.advance(1);
            if (b.logic.outputs().lamp != previous)
                ++toggles;
            previous = b.logic.outputs().lamp;
        }
        QCOMPARE(toggles, 4); // 1 Hz: two on/off cycles in 2 s
    }

    void testWdt_onlyWhileTripped_stopsFeeding()
    {
        Bench b;
        b.boot();
        b.frames();
        QVERIFY(b.logic.feedHardwareWatchdog());
        QVERIFY(find<io::AckFrame>(b.command(2, "TEST WDT")));
        QVERIFY(!b.logic.feedHardwareWatchdog());
    }

    void encoderMode_configurable()
    {
        Bench b;
        b.boot();
        QCOMPARE(b.logic.config().encoderMode, iofw::EncoderMode::Quadrature);
        b.command(2, "CONFIG ENC PULSE");
        QCOMPARE(b.logic.config().encoderMode, iofw::EncoderMode::Pulse);
    }

    void duplicateRetransmission_isHarmless()
    {
        Bench b;
        b.ready();
        const std::string frame = io::encodeCommand(40, "SPEED 600");
        b.bytes(frame);
        b.bytes(frame); // a retry after a lost ack
        const auto frames = b.frames();
        int acks = 0;
        for (const io::BoardFrame &f : frames)
            acks += std::holds_alternative<io::AckFrame>(f) ? 1 : 0;
        QCOMPARE(acks, 2);
        QCOMPARE(b.logic.speedPermille(), std::uint16_t{600});
    }

    /// The firmware parser under 300k random bytes: nothing crashes, nothing is acted on, and the
    /// board still understands a valid frame afterwards.
    void randomGarbage_neverActsNorCrashes()
    {
        Bench b;
        b.ready();
        b.command(2, "CONFIG WDT 10000");
        std::mt19937 rng(424242u);
        const std::string alphabet = "0123456789 SPEDVALCONFIGWT*\n\r";
        std::uniform_int_distribution<int> pick(0, 9);
        std::uniform_int_distribution<int> anyByte(0, 255);
        std::uniform_int_distribution<std::size_t> fromAlphabet(0, alphabet.size() - 1);
        for (int i = 0; i < 300000; ++i) {
            const char c = pick(rng) < 8 ? alphabet[fromAlphabet(rng)] : static_cast<char>(anyByte(rng));
            b.logic.receive(static_cast<uint8_t>(c), b.now);
            if (i % 1000 == 0) {
                b.logic.update(++b.now, b.inputs);
                b.sink.takeLines();
            }
        }
        QCOMPARE(b.logic.outputs().pwmCounts, std::uint16_t{0});
        QVERIFY(!b.logic.outputs().valve);
        b.bytes("\n");
        b.sink.takeLines();
        QVERIFY(find<io::AckFrame>(b.command(3, "SPEED 100")));
    }
};

QTEST_GUILESS_MAIN(TestFirmwareLogicHost)
#include "test_firmware_logic_host.moc"
