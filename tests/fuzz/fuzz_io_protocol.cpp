// libFuzzer target: the desktop-side IO-board framer and parser (core/io) on arbitrary bytes.
// Invariants: no crash or sanitizer report; lines never exceed the framer's bound; a frame is only
// accepted when its CRC matches; an accepted frame re-encodes to the same CRC.

#include "core/io/io_crc16.h"
#include "core/io/io_line_framer.h"
#include "core/io/io_protocol.h"

#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace deltapick::io;
    IoLineFramer framer(kMaxBoardLineLength);
    // Feed in two chunks so that the split point is exercised too.
    const std::string_view all(reinterpret_cast<const char *>(data), size);
    const std::size_t half = size / 2;
    framer.feed(all.substr(0, half));
    framer.feed(all.substr(half));
    while (const auto line = framer.next()) {
        if (line->size() > kMaxBoardLineLength)
            std::abort();
        const ParseResult result = parseBoardLine(*line);
        if (!result.frame)
            continue;
        const std::string_view body = std::string_view(*line).substr(0, line->size() - 5);
        const std::string reencoded = encodeFrame(body);
        const std::uint16_t crc = ioCrc16(body);
        if (std::strtoul(line->substr(line->size() - 4).c_str(), nullptr, 16) != crc)
            std::abort();
        if (reencoded.size() != line->size() + 1)
            std::abort();
    }
    return 0;
}
