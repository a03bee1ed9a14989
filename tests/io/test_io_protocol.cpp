// Desktop-side IO-board codec: CRC, frame encoding, parsing of every board frame type, rejection
// of damaged lines, the streaming framer, and a seeded random-garbage run (no crash, no
// acceptance of a frame whose CRC does not match).

#include "core/io/io_crc16.h"
#include "core/io/io_line_framer.h"
#include "core/io/io_protocol.h"

#include <QtTest>

#include <random>
#include <string>
#include <variant>

using namespace deltapick::io;

class TestIoProtocol : public QObject
{
    Q_OBJECT

private slots:
    void crc_matchesStandardCheckValue()
    {
        QCOMPARE(ioCrc16("123456789"), std::uint16_t{0x29B1});
        QCOMPARE(ioCrc16(""), std::uint16_t{0xFFFF});
    }

    void encodeCommand_hasSeqBodyAndUpperHexCrc()
    {
        const std::string frame = encodeCommand(17, commands::speed(400));
        QCOMPARE(frame.substr(0, 13), std::string("17 SPEED 400*"));
        QCOMPARE(frame.size(), std::size_t{13 + 4 + 1});
        QCOMPARE(frame.back(), '\n');
        char expected[8];
        std::snprintf(expected, sizeof(expected), "%04X", static_cast<unsigned>(ioCrc16("17 SPEED 400")));
        QCOMPARE(frame.substr(13, 4), std::string(expected));
        QVERIFY(frame.size() - 1 <= kMaxCommandLineLength);
    }

    void commands_clampAndSpell()
    {
        QCOMPARE(commands::speed(-5), std::string("SPEED 0"));
        QCOMPARE(commands::speed(1200), std::string("SPEED 1000"));
        QCOMPARE(commands::valve(true), std::string("VALVE 1"));
        QCOMPARE(commands::configValveSafeKeep(true), std::string("CONFIG SAFE KEEP"));
        QCOMPARE(commands::configEncoderPulse(false), std::string("CONFIG ENC QUAD"));
        QCOMPARE(commandName("CONFIG WDT 300"), std::string_view("CONFIG"));
    }

    void ack_roundTrip()
    {
        const ParseResult r = parseBoardLine(body("A 42 CONFIG WDT 300"));
        QCOMPARE(r.error, ParseError::None);
        const auto *ack = std::get_if<AckFrame>(&*r.frame);
        QVERIFY(ack);
        QCOMPARE(ack->seq, std::uint8_t{42});
        QCOMPARE(ack->command, std::string("CONFIG"));
        QCOMPARE(ack->values.size(), std::size_t{2});
        QCOMPARE(ack->values[1], std::string("300"));
    }

    void nak_withAndWithoutSeq()
    {
        const ParseResult withSeq = parseBoardLine(body("N 7 TRIPPED"));
        const auto *a = std::get_if<NakFrame>(&*withSeq.frame);
        QVERIFY(a);
        QCOMPARE(a->seq, std::optional<std::uint8_t>(7));
        QCOMPARE(a->reason, NakReason::Tripped);
        QVERIFY(!isTransportNak(a->reason));

        const ParseResult noSeq = parseBoardLine(body("N - CRC"));
        const auto *b = std::get_if<NakFrame>(&*noSeq.frame);
        QVERIFY(b);
        QVERIFY(!b->seq);
        QCOMPARE(b->reason, NakReason::Crc);
        QVERIFY(isTransportNak(b->reason));

        const ParseResult unknown = parseBoardLine(body("N 3 SOMETHING"));
        QCOMPARE(std::get<NakFrame>(*unknown.frame).reason, NakReason::Unknown);
    }

