#include "core/modbus/mbap_frame.h"

namespace deltapick::modbus {

Bytes encodeMbapAdu(std::uint16_t transactionId, std::uint8_t unit, std::span<const std::uint8_t> pdu)
{
    Bytes out;
    out.reserve(kMbapHeaderSize + pdu.size());
    appendWordBe(out, transactionId);
    appendWordBe(out, 0);
    appendWordBe(out, static_cast<std::uint16_t>(pdu.size() + 1));
    out.push_back(unit);
    out.insert(out.end(), pdu.begin(), pdu.end());
    return out;
}

void MbapStreamParser::feed(std::span<const std::uint8_t> bytes)
{
    if (!m_failed)
        m_buffer.insert(m_buffer.end(), bytes.begin(), bytes.end());
}

std::optional<MbapAdu> MbapStreamParser::next()
{
    if (m_failed || m_buffer.size() < kMbapHeaderSize)
        return std::nullopt;
    const std::span<const std::uint8_t> buffer(m_buffer);
    const std::uint16_t protocol = readWordBe(buffer, 2);
    const std::size_t length = readWordBe(buffer, 4);
    if (protocol != 0 || length < 2 || length > kMaxMbapLength) {
        m_failed = true;
        m_buffer.clear();
        return std::nullopt;
    }
    const std::size_t total = 6 + length;
    if (m_buffer.size() < total)
        return std::nullopt;
    MbapAdu adu;
    adu.transactionId = readWordBe(buffer, 0);
    adu.unit = buffer[6];
    adu.pdu.assign(m_buffer.begin() + 7, m_buffer.begin() + static_cast<std::ptrdiff_t>(total));
    m_buffer.erase(m_buffer.begin(), m_buffer.begin() + static_cast<std::ptrdiff_t>(total));
    return adu;
}

} // namespace deltapick::modbus
