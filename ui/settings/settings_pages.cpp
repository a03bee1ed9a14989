#include "ui/settings/settings_pages.h"

#include "ui/settings/form_page.h"

#include <QLocale>

namespace deltapick::ui {

using config::AppConfig;

namespace {

QString busKey(qsizetype b, const char *field)
{
    return QStringLiteral("driveBuses[%1].%2").arg(b).arg(QLatin1String(field));
}

QString driveKey(qsizetype b, qsizetype d, const char *field)
{
    return QStringLiteral("driveBuses[%1].drives[%2].%3").arg(b).arg(d).arg(QLatin1String(field));
}

/// A number field bound to a double member reached through `at`.
template <typename At>
void number(FormPage &page, const QString &key, const QString &label, const QString &unit, At at)
{
    page.addNumber(key, label, unit, [at](const AppConfig &c) { return at(c); },
                   [at](AppConfig &c, double v) { at(c) = v; });
}

template <typename At>
void integer(FormPage &page, const QString &key, const QString &label, const QString &unit, At at)
{
    page.addInteger(key, label, unit, [at](const AppConfig &c) { return at(c); },
                    [at](AppConfig &c, int v) { at(c) = v; });
}

} // namespace

QString SettingsPages::portKey(qsizetype bus)
{
    return busKey(bus, "portName");
}

QStringList SettingsPages::portSuggestions(const QVector<drivebus::SerialPortCandidate> &ports)
{
    QStringList out;
    for (const auto &p : ports)
        out << p.systemLocation;
    return out;
}

void SettingsPages::addDriveBuses(FormPage &page, const QVector<drivebus::DriveBusConfig> &buses, const QStringList &ports)
{
    const QStringList bauds{QStringLiteral("9600"), QStringLiteral("19200"), QStringLiteral("38400"), QStringLiteral("57600"),
                            QStringLiteral("115200"), QStringLiteral("230400"), QStringLiteral("460800")};
    for (qsizetype b = 0; b < buses.size(); ++b) {
        page.addSection(tr("Drive bus %1").arg(b + 1));
        page.addText(busKey(b, "name"), tr("Name"), [b](const AppConfig &c) { return c.buses[b].name; },
                     [b](AppConfig &c, QString v) { c.buses[b].name = v; });
        page.addChoice(busKey(b, "transport"), tr("Transport"),
                       {{tr("Modbus RTU (serial)"), QStringLiteral("rtu")}, {tr("Modbus TCP gateway"), QStringLiteral("tcp")}},
                       [b](const AppConfig &c) { return config::busTransportName(c.buses[b].transport); },
                       [b](AppConfig &c, const QString &v) {
                           c.buses[b].transport = v == QLatin1String("tcp") ? drivebus::BusTransport::Tcp
                                                                             : drivebus::BusTransport::RtuSerial;
                       });
        page.addSuggested(
            portKey(b), tr("Serial port"), ports, [b](const AppConfig &c) { return c.buses[b].portName; },
            [b](AppConfig &c, const QString &v) {
                c.buses[b].portName = v;
                return QString();
            },
            [](const QString &path) { return drivebus::validatePortPath(path); });
        page.addSuggested(
            busKey(b, "baud"), tr("Baud rate"), bauds, [b](const AppConfig &c) { return QString::number(c.buses[b].baud); },
            [b](AppConfig &c, const QString &v) {
                bool ok = false;
                const int baud = QLocale::c().toInt(v, &ok);
                if (!ok)
                    return tr("not a whole number");
                c.buses[b].baud = baud;
                return QString();
            });
        page.addChoice(busKey(b, "parity"), tr("Parity"),
                       {{tr("none"), QStringLiteral("N")}, {tr("even"), QStringLiteral("E")}, {tr("odd"), QStringLiteral("O")}},
                       [b](const AppConfig &c) { return QString(QLatin1Char(c.buses[b].parity)); },
                       [b](AppConfig &c, const QString &v) { c.buses[b].parity = v.isEmpty() ? 'N' : v.front().toLatin1(); });
        integer(page, busKey(b, "dataBits"), tr("Data bits"), {}, [b](auto &c) -> auto & { return c.buses[b].dataBits; });
        integer(page, busKey(b, "stopBits"), tr("Stop bits"), {}, [b](auto &c) -> auto & { return c.buses[b].stopBits; });
        integer(page, busKey(b, "timeoutMs"), tr("Reply timeout"), tr("ms"),
                [b](auto &c) -> auto & { return c.buses[b].timeoutMs; });
        integer(page, busKey(b, "retries"), tr("Retries"), {}, [b](auto &c) -> auto & { return c.buses[b].retries; });
        page.addText(busKey(b, "host"), tr("TCP gateway host"), [b](const AppConfig &c) { return c.buses[b].host; },
                     [b](AppConfig &c, QString v) { c.buses[b].host = v; });
        integer(page, busKey(b, "tcpPort"), tr("TCP port"), {}, [b](auto &c) -> auto & { return c.buses[b].tcpPort; });
        for (qsizetype d = 0; d < buses[b].drives.size(); ++d) {
            integer(page, driveKey(b, d, "slaveId"), tr("Drive %1 slave ID").arg(d + 1), {},
                    [b, d](auto &c) -> auto & { return c.buses[b].drives[d].slaveId; });
            integer(page, driveKey(b, d, "joint"), tr("Drive %1 moves joint").arg(d + 1), tr("(0-based)"),
                    [b, d](auto &c) -> auto & { return c.buses[b].drives[d].joint; });
        }
    }
}

void SettingsPages::addGeometry(FormPage &page)
{
    page.addSection(tr("Mechanism"));
    page.addChoice(QStringLiteral("geometry.platform"), tr("Platform"),
                   {{tr("paper rigid plate"), QStringLiteral("paper-rigid")},
                    {tr("articulated plate"), QStringLiteral("articulated-plate")},
                    {tr("three arms + rotary axis"), QStringLiteral("three-arms-rotary")}},
                   [](const AppConfig &c) { return QString::fromLatin1(kinematics::platformKindName(c.geometry.platform)); },
                   [](AppConfig &c, const QString &v) {
                       if (const auto kind = kinematics::platformKindFromName(v.toStdString()))
                           c.geometry.platform = *kind;
                   });
    const QString m = tr("m"), rad = tr("rad");
    number(page, QStringLiteral("geometry.baseRadius"), tr("Base radius R1"), m, [](auto &c) -> auto & { return c.geometry.baseRadius; });
    number(page, QStringLiteral("geometry.platformRadius"), tr("Platform radius R2"), m,
           [](auto &c) -> auto & { return c.geometry.platformRadius; });
    number(page, QStringLiteral("geometry.upperArm"), tr("Upper arm L1"), m, [](auto &c) -> auto & { return c.geometry.upperArm; });
    number(page, QStringLiteral("geometry.forearm"), tr("Forearm L2"), m, [](auto &c) -> auto & { return c.geometry.forearm; });
    for (std::size_t i = 0; i < 4; ++i)
        number(page, QStringLiteral("geometry.armAzimuth[%1]").arg(i), tr("Arm %1 azimuth").arg(i + 1), rad,
               [i](auto &c) -> auto & { return c.geometry.armAzimuth[i]; });
    number(page, QStringLiteral("geometry.paperAttachmentOffset"), tr("Attachment offset β"), rad,
           [](auto &c) -> auto & { return c.geometry.paperAttachmentOffset; });
    number(page, QStringLiteral("geometry.plateGearRatio"), tr("Plate gear ratio k"), {},
           [](auto &c) -> auto & { return c.geometry.plateGearRatio; });
    number(page, QStringLiteral("geometry.rotaryOffset"), tr("Rotary offset"), rad, [](auto &c) -> auto & { return c.geometry.rotaryOffset; });
    page.addChoice(QStringLiteral("geometry.elbowBranch"), tr("Elbow branch"), {{tr("out"), QStringLiteral("out")}, {tr("in"), QStringLiteral("in")}},
                   [](const AppConfig &c) {
                       return c.geometry.branch == kinematics::ElbowBranch::Out ? QStringLiteral("out") : QStringLiteral("in");
                   },
                   [](AppConfig &c, const QString &v) {
                       c.geometry.branch = v == QLatin1String("in") ? kinematics::ElbowBranch::In : kinematics::ElbowBranch::Out;
                   });
    page.addSection(tr("Joint limits"));
    for (std::size_t i = 0; i < 4; ++i) {
        number(page, QStringLiteral("limits.jointMin[%1]").arg(i), tr("Joint %1 minimum").arg(i + 1), rad,
               [i](auto &c) -> auto & { return c.geometry.jointMin[i]; });
        number(page, QStringLiteral("limits.jointMax[%1]").arg(i), tr("Joint %1 maximum").arg(i + 1), rad,
               [i](auto &c) -> auto & { return c.geometry.jointMax[i]; });
    }
    number(page, QStringLiteral("limits.rotaryJointLimit"), tr("Rotary joint limit"), rad,
           [](auto &c) -> auto & { return c.geometry.rotaryJointLimit; });
    number(page, QStringLiteral("limits.toolRotationLimit"), tr("Tool rotation limit"), rad,
           [](auto &c) -> auto & { return c.geometry.toolRotationLimit; });
    number(page, QStringLiteral("limits.ballJointLimit"), tr("Ball joint limit"), rad,
           [](auto &c) -> auto & { return c.geometry.ballJointLimit; });
}

void SettingsPages::addDriveTrain(FormPage &page)
{
    number(page, QStringLiteral("driveTrain.motorMaxRpm"), tr("Motor speed limit"), tr("rpm"),
           [](auto &c) -> auto & { return c.driveTrain.motorMaxRpm; });
    number(page, QStringLiteral("driveTrain.gearRatio"), tr("Gear ratio N"), {}, [](auto &c) -> auto & { return c.driveTrain.gearRatio; });
    number(page, QStringLiteral("driveTrain.jointMaxAcceleration"), tr("Joint acceleration limit"), tr("rad/s²"),
           [](auto &c) -> auto & { return c.driveTrain.jointMaxAcceleration; });
    number(page, QStringLiteral("driveTrain.jointMaxJerk"), tr("Joint jerk limit"), tr("rad/s³"),
           [](auto &c) -> auto & { return c.driveTrain.jointMaxJerk; });
}

void SettingsPages::addGains(FormPage &page)
{
    using control::ControlLaw;
    QList<QPair<QString, QString>> laws;
    for (const ControlLaw law : {ControlLaw::FeedForwardPid, ControlLaw::Pid, ControlLaw::PdFiltered, ControlLaw::PdRaw, ControlLaw::P})
        laws.append({QString::fromLatin1(control::controlLawName(law).data(), qsizetype(control::controlLawName(law).size())),
                     config::controlLawKey(law)});
    page.addChoice(QStringLiteral("controller.law"), tr("Control law"), laws,
                   [](const AppConfig &c) { return config::controlLawKey(c.gains.law); },
                   [](AppConfig &c, const QString &v) {
                       if (const auto law = config::controlLawFromKey(v))
                           c.gains.law = *law;
                   });
    number(page, QStringLiteral("controller.kp"), tr("Kp"), tr("1/s"), [](auto &c) -> auto & { return c.gains.kp; });
    number(page, QStringLiteral("controller.ki"), tr("Ki"), tr("1/s²"), [](auto &c) -> auto & { return c.gains.ki; });
    number(page, QStringLiteral("controller.kd"), tr("Kd"), {}, [](auto &c) -> auto & { return c.gains.kd; });
    number(page, QStringLiteral("controller.derivativeTau"), tr("Derivative filter τd"), tr("s"),
           [](auto &c) -> auto & { return c.gains.derivativeTau; });
    number(page, QStringLiteral("controller.maxVelocity"), tr("Output clamp (0 = none)"), tr("rad/s"),
           [](auto &c) -> auto & { return c.gains.maxVelocity; });
    number(page, QStringLiteral("controller.integralLimit"), tr("Integral bound (0 = none)"), tr("rad·s"),
           [](auto &c) -> auto & { return c.gains.integralLimit; });
    integer(page, QStringLiteral("controller.delayCycles"), tr("Bus delay compensation"), tr("cycles"),
            [](auto &c) -> auto & { return c.gains.delayCycles; });
}

void SettingsPages::addCamera(FormPage &page)
{
    page.addSection(tr("Camera"));
    integer(page, QStringLiteral("camera.deviceIndex"), tr("Device index"), tr("(/dev/videoN)"),
            [](auto &c) -> auto & { return c.camera.deviceIndex; });
    page.addText(QStringLiteral("camera.devicePath"), tr("Device path (empty = index)"),
                 [](const AppConfig &c) { return c.camera.devicePath; }, [](AppConfig &c, QString v) { c.camera.devicePath = v.trimmed(); });
    integer(page, QStringLiteral("camera.width"), tr("Width"), tr("px"), [](auto &c) -> auto & { return c.camera.width; });
    integer(page, QStringLiteral("camera.height"), tr("Height"), tr("px"), [](auto &c) -> auto & { return c.camera.height; });
    number(page, QStringLiteral("camera.fps"), tr("Frame rate"), tr("1/s"), [](auto &c) -> auto & { return c.camera.fps; });
    page.addSection(tr("Colour classes"));
    page.addText(QStringLiteral("vision.detectorParams"), tr("Colour-class file"),
                 [](const AppConfig &c) { return c.detectorParamsFile; }, [](AppConfig &c, QString v) { c.detectorParamsFile = v; });
}

} // namespace deltapick::ui
