#include "core/config/cell_sections.h"

#include "core/config/json_fields.h"

#include <QJsonArray>

#include <cmath>

namespace deltapick::config {

namespace {

QJsonArray poseToJson(const std::array<double, 4> &p)
{
    return QJsonArray{p[0], p[1], p[2], p[3]};
}

bool finiteMetres(double v) { return std::isfinite(v) && std::abs(v) <= 10.0; }

void readBool(FieldReader &r, const QJsonObject &object, const char *key, bool &value)
{
    const QJsonValue v = object.value(QLatin1String(key));
    if (v.isUndefined())
        return;
    if (!v.isBool())
        r.reject(key, v, QStringLiteral("must be true or false"));
    else
        value = v.toBool();
}

} // namespace

QString deviceModeKey(DeviceMode mode)
{
    return mode == DeviceMode::Hardware ? QStringLiteral("hardware") : QStringLiteral("virtual");
}

std::optional<DeviceMode> deviceModeFromKey(const QString &key)
{
    if (key == QLatin1String("virtual"))
        return DeviceMode::Virtual;
    if (key == QLatin1String("hardware"))
        return DeviceMode::Hardware;
    return std::nullopt;
}

void readDeviceMode(FieldReader &root, DeviceMode &mode, QStringList &errors)
{
    const qsizetype before = errors.size();
    QString key = deviceModeKey(mode);
    root.string("devices", key);
    if (errors.size() != before)
        return;
    if (const auto m = deviceModeFromKey(key))
        mode = *m;
    else
        root.reject("devices", QJsonValue(key), QStringLiteral("must be \"virtual\" or \"hardware\""));
}

void readIoBoardSection(FieldReader &root, IoBoardConfig &io, QStringList &errors, QStringList &warnings)
{
    FieldReader r(root.object("ioBoard"), QStringLiteral("ioBoard"), errors);
    QString port = io.portName;
    r.string("portName", port);
    if (port.trimmed().isEmpty())
        r.reject("portName", QJsonValue(port), QStringLiteral("must name the IO board's serial port"));
    else
        io.portName = port;
    r.integer("baud", io.baud, 1200, 4000000);
    r.integer("statusPeriodMs", io.statusPeriodMs, 20, 5000);
    r.reportUnknown({QStringLiteral("portName"), QStringLiteral("baud"), QStringLiteral("statusPeriodMs")}, warnings);
}

void readCellSection(FieldReader &root, CellSiteConfig &cell, QStringList &errors, QStringList &warnings)
{
    const QJsonObject object = root.object("cell");
    FieldReader r(object, QStringLiteral("cell"), errors);
    r.number("fullScaleBeltSpeed", cell.fullScaleBeltSpeed, [](double v) { return v > 0 && v <= 10; },
             "must be in (0, 10] m/s");
    const double fullScale = cell.fullScaleBeltSpeed;
    r.number("beltSpeed", cell.beltSpeed, [fullScale](double v) { return v > 0 && v <= fullScale; },
             "must be > 0 and at most fullScaleBeltSpeed m/s");
    readBool(r, object, "vacuumSwitchFitted", cell.vacuumSwitchFitted);
    r.number("beltWidth", cell.beltWidth, [](double v) { return v > 0 && v <= 10; }, "must be in (0, 10] m");
    r.numberArray("waitPose", cell.waitPose, finiteMetres, "must be a finite pose [x, y, z m, φ rad] within 10 m");
    r.string("calibrationDirectory", cell.calibrationDirectory);
    bool hasBins = false;
    const QJsonArray bins = r.array("bins", &hasBins);
    if (hasBins) {
        QVector<BinConfig> read;
        for (qsizetype i = 0; i < bins.size(); ++i) {
            const QString prefix = QStringLiteral("cell.bins[%1]").arg(i);
            if (!bins.at(i).isObject()) {
                errors << QStringLiteral("%1 = %2: must be an object {\"name\", \"pose\"}").arg(prefix, showJson(bins.at(i)));
                continue;
            }
            FieldReader b(bins.at(i).toObject(), prefix, errors);
            BinConfig bin;
            bin.name = QStringLiteral("bin %1").arg(i + 1);
            b.string("name", bin.name);
            b.numberArray("pose", bin.pose, finiteMetres, "must be a finite pose [x, y, z m, φ rad] within 10 m");
            b.reportUnknown({QStringLiteral("name"), QStringLiteral("pose")}, warnings);
            read.push_back(bin);
        }
        if (bins.isEmpty())
            r.reject("bins", QJsonValue(bins), QStringLiteral("must list at least one bin"));
        else
            cell.bins = read;
    }
    r.reportUnknown({QStringLiteral("beltSpeed"), QStringLiteral("fullScaleBeltSpeed"), QStringLiteral("vacuumSwitchFitted"),
                     QStringLiteral("beltWidth"),
                     QStringLiteral("waitPose"), QStringLiteral("bins"), QStringLiteral("calibrationDirectory")},
                    warnings);
}

QJsonObject ioBoardToJson(const IoBoardConfig &io)
{
    return QJsonObject{{QStringLiteral("portName"), io.portName},
                       {QStringLiteral("baud"), io.baud},
                       {QStringLiteral("statusPeriodMs"), io.statusPeriodMs}};
}

QJsonObject cellToJson(const CellSiteConfig &cell)
{
    QJsonArray bins;
    for (const BinConfig &b : cell.bins)
        bins.append(QJsonObject{{QStringLiteral("name"), b.name}, {QStringLiteral("pose"), poseToJson(b.pose)}});
    return QJsonObject{{QStringLiteral("beltSpeed"), cell.beltSpeed},
                       {QStringLiteral("fullScaleBeltSpeed"), cell.fullScaleBeltSpeed},
                       {QStringLiteral("vacuumSwitchFitted"), cell.vacuumSwitchFitted},
                       {QStringLiteral("beltWidth"), cell.beltWidth},
                       {QStringLiteral("waitPose"), poseToJson(cell.waitPose)},
                       {QStringLiteral("bins"), bins},
                       {QStringLiteral("calibrationDirectory"), cell.calibrationDirectory}};
}

} // namespace deltapick::config
