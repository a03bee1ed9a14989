#include "core/vision/calibration/calibration_store.h"

#include "core/files/atomic_file.h"

#include "core/vision/calibration/calibration_json.h"

#include <QCryptographicHash>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>

namespace deltapick::vision {

namespace {

const QLatin1String kFormat("deltapick-calibration");

struct RawStep
{
    bool ok = false;
    bool missing = false;
    QString error;
    StepJson json;
    StepInfo info;
};

QString digestOf(const StepJson &j)
{
    const QJsonObject all{{QStringLiteral("inputs"), j.inputs},
                          {QStringLiteral("result"), j.result},
                          {QStringLiteral("residuals"), j.residuals}};
    const QByteArray bytes = QJsonDocument(all).toJson(QJsonDocument::Compact);
    return QString::fromLatin1(QCryptographicHash::hash(bytes, QCryptographicHash::Sha256).toHex());
}

std::optional<CalibrationStep> upstreamOf(CalibrationStep step)
{
    switch (step) {
    case CalibrationStep::Intrinsics: return std::nullopt;
    case CalibrationStep::BeltPlane: return CalibrationStep::Intrinsics;
    case CalibrationStep::BeltMotion: return CalibrationStep::BeltPlane;
    case CalibrationStep::Registration: return CalibrationStep::BeltMotion;
    }
    return std::nullopt;
}

RawStep readStep(const QString &path, CalibrationStep step)
{
    RawStep raw;
    const QString name = QLatin1String(calibrationStepName(step));
    QFile file(path);
    if (!file.exists()) {
        raw.missing = true;
        raw.error = QStringLiteral("%1 calibration missing (%2): run that step").arg(name, path);
        return raw;
    }
    if (!file.open(QIODevice::ReadOnly)) {
        raw.error = QStringLiteral("%1 calibration %2 cannot be read: %3").arg(name, path, file.errorString());
        return raw;
    }
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &parseError);
    if (doc.isNull() || !doc.isObject()) {
        raw.error = QStringLiteral("%1 calibration %2 is corrupt: %3 at byte %4; redo the step")
                        .arg(name, path, parseError.errorString())
                        .arg(parseError.offset);
        return raw;
    }
    const QJsonObject o = doc.object();
    if (o.value(QLatin1String("format")).toString() != kFormat || o.value(QLatin1String("step")).toString() != name) {
        raw.error = QStringLiteral("%1 is not a DeltaPick %2 calibration file").arg(path, name);
        return raw;
    }
    raw.info.version = o.value(QLatin1String("version")).toInt();
    if (raw.info.version != CalibrationStore::kVersion) {
        raw.error = QStringLiteral("%1 calibration %2 has format version %3; this DeltaPick reads version %4")
                        .arg(name, path)
                        .arg(raw.info.version)
                        .arg(CalibrationStore::kVersion);
        return raw;
    }
    raw.info.created = QDateTime::fromString(o.value(QLatin1String("created")).toString(), Qt::ISODateWithMs);
    if (!raw.info.created.isValid()) {
        raw.error = QStringLiteral("%1 calibration %2: creation date missing or invalid").arg(name, path);
        return raw;
    }
    raw.info.configHash = o.value(QLatin1String("configHash")).toString();
    raw.info.parentDigest = o.value(QLatin1String("parentDigest")).toString();
    raw.info.digest = o.value(QLatin1String("digest")).toString();
    raw.json.inputs = o.value(QLatin1String("inputs")).toObject();
    raw.json.result = o.value(QLatin1String("result")).toObject();
    raw.json.residuals = o.value(QLatin1String("residuals")).toObject();
    if (digestOf(raw.json) != raw.info.digest) {
        raw.error = QStringLiteral("%1 calibration %2 was damaged or edited by hand (content digest mismatch); "
                                   "redo the step")
                        .arg(name, path);
        return raw;
    }
    raw.ok = true;
    return raw;
}

template<typename T>
LoadedStep<T> loadTyped(const QString &path, CalibrationStep step)
{
    LoadedStep<T> loaded;
    const RawStep raw = readStep(path, step);
    loaded.info = raw.info;
    if (!raw.ok) {
        loaded.error = raw.error;
        return loaded;
    }
    QStringList errors;
    if (!fromJson(raw.json, loaded.data, errors)) {
        loaded.error = QStringLiteral("%1 calibration %2 is invalid: %3")
                           .arg(QLatin1String(calibrationStepName(step)), path, errors.join(QStringLiteral("; ")));
        return loaded;
    }
    loaded.ok = true;
    return loaded;
}

QString writeStep(const CalibrationStore &store, CalibrationStep step, const StepJson &json, const QString &configHash,
                  const QDateTime &created)
{
    const QString name = QLatin1String(calibrationStepName(step));
    QString parentDigest;
    if (const auto up = upstreamOf(step)) {
        const RawStep parent = readStep(store.filePath(*up), *up);
        if (!parent.ok)
            return QStringLiteral("%1 not saved: %2").arg(name, parent.error);
        parentDigest = parent.info.digest;
    }
    if (!QDir().mkpath(store.directory()))
        return QStringLiteral("cannot create calibration directory %1").arg(store.directory());
    const QString path = store.filePath(step);
    if (QFileInfo::exists(path)) {
        const RawStep old = readStep(path, step);
        const QString stamp = old.info.created.isValid() ? old.info.created.toString(QStringLiteral("yyyyMMddTHHmmsszzzZ"))
                                                         : QStringLiteral("unknown");
        const QString historyDir = store.directory() + QStringLiteral("/history");
        QDir().mkpath(historyDir);
        QString target = QStringLiteral("%1/%2-%3.json").arg(historyDir, name, stamp);
        for (int n = 2; QFileInfo::exists(target); ++n)
            target = QStringLiteral("%1/%2-%3-%4.json").arg(historyDir, name, stamp).arg(n);
        if (!QFile::copy(path, target))
            return QStringLiteral("%1 not saved: cannot keep the previous file in %2").arg(name, historyDir);
    }
    const QJsonObject top{{QStringLiteral("format"), kFormat},
                          {QStringLiteral("step"), name},
                          {QStringLiteral("version"), CalibrationStore::kVersion},
                          {QStringLiteral("created"), created.toUTC().toString(Qt::ISODateWithMs)},
                          {QStringLiteral("configHash"), configHash},
                          {QStringLiteral("parentDigest"), parentDigest},
                          {QStringLiteral("digest"), digestOf(json)},
                          {QStringLiteral("inputs"), json.inputs},
                          {QStringLiteral("result"), json.result},
                          {QStringLiteral("residuals"), json.residuals}};
    return files::writeFileAtomically(path, QJsonDocument(top).toJson(QJsonDocument::Indented));
}

double maxAgeDays(const StalenessPolicy &p, CalibrationStep step)
{
    switch (step) {
    case CalibrationStep::Intrinsics: return p.intrinsicsDays;
    case CalibrationStep::BeltPlane: return p.beltPlaneDays;
    case CalibrationStep::BeltMotion: return p.beltMotionDays;
    case CalibrationStep::Registration: return p.registrationDays;
    }
    return 0.0;
}

bool validatesAs(CalibrationStep step, const StepJson &json, QStringList &errors)
{
    switch (step) {
    case CalibrationStep::Intrinsics: {
        IntrinsicsCalibration c;
        return fromJson(json, c, errors);
    }
    case CalibrationStep::BeltPlane: {
        BeltPlaneCalibration c;
        return fromJson(json, c, errors);
    }
    case CalibrationStep::BeltMotion: {
        BeltMotionCalibration c;
        return fromJson(json, c, errors);
    }
    case CalibrationStep::Registration: {
        RegistrationCalibration c;
        return fromJson(json, c, errors);
    }
    }
    return false;
}

} // namespace