    void status_allFields()
    {
        const ParseResult r = parseBoardLine(
            body("S 9 ENC=-2147483648 VAC=1 EST=0 TRIP=1 CAUSE=LINK SPD=0 VLV=1 LAMP=1 AGE=65535 WDT=500 ERR=3"));
        QCOMPARE(r.error, ParseError::None);
        const auto &s = std::get<StatusFrame>(*r.frame);
        QCOMPARE(s.seq, std::uint8_t{9});
        QCOMPARE(s.encoderCount, std::numeric_limits<std::int32_t>::min());
        QVERIFY(s.vacuumPresent);
        QVERIFY(!s.estopActive);
        QVERIFY(s.tripped);
        QCOMPARE(s.tripCause, TripCause::Link);
        QVERIFY(s.valveOn);
        QVERIFY(s.lampRequested);
        QCOMPARE(s.linkAgeMs, 65535u);
        QCOMPARE(s.linkTimeoutMs, std::uint16_t{500});
        QCOMPARE(s.rejectedFrames, std::uint16_t{3});
    }

    void status_unknownKeysIgnored_missingKeysRejected()
    {
        QCOMPARE(parseBoardLine(body("S 1 ENC=5 VAC=0 EST=0 TRIP=0 CAUSE=NONE NEWKEY=7")).error, ParseError::None);
        QCOMPARE(parseBoardLine(body("S 1 ENC=5 VAC=0 EST=0 TRIP=0")).error, ParseError::BadField);
        QCOMPARE(parseBoardLine(body("S 1 ENC=5 VAC=2 EST=0 TRIP=0 CAUSE=NONE")).error, ParseError::BadField);
        QCOMPARE(parseBoardLine(body("S 1 ENC=x VAC=0 EST=0 TRIP=0 CAUSE=NONE")).error, ParseError::BadField);
        QCOMPARE(parseBoardLine(body("S 1 ENC=1 VAC=0 EST=0 TRIP=1 CAUSE=NONE")).error, ParseError::BadField);
        QCOMPARE(parseBoardLine(body("S 1 ENC=1 VAC=0 EST=0 TRIP=0 CAUSE=NONE SPD=1001")).error, ParseError::BadField);
    }

    void identity_roundTrip()
    {
        const ParseResult r = parseBoardLine(body("I 0 DELTAPICK-IO 1.0.0 1 WDT"));
        const auto &id = std::get<IdentityFrame>(*r.frame);
        QCOMPARE(id.board, std::string(kBoardName));
        QCOMPARE(id.firmwareVersion, std::string("1.0.0"));
        QCOMPARE(id.protocolVersion, 1);
        QCOMPARE(id.resetCause, ResetCause::Watchdog);
        QCOMPARE(std::get<IdentityFrame>(*parseBoardLine(body("I 0 X 2 1 ???")).frame).resetCause, ResetCause::Unknown);
    }

    void damagedLines_rejected_data()
    {
        QTest::addColumn<QByteArray>("line");
        QTest::addColumn<int>("error");
        const std::string good = body("A 1 PING");
        std::string flipped = good;
        flipped[2] = '2';
        std::string badHex = good;
        badHex[badHex.size() - 1] = 'G';
        QTest::newRow("crc mismatch") << QByteArray::fromStdString(flipped) << int(ParseError::Crc);
        QTest::newRow("bad hex") << QByteArray::fromStdString(badHex) << int(ParseError::Syntax);
        QTest::newRow("truncated") << QByteArray::fromStdString(good.substr(0, good.size() - 2)) << int(ParseError::Syntax);
        QTest::newRow("no trailer") << QByteArray("A 1 PING") << int(ParseError::Syntax);
        QTest::newRow("empty") << QByteArray("") << int(ParseError::Syntax);
        QTest::newRow("only star") << QByteArray("*0000") << int(ParseError::Syntax);
        QTest::newRow("control char") << QByteArray::fromStdString(encodeBody(std::string("A 1 P\x01NG"))) << int(ParseError::Syntax);
        QTest::newRow("unknown type") << QByteArray::fromStdString(body("X 1 PING")) << int(ParseError::UnknownType);
        QTest::newRow("double space") << QByteArray::fromStdString(body("A  1 PING")) << int(ParseError::BadField);
        QTest::newRow("seq 256") << QByteArray::fromStdString(body("A 256 PING")) << int(ParseError::BadField);
        QTest::newRow("seq sign") << QByteArray::fromStdString(body("A +1 PING")) << int(ParseError::BadField);
        QTest::newRow("ack no command") << QByteArray::fromStdString(body("A 1")) << int(ParseError::BadField);
        QTest::newRow("nak extra") << QByteArray::fromStdString(body("N 1 CRC X")) << int(ParseError::BadField);
        QTest::newRow("identity short") << QByteArray::fromStdString(body("I 0 DELTAPICK-IO 1.0.0 1")) << int(ParseError::BadField);
    }

