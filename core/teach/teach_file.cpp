// Reading and writing the teach file, in the configuration file's style: every field checked with

#include "core/files/atomic_file.h"
// its full path and value, bounded reading, atomic writing that never truncates the old file.
#include "core/teach/teach_file.h"

#include "core/config/json_fields.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace deltapick::teach {

using config::FieldReader;
using config::showJson;

namespace {

/// A teach file is a few kB; refuse anything absurdly large instead of parsing it.
constexpr qint64 kMaxBytes = 4 * 1024 * 1024;

const QString kFormat = QStringLiteral("deltapick-teach");

bool anyNumber(double) { return true; }

/// A required number: missing or not finite is an error.
void requiredNumber(FieldReader &reader, const QJsonObject &o, const QString &prefix, const char *key, double &value,
                    QStringList &errors)
{
    if (!o.contains(QLatin1String(key))) {
        errors << QStringLiteral("%1.%2: missing").arg(prefix, QLatin1String(key));
        return;
    }
    reader.number(key, value, anyNumber, "must be a finite number");
}

void requiredString(FieldReader &reader, const QJsonObject &o, const QString &prefix, const char *key, QString &value,
                    QStringList &errors)
{
    if (!o.contains(QLatin1String(key))) {
        errors << QStringLiteral("%1.%2: missing").arg(prefix, QLatin1String(key));
        return;
    }
    reader.string(key, value);
}

TeachPoint readPoint(const QJsonValue &v, const QString &at, QStringList &errors, QStringList &warnings)
{
    TeachPoint p;
    if (!v.isObject()) {
        errors << QStringLiteral("%1 = %2: must be an object").arg(at, showJson(v));
        return p;
    }
    const QJsonObject o = v.toObject();
    FieldReader r(o, at, errors);
    requiredString(r, o, at, "name", p.name, errors);
    requiredNumber(r, o, at, "x", p.pose.x, errors);
    requiredNumber(r, o, at, "y", p.pose.y, errors);
    requiredNumber(r, o, at, "z", p.pose.z, errors);
    requiredNumber(r, o, at, "phi", p.pose.phi, errors);
    r.string("note", p.note);
    r.reportUnknown({QStringLiteral("name"), QStringLiteral("x"), QStringLiteral("y"), QStringLiteral("z"),
                     QStringLiteral("phi"), QStringLiteral("note")},
                    warnings);
    return p;
}

ProgramStep readStep(const QJsonValue &v, const QString &at, QStringList &errors, QStringList &warnings)
{
    ProgramStep s;
    if (!v.isObject()) {
        errors << QStringLiteral("%1 = %2: must be an object").arg(at, showJson(v));
        return s;
    }
    const QJsonObject o = v.toObject();
    FieldReader r(o, at, errors);
    QString kind;
    requiredString(r, o, at, "kind", kind, errors);
    if (!o.value(QStringLiteral("kind")).isString())
        return s;
    const auto k = stepKindFromName(kind);
    if (!k) {
        r.reject("kind", o.value(QStringLiteral("kind")), QStringLiteral("unknown kind (expected move, vacuum, wait or conveyor)"));
        return s;
    }
    s.kind = *k;
    QStringList known{QStringLiteral("kind")};
    switch (s.kind) {
    case ProgramStep::Move:
        requiredString(r, o, at, "point", s.point, errors);
        requiredNumber(r, o, at, "speed", s.speed, errors);
        known << QStringLiteral("point") << QStringLiteral("speed");
        break;
    case ProgramStep::Vacuum:
        if (!o.contains(QStringLiteral("on")))
            errors << QStringLiteral("%1.on: missing").arg(at);
        else if (!o.value(QStringLiteral("on")).isBool())
            r.reject("on", o.value(QStringLiteral("on")), QStringLiteral("must be true or false"));
        else
            s.on = o.value(QStringLiteral("on")).toBool();
        known << QStringLiteral("on");
        break;
    case ProgramStep::Wait:
        requiredNumber(r, o, at, "seconds", s.seconds, errors);
        known << QStringLiteral("seconds");
        break;
    case ProgramStep::Conveyor:
        requiredNumber(r, o, at, "conveyorSpeed", s.conveyorSpeed, errors);
        known << QStringLiteral("conveyorSpeed");
        break;
    }
    r.reportUnknown(known, warnings);
    return s;
}

TeachProgram readProgram(const QJsonValue &v, const QString &at, QStringList &errors, QStringList &warnings)
{
    TeachProgram p;
    if (!v.isObject()) {
        errors << QStringLiteral("%1 = %2: must be an object").arg(at, showJson(v));
        return p;
    }
    const QJsonObject o = v.toObject();
    FieldReader r(o, at, errors);
    requiredString(r, o, at, "name", p.name, errors);
    const QJsonArray steps = r.array("steps");
    for (qsizetype i = 0; i < steps.size(); ++i)
        p.steps.push_back(readStep(steps.at(i), QStringLiteral("%1.steps[%2]").arg(at).arg(i), errors, warnings));
    r.reportUnknown({QStringLiteral("name"), QStringLiteral("steps")}, warnings);
    return p;
}

} // namespace

