// Modbus codec: CRC, PDUs, RTU ADUs and frame lengths, the slave-side frame assembler, MBAP framing,
// the register server and the wire-time formulas.

#include "core/modbus/crc16.h"
#include "core/modbus/mbap_frame.h"
#include "core/modbus/pdu.h"
#include "core/modbus/register_server.h"
#include "core/modbus/rtu_frame.h"
#include "core/modbus/rtu_frame_assembler.h"
#include "core/modbus/wire_timing.h"

#include <QTest>

#include <map>
#include <random>
#include <string>

using namespace deltapick::modbus;
using namespace std::chrono_literals;

namespace {

Bytes bytes(std::initializer_list<int> list)
{
    Bytes out;
    for (const int b : list)
        out.push_back(static_cast<std::uint8_t>(b));
    return out;
}

Bytes withCrc(Bytes frame)
{
    const std::uint16_t crc = crc16Modbus(frame);
    frame.push_back(static_cast<std::uint8_t>(crc & 0xFF));
    frame.push_back(static_cast<std::uint8_t>(crc >> 8));
    return frame;
}

/// A register map over a std::map; addresses absent from the map are refused.
class MapRegisters : public HoldingRegisterMap
{
public:
    std::map<std::uint16_t, std::uint16_t> words;
    std::optional<ExceptionCode> readHoldingRegisters(std::uint16_t start, std::span<std::uint16_t> out) override
    {
        for (std::size_t i = 0; i < out.size(); ++i) {
            const auto it = words.find(static_cast<std::uint16_t>(start + i));
            if (it == words.end())
                return ExceptionCode::IllegalDataAddress;
            out[i] = it->second;
        }
        return std::nullopt;
    }
    std::optional<ExceptionCode> writeHoldingRegisters(std::uint8_t, std::uint16_t start,
                                                       std::span<const std::uint16_t> values) override
    {
        for (std::size_t i = 0; i < values.size(); ++i)
            if (!words.contains(static_cast<std::uint16_t>(start + i)))
                return ExceptionCode::IllegalDataAddress;
        for (std::size_t i = 0; i < values.size(); ++i)
            words[static_cast<std::uint16_t>(start + i)] = values[i];
        return std::nullopt;
    }
};

using TimePoint = std::chrono::steady_clock::time_point;

} // namespace

class TestModbusCodec : public QObject
{
    Q_OBJECT

private slots:
    void crc_matchesStandardVectors_data()
    {
        QTest::addColumn<QByteArray>("data");
        QTest::addColumn<int>("crc");
        QTest::newRow("check string") << QByteArray("123456789") << 0x4B37;
        QTest::newRow("spec example 11 03 00 6B 00 03") << QByteArray::fromHex("1103006B0003") << 0x8776;
        QTest::newRow("read 1 register of unit 1") << QByteArray::fromHex("010300000001") << 0x0A84;
        QTest::newRow("empty") << QByteArray() << 0xFFFF;
    }
    void crc_matchesStandardVectors()
    {
        QFETCH(QByteArray, data);
        QFETCH(int, crc);
        const auto *p = reinterpret_cast<const std::uint8_t *>(data.constData());
        QCOMPARE(int{crc16Modbus(std::span<const std::uint8_t>(p, static_cast<std::size_t>(data.size())))}, crc);
    }

    void rtuAdu_appendsCrcLowByteFirst()
    {
        const Bytes adu = encodeRtuAdu(0x11, bytes({0x03, 0x00, 0x6B, 0x00, 0x03}));
        QCOMPARE(adu, bytes({0x11, 0x03, 0x00, 0x6B, 0x00, 0x03, 0x76, 0x87}));
        const auto decoded = decodeRtuAdu(adu);
        QVERIFY(decoded);
        QCOMPARE(decoded->unit, std::uint8_t{0x11});
        QCOMPARE(decoded->pdu, bytes({0x03, 0x00, 0x6B, 0x00, 0x03}));
        Bytes broken = adu;
        broken[3] ^= 0x01;
        QVERIFY(!decodeRtuAdu(broken));
        QVERIFY(!decodeRtuAdu(bytes({0x01, 0x03, 0x00})));
    }

