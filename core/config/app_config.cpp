#include "core/config/app_config.h"

#include "core/config/bus_config_json.h"
#include "core/config/config_migration.h"
#include "core/config/json_fields.h"

#include <QJsonArray>
#include <QJsonDocument>

#include <cmath>

namespace deltapick::config {

using kinematics::DeltaGeometry;
using kinematics::PlatformKind;

AppConfig defaultConfig()
{
    return AppConfig{};
}

namespace {

const auto any = [](double) { return true; };
const auto positive = [](double v) { return v > 0.0; };

void readGeometry(FieldReader &root, AppConfig &c, QStringList &errors, QStringList &warnings)
{
    FieldReader g(root.object("geometry"), QStringLiteral("geometry"), errors);
    QString platform = QString::fromLatin1(kinematics::platformKindName(c.geometry.platform));
    g.string("platform", platform);
    if (const auto kind = kinematics::platformKindFromName(platform.toStdString())) {
        // Azimuths default per platform; explicit ones below override.
        const DeltaGeometry defaults = DeltaGeometry::defaultFor(*kind);
        c.geometry.platform = *kind;
        c.geometry.armAzimuth = defaults.armAzimuth;
    } else {
        errors << QStringLiteral("geometry.platform = \"%1\": must be one of paper-rigid, articulated-plate, three-arms-rotary")
                      .arg(platform);
    }
    g.number("baseRadius", c.geometry.baseRadius, positive, "must be a positive length in metres");
    g.number("platformRadius", c.geometry.platformRadius, positive, "must be a positive length in metres");
    g.number("upperArm", c.geometry.upperArm, positive, "must be a positive length in metres");
    g.number("forearm", c.geometry.forearm, positive, "must be a positive length in metres");
    g.numberArray("armAzimuth", c.geometry.armAzimuth, any, "must be a finite angle in radians");
    g.number("paperAttachmentOffset", c.geometry.paperAttachmentOffset, any, "must be finite");
    g.number("plateGearRatio", c.geometry.plateGearRatio, positive, "must be positive");
    g.number("rotaryOffset", c.geometry.rotaryOffset, any, "must be finite");
    QString branch = c.geometry.branch == kinematics::ElbowBranch::Out ? QStringLiteral("out") : QStringLiteral("in");
    g.string("elbowBranch", branch);
    if (branch == QLatin1String("out"))
        c.geometry.branch = kinematics::ElbowBranch::Out;
    else if (branch == QLatin1String("in"))
        c.geometry.branch = kinematics::ElbowBranch::In;
    else
        errors << QStringLiteral("geometry.elbowBranch = \"%1\": must be \"out\" or \"in\"").arg(branch);
    g.reportUnknown({QStringLiteral("platform"), QStringLiteral("baseRadius"), QStringLiteral("platformRadius"),
                     QStringLiteral("upperArm"), QStringLiteral("forearm"), QStringLiteral("armAzimuth"),
                     QStringLiteral("paperAttachmentOffset"), QStringLiteral("plateGearRatio"),
                     QStringLiteral("rotaryOffset"), QStringLiteral("elbowBranch")},
                    warnings);

    FieldReader l(root.object("limits"), QStringLiteral("limits"), errors);
    l.numberArray("jointMin", c.geometry.jointMin, any, "must be a finite angle in radians");
    l.numberArray("jointMax", c.geometry.jointMax, any, "must be a finite angle in radians");
    l.number("rotaryJointLimit", c.geometry.rotaryJointLimit, positive, "must be a positive angle in radians");
    l.number("toolRotationLimit", c.geometry.toolRotationLimit, positive, "must be a positive angle in radians");
    l.number("ballJointLimit", c.geometry.ballJointLimit, positive, "must be a positive angle in radians");
    l.reportUnknown({QStringLiteral("jointMin"), QStringLiteral("jointMax"), QStringLiteral("rotaryJointLimit"),
                     QStringLiteral("toolRotationLimit"), QStringLiteral("ballJointLimit")},
                    warnings);
}

void readDriveTrain(FieldReader &root, AppConfig &c, QStringList &errors, QStringList &warnings)
{
    FieldReader d(root.object("driveTrain"), QStringLiteral("driveTrain"), errors);
    auto &t = c.driveTrain;
    d.number("motorMaxRpm", t.motorMaxRpm, [](double v) { return v > 0 && v <= 20000; }, "must be in (0, 20000] rpm");
    d.number("gearRatio", t.gearRatio, [](double v) { return v >= 1 && v <= 1000; }, "must be in [1, 1000]");
    d.number("jointMaxAcceleration", t.jointMaxAcceleration, [](double v) { return v > 0 && v <= 1e4; },
             "must be in (0, 10000] rad/s²");
    d.number("jointMaxJerk", t.jointMaxJerk, [](double v) { return v > 0 && v <= 1e7; }, "must be in (0, 1e7] rad/s³");
    d.reportUnknown({QStringLiteral("motorMaxRpm"), QStringLiteral("gearRatio"), QStringLiteral("jointMaxAcceleration"),
                     QStringLiteral("jointMaxJerk")},
                    warnings);
}

QJsonArray toArray(const std::array<double, 4> &a)
{
    return QJsonArray{a[0], a[1], a[2], a[3]};
}

} // namespace

ConfigLoadResult configFromJson(const QByteArray &json)
{
    ConfigLoadResult result;
    result.config = defaultConfig();
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        result.errors << QStringLiteral("not valid JSON at byte %1: %2").arg(parseError.offset).arg(parseError.errorString());
        return result;
    }
    if (!doc.isObject()) {
        result.errors << QStringLiteral("the top level must be a JSON object");
        return result;
    }
    QJsonObject top = doc.object();
    QStringList errors, warnings;
    AppConfig c = defaultConfig();
    {
        FieldReader version(top, QStringLiteral("config"), errors);
        if (!top.contains(QStringLiteral("version"))) {
            errors << QStringLiteral("config.version: missing; this file format needs \"version\": %1").arg(kConfigVersion);
        } else {
            version.integer("version", c.version, 1, 1000000);
            if (c.version > kConfigVersion)
                errors << QStringLiteral("config.version = %1: written by a newer DeltaPick (this one reads up to %2)")
                              .arg(c.version)
                              .arg(kConfigVersion);
            else if (errors.isEmpty())
                result.fileVersion = c.version;
        }
    }
    if (result.fileVersion > 0 && result.fileVersion < kConfigVersion)
        top = migrateConfig(top, result.fileVersion);
    FieldReader root(top, QStringLiteral("config"), errors);
    readGeometry(root, c, errors, warnings);
    readDriveTrain(root, c, errors, warnings);
    bool hasBuses = false;
    const QJsonArray buses = root.array("driveBuses", &hasBuses);
    if (hasBuses)
        readDriveBuses(buses, QStringLiteral("driveBuses"), c.buses, errors, warnings);
    readControllerSection(root, c.gains, errors, warnings);
    readCameraSection(root, c.camera, errors, warnings);
    readVisionSection(root, c.detectorParamsFile, errors, warnings);
    readDeviceMode(root, c.devices, errors);
    readIoBoardSection(root, c.ioBoard, errors, warnings);
    readCellSection(root, c.cell, errors, warnings);
    root.reportUnknown({QStringLiteral("version"), QStringLiteral("geometry"), QStringLiteral("limits"),
                        QStringLiteral("driveTrain"), QStringLiteral("driveBuses"), QStringLiteral("controller"),
                        QStringLiteral("camera"), QStringLiteral("vision"), QStringLiteral("devices"),
                        QStringLiteral("ioBoard"), QStringLiteral("cell")},
                       warnings);
    if (errors.isEmpty()) {
        if (const auto e = kinematics::validate(c.geometry))
            errors << QString::fromStdString(e->message());
    }
    if (!errors.isEmpty()) {
        result.errors = errors + warnings;
        return result;
    }
    c.version = kConfigVersion;
    result.config = c;
    result.ok = true;
    result.usedDefaults = false;
    result.errors = warnings;
    return result;
}

