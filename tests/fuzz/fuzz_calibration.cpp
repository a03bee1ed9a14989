// libFuzzer target: the calibration loader (core/vision/calibration fromJson of each step) on
// arbitrary bytes. The input is read as a calibration store file; its "inputs", "result" and
// "residuals" go to all four steps' readers (the digest check of the store is bypassed: it would turn
// away almost every mutation before the readers see it).
// Invariants: no crash or sanitizer report; a refused step names at least one problem; an accepted
// step writes (toJson) to JSON that reads again and writes the same.

#include "core/vision/calibration/calibration_json.h"

#include <QByteArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdint>
#include <cstdlib>

namespace {

QByteArray bytesOf(const deltapick::vision::StepJson &j)
{
    const QJsonObject all{{QStringLiteral("inputs"), j.inputs},
                          {QStringLiteral("result"), j.result},
                          {QStringLiteral("residuals"), j.residuals}};
    return QJsonDocument(all).toJson(QJsonDocument::Compact);
}

template<typename Calibration>
void check(const deltapick::vision::StepJson &json)
{
    using namespace deltapick::vision;
    Calibration c{};
    QStringList errors;
    if (!fromJson(json, c, errors)) {
        if (errors.isEmpty())
            std::abort();
        return;
    }
    const StepJson written = toJson(c);
    Calibration again{};
    QStringList againErrors;
    if (!fromJson(written, again, againErrors) || bytesOf(toJson(again)) != bytesOf(written))
        std::abort();
}

} // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    using namespace deltapick::vision;
    const QByteArray input(reinterpret_cast<const char *>(data), static_cast<qsizetype>(size));
    const QJsonDocument doc = QJsonDocument::fromJson(input);
    if (!doc.isObject())
        return 0;
    const QJsonObject o = doc.object();
    StepJson json;
    json.inputs = o.value(QLatin1String("inputs")).toObject();
    json.result = o.value(QLatin1String("result")).toObject();
    json.residuals = o.value(QLatin1String("residuals")).toObject();
    check<IntrinsicsCalibration>(json);
    check<BeltPlaneCalibration>(json);
    check<BeltMotionCalibration>(json);
    check<RegistrationCalibration>(json);
    return 0;
}
