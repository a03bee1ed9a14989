// deltapick-virtual-drives: simulated Kinco FD422 drives on benches, served over pseudo-terminals (and
// optionally Modbus TCP), until SIGINT / SIGTERM. Prints the device paths to point a Modbus master at:
//
//   deltapick-virtual-drives --drives 4 --baud 19200
//   mbpoll -m rtu -a 1 -b 19200 -P none -t 4:int -r 0x3701 -c 1 -1 /dev/pts/7

#include "core/rig/bus/bus_topology.h"
#include "core/rig/bus/modbus_tcp_server.h"
#include "core/rig/drive/drive_bench.h"

#include <QCommandLineParser>
#include <QCoreApplication>

#include <csignal>
#include <cstdio>
#include <memory>
#include <vector>

using namespace deltapick;

namespace {

struct Options
{
    int drives = 4;
    rig::BusTopology topology = rig::BusTopology::SharedBus;
    rig::RtuBusConfig bus;
    std::string linkPrefix;
    int tcpPort = -1; ///< -1 = no TCP server
    bool bonmet = false;
    double loadInertia = 0.3;
    double viscousFriction = 1.0;
};

bool parse(const QCoreApplication &app, Options &options)
{
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("Simulated Kinco FD422 drives on Modbus RTU pseudo-terminals."));
    parser.addHelpOption();
    const QCommandLineOption drives(QStringLiteral("drives"), QStringLiteral("Number of drives, unit ids 1..n (1-8)."),
                                    QStringLiteral("n"), QStringLiteral("4"));
    const QCommandLineOption baud(QStringLiteral("baud"), QStringLiteral("Baud rate."), QStringLiteral("baud"),
                                  QStringLiteral("19200"));
    const QCommandLineOption bits(QStringLiteral("bits"), QStringLiteral("Bits per character: 10 (8N1) or 11 (8E1, 8N2)."),
                                  QStringLiteral("bits"), QStringLiteral("10"));
    const QCommandLineOption latency(QStringLiteral("latency-us"), QStringLiteral("Drive response latency [µs]."),
                                     QStringLiteral("us"), QStringLiteral("1000"));
    const QCommandLineOption perDrive(QStringLiteral("bus-per-drive"), QStringLiteral("One pseudo-terminal per drive."));
    const QCommandLineOption noTiming(QStringLiteral("no-wire-timing"), QStringLiteral("Answer without wire delays."));
    const QCommandLineOption link(QStringLiteral("link-prefix"), QStringLiteral("Symlinks <prefix>0, <prefix>1, ..."),
                                  QStringLiteral("path"));
    const QCommandLineOption tcp(QStringLiteral("tcp-port"), QStringLiteral("Also serve Modbus TCP on 127.0.0.1 (0 = any port)."),
                                 QStringLiteral("port"));
    const QCommandLineOption bonmet(QStringLiteral("bonmet"), QStringLiteral("First version: Bonmet 6 N·m direct drives."));
    const QCommandLineOption load(QStringLiteral("load-inertia"), QStringLiteral("Load inertia at each joint [kg·m²]."),
                                  QStringLiteral("kgm2"), QStringLiteral("0.3"));
    parser.addOptions({drives, baud, bits, latency, perDrive, noTiming, link, tcp, bonmet, load});
    parser.process(app);

    bool ok = true;
    options.drives = parser.value(drives).toInt(&ok);
    if (!ok || options.drives < 1 || options.drives > 8)
        return false;
    options.bus.line.baud = parser.value(baud).toInt(&ok);
    if (!ok || options.bus.line.baud <= 0)
        return false;
    options.bus.line.bitsPerChar = parser.value(bits).toInt(&ok);
    if (!ok || (options.bus.line.bitsPerChar != 10 && options.bus.line.bitsPerChar != 11))
        return false;
    options.bus.responseLatency = std::chrono::microseconds(parser.value(latency).toLongLong(&ok));
    if (!ok)
        return false;
    options.bus.emulateWireTiming = !parser.isSet(noTiming);
    options.topology = parser.isSet(perDrive) ? rig::BusTopology::BusPerDrive : rig::BusTopology::SharedBus;
    options.linkPrefix = parser.value(link).toStdString();
    if (parser.isSet(tcp)) {
        options.tcpPort = parser.value(tcp).toInt(&ok);
        if (!ok || options.tcpPort < 0 || options.tcpPort > 65535)
            return false;
    }
    options.bonmet = parser.isSet(bonmet);
    options.loadInertia = parser.value(load).toDouble(&ok);
    return ok && options.loadInertia >= 0.0;
}

} // namespace

int main(int argc, char **argv)
{
    // Block the stop signals before any thread starts, so only sigwait() below receives them.
    sigset_t stopSignals;
    sigemptyset(&stopSignals);
    sigaddset(&stopSignals, SIGINT);
    sigaddset(&stopSignals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stopSignals, nullptr);

    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("deltapick-virtual-drives"));
    Options options;
    if (!parse(app, options)) {
        std::fprintf(stderr, "deltapick-virtual-drives: invalid option value (see --help)\n");
        return 2;
    }

    rig::DriveBench bench;
    std::vector<std::shared_ptr<modbus::SlaveDevice>> devices;
    for (int i = 0; i < options.drives; ++i) {
        rig::SimulatedKincoDriveConfig config;
        config.unitId = static_cast<std::uint8_t>(i + 1);
        if (options.bonmet)
            config.train = rig::bonmetDirectDrive();
        auto drive = std::make_shared<rig::SimulatedKincoDrive>(config);
        bench.addAxis(drive, rig::benchPlantFor(config.train, options.loadInertia, options.viscousFriction));
        devices.push_back(drive);
    }
    auto buses = rig::makeRtuBuses(devices, options.topology, options.bus, options.linkPrefix);
    std::unique_ptr<rig::ModbusTcpServer> tcp;
    if (options.tcpPort >= 0) {
        rig::ModbusTcpServerConfig tcpConfig;
        tcpConfig.port = static_cast<std::uint16_t>(options.tcpPort);
        tcp = std::make_unique<rig::ModbusTcpServer>(tcpConfig);
        for (const auto &device : devices)
            tcp->addDevice(device);
    }

    bench.start();
    for (std::size_t i = 0; i < buses.size(); ++i) {
        buses[i]->start();
        std::printf("bus %zu: %s", i, buses[i]->devicePath().c_str());
        if (buses[i]->clientPath() != buses[i]->devicePath())
            std::printf(" (link %s)", buses[i]->clientPath().c_str());
        std::printf("  %d baud, %d bits/char\n", options.bus.line.baud, options.bus.line.bitsPerChar);
    }
    if (tcp) {
        tcp->start();
        std::printf("tcp: 127.0.0.1:%u\n", unsigned{tcp->port()});
    }
    std::printf("example: mbpoll -m rtu -a 1 -b %d -P none -t 4:int -r 0x3701 -c 1 -1 %s\n", options.bus.line.baud,
                buses.front()->clientPath().c_str());
    std::fflush(stdout);

    int signal = 0;
    sigwait(&stopSignals, &signal);
    std::printf("stopping (signal %d)\n", signal);
    if (tcp)
        tcp->stop();
    for (auto &bus : buses)
        bus->stop();
    bench.stop();
    return 0;
}
