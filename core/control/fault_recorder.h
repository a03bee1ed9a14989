#pragma once
/// The motion controller's flight recorder. On onFault() (the cell assembly calls it when the controller
/// enters Fault or EStop), the telemetry of the
/// cycles before it and of the stop after it goes to `<directory>/fault-<UTC date and time>.csv`, in the
/// columns of the telemetry export (telemetry_csv.h: desired and measured joints, errors, commands,
/// cycle periods), written atomically. An integrator reads in it what the joints did before a following
/// error; the operator's alarm says where the file is. The newest `keep` recordings are kept.
///
/// The ring (8 192 cycles, over two minutes) is copied without locks, so recording never holds up the
/// control thread. A fault while a recording is pending joins it (a fault, then its quick stop's
/// messages, make one recording).

#include "core/control/motion_controller.h"

#include <QObject>
#include <QString>
#include <QTimer>

#include <memory>

namespace deltapick::control {

class FaultRecorder : public QObject
{
    Q_OBJECT

public:
    struct Options
    {
        QString directory;   ///< created when the first recording is written
        double before = 10.0; ///< [s] of telemetry before the fault
        double after = 1.0;   ///< [s] waited after the fault, so the stop is in the recording too
        int keep = 20;        ///< recordings kept, the oldest removed first
    };

    FaultRecorder(std::shared_ptr<const TelemetryBuffer> ring, Options options, QObject *parent = nullptr);

    /// A fault was raised: records `after` seconds from now (once for faults that come meanwhile).
    void onFault(const QString &reason);
    /// Writes a pending recording at once (the cell is closing); nothing when none is pending.
    void flush();

signals:
    void recorded(const QString &path, const QString &reason);
    void failed(const QString &error);

private:
    void write();
    void prune();

    std::shared_ptr<const TelemetryBuffer> m_ring;
    Options m_options;
    QTimer m_delay;
    QString m_reason;
};

} // namespace deltapick::control
