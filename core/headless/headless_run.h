#pragma once
/// The headless production run: the virtual cell (virtual_cell.h) picks N parts without a window and
/// the run is judged against the rig's ground truth. Prints a table and, as its last line, one JSON
/// object: picks, misses by reason, success rate (of all parts and of the reachable ones), double
/// picks, picks/min, cycle-time and latency percentiles, and the faults injected with the time the
/// cell took to reach its safe state and whether it recovered.
///
/// Faults (--fault NAME@SECONDS, repeatable): drive-silent (joint 1 stops answering), io-reset (the
/// IO board's MCU resets), camera-freeze, vacuum-loss (air supply lost), conveyor-stall. With
/// --recover the run clears the fault after recoverDelay, recovers the cell and resumes.
///
/// Soak (docs/reliability.md): --duration S runs by time with endless parts, --crc-errors P damages
/// that fraction of the drives' replies on every bus; the JSON then carries the resident memory
/// (rss_*_kb, sampled after a warm-up) and unsafe_events (double picks + picks at no part + samples in
/// which a drive was still commanded to move well after the cell reached Fault or EStop).

#include "core/headless/virtual_cell.h"

#include <QCommandLineParser>
#include <QJsonObject>
#include <QStringList>
#include <QTextStream>

#include <vector>

namespace deltapick::headless {

struct InjectedFault
{
    QString name;         ///< drive-silent, io-reset, camera-freeze, vacuum-loss, conveyor-stall
    double at = 0.0;      ///< [s] after the cell reached running
};

struct HeadlessOptions
{
    VirtualCellOptions cell;
    std::vector<InjectedFault> faults;
    bool recover = true;        ///< clear each fault, recover() and resume()
    double recoverDelay = 1.5;  ///< [s] from the safe state to the recovery
    double timeout = 0.0;       ///< [s] 0: from the part count, rate and belt
    double crcErrors = 0.0;     ///< [0, 1] probability that a drive's reply has a damaged CRC (every bus)
    double duration = 0.0;      ///< [s] > 0: parts endless, the run ends (completed) after this long
    double rssWarmup = 20.0;    ///< [s] after the start before resident memory is sampled
    double rssPeriod = 5.0;     ///< [s] between resident-memory samples
    double faultGrace = 0.5;    ///< [s] after Fault/EStop before a moving command counts as unsafe
    /// recover() a fault that followed a machine stall (RigStallWatch: this PC did not run the rig for
    /// > 25 ms), as an operator who read the alarm would; the soak does, and counts each. A fault with
    /// no stall reported from 1 s before it to 0.6 s after it still ends the run.
    bool recoverMachineStalls = false;
};

/// The run's figures (also the JSON line).
struct HeadlessReport
{
    bool completed = false;       ///< every spawned part was decided before the timeout
    QString error;
    QJsonObject json;
    std::uint64_t picked = 0, missed = 0, doublePicks = 0, reachable = 0;
    double reachableSuccessRate = 0.0;
    int faultsRecovered = 0;
    int machineStallFaults = 0;   ///< faults that followed a machine stall (recoverMachineStalls)
    int machineStallFaultsRecovered = 0;
    qint64 rssStartKb = 0;        ///< [kB] first sample after the warm-up (the end one if the run was shorter)
    qint64 rssEndKb = 0;          ///< [kB] at the end of the run
    qint64 rssMaxKb = 0;          ///< [kB] largest sample
    std::uint64_t unsafeEvents = 0; ///< double picks + picks at no part + drive commands while faulted
};

/// VmRSS of this process from /proc/self/status [kB]; 0 where it cannot be read.
[[nodiscard]] qint64 residentSetKb();

void addHeadlessOptions(QCommandLineParser &parser);
/// Parses the flags (values in the units the help text gives: mm/s, parts/s); on a bad value sets
/// *error naming the flag and value.
[[nodiscard]] HeadlessOptions parseHeadlessOptions(const QCommandLineParser &parser, QString *error);

/// Runs the production (blocking, with its own event loop) and writes the table to `out`.
[[nodiscard]] HeadlessReport runHeadless(const HeadlessOptions &options, QTextStream &out);

} // namespace deltapick::headless
