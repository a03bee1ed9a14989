#include "core/config/device_sections.h"

#include "core/config/json_fields.h"

#include <QDir>
#include <QFileInfo>

#include <array>
#include <utility>

namespace deltapick::config {

using control::ControlLaw;

namespace {

const std::array<std::pair<ControlLaw, const char *>, 5> kLawKeys{{
    {ControlLaw::P, "p"},
    {ControlLaw::PdRaw, "pd-raw"},
    {ControlLaw::PdFiltered, "pd-filtered"},
    {ControlLaw::Pid, "pid"},
    {ControlLaw::FeedForwardPid, "ff-pid"},
}};

} // namespace

QString defaultDetectorParamsFile()
{
    return QStringLiteral("detector-params.json");
}

QString controlLawKey(ControlLaw law)
{
    for (const auto &[l, key] : kLawKeys) {
        if (l == law)
            return QString::fromLatin1(key);
    }
    return QStringLiteral("ff-pid");
}

std::optional<ControlLaw> controlLawFromKey(const QString &key)
{
    for (const auto &[l, k] : kLawKeys) {
        if (key == QLatin1String(k))
            return l;
    }
    return std::nullopt;
}

void readControllerSection(FieldReader &root, control::ControllerGains &gains, QStringList &errors, QStringList &warnings)
{
    FieldReader r(root.object("controller"), QStringLiteral("controller"), errors);
    QString law = controlLawKey(gains.law);
    r.string("law", law);
    if (const auto parsed = controlLawFromKey(law))
        gains.law = *parsed;
    else
        r.reject("law", QJsonValue(law), QStringLiteral("must be one of p, pd-raw, pd-filtered, pid, ff-pid"));
    r.number("kp", gains.kp, [](double v) { return v >= 0 && v <= 1e4; }, "must be in [0, 10000] 1/s");
    r.number("ki", gains.ki, [](double v) { return v >= 0 && v <= 1e5; }, "must be in [0, 100000] 1/s²");
    r.number("kd", gains.kd, [](double v) { return v >= 0 && v <= 100; }, "must be in [0, 100]");
    r.number("derivativeTau", gains.derivativeTau, [](double v) { return v >= 0 && v <= 1; }, "must be in [0, 1] s");
    r.number("maxVelocity", gains.maxVelocity, [](double v) { return v >= 0 && v <= 100; },
             "must be in [0, 100] rad/s (0 = no clamp)");
    r.number("integralLimit", gains.integralLimit, [](double v) { return v >= 0 && v <= 10; },
             "must be in [0, 10] rad·s (0 = no bound)");
    r.integer("delayCycles", gains.delayCycles, 0, 3);
    r.reportUnknown({QStringLiteral("law"), QStringLiteral("kp"), QStringLiteral("ki"), QStringLiteral("kd"),
                     QStringLiteral("derivativeTau"), QStringLiteral("maxVelocity"), QStringLiteral("integralLimit"),
                     QStringLiteral("delayCycles")},
                    warnings);
}

void readCameraSection(FieldReader &root, CameraConfig &camera, QStringList &errors, QStringList &warnings)
{
    FieldReader r(root.object("camera"), QStringLiteral("camera"), errors);
    r.integer("deviceIndex", camera.deviceIndex, 0, 63);
    r.string("devicePath", camera.devicePath);
    const qsizetype before = errors.size();
    r.integer("width", camera.width, 0, 16384);
    r.integer("height", camera.height, 0, 16384);
    if (errors.size() == before && (camera.width == 0) != (camera.height == 0))
        r.reject(camera.width == 0 ? "width" : "height", QJsonValue(0),
                 QStringLiteral("width and height are both 0 (the driver's default) or both set"));
    r.number("fps", camera.fps, [](double v) { return v > 0 && v <= 1000; }, "must be in (0, 1000] frames per second");
    r.reportUnknown({QStringLiteral("deviceIndex"), QStringLiteral("devicePath"), QStringLiteral("width"),
                     QStringLiteral("height"), QStringLiteral("fps")},
                    warnings);
}

void readVisionSection(FieldReader &root, QString &detectorParamsFile, QStringList &errors, QStringList &warnings)
{
    FieldReader r(root.object("vision"), QStringLiteral("vision"), errors);
    QString file = detectorParamsFile;
    r.string("detectorParams", file);
    if (file.trimmed().isEmpty())
        r.reject("detectorParams", QJsonValue(file), QStringLiteral("must name the colour-class file"));
    else
        detectorParamsFile = file;
    r.reportUnknown({QStringLiteral("detectorParams")}, warnings);
}

QJsonObject controllerToJson(const control::ControllerGains &g)
{
    return QJsonObject{
        {QStringLiteral("law"), controlLawKey(g.law)},
        {QStringLiteral("kp"), g.kp},
        {QStringLiteral("ki"), g.ki},
        {QStringLiteral("kd"), g.kd},
        {QStringLiteral("derivativeTau"), g.derivativeTau},
        {QStringLiteral("maxVelocity"), g.maxVelocity},
        {QStringLiteral("integralLimit"), g.integralLimit},
        {QStringLiteral("delayCycles"), g.delayCycles},
    };
}

QJsonObject cameraToJson(const CameraConfig &c)
{
    return QJsonObject{
        {QStringLiteral("deviceIndex"), c.deviceIndex},
        {QStringLiteral("devicePath"), c.devicePath},
        {QStringLiteral("width"), c.width},
        {QStringLiteral("height"), c.height},
        {QStringLiteral("fps"), c.fps},
    };
}

QJsonObject visionToJson(const QString &detectorParamsFile)
{
    return QJsonObject{{QStringLiteral("detectorParams"), detectorParamsFile}};
}

QString resolveDetectorParamsPath(const QString &configPath, const QString &file)
{
    if (QFileInfo(file).isAbsolute())
        return QDir::cleanPath(file);
    const QString folder = configPath.isEmpty() ? QDir::currentPath() : QFileInfo(configPath).absolutePath();
    return QDir::cleanPath(QDir(folder).filePath(file));
}

} // namespace deltapick::config
