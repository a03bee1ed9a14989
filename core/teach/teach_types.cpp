#include "core/teach/teach_types.h"

#include <QSet>

#include <cmath>

namespace deltapick::teach {

ProgramStep ProgramStep::move(const QString &point, double speed)
{
    ProgramStep s;
    s.kind = Move;
    s.point = point;
    s.speed = speed;
    return s;
}

ProgramStep ProgramStep::vacuum(bool on)
{
    ProgramStep s;
    s.kind = Vacuum;
    s.on = on;
    return s;
}

ProgramStep ProgramStep::wait(double seconds)
{
    ProgramStep s;
    s.kind = Wait;
    s.seconds = seconds;
    return s;
}

ProgramStep ProgramStep::conveyor(double speed)
{
    ProgramStep s;
    s.kind = Conveyor;
    s.conveyorSpeed = speed;
    return s;
}

QString stepKindName(ProgramStep::Kind kind)
{
    switch (kind) {
    case ProgramStep::Move:
        return QStringLiteral("move");
    case ProgramStep::Vacuum:
        return QStringLiteral("vacuum");
    case ProgramStep::Wait:
        return QStringLiteral("wait");
    case ProgramStep::Conveyor:
        return QStringLiteral("conveyor");
    }
    return QStringLiteral("move");
}

std::optional<ProgramStep::Kind> stepKindFromName(const QString &name)
{
    for (const ProgramStep::Kind k : {ProgramStep::Move, ProgramStep::Vacuum, ProgramStep::Wait, ProgramStep::Conveyor})
        if (stepKindName(k) == name)
            return k;
    return std::nullopt;
}

QString describeStep(const ProgramStep &step)
{
    switch (step.kind) {
    case ProgramStep::Move:
        return QStringLiteral("move to %1 at %2 %").arg(step.point).arg(step.speed * 100.0, 0, 'f', 0);
    case ProgramStep::Vacuum:
        return step.on ? QStringLiteral("vacuum on") : QStringLiteral("vacuum off");
    case ProgramStep::Wait:
        return QStringLiteral("wait %1 s").arg(step.seconds, 0, 'f', 2);
    case ProgramStep::Conveyor:
        return QStringLiteral("conveyor %1 m/s").arg(step.conveyorSpeed, 0, 'f', 3);
    }
    return {};
}

int TeachDocument::pointIndex(const QString &name) const
{
    for (std::size_t i = 0; i < points.size(); ++i)
        if (points[i].name == name)
            return int(i);
    return -1;
}

int TeachDocument::programIndex(const QString &name) const
{
    for (std::size_t i = 0; i < programs.size(); ++i)
        if (programs[i].name == name)
            return int(i);
    return -1;
}

const TeachPoint *TeachDocument::point(const QString &name) const
{
    const int i = pointIndex(name);
    return i < 0 ? nullptr : &points[std::size_t(i)];
}

const TeachProgram *TeachDocument::program(const QString &name) const
{
    const int i = programIndex(name);
    return i < 0 ? nullptr : &programs[std::size_t(i)];
}

bool operator==(const TeachPoint &a, const TeachPoint &b)
{
    return a.name == b.name && a.note == b.note && a.pose.vector() == b.pose.vector();
}

bool operator==(const ProgramStep &a, const ProgramStep &b)
{
    if (a.kind != b.kind)
        return false;
    switch (a.kind) {
    case ProgramStep::Move:
        return a.point == b.point && a.speed == b.speed;
    case ProgramStep::Vacuum:
        return a.on == b.on;
    case ProgramStep::Wait:
        return a.seconds == b.seconds;
    case ProgramStep::Conveyor:
        return a.conveyorSpeed == b.conveyorSpeed;
    }
    return false;
}

bool operator==(const TeachProgram &a, const TeachProgram &b) { return a.name == b.name && a.steps == b.steps; }

bool operator==(const TeachDocument &a, const TeachDocument &b) { return a.points == b.points && a.programs == b.programs; }

namespace {

QString quoted(const QString &s) { return QLatin1Char('"') + s + QLatin1Char('"'); }

void checkName(const QString &field, const QString &name, QSet<QString> &seen, QStringList &errors)
{
    if (name.trimmed().isEmpty())
        errors << QStringLiteral("%1 = %2: must not be empty").arg(field, quoted(name));
    else if (seen.contains(name))
        errors << QStringLiteral("%1 = %2: duplicate name").arg(field, quoted(name));
    seen.insert(name);
}

} // namespace

QStringList validateTeach(const TeachDocument &document)
{
    QStringList errors;
    QSet<QString> pointNames;
    for (std::size_t i = 0; i < document.points.size(); ++i) {
        const TeachPoint &p = document.points[i];
        const QString at = QStringLiteral("points[%1]").arg(i);
        checkName(at + QStringLiteral(".name"), p.name, pointNames, errors);
        const std::pair<const char *, double> coords[] = {{"x", p.pose.x}, {"y", p.pose.y}, {"z", p.pose.z}, {"phi", p.pose.phi}};
        for (const auto &[key, value] : coords)
            if (!std::isfinite(value))
                errors << QStringLiteral("%1.%2 = %3: must be a finite number").arg(at, QLatin1String(key)).arg(value);
    }
    QSet<QString> programNames;
    for (std::size_t i = 0; i < document.programs.size(); ++i) {
        const TeachProgram &program = document.programs[i];
        const QString at = QStringLiteral("programs[%1]").arg(i);
        checkName(at + QStringLiteral(".name"), program.name, programNames, errors);
        for (std::size_t j = 0; j < program.steps.size(); ++j) {
            const ProgramStep &s = program.steps[j];
            const QString st = QStringLiteral("%1.steps[%2]").arg(at).arg(j);
            switch (s.kind) {
            case ProgramStep::Move:
                if (document.pointIndex(s.point) < 0)
                    errors << QStringLiteral("%1.point = %2: no such point").arg(st, quoted(s.point));
                if (!(std::isfinite(s.speed) && s.speed > 0.0 && s.speed <= 1.0))
                    errors << QStringLiteral("%1.speed = %2: must lie in (0, 1]").arg(st).arg(s.speed);
                break;
            case ProgramStep::Vacuum:
                break;
            case ProgramStep::Wait:
                if (!(std::isfinite(s.seconds) && s.seconds >= 0.0))
                    errors << QStringLiteral("%1.seconds = %2: must be a finite number ≥ 0").arg(st).arg(s.seconds);
                break;
            case ProgramStep::Conveyor:
                if (!(std::isfinite(s.conveyorSpeed) && s.conveyorSpeed >= 0.0))
                    errors << QStringLiteral("%1.conveyorSpeed = %2: must be a finite number ≥ 0 m/s").arg(st).arg(s.conveyorSpeed);
                break;
            }
        }
    }
    return errors;
}

} // namespace deltapick::teach