    void writeMultiple_kincoManualValue_isLowWordFirstOnTheWire()
    {
        // drives-modbus.md: 0x001B4E82 is sent as 4E 82 00 1B; the words come from kinco_units.
        WriteMultipleRegistersRequest request{0x6F00, {0x4E82, 0x001B}};
        QCOMPARE(encodeRequestPdu(request), bytes({0x10, 0x6F, 0x00, 0x00, 0x02, 0x04, 0x4E, 0x82, 0x00, 0x1B}));
    }

    void requests_roundTrip()
    {
        const std::vector<Request> requests{ReadHoldingRegistersRequest{0x3700, 2},
                                            WriteSingleRegisterRequest{0x3100, 0x000F},
                                            WriteMultipleRegistersRequest{0x6F00, {1, 2, 3}}};
        for (const Request &request : requests) {
            const Bytes pdu = encodeRequestPdu(request);
            const RequestDecodeResult decoded = decodeRequestPdu(pdu);
            QVERIFY(decoded.request);
            QVERIFY(!decoded.refusal);
            QCOMPARE(encodeRequestPdu(*decoded.request), pdu);
        }
    }

    void requests_malformedOrUnsupported_areRefusedAsASlaveWould_data()
    {
        QTest::addColumn<QByteArray>("pdu");
        QTest::addColumn<int>("exception");
        QTest::newRow("read input registers") << QByteArray::fromHex("0400000001") << 0x01;
        QTest::newRow("read/write multiple") << QByteArray::fromHex("17000000010000000102ABCD") << 0x01;
        QTest::newRow("read count 0") << QByteArray::fromHex("0300000000") << 0x03;
        QTest::newRow("read count 126") << QByteArray::fromHex("030000007E") << 0x03;
        QTest::newRow("read too short") << QByteArray::fromHex("03000000") << 0x03;
        QTest::newRow("write single too long") << QByteArray::fromHex("06310000060000") << 0x03;
        QTest::newRow("write multiple byte count mismatch") << QByteArray::fromHex("106F0000020300000000") << 0x03;
        QTest::newRow("write multiple missing data") << QByteArray::fromHex("106F00000204000000") << 0x03;
        QTest::newRow("write multiple count 124") << QByteArray::fromHex("100000007CF8") << 0x03;
    }
    void requests_malformedOrUnsupported_areRefusedAsASlaveWould()
    {
        QFETCH(QByteArray, pdu);
        QFETCH(int, exception);
        const auto *p = reinterpret_cast<const std::uint8_t *>(pdu.constData());
        const RequestDecodeResult decoded =
            decodeRequestPdu(std::span<const std::uint8_t>(p, static_cast<std::size_t>(pdu.size())));
        QVERIFY(!decoded.request);
        QVERIFY(decoded.refusal);
        QCOMPARE(int(*decoded.refusal), exception);
    }

    void responses_roundTrip_andExceptionStyles()
    {
        const Bytes read = encodeResponsePdu(ReadHoldingRegistersResponse{{0x1234, 0xABCD}});
        QCOMPARE(read, bytes({0x03, 0x04, 0x12, 0x34, 0xAB, 0xCD}));
        const auto decodedRead = decodeResponsePdu(read, fc::ReadHoldingRegisters);
        QVERIFY(decodedRead);
        QCOMPARE(std::get<ReadHoldingRegistersResponse>(*decodedRead).values, (std::vector<std::uint16_t>{0x1234, 0xABCD}));

        QCOMPARE(encodeExceptionPdu(fc::ReadHoldingRegisters, ExceptionCode::IllegalDataAddress),
                 bytes({0x83, 0x02}));
        QCOMPARE(encodeExceptionPdu(fc::ReadHoldingRegisters, ExceptionCode::IllegalDataAddress,
                                    ExceptionStyle::KincoManual),
                 bytes({0x81, 0x02}));
        QCOMPARE(encodeExceptionPdu(fc::WriteSingleRegister, ExceptionCode::IllegalDataValue,
                                    ExceptionStyle::KincoManual),
                 bytes({0x86, 0x03}));
        QCOMPARE(encodeExceptionPdu(fc::WriteMultipleRegisters, ExceptionCode::IllegalDataValue,
                                    ExceptionStyle::KincoManual),
                 bytes({0x90, 0x03}));
        for (const Bytes &pdu : {bytes({0x83, 0x02}), bytes({0x81, 0x02})}) {
            const auto decoded = decodeResponsePdu(pdu, fc::ReadHoldingRegisters);
            QVERIFY(decoded);
            QCOMPARE(std::get<ExceptionResponse>(*decoded).code, ExceptionCode::IllegalDataAddress);
        }
        QVERIFY(!decodeResponsePdu(bytes({0x06, 0x31, 0x00, 0x00, 0x0F}), fc::ReadHoldingRegisters));
        QVERIFY(!decodeResponsePdu(bytes({0x03, 0x03, 0x00, 0x01, 0x02}), fc::ReadHoldingRegisters));
        const auto write = decodeResponsePdu(encodeResponsePdu(WriteMultipleRegistersResponse{0x6F00, 2}),
                                             fc::WriteMultipleRegisters);
        QVERIFY(write);
        QCOMPARE(std::get<WriteMultipleRegistersResponse>(*write).count, std::uint16_t{2});
    }

