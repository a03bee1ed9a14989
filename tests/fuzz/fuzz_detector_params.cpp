// libFuzzer target: the detector parameters loader (core/vision paramsFromJson) on arbitrary bytes.
// Invariants: no crash or sanitizer report; a refused document carries at least one message; accepted
// parameters save (paramsToJson) to a document that loads again and saves to the same bytes.

#include "core/vision/detector_params_io.h"

#include <QByteArray>

#include <cstdint>
#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace deltapick::vision;
    const QByteArray input(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const ParamsLoadResult loaded = paramsFromJson(input);
    if (!loaded.ok) {
        if (loaded.errors.isEmpty())
            std::abort();
        return 0;
    }
    const QByteArray saved = paramsToJson(loaded.params);
    const ParamsLoadResult again = paramsFromJson(saved);
    if (!again.ok || paramsToJson(again.params) != saved)
        std::abort();
    return 0;
}