QByteArray configToJson(const AppConfig &c)
{
    const auto &g = c.geometry;
    QJsonObject geometry{
        {QStringLiteral("platform"), QString::fromLatin1(kinematics::platformKindName(g.platform))},
        {QStringLiteral("baseRadius"), g.baseRadius},
        {QStringLiteral("platformRadius"), g.platformRadius},
        {QStringLiteral("upperArm"), g.upperArm},
        {QStringLiteral("forearm"), g.forearm},
        {QStringLiteral("armAzimuth"), toArray(g.armAzimuth)},
        {QStringLiteral("paperAttachmentOffset"), g.paperAttachmentOffset},
        {QStringLiteral("plateGearRatio"), g.plateGearRatio},
        {QStringLiteral("rotaryOffset"), g.rotaryOffset},
        {QStringLiteral("elbowBranch"), g.branch == kinematics::ElbowBranch::Out ? QStringLiteral("out") : QStringLiteral("in")},
    };
    QJsonObject limits{
        {QStringLiteral("jointMin"), toArray(g.jointMin)},
        {QStringLiteral("jointMax"), toArray(g.jointMax)},
        {QStringLiteral("rotaryJointLimit"), g.rotaryJointLimit},
        {QStringLiteral("toolRotationLimit"), g.toolRotationLimit},
        {QStringLiteral("ballJointLimit"), g.ballJointLimit},
    };
    const auto &t = c.driveTrain;
    QJsonObject driveTrain{
        {QStringLiteral("motorMaxRpm"), t.motorMaxRpm},
        {QStringLiteral("gearRatio"), t.gearRatio},
        {QStringLiteral("jointMaxAcceleration"), t.jointMaxAcceleration},
        {QStringLiteral("jointMaxJerk"), t.jointMaxJerk},
    };
    QJsonObject top{
        {QStringLiteral("version"), kConfigVersion},
        {QStringLiteral("geometry"), geometry},
        {QStringLiteral("limits"), limits},
        {QStringLiteral("driveTrain"), driveTrain},
        {QStringLiteral("driveBuses"), driveBusesToJson(c.buses)},
        {QStringLiteral("controller"), controllerToJson(c.gains)},
        {QStringLiteral("camera"), cameraToJson(c.camera)},
        {QStringLiteral("vision"), visionToJson(c.detectorParamsFile)},
        {QStringLiteral("devices"), deviceModeKey(c.devices)},
        {QStringLiteral("ioBoard"), ioBoardToJson(c.ioBoard)},
        {QStringLiteral("cell"), cellToJson(c.cell)},
    };
    return QJsonDocument(top).toJson(QJsonDocument::Indented);
}

} // namespace deltapick::config
