#pragma once
/// The calibration chain on disk: one JSON file per step in a directory (intrinsics.json,
/// belt-plane.json, belt-motion.json, registration.json), each with its format version, creation date
/// (UTC), the camera-configuration hash it was made for, the digest of the upstream step it was built
/// on, a digest of its own content, and its inputs, result and residuals. Saving is atomic and moves the
/// previous file to history/. Loading validates everything: a missing, corrupt or hand-edited file gives
/// a clear error. check() says whether production may run: every step present, valid, younger than its
/// maximum age, made for the current camera configuration and built on the current upstream step.

#include "core/vision/calibration/belt_mapping.h"
#include "core/vision/calibration/belt_motion.h"
#include "core/vision/calibration/belt_plane.h"
#include "core/vision/calibration/intrinsics.h"
#include "core/vision/calibration/registration.h"

#include <QDateTime>
#include <QString>
#include <QStringList>

#include <array>
#include <optional>
#include <vector>

namespace deltapick::vision {

enum class CalibrationStep { Intrinsics, BeltPlane, BeltMotion, Registration };
inline constexpr std::array kCalibrationSteps{CalibrationStep::Intrinsics, CalibrationStep::BeltPlane,
                                              CalibrationStep::BeltMotion, CalibrationStep::Registration};

/// "intrinsics", "belt-plane", "belt-motion", "registration" (also the file names).
[[nodiscard]] const char *calibrationStepName(CalibrationStep step);

struct StepInfo
{
    int version = 0;
    QDateTime created;          ///< UTC
    QString configHash;         ///< camera configuration the step was made for
    QString parentDigest;       ///< digest of the upstream step used (empty for intrinsics)
    QString digest;             ///< SHA-256 of this step's inputs + result + residuals
};

template<typename T>
struct LoadedStep
{
    bool ok = false;
    QString error;
    T data{};
    StepInfo info;
};

enum class StepState { Ok, Missing, Corrupt, TooOld, ConfigChanged, UpstreamChanged };

struct StepCheck
{
    CalibrationStep step = CalibrationStep::Intrinsics;
    StepState state = StepState::Missing;
    QString message;
    StepInfo info;
};

/// Maximum ages [days] of each step before production refuses it.
struct StalenessPolicy
{
    double intrinsicsDays = 365.0;  ///< the lens and focus rarely change
    double beltPlaneDays = 90.0;    ///< the camera mount can be knocked
    double beltMotionDays = 90.0;   ///< belt wear changes the scale slowly
    double registrationDays = 30.0; ///< the robot-to-conveyor relation matters most; check it monthly
};

class CalibrationStore
{
public:
    explicit CalibrationStore(QString directory);

    [[nodiscard]] QString directory() const { return m_directory; }
    [[nodiscard]] QString filePath(CalibrationStep step) const;

    /// Each returns an empty string on success, else the reason. The upstream step must be stored first
    /// (its digest is recorded, so re-doing it later makes this one stale).
    QString save(const IntrinsicsCalibration &c, const QString &configHash, const QDateTime &created = QDateTime::currentDateTimeUtc());
    QString save(const BeltPlaneCalibration &c, const QString &configHash, const QDateTime &created = QDateTime::currentDateTimeUtc());
    QString save(const BeltMotionCalibration &c, const QString &configHash, const QDateTime &created = QDateTime::currentDateTimeUtc());
    QString save(const RegistrationCalibration &c, const QString &configHash, const QDateTime &created = QDateTime::currentDateTimeUtc());

    [[nodiscard]] LoadedStep<IntrinsicsCalibration> loadIntrinsics() const;
    [[nodiscard]] LoadedStep<BeltPlaneCalibration> loadBeltPlane() const;
    [[nodiscard]] LoadedStep<BeltMotionCalibration> loadBeltMotion() const;
    [[nodiscard]] LoadedStep<RegistrationCalibration> loadRegistration() const;

    /// The state of every step, in chain order.
    [[nodiscard]] std::vector<StepCheck> check(const QString &configHash, const StalenessPolicy &policy = {},
                                               const QDateTime &now = QDateTime::currentDateTimeUtc()) const;
    /// True when every step is Ok; otherwise `problems` lists what to redo, in chain order.
    [[nodiscard]] bool readyForProduction(const QString &configHash, QStringList *problems = nullptr,
                                          const StalenessPolicy &policy = {},
                                          const QDateTime &now = QDateTime::currentDateTimeUtc()) const;

    /// The pixel → belt mapping from the stored intrinsics, belt plane and belt motion.
    [[nodiscard]] std::optional<BeltMapping> loadMapping(QString *error = nullptr) const;

    static constexpr int kVersion = 1;

private:
    QString m_directory;
};

} // namespace deltapick::vision
