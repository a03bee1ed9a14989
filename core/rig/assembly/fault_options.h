#pragma once
/// Command-line flags that inject the virtual rig's faults at start-up, shared by deltapick-rig and
/// the headless application: a drive that stops answering, CRC corruption, latency spikes, a drive
/// alarm, an encoder jump, a pulled bus cable and a conveyor stall.

#include <QCommandLineParser>
#include <QString>

#include <chrono>
#include <cstdint>
#include <optional>
#include <vector>

namespace deltapick::rig {

class VirtualRig;

struct FaultOptions
{
    std::vector<int> silentJoints;          ///< 0-based
    double crcRate = 0.0;                   ///< [0, 1]
    double spikeProbability = 0.0;
    std::chrono::milliseconds spike{0};
    std::vector<int> alarmJoints;           ///< 0-based; over-current alarm
    std::optional<std::pair<int, std::int64_t>> encoderJump; ///< joint, increments
    std::vector<int> unpluggedBuses;        ///< 0-based
    bool conveyorStall = false;
};

void addFaultOptions(QCommandLineParser &parser);
/// Parses the flags; on a bad value sets *error (naming the flag and value) and returns {}.
[[nodiscard]] FaultOptions parseFaultOptions(const QCommandLineParser &parser, QString *error);
void applyFaults(VirtualRig &rig, const FaultOptions &faults);

} // namespace deltapick::rig
