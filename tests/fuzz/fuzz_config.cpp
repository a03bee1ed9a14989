// libFuzzer target: the configuration loader (core/config configFromJson) on arbitrary bytes.
// Invariants: no crash or sanitizer report; a refused document carries at least one message; an
// accepted one saves (configToJson) to a document that loads again and saves to the same bytes.

#include "core/config/app_config.h"

#include <QByteArray>

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace deltapick::config;
    const QByteArray input(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const ConfigLoadResult loaded = configFromJson(input);
    if (!loaded.ok) {
        if (loaded.errors.isEmpty())
            std::abort();
        return 0;
    }
    const QByteArray saved = configToJson(loaded.config);
    const ConfigLoadResult again = configFromJson(saved);
    if (!again.ok || configToJson(again.config) != saved)
        std::abort();
    return 0;
}
