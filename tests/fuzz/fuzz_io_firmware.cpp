// libFuzzer target: the IO-board firmware's receive path (packaging/firmware/io-board), compiled for
// the host. The input is a byte stream with a time step after each byte taken from the input
// itself, so idle timeouts, the link watchdog and status frames are exercised as well.
// Invariants: no crash or sanitizer report; every frame the firmware writes is a bounded line.

#include "io_board_logic.h"

#include <cstdint>
#include <cstdlib>

namespace {

class CheckingSink final : public iofw::Sink
{
public:
    void write(const char *data, uint8_t length) override
    {
        if (length == 0 || length > iofw::LineWriter::kCapacity || data[length - 1] != '\n')
            std::abort();
        for (uint8_t i = 0; i + 1 < length; ++i) {
            if (data[i] < ' ' || data[i] > '~')
                std::abort();
        }
    }
};

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    CheckingSink sink;
    iofw::BoardLogic logic(sink);
    iofw::Inputs inputs;
    uint32_t now = 0;
    logic.begin(iofw::ResetCause::PowerOn, now, inputs);
    for (std::size_t i = 0; i < size; ++i) {
        const std::uint8_t byte = data[i];
        logic.receive(byte, now);
        // Low bits of every 8th byte decide how much time passes, and flip the inputs.
        if (i % 8 == 7) {
            now += byte & 0x3Fu;
            inputs.vacuumPresent = (byte & 0x40u) != 0;
            inputs.estopActive = (byte & 0x80u) != 0 && (i % 64 == 63);
            inputs.encoderCount += static_cast<int8_t>(byte);
        }
        logic.update(now, inputs);
        if (logic.outputs().pwmCounts > iofw::Outputs::kPwmFullScale)
            std::abort();
    }
    return 0;
}
