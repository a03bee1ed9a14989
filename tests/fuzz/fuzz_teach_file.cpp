// libFuzzer target: the teach-point loader (core/teach teachFromJson) on arbitrary bytes.
// Invariants: no crash or sanitizer report; a refused document carries at least one message; an
// accepted document saves (teachToJson) to one that loads again and saves to the same bytes.

#include "core/teach/teach_file.h"

#include <QByteArray>

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace deltapick::teach;
    const QByteArray input(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const auto loaded = teachFromJson(input);
    if (!loaded.ok) {
        if (loaded.errors.isEmpty())
            std::abort();
        return 0;
    }
    const QByteArray saved = teachToJson(loaded.document);
    const auto again = teachFromJson(saved);
    if (!again.ok || teachToJson(again.document) != saved)
        std::abort();
    return 0;
}