    void frameLengths_followTheFunctionCode()
    {
        QCOMPARE(requestAduLength(bytes({0x01, 0x03})).bytes, std::size_t{8});
        QCOMPARE(requestAduLength(bytes({0x01, 0x06})).bytes, std::size_t{8});
        QCOMPARE(requestAduLength(bytes({0x01, 0x10, 0x6F, 0x00, 0x00, 0x02})).status, FrameLength::Status::NeedMore);
        QCOMPARE(requestAduLength(bytes({0x01, 0x10, 0x6F, 0x00, 0x00, 0x02, 0x04})).bytes, std::size_t{13});
        QCOMPARE(requestAduLength(bytes({0x01, 0x11})).bytes, std::size_t{4});
        QCOMPARE(requestAduLength(bytes({0x01, 0x55})).status, FrameLength::Status::Unknown);
        QCOMPARE(responseAduLength(bytes({0x01, 0x03, 0x04}), fc::ReadHoldingRegisters).bytes, std::size_t{9});
        QCOMPARE(responseAduLength(bytes({0x01, 0x83}), fc::ReadHoldingRegisters).bytes, std::size_t{5});
        QCOMPARE(responseAduLength(bytes({0x01, 0x81}), fc::ReadHoldingRegisters).bytes, std::size_t{5});
        QCOMPARE(responseAduLength(bytes({0x01, 0x10}), fc::WriteMultipleRegisters).bytes, std::size_t{8});
    }

    void assembler_findsFramesBehindGarbageAndAcrossChunks()
    {
        RtuFrameAssembler assembler;
        const TimePoint t0{std::chrono::milliseconds(100)};
        const Bytes frame = withCrc(bytes({0x02, 0x03, 0x37, 0x00, 0x00, 0x02}));
        Bytes stream = bytes({0xFF, 0xFE, 0x05, 0x01}); // impossible ids, then a 0x01 "read coils" lookalike
        stream.insert(stream.end(), frame.begin(), frame.end());
        assembler.feed(std::span(stream).first(6), t0);
        QVERIFY(!assembler.next());
        assembler.feed(std::span(stream).subspan(6), t0 + 1ms);
        const auto found = assembler.next();
        QVERIFY(found);
        QCOMPARE(found->bytes, frame);
        QCOMPARE(found->firstByte, t0);
        QCOMPARE(found->lastByte, t0 + 1ms);
        QVERIFY(assembler.empty());
        QCOMPARE(assembler.stats().discardedBytes, std::uint64_t{4});
    }

    void assembler_resyncsAfterACorruptFrame()
    {
        RtuFrameAssembler assembler;
        Bytes bad = withCrc(bytes({0x01, 0x06, 0x31, 0x00, 0x00, 0x0F}));
        bad[4] ^= 0x40;
        const Bytes good = withCrc(bytes({0x01, 0x10, 0x6F, 0x00, 0x00, 0x02, 0x04, 0x4E, 0x82, 0x00, 0x1B}));
        Bytes stream = bad;
        stream.insert(stream.end(), good.begin(), good.end());
        assembler.feed(stream, TimePoint{});
        std::optional<RtuFrameAssembler::Frame> found = assembler.next();
        if (!found)
            found = assembler.next(true);
        QVERIFY(found);
        QCOMPARE(found->bytes, good);
        QVERIFY(assembler.stats().crcErrors >= 1);
        QVERIFY(assembler.empty());
    }