    void damagedLines_rejected()
    {
        QFETCH(QByteArray, line);
        QFETCH(int, error);
        const ParseResult r = parseBoardLine(std::string_view(line.constData(), static_cast<std::size_t>(line.size())));
        QVERIFY(!r.frame);
        QCOMPARE(int(r.error), error);
    }

    void framer_splitsChunksAndStripsCr()
    {
        IoLineFramer framer(kMaxBoardLineLength);
        framer.feed("A 1 PI");
        QVERIFY(!framer.next());
        framer.feed("NG*1234\r\nS 2 X\n\n\nI 3");
        QCOMPARE(*framer.next(), std::string("A 1 PING*1234"));
        QCOMPARE(*framer.next(), std::string("S 2 X"));
        QVERIFY(!framer.next());
        QCOMPARE(framer.pendingBytes(), std::size_t{3});
        framer.clear();
        QCOMPARE(framer.pendingBytes(), std::size_t{0});
    }

    void framer_dropsOverlongLinesAndResyncs()
    {
        IoLineFramer framer(16);
        framer.feed(std::string(100, 'x'));
        QVERIFY(framer.pendingBytes() <= 16);
        framer.feed("\nshort\n");
        QCOMPARE(*framer.next(), std::string("short"));
        QVERIFY(!framer.next());
        QCOMPARE(framer.stats().overlongLines, std::uint64_t{1});
        framer.feed(std::string(16, 'y') + "\n");
        QCOMPARE(framer.next()->size(), std::size_t{16}); // exactly maxLength still fits
    }

    /// 200k random chunks: bytes biased towards protocol characters so that many lines get far
    /// into the parser. Nothing may crash, and every accepted frame must carry a valid CRC.
    void randomGarbage_neverCrashesNorAcceptsBadCrc()
    {
        std::mt19937 rng(20240611u);
        const std::string alphabet = "0123456789ABCDEFSNIA *=-\n\r ENCVAT";
        std::uniform_int_distribution<int> length(0, 200);
        std::uniform_int_distribution<int> pick(0, 9);
        std::uniform_int_distribution<int> anyByte(0, 255);
        std::uniform_int_distribution<std::size_t> fromAlphabet(0, alphabet.size() - 1);
        IoLineFramer framer(kMaxBoardLineLength);
        std::uint64_t accepted = 0;
        std::uint64_t lines = 0;
        for (int iteration = 0; iteration < 200000; ++iteration) {
            std::string chunk;
            const int n = length(rng);
            for (int i = 0; i < n; ++i)
                chunk.push_back(pick(rng) < 8 ? alphabet[fromAlphabet(rng)] : static_cast<char>(anyByte(rng)));
            if (iteration % 97 == 0) // now and then a valid frame on a line of its own
                chunk += "\n" + body("S 1 ENC=5 VAC=0 EST=0 TRIP=0 CAUSE=NONE") + "\n";
            framer.feed(chunk);
            while (const auto line = framer.next()) {
                ++lines;
                QVERIFY(line->size() <= kMaxBoardLineLength);
                const ParseResult r = parseBoardLine(*line);
                if (!r.frame)
                    continue;
                ++accepted;
                const std::size_t star = line->size() - 5;
                QCOMPARE(ioCrc16(std::string_view(*line).substr(0, star)),
                         static_cast<std::uint16_t>(std::stoul(line->substr(star + 1), nullptr, 16)));
            }
        }
        QVERIFY(lines > 100000);
        QVERIFY(accepted >= 200000 / 97); // every planted frame is found
    }

private:
    static std::string encodeBody(const std::string &text)
    {
        std::string frame = encodeFrame(text);
        frame.pop_back();
        return frame;
    }
    /// A valid board line (no LF) for `text`.
    static std::string body(const std::string &text) { return encodeBody(text); }
};

QTEST_GUILESS_MAIN(TestIoProtocol)
#include "test_io_protocol.moc"
