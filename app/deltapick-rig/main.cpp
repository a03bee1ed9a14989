// deltapick-rig: the virtual cell as a standalone process. It prints the serial devices (and the
// Modbus TCP port) its simulated Kinco drives answer on, so DeltaPick or any Modbus tool (mbpoll)
// connects to it as to hardware, and runs until SIGINT or SIGTERM, then closes every pty cleanly.
#include "core/config/app_config.h"
#include "core/headless/rehearsal_config.h"
#include "core/rig/assembly/fault_options.h"
#include "core/rig/assembly/virtual_rig.h"

#include <QCommandLineParser>
#include <QCoreApplication>
#include <QSocketNotifier>

#include <csignal>
#include <cstdio>
#include <sys/socket.h>
#include <unistd.h>

using namespace deltapick;

namespace {

int g_signalPipe[2] = {-1, -1};

void onSignal(int)
{
    const char c = 1;
    [[maybe_unused]] const auto n = ::write(g_signalPipe[1], &c, 1); // async-signal-safe
}

} // namespace

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    QCoreApplication::setApplicationName(QStringLiteral("deltapick-rig"));
    QCoreApplication::setApplicationVersion(QStringLiteral(DELTAPICK_VERSION));
    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral(
        "DeltaPick's virtual rig: four simulated Kinco FD422 drives on Modbus RTU over pseudo-terminals, the "
        "delta mechanism, conveyor, parts and suction, in real time."));
    parser.addHelpOption();
    parser.addVersionOption();
    const QCommandLineOption baud(QStringLiteral("baud"), QStringLiteral("Bus baud rate (default 115200)."), QStringLiteral("baud"), QStringLiteral("115200"));
    const QCommandLineOption perDrive(QStringLiteral("bus-per-drive"), QStringLiteral("One RS485 bus (pty) per drive instead of one shared bus."));
    const QCommandLineOption parity(QStringLiteral("even-parity"), QStringLiteral("11-bit characters (8E1) instead of 8N1."));
    const QCommandLineOption latency(QStringLiteral("latency-us"), QStringLiteral("Drive response latency [µs] (default 1000)."), QStringLiteral("us"), QStringLiteral("1000"));
    const QCommandLineOption link(QStringLiteral("link"), QStringLiteral("Also create symlinks PREFIX0, PREFIX1, ... to the bus devices."), QStringLiteral("prefix"));
    const QCommandLineOption tcp(QStringLiteral("tcp"), QStringLiteral("Also serve the drives over Modbus TCP on 127.0.0.1:PORT (0 = any free port)."), QStringLiteral("port"));
    const QCommandLineOption direct(QStringLiteral("bonmet"), QStringLiteral("The paper's first version: Bonmet 6 N·m direct drive, no gearbox."));
    const QCommandLineOption noIo(QStringLiteral("no-io-board"), QStringLiteral("Do not run the IO-board firmware (conveyor and suction then have no controller)."));
    const QCommandLineOption ioPort(QStringLiteral("io-port"), QStringLiteral("Stable path for the IO board's serial port."), QStringLiteral("path"));
    const QCommandLineOption seed(QStringLiteral("seed"), QStringLiteral("Random seed for faults and parts."), QStringLiteral("n"), QStringLiteral("1"));
    const QCommandLineOption writeConfig(QStringLiteral("write-config"),
                                         QStringLiteral("Write a hardware configuration for this rig (its ptys, zero offsets, IO port) to FILE: "
                                                        "`deltapick --config FILE` then drives the rig as real hardware."),
                                         QStringLiteral("file"));
    parser.addOptions({baud, perDrive, parity, latency, link, tcp, direct, noIo, ioPort, seed, writeConfig});
    rig::addFaultOptions(parser);
    parser.process(app);

    rig::VirtualRigConfig config;
    bool ok = true;
    config.line.baud = parser.value(baud).toInt(&ok);
    if (!ok || config.line.baud < 1200 || config.line.baud > 4000000) {
        std::fprintf(stderr, "deltapick-rig: --baud %s is not a baud rate\n", qPrintable(parser.value(baud)));
        return 2;
    }
    config.line.bitsPerChar = parser.isSet(parity) ? 11 : 10;
    config.topology = parser.isSet(perDrive) ? rig::BusTopology::BusPerDrive : rig::BusTopology::SharedBus;
    config.driveLatency = std::chrono::microseconds(std::max(0, parser.value(latency).toInt()));
    config.linkPrefix = parser.value(link).toStdString();
    config.tcpGateway = parser.isSet(tcp);
    config.tcpPort = quint16(parser.value(tcp).toUInt());
    config.drivePreset = parser.isSet(direct) ? rig::DriveTrainPreset::BonmetDirect : rig::DriveTrainPreset::KincoGeared;
    config.seed = parser.value(seed).toULongLong();
    config.withIoBoard = rig::VirtualRig::hasIoBoard() && !parser.isSet(noIo);
    config.ioBoardPortPath = parser.value(ioPort).toStdString();

    QString faultError;
    const auto faults = rig::parseFaultOptions(parser, &faultError);
    if (!faultError.isEmpty()) {
        std::fprintf(stderr, "deltapick-rig: %s\n", qPrintable(faultError));
        return 2;
    }

    rig::VirtualRig virtualRig(config);
    std::string why;
    if (!virtualRig.start(&why)) {
        std::fprintf(stderr, "deltapick-rig: %s\n", why.c_str());
        return 1;
    }
    rig::applyFaults(virtualRig, faults);

    const auto paths = virtualRig.busDevicePaths();
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const int first = config.topology == rig::BusTopology::SharedBus ? 1 : int(i) + 1;
        const int last = config.topology == rig::BusTopology::SharedBus ? 4 : int(i) + 1;
        std::printf("bus %zu: %s  (Modbus RTU, %d baud, %s, drives %d-%d = joints %d-%d)\n", i + 1, paths[i].c_str(),
                    config.line.baud, config.line.bitsPerChar == 11 ? "8E1" : "8N1", first, last, first, last);
    }
    if (config.withIoBoard)
        std::printf("io board: %s  (DeltaPick IO protocol, 115200 8N1, real firmware in simavr)\n", virtualRig.ioBoardPortPath().c_str());
    if (config.tcpGateway)
        std::printf("tcp: 127.0.0.1:%u  (Modbus TCP, unit ids 1-4)\n", unsigned(virtualRig.tcpPort()));
    if (parser.isSet(writeConfig)) {
        const QString path = parser.value(writeConfig);
        if (const QString e = config::saveConfigFile(path, headless::rehearsalConfig(virtualRig)); !e.isEmpty()) {
            std::fprintf(stderr, "deltapick-rig: cannot write %s: %s\n", qPrintable(path), qPrintable(e));
            virtualRig.stop();
            return 1;
        }
        std::printf("config: %s  (devices: hardware, for `deltapick --config %s`)\n", qPrintable(path), qPrintable(path));
    }
    std::printf("ready: the arms rest at the home pose with the brakes on; Ctrl+C stops the rig\n");
    std::fflush(stdout);

    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, g_signalPipe) != 0)
        return 1;
    QSocketNotifier notifier(g_signalPipe[0], QSocketNotifier::Read);
    QObject::connect(&notifier, &QSocketNotifier::activated, &app, [] { QCoreApplication::quit(); });
    struct sigaction sa = {};
    sa.sa_handler = onSignal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);

    const int rc = app.exec();
    virtualRig.stop();
    std::printf("stopped\n");
    return rc;
}