const char *calibrationStepName(CalibrationStep step)
{
    switch (step) {
    case CalibrationStep::Intrinsics: return "intrinsics";
    case CalibrationStep::BeltPlane: return "belt-plane";
    case CalibrationStep::BeltMotion: return "belt-motion";
    case CalibrationStep::Registration: return "registration";
    }
    return "unknown";
}

CalibrationStore::CalibrationStore(QString directory) : m_directory(std::move(directory)) {}

QString CalibrationStore::filePath(CalibrationStep step) const
{
    return QStringLiteral("%1/%2.json").arg(m_directory, QLatin1String(calibrationStepName(step)));
}

QString CalibrationStore::save(const IntrinsicsCalibration &c, const QString &configHash, const QDateTime &created)
{
    return writeStep(*this, CalibrationStep::Intrinsics, toJson(c), configHash, created);
}
QString CalibrationStore::save(const BeltPlaneCalibration &c, const QString &configHash, const QDateTime &created)
{
    return writeStep(*this, CalibrationStep::BeltPlane, toJson(c), configHash, created);
}
QString CalibrationStore::save(const BeltMotionCalibration &c, const QString &configHash, const QDateTime &created)
{
    return writeStep(*this, CalibrationStep::BeltMotion, toJson(c), configHash, created);
}
QString CalibrationStore::save(const RegistrationCalibration &c, const QString &configHash, const QDateTime &created)
{
    return writeStep(*this, CalibrationStep::Registration, toJson(c), configHash, created);
}