    void assembler_backToBackFramesComeOutInOrder()
    {
        RtuFrameAssembler assembler;
        const Bytes a = withCrc(bytes({0x01, 0x03, 0x32, 0x00, 0x00, 0x01}));
        const Bytes b = withCrc(bytes({0x02, 0x06, 0x31, 0x00, 0x00, 0x06}));
        Bytes stream = a;
        stream.insert(stream.end(), b.begin(), b.end());
        assembler.feed(stream, TimePoint{});
        QCOMPARE(assembler.next()->bytes, a);
        QCOMPARE(assembler.next()->bytes, b);
        QVERIFY(!assembler.next());
    }

    void assembler_unknownFunctionCode_endsOnSilenceOnly()
    {
        RtuFrameAssembler assembler;
        const Bytes odd = withCrc(bytes({0x01, 0x55, 0x12, 0x34}));
        assembler.feed(odd, TimePoint{});
        QVERIFY(!assembler.next(false));
        const auto found = assembler.next(true);
        QVERIFY(found);
        QCOMPARE(found->bytes, odd);
        // A partial known frame is dropped on silence.
        assembler.feed(bytes({0x01, 0x03, 0x00}), TimePoint{});
        QVERIFY(!assembler.next(false));
        QVERIFY(!assembler.next(true));
        QVERIFY(assembler.empty());
    }

    void assembler_randomGarbage_neverLosesTheValidFrames()
    {
        std::mt19937 random(20240611u); // seeded: deterministic
        RtuFrameAssembler assembler;
        int expected = 0;
        int found = 0;
        for (int round = 0; round < 200; ++round) {
            Bytes garbage(random() % 12);
            for (auto &b : garbage)
                b = static_cast<std::uint8_t>(0xF8 + random() % 8); // ids 248-255 can never start a frame
            const Bytes frame = withCrc(bytes({int(1 + random() % 4), 0x03, 0x37, 0x00, 0x00, 0x02}));
            garbage.insert(garbage.end(), frame.begin(), frame.end());
            assembler.feed(garbage, TimePoint{});
            ++expected;
            while (auto f = assembler.next()) {
                QCOMPARE(f->bytes.size(), std::size_t{8});
                ++found;
            }
        }
        QCOMPARE(found, expected);
    }

    void mbap_roundTripAndProtocolErrors()
    {
        const Bytes adu = encodeMbapAdu(0x1234, 3, bytes({0x03, 0x32, 0x00, 0x00, 0x01}));
        QCOMPARE(adu, bytes({0x12, 0x34, 0x00, 0x00, 0x00, 0x06, 0x03, 0x03, 0x32, 0x00, 0x00, 0x01}));
        MbapStreamParser parser;
        parser.feed(std::span(adu).first(5));
        QVERIFY(!parser.next());
        parser.feed(std::span(adu).subspan(5));
        const auto parsed = parser.next();
        QVERIFY(parsed);
        QCOMPARE(parsed->transactionId, std::uint16_t{0x1234});
        QCOMPARE(parsed->unit, std::uint8_t{3});
        QCOMPARE(parsed->pdu, bytes({0x03, 0x32, 0x00, 0x00, 0x01}));
        MbapStreamParser bad;
        bad.feed(bytes({0x00, 0x01, 0x00, 0x07, 0x00, 0x02, 0x01, 0x03}));
        QVERIFY(!bad.next());
        QVERIFY(bad.failed());
    }