TeachLoadResult teachFromJson(const QByteArray &json)
{
    TeachLoadResult result;
    QJsonParseError parseError{};
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        result.errors << QStringLiteral("not valid JSON at byte %1: %2").arg(parseError.offset).arg(parseError.errorString());
        return result;
    }
    if (!doc.isObject()) {
        result.errors << QStringLiteral("the top level must be a JSON object");
        return result;
    }
    const QJsonObject top = doc.object();
    QStringList errors, warnings;
    FieldReader root(top, QStringLiteral("teach"), errors);
    const QJsonValue format = top.value(QStringLiteral("format"));
    if (!top.contains(QStringLiteral("format")))
        errors << QStringLiteral("teach.format: missing; a teach file declares \"format\": \"%1\"").arg(kFormat);
    else if (format.toString() != kFormat)
        root.reject("format", format, QStringLiteral("not a teach file (expected \"%1\")").arg(kFormat));
    int version = 0;
    if (!top.contains(QStringLiteral("version"))) {
        errors << QStringLiteral("teach.version: missing; this file format needs \"version\": %1").arg(kTeachVersion);
    } else {
        root.integer("version", version, 1, 1000000);
        if (version > kTeachVersion)
            errors << QStringLiteral("teach.version = %1: written by a newer DeltaPick (this one reads up to %2)")
                          .arg(version)
                          .arg(kTeachVersion);
    }
    if (!errors.isEmpty()) { // not a teach file this build understands: do not guess at its contents
        result.errors = errors;
        return result;
    }
    TeachDocument d;
    const QJsonArray points = root.array("points");
    for (qsizetype i = 0; i < points.size(); ++i)
        d.points.push_back(readPoint(points.at(i), QStringLiteral("points[%1]").arg(i), errors, warnings));
    const QJsonArray programs = root.array("programs");
    for (qsizetype i = 0; i < programs.size(); ++i)
        d.programs.push_back(readProgram(programs.at(i), QStringLiteral("programs[%1]").arg(i), errors, warnings));
    root.reportUnknown({QStringLiteral("format"), QStringLiteral("version"), QStringLiteral("points"), QStringLiteral("programs")},
                       warnings);
    if (errors.isEmpty())
        errors = validateTeach(d);
    if (!errors.isEmpty()) {
        result.errors = errors + warnings;
        return result;
    }
    result.document = std::move(d);
    result.ok = true;
    result.errors = warnings;
    return result;
}

QByteArray teachToJson(const TeachDocument &document)
{
    QJsonArray points;
    for (const TeachPoint &p : document.points) {
        QJsonObject o;
        o.insert(QStringLiteral("name"), p.name);
        o.insert(QStringLiteral("x"), p.pose.x);
        o.insert(QStringLiteral("y"), p.pose.y);
        o.insert(QStringLiteral("z"), p.pose.z);
        o.insert(QStringLiteral("phi"), p.pose.phi);
        o.insert(QStringLiteral("note"), p.note);
        points.append(o);
    }
    QJsonArray programs;
    for (const TeachProgram &program : document.programs) {
        QJsonArray steps;
        for (const ProgramStep &s : program.steps) {
            QJsonObject o;
            o.insert(QStringLiteral("kind"), stepKindName(s.kind));
            switch (s.kind) {
            case ProgramStep::Move:
                o.insert(QStringLiteral("point"), s.point);
                o.insert(QStringLiteral("speed"), s.speed);
                break;
            case ProgramStep::Vacuum:
                o.insert(QStringLiteral("on"), s.on);
                break;
            case ProgramStep::Wait:
                o.insert(QStringLiteral("seconds"), s.seconds);
                break;
            case ProgramStep::Conveyor:
                o.insert(QStringLiteral("conveyorSpeed"), s.conveyorSpeed);
                break;
            }
            steps.append(o);
        }
        QJsonObject o;
        o.insert(QStringLiteral("name"), program.name);
        o.insert(QStringLiteral("steps"), steps);
        programs.append(o);
    }
    QJsonObject top;
    top.insert(QStringLiteral("format"), kFormat);
    top.insert(QStringLiteral("version"), kTeachVersion);
    top.insert(QStringLiteral("points"), points);
    top.insert(QStringLiteral("programs"), programs);
    return QJsonDocument(top).toJson(QJsonDocument::Indented);
}

TeachLoadResult loadTeachFile(const QString &path)
{
    TeachLoadResult r;
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        r.errors << QStringLiteral("cannot read %1: %2").arg(path, file.errorString());
        return r;
    }
    if (file.size() > kMaxBytes) {
        r.errors << QStringLiteral("%1 is %2 bytes; a teach file is at most %3").arg(path).arg(file.size()).arg(kMaxBytes);
        return r;
    }
    r = teachFromJson(file.readAll());
    for (QString &e : r.errors)
        e = QFileInfo(path).fileName() + QStringLiteral(": ") + e;
    return r;
}

QString saveTeachFile(const QString &path, const TeachDocument &document)
{
    if (const QStringList errors = validateTeach(document); !errors.isEmpty())
        return QStringLiteral("not saved: %1").arg(errors.join(QStringLiteral("; ")));
    return files::writeFileAtomically(path, teachToJson(document), files::Folder::Create);
}

} // namespace deltapick::teach
