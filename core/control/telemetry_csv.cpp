#include "core/control/telemetry_csv.h"

#include "core/files/atomic_file.h"


#include <array>
#include <charconv>

namespace deltapick::control {

namespace {

/// Shortest round-trip text; std::to_chars ignores the C and Qt locales.
void append(QByteArray &out, double value)
{
    std::array<char, 32> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), ec == std::errc() ? end - buffer.data() : 0);
}

void append(QByteArray &out, std::uint64_t value)
{
    std::array<char, 24> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), ec == std::errc() ? end - buffer.data() : 0);
}

void append(QByteArray &out, std::int64_t value)
{
    std::array<char, 24> buffer{};
    const auto [end, ec] = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
    out.append(buffer.data(), ec == std::errc() ? end - buffer.data() : 0);
}

template<typename T, std::size_t N>
constexpr std::size_t capacityOf(const TelemetryRing<T, N> &)
{
    return N;
}

void fail(QString *error, const QString &message)
{
    if (error)
        *error = message;
}

} // namespace

QByteArray telemetryCsvHeader()
{
    QByteArray h = "cycle,time [s],period [s],state,state_name";
    for (const char *name : {"q_d%1 [rad]", "q%1 [rad]", "error%1 [rad]", "command%1 [rad/s]"}) {
        for (int j = 1; j <= 4; ++j)
            h += ',' + QByteArray(name).replace("%1", QByteArray::number(j));
    }
    h += ",x_d [m],y_d [m],z_d [m],phi_d [rad],x [m],y [m],z [m],phi [rad],comm_errors";
    return h;
}

QByteArray telemetryCsvRow(const TelemetrySample &s)
{
    QByteArray row;
    row.reserve(512);
    append(row, s.cycle);
    row += ',';
    append(row, s.time);
    row += ',';
    append(row, s.period);
    row += ',';
    append(row, std::int64_t{s.state});
    row += ',';
    row += motionStateName(static_cast<MotionState>(s.state));
    const auto joints = [&](const std::array<double, 4> &values) {
        for (const double v : values) {
            row += ',';
            append(row, v);
        }
    };
    joints(s.desired);
    joints(s.measured);
    for (std::size_t j = 0; j < 4; ++j) {
        row += ',';
        append(row, s.desired[j] - s.measured[j]);
    }
    joints(s.command);
    joints(s.desiredPose);
    joints(s.measuredPose);
    row += ',';
    append(row, std::uint64_t{s.commErrors});
    return row;
}

bool writeTelemetryCsv(const std::vector<TelemetrySample> &samples, const QString &path, QString *error)
{
    QByteArray text = telemetryCsvHeader() + '\n';
    text.reserve(qsizetype(samples.size() + 1) * 400);
    for (const TelemetrySample &s : samples)
        text += telemetryCsvRow(s) + '\n';
    if (const QString why = files::writeFileAtomically(path, text); !why.isEmpty()) {
        fail(error, why);
        return false;
    }
    return true;
}

bool exportTelemetryCsv(const TelemetryBuffer &ring, const QString &path, QString *error)
{
    std::vector<TelemetrySample> samples;
    samples.reserve(capacityOf(ring));
    ring.readSince(0, samples);
    return writeTelemetryCsv(samples, path, error);
}

} // namespace deltapick::control
