#pragma once
/// Taught points and the programs built from them. Units are the core's: metres and radians; the UI
/// converts to mm and degrees at its edge.

#include "core/kinematics/types.h"

#include <QString>
#include <QStringList>

#include <optional>
#include <vector>

namespace deltapick::teach {

/// A named tool pose recorded by the operator.
struct TeachPoint
{
    QString name;         ///< unique within a document, never empty
    kinematics::Pose pose; ///< [m, rad]
    QString note;         ///< free text
};

/// One instruction of a program. Only the fields of its kind are used.
struct ProgramStep
{
    enum Kind { Move, Vacuum, Wait, Conveyor };

    Kind kind = Move;
    QString point;              ///< Move: the point to go to (by name)
    double speed = 0.5;         ///< Move: fraction (0, 1] of the robot's limits
    bool on = false;            ///< Vacuum: valve open
    double seconds = 0.0;       ///< Wait: duration [s], ≥ 0
    double conveyorSpeed = 0.0; ///< Conveyor: belt set-point [m/s], ≥ 0

    [[nodiscard]] static ProgramStep move(const QString &point, double speed);
    [[nodiscard]] static ProgramStep vacuum(bool on);
    [[nodiscard]] static ProgramStep wait(double seconds);
    [[nodiscard]] static ProgramStep conveyor(double speed);
};

/// The file's name of a step kind: "move", "vacuum", "wait", "conveyor".
[[nodiscard]] QString stepKindName(ProgramStep::Kind kind);
[[nodiscard]] std::optional<ProgramStep::Kind> stepKindFromName(const QString &name);
/// Log text of a step, e.g. "move to A at 50 %", "wait 0.20 s".
[[nodiscard]] QString describeStep(const ProgramStep &step);

struct TeachProgram
{
    QString name; ///< unique within a document, never empty
    std::vector<ProgramStep> steps;
};

struct TeachDocument
{
    std::vector<TeachPoint> points;
    std::vector<TeachProgram> programs;

    /// Index of the point / program of that name, −1 if none.
    [[nodiscard]] int pointIndex(const QString &name) const;
    [[nodiscard]] int programIndex(const QString &name) const;
    /// The point / program of that name, nullptr if none.
    [[nodiscard]] const TeachPoint *point(const QString &name) const;
    [[nodiscard]] const TeachProgram *program(const QString &name) const;
};

[[nodiscard]] bool operator==(const TeachPoint &a, const TeachPoint &b);
[[nodiscard]] bool operator==(const ProgramStep &a, const ProgramStep &b);
[[nodiscard]] bool operator==(const TeachProgram &a, const TeachProgram &b);
[[nodiscard]] bool operator==(const TeachDocument &a, const TeachDocument &b);

/// Every problem of a document as "field = value: reason" (field paths as in the file, e.g.
/// "points[1].name"): empty or duplicate names, non-finite poses, a Move to an unknown point, a speed
/// outside (0, 1], a negative or non-finite wait or conveyor speed. Empty when the document is valid.
[[nodiscard]] QStringList validateTeach(const TeachDocument &document);

} // namespace deltapick::teach