LoadedStep<IntrinsicsCalibration> CalibrationStore::loadIntrinsics() const
{
    return loadTyped<IntrinsicsCalibration>(filePath(CalibrationStep::Intrinsics), CalibrationStep::Intrinsics);
}
LoadedStep<BeltPlaneCalibration> CalibrationStore::loadBeltPlane() const
{
    return loadTyped<BeltPlaneCalibration>(filePath(CalibrationStep::BeltPlane), CalibrationStep::BeltPlane);
}
LoadedStep<BeltMotionCalibration> CalibrationStore::loadBeltMotion() const
{
    return loadTyped<BeltMotionCalibration>(filePath(CalibrationStep::BeltMotion), CalibrationStep::BeltMotion);
}
LoadedStep<RegistrationCalibration> CalibrationStore::loadRegistration() const
{
    return loadTyped<RegistrationCalibration>(filePath(CalibrationStep::Registration), CalibrationStep::Registration);
}

std::vector<StepCheck> CalibrationStore::check(const QString &configHash, const StalenessPolicy &policy,
                                               const QDateTime &now) const
{
    std::vector<StepCheck> checks;
    QString upstreamDigest;
    bool upstreamOk = true;
    for (CalibrationStep step : kCalibrationSteps) {
        StepCheck c;
        c.step = step;
        const QString name = QLatin1String(calibrationStepName(step));
        const RawStep raw = readStep(filePath(step), step);
        c.info = raw.info;
        QStringList errors;
        if (raw.missing) {
            c.state = StepState::Missing;
            c.message = raw.error;
        } else if (!raw.ok) {
            c.state = StepState::Corrupt;
            c.message = raw.error;
        } else if (!validatesAs(step, raw.json, errors)) {
            c.state = StepState::Corrupt;
            c.message = QStringLiteral("%1 calibration is invalid: %2").arg(name, errors.join(QStringLiteral("; ")));
        } else if (const double days = double(raw.info.created.secsTo(now)) / 86400.0; days > maxAgeDays(policy, step)) {
            c.state = StepState::TooOld;
            c.message = QStringLiteral("%1 calibration is %2 days old (limit %3 days): redo it")
                            .arg(name).arg(days, 0, 'f', 1).arg(maxAgeDays(policy, step));
        } else if (raw.info.configHash != configHash) {
            c.state = StepState::ConfigChanged;
            c.message = QStringLiteral("%1 calibration was made for another camera configuration (%2, now %3): redo it")
                            .arg(name, raw.info.configHash, configHash);
        } else if (step != CalibrationStep::Intrinsics && (!upstreamOk || raw.info.parentDigest != upstreamDigest)) {
            c.state = StepState::UpstreamChanged;
            c.message = upstreamOk ? QStringLiteral("%1 calibration was built on an earlier %2 step: redo it")
                                         .arg(name, QLatin1String(calibrationStepName(*upstreamOf(step))))
                                   : QStringLiteral("%1 calibration depends on the %2 step, which is not usable")
                                         .arg(name, QLatin1String(calibrationStepName(*upstreamOf(step))));
        } else {
            c.state = StepState::Ok;
            c.message = QStringLiteral("%1 calibration from %2 is current").arg(name, raw.info.created.toString(Qt::ISODate));
        }
        upstreamOk = c.state == StepState::Ok;
        upstreamDigest = raw.info.digest;
        checks.push_back(c);
    }
    return checks;
}

bool CalibrationStore::readyForProduction(const QString &configHash, QStringList *problems,
                                          const StalenessPolicy &policy, const QDateTime &now) const
{
    bool ready = true;
    for (const StepCheck &c : check(configHash, policy, now))
        if (c.state != StepState::Ok) {
            ready = false;
            if (problems)
                *problems << c.message;
        }
    return ready;
}

std::optional<BeltMapping> CalibrationStore::loadMapping(QString *error) const
{
    const auto intrinsics = loadIntrinsics();
    const auto plane = loadBeltPlane();
    const auto motion = loadBeltMotion();
    for (const QString *e : {&intrinsics.error, &plane.error, &motion.error})
        if (!e->isEmpty()) {
            if (error)
                *error = *e;
            return std::nullopt;
        }
    return BeltMapping(intrinsics.data, plane.data, motion.data);
}

} // namespace deltapick::vision
