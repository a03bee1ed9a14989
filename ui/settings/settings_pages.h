#pragma once
/// The fields of each page of the settings dialog, named by their keys in the configuration file
/// (docs/configuration.md), in the file's units.

#include "core/config/app_config.h"
#include "core/drivebus/serial_ports.h"

#include <QCoreApplication>
#include <QStringList>
#include <QVector>

namespace deltapick::ui {

class FormPage;

struct SettingsPages
{
    Q_DECLARE_TR_FUNCTIONS(SettingsPages)

public:
    /// Per bus of `buses`: name, transport, serial port (suggestions `ports`, any typed path accepted and
    /// checked with drivebus::validatePortPath() as a warning), baud, parity, data/stop bits, reply
    /// timeout, retries, TCP gateway; per drive its slave id and joint.
    static void addDriveBuses(FormPage &page, const QVector<drivebus::DriveBusConfig> &buses, const QStringList &ports);
    static void addGeometry(FormPage &page);
    static void addDriveTrain(FormPage &page);
    static void addGains(FormPage &page);
    /// The camera and the colour-class file.
    static void addCamera(FormPage &page);

    /// The ports to suggest: their system locations (/dev/ttyUSB0), likely RS485 adapters first.
    [[nodiscard]] static QStringList portSuggestions(const QVector<drivebus::SerialPortCandidate> &ports);
    /// "driveBuses[b].portName" for bus `b`.
    [[nodiscard]] static QString portKey(qsizetype bus);
};

} // namespace deltapick::ui