    void registerServer_executesAndRefuses()
    {
        MapRegisters map;
        map.words = {{0x3100, 0}, {0x6F00, 0}, {0x6F01, 0}};
        QCOMPARE(serveHoldingRegisterRequest(encodeRequestPdu(WriteSingleRegisterRequest{0x3100, 0x0F}), map),
                 bytes({0x06, 0x31, 0x00, 0x00, 0x0F}));
        QCOMPARE(map.words[0x3100], std::uint16_t{0x0F});
        QCOMPARE(serveHoldingRegisterRequest(encodeRequestPdu(WriteMultipleRegistersRequest{0x6F00, {0x4E82, 0x1B}}), map),
                 bytes({0x10, 0x6F, 0x00, 0x00, 0x02}));
        QCOMPARE(serveHoldingRegisterRequest(encodeRequestPdu(ReadHoldingRegistersRequest{0x6F00, 2}), map),
                 bytes({0x03, 0x04, 0x4E, 0x82, 0x00, 0x1B}));
        QCOMPARE(serveHoldingRegisterRequest(encodeRequestPdu(ReadHoldingRegistersRequest{0x6F01, 2}), map),
                 bytes({0x83, 0x02}));
        QCOMPARE(serveHoldingRegisterRequest(bytes({0x04, 0x00, 0x00, 0x00, 0x01}), map), bytes({0x84, 0x01}));
        QCOMPARE(serveHoldingRegisterRequest(bytes({0x2B, 0x0E, 0x01, 0x00}), map, ExceptionStyle::KincoManual),
                 bytes({0xAB, 0x01}));
    }

    void wireTiming_matchesTheFormula()
    {
        const SerialLine s19200{19200, 10};
        const SerialLine s115200{115200, 10};
        QCOMPARE(characterTime(s19200).count(), 520833LL);
        QCOMPARE(t35(s19200).count(), 1822916LL);               // 3.5 × 10 / 19200
        QCOMPARE(t35(SerialLine{19200, 11}).count(), 2005208LL);
        QCOMPARE(t35(s115200), kFixedT35);                      // fixed above 19200
        QCOMPARE(t35(SerialLine{9600, 10}).count(), 3645833LL);
        QCOMPARE(frameTime(17, s115200).count(), 1475694LL);
        // FC 0x03, 2 registers: 8 + 9 bytes; 1 ms latency.
        QCOMPARE(transactionTime(8, 9, s19200, 1ms).count(), 8854166LL + 1822916LL + 1000000LL);
        QCOMPARE(bitsPerCharacter(8, false, 1), 10);
        QCOMPARE(bitsPerCharacter(8, true, 1), 11);
        QCOMPARE(bitsPerCharacter(8, false, 2), 11);
    }

    void wireTiming_reproducesTheFourDriveCycleTable_data()
    {
        QTest::addColumn<int>("baud");
        QTest::addColumn<double>("cycleMs");
        // drives-modbus.md, "The physical limit of the bus", wire + t3.5 only, 10-bit characters.
        QTest::newRow("9600") << 9600 << 216.7;
        QTest::newRow("19200") << 19200 << 108.3;
        QTest::newRow("38400") << 38400 << 67.6;
        QTest::newRow("115200") << 115200 << 41.2;
    }
    void wireTiming_reproducesTheFourDriveCycleTable()
    {
        QFETCH(int, baud);
        QFETCH(double, cycleMs);
        const SerialLine line{baud, 10};
        // Per drive: read position (8 + 9 B) and write speed (13 + 8 B), each with two t3.5.
        const auto cycle = 4 * (pollPeriod(8, 9, line, 0ms) + pollPeriod(13, 8, line, 0ms));
        QVERIFY2(std::abs(std::chrono::duration<double, std::milli>(cycle).count() - cycleMs) < 0.06,
                 qPrintable(QString::number(std::chrono::duration<double, std::milli>(cycle).count())));
    }

    void wireTiming_requestEndAccountsForABusyLine()
    {
        const SerialLine line{19200, 10};
        const TimePoint t0{std::chrono::seconds(1)};
        // Idle line: the request ends its own wire time after the first byte.
        QCOMPARE(requestEndOnWire(t0, t0, 8, line, TimePoint{}), t0 + frameTime(8, line));
        // Busy line: it starts when the line is free.
        QCOMPARE(requestEndOnWire(t0, t0, 8, line, t0 + 5ms), t0 + 5ms + frameTime(8, line));
        // Bytes that trickled in slower than the wire: the last byte decides.
        QCOMPARE(requestEndOnWire(t0, t0 + 20ms, 8, line, TimePoint{}), t0 + 20ms);
        QCOMPARE(replyEndOnWire(t0, 9, line, 1ms), t0 + t35(line) + 1ms + frameTime(9, line));
    }
};

QTEST_GUILESS_MAIN(TestModbusCodec)
#include "test_modbus_codec.moc"
