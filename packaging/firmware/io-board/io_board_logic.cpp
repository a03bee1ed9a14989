#include "io_board_logic.h"

namespace iofw {

namespace {

uint32_t elapsed(uint32_t nowMs, uint32_t sinceMs)
{
    return static_cast<uint32_t>(nowMs - sinceMs);
}

bool parseBit(const char *text, bool &value)
{
    uint16_t v = 0;
    if (!parseUnsigned(text, 1, v))
        return false;
    value = v != 0;
    return true;
}

} // namespace

void BoardLogic::send()
{
    const uint8_t length = m_writer.finish();
    m_sink.write(m_writer.data(), length);
}

void BoardLogic::begin(ResetCause cause, uint32_t nowMs, const Inputs &inputs)
{
    m_resetCause = cause;
    m_tripCause = TripCause::Boot;
    m_lastValidMs = nowMs;
    m_lastStatusMs = nowMs;
    m_vacuumRaw = inputs.vacuumPresent;
    m_vacuum = inputs.vacuumPresent;
    m_vacuumChangeMs = nowMs;
    m_estop = inputs.estopActive;
    m_estopInactiveSinceMs = nowMs;
    m_encoder = inputs.encoderCount;
    refreshOutputs(nowMs);
    // A reset can cut a frame in half, and the host may have opened the port in the middle of one:
    // an empty line first puts the identity frame on a line of its own.
    m_sink.write("\n", 1);
    sendIdentity();
    sendStatus(nowMs);
}

void BoardLogic::sendIdentity()
{
    m_writer.start('I');
    m_writer.number(m_boardSeq++);
    m_writer.word(kBoardName);
    m_writer.word(kFirmwareVersion);
    m_writer.number(kProtocolVersion);
    m_writer.word(resetCauseName(m_resetCause));
    send();
}

void BoardLogic::sendStatus(uint32_t nowMs)
{
    uint32_t age = elapsed(nowMs, m_lastValidMs);
    if (age > 65535u)
        age = 65535u;
    m_writer.start('S');
    m_writer.number(m_boardSeq++);
    m_writer.field("ENC=", m_encoder);
    m_writer.field("VAC=", m_vacuum ? 1 : 0);
    m_writer.field("EST=", m_estop ? 1 : 0);
    m_writer.field("TRIP=", tripped() ? 1 : 0);
    m_writer.field("CAUSE=", tripCauseName(m_tripCause));
    m_writer.field("SPD=", static_cast<int32_t>(tripped() ? 0 : m_speedPermille));
    m_writer.field("VLV=", m_outputs.valve ? 1 : 0);
    m_writer.field("LAMP=", m_lampRequest ? 1 : 0);
    m_writer.field("AGE=", static_cast<int32_t>(age));
    m_writer.field("WDT=", static_cast<int32_t>(m_config.linkTimeoutMs));
    m_writer.field("ERR=", static_cast<int32_t>(m_rejected));
    send();
    m_lastStatusMs = nowMs;
    m_statusDue = false;
}

void BoardLogic::nak(int16_t seq, NakReason reason)
{
    ++m_rejected;
    m_writer.start('N');
    if (seq < 0)
        m_writer.word("-");
    else
        m_writer.number(static_cast<uint32_t>(seq));
    m_writer.word(nakReasonName(reason));
    send();
}

void BoardLogic::ack(const Frame &frame)
{
    m_writer.start('A');
    m_writer.number(frame.seq);
    m_writer.word(frame.command);
}

void BoardLogic::ackFinish()
{
    send();
}

void BoardLogic::trip(TripCause cause, uint32_t nowMs)
{
    if (tripped())
        return; // the first cause is kept until CLEAR
    m_tripCause = cause;
    m_speedPermille = 0;
    if (m_config.valveSafe == ValveSafeState::Off)
        m_valve = false;
    refreshOutputs(nowMs);
    m_statusDue = true;
}

void BoardLogic::receive(uint8_t byte, uint32_t nowMs)
{
    switch (m_reader.push(byte, nowMs)) {
    case LineReader::Event::Line:
        handleLine(m_reader.line(), m_reader.length(), nowMs);
        break;
    case LineReader::Event::Overflow:
        nak(-1, NakReason::Long);
        break;
    case LineReader::Event::Truncated:
        nak(-1, NakReason::Trunc);
        break;
    case LineReader::Event::None:
        break;
    }
}

void BoardLogic::handleLine(char *line, uint8_t length, uint32_t nowMs)
{
    Frame frame;
    switch (parseFrame(line, length, frame)) {
    case ParseResult::Empty:
        return;
    case ParseResult::BadFrame:
        nak(-1, NakReason::Frame);
        return;
    case ParseResult::BadCrc:
        nak(-1, NakReason::Crc);
        return;
    case ParseResult::BadArgs:
        m_lastValidMs = nowMs;
        nak(frame.seq, NakReason::Arg);
        return;
    case ParseResult::Ok:
        m_lastValidMs = nowMs;
        execute(frame, nowMs);
        return;
    }
}

void BoardLogic::execute(const Frame &frame, uint32_t nowMs)
{
    const char *cmd = frame.command;
    const int16_t seq = frame.seq;
    if (textEquals(cmd, "PING")) {
        if (frame.argCount != 0)
            return nak(seq, NakReason::Arg);
        ack(frame);
        return ackFinish();
    }
    if (textEquals(cmd, "SPEED")) {
        uint16_t permille = 0;
        if (frame.argCount != 1 || !parseUnsigned(frame.args[0], kMaxSpeedPermille, permille))
            return nak(seq, NakReason::Arg);
        if (tripped())
            return nak(seq, NakReason::Tripped);
        m_speedPermille = permille;
        refreshOutputs(nowMs);
        ack(frame);
        m_writer.number(permille);
        return ackFinish();
    }
    if (textEquals(cmd, "VALVE")) {
        bool on = false;
        if (frame.argCount != 1 || !parseBit(frame.args[0], on))
            return nak(seq, NakReason::Arg);
        if (tripped())
            return nak(seq, NakReason::Tripped);
        m_valve = on;
        refreshOutputs(nowMs);
        ack(frame);
        m_writer.number(on ? 1u : 0u);
        return ackFinish();
    }
    if (textEquals(cmd, "LAMP")) {
        bool on = false;
        if (frame.argCount != 1 || !parseBit(frame.args[0], on))
            return nak(seq, NakReason::Arg);
        m_lampRequest = on;
        refreshOutputs(nowMs);
        ack(frame);
        m_writer.number(on ? 1u : 0u);
        return ackFinish();
    }
    if (textEquals(cmd, "CLEAR")) {
        if (frame.argCount != 0)
            return nak(seq, NakReason::Arg);
        if (m_estop)
            return nak(seq, NakReason::EStop);
        const bool wasTripped = tripped();
        m_tripCause = TripCause::None;
        refreshOutputs(nowMs);
        ack(frame);
        ackFinish();
        if (wasTripped)
            sendStatus(nowMs);
        return;
    }
    if (textEquals(cmd, "STATUS")) {
        if (frame.argCount != 0)
            return nak(seq, NakReason::Arg);
        ack(frame);
        ackFinish();
        return sendStatus(nowMs);
    }
    if (textEquals(cmd, "HELLO")) {
        if (frame.argCount != 0)
            return nak(seq, NakReason::Arg);
        ack(frame);
        m_writer.word(kBoardName);
        m_writer.word(kFirmwareVersion);
        m_writer.number(kProtocolVersion);
        m_writer.word(resetCauseName(m_resetCause));
        return ackFinish();
    }
    if (textEquals(cmd, "CONFIG"))
        return executeConfig(frame);
    if (textEquals(cmd, "TEST")) {
        if (frame.argCount != 1 || !textEquals(frame.args[0], "WDT"))
            return nak(seq, NakReason::Arg);
        if (!tripped())
            return nak(seq, NakReason::State);
        ack(frame);
        m_writer.word("WDT");
        ackFinish();
        m_feedWatchdog = false;
        return;
    }
    nak(seq, NakReason::Cmd);
}

void BoardLogic::executeConfig(const Frame &frame)
{
    const int16_t seq = frame.seq;
    if (frame.argCount != 2)
        return nak(seq, NakReason::Arg);
    const char *key = frame.args[0];
    const char *value = frame.args[1];
    if (textEquals(key, "WDT")) {
        uint16_t ms = 0;
        if (!parseUnsigned(value, Config::kMaxLinkTimeoutMs, ms) || ms < Config::kMinLinkTimeoutMs)
            return nak(seq, NakReason::Arg);
        m_config.linkTimeoutMs = ms;
    } else if (textEquals(key, "STATUS")) {
        uint16_t ms = 0;
        if (!parseUnsigned(value, Config::kMaxStatusPeriodMs, ms)
            || (ms != 0 && ms < Config::kMinStatusPeriodMs))
            return nak(seq, NakReason::Arg);
        m_config.statusPeriodMs = ms;
    } else if (textEquals(key, "SAFE")) {
        if (textEquals(value, "OFF"))
            m_config.valveSafe = ValveSafeState::Off;
        else if (textEquals(value, "KEEP"))
            m_config.valveSafe = ValveSafeState::Keep;
        else
            return nak(seq, NakReason::Arg);
    } else if (textEquals(key, "ENC")) {
        if (textEquals(value, "QUAD"))
            m_config.encoderMode = EncoderMode::Quadrature;
        else if (textEquals(value, "PULSE"))
            m_config.encoderMode = EncoderMode::Pulse;
        else
            return nak(seq, NakReason::Arg);
    } else {
        return nak(seq, NakReason::Arg);
    }
    ack(frame);
    m_writer.word(key);
    m_writer.word(value);
    ackFinish();
}

void BoardLogic::debounce(uint32_t nowMs, const Inputs &inputs)
{
    if (inputs.vacuumPresent != m_vacuumRaw) {
        m_vacuumRaw = inputs.vacuumPresent;
        m_vacuumChangeMs = nowMs;
    }
    if (m_vacuumRaw != m_vacuum && elapsed(nowMs, m_vacuumChangeMs) >= kVacuumDebounceMs) {
        m_vacuum = m_vacuumRaw;
        m_statusDue = true;
    }

    if (inputs.estopActive) {
        m_estopInactiveSinceMs = nowMs;
        if (!m_estop) {
            m_estop = true;
            m_statusDue = true;
        }
    } else if (m_estop && elapsed(nowMs, m_estopInactiveSinceMs) >= kEStopReleaseMs) {
        m_estop = false;
        m_statusDue = true;
    }
    m_encoder = inputs.encoderCount;
}

void BoardLogic::refreshOutputs(uint32_t nowMs)
{
    const uint32_t permille = tripped() ? 0u : m_speedPermille;
    m_outputs.pwmCounts = static_cast<uint16_t>(
        (permille * Outputs::kPwmFullScale + kMaxSpeedPermille / 2) / kMaxSpeedPermille);
    m_outputs.valve = m_valve;
    if (m_estop)
        m_outputs.lamp = (nowMs / kEStopBlinkHalfMs) % 2u == 0;
    else if (tripped())
        m_outputs.lamp = (nowMs / kTripBlinkHalfMs) % 2u == 0;
    else
        m_outputs.lamp = m_lampRequest;
}

void BoardLogic::update(uint32_t nowMs, const Inputs &inputs)
{
    switch (m_reader.poll(nowMs)) {
    case LineReader::Event::Overflow:
        nak(-1, NakReason::Long);
        break;
    case LineReader::Event::Truncated:
        nak(-1, NakReason::Trunc);
        break;
    case LineReader::Event::Line:
    case LineReader::Event::None:
        break;
    }
    debounce(nowMs, inputs);
    if (m_estop)
        trip(TripCause::EStop, nowMs);
    if (!tripped() && elapsed(nowMs, m_lastValidMs) >= m_config.linkTimeoutMs)
        trip(TripCause::Link, nowMs);
    refreshOutputs(nowMs);
    if (m_statusDue
        || (m_config.statusPeriodMs != 0
            && elapsed(nowMs, m_lastStatusMs) >= m_config.statusPeriodMs))
        sendStatus(nowMs);
}

} // namespace iofw
