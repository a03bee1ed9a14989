// The teach panel without devices: Record takes the measured pose, cells are edited and checked,
// points deleted and reordered, programs built from steps of the four kinds; every edit undoes and
// redoes (buttons and Ctrl+Z / Ctrl+Shift+Z); a saved document loads back equal, a broken file or an
// unwritable path is reported and changes nothing; the reach column follows the attached robot.
#include "ui/teach/point_table_model.h"
#include "ui/teach/program_panel.h"
#include "ui/teach/step_table_model.h"
#include "ui/teach/teach_editor.h"
#include "ui/teach/teach_panel.h"

#include "core/teach/teach_file.h"

#include <QComboBox>
#include <QFile>
#include <QPushButton>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QToolButton>
#include <QUndoStack>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;
using teach::ProgramStep;

namespace {

template <typename T = QPushButton>
T *child(QWidget *w, const char *name)
{
    T *c = w->findChild<T *>(QLatin1String(name));
    if (!c)
        qFatal("no child %s", name);
    return c;
}

void click(QWidget *w, const char *name) { QTest::mouseClick(child<QAbstractButton>(w, name), Qt::LeftButton); }

QStringList names(const teach::TeachDocument &d)
{
    QStringList n;
    for (const auto &p : d.points)
        n << p.name;
    return n;
}

} // namespace

class TestTeachPanel : public QObject
{
    Q_OBJECT

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void recordEditDeleteMove_withUndoRedo()
    {
        TeachPanel panel;
        panel.resize(1100, 600);
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        PointTableModel *model = panel.pointModel();
        QUndoStack *stack = panel.editor()->undoStack();

        QVERIFY(!child(&panel, "teachRecord")->isEnabled()); // no measured pose yet
        panel.setMeasured({0.010, -0.020, -0.700, 0.1});
        click(&panel, "teachRecord");
        panel.setMeasured({0.050, 0.030, -0.650, -0.2});
        click(&panel, "teachRecord");
        QCOMPARE(names(panel.document()), (QStringList{QStringLiteral("P1"), QStringLiteral("P2")}));
        QCOMPARE(model->data(model->index(0, PointTableModel::X), Qt::DisplayRole).toString(), QStringLiteral("10.0"));
        QCOMPARE(model->data(model->index(1, PointTableModel::Z), Qt::DisplayRole).toString(), QStringLiteral("-650.0"));
        QCOMPARE(model->data(model->index(0, PointTableModel::Phi), Qt::DisplayRole).toString(), QStringLiteral("5.73"));
        QCOMPARE(model->data(model->index(0, PointTableModel::Reach), Qt::DisplayRole).toString(), QStringLiteral("–"));
        QCOMPARE(panel.selectedPoint(), 1);
        QVERIFY2(panel.previewText().contains(QLatin1String("P2: 0.0 mm")), qPrintable(panel.previewText()));

        // Edits: a coordinate in mm, a rename; a non-number and a duplicate name are refused.
        QVERIFY(model->setData(model->index(0, PointTableModel::X), QStringLiteral("12.5"), Qt::EditRole));
        QCOMPARE(panel.document().points[0].pose.x, 0.0125);
        QVERIFY(!model->setData(model->index(0, PointTableModel::Y), QStringLiteral("abc"), Qt::EditRole));
        QVERIFY2(panel.statusText().contains(QLatin1String("abc")), qPrintable(panel.statusText()));
        QVERIFY(model->setData(model->index(1, PointTableModel::Name), QStringLiteral("B"), Qt::EditRole));
        QVERIFY(!model->setData(model->index(1, PointTableModel::Name), QStringLiteral("P1"), Qt::EditRole));
        QVERIFY2(panel.statusText().contains(QLatin1String("duplicate name")), qPrintable(panel.statusText()));
        QVERIFY(!model->setData(model->index(1, PointTableModel::Name), QStringLiteral("  "), Qt::EditRole));
        QCOMPARE(names(panel.document()), (QStringList{QStringLiteral("P1"), QStringLiteral("B")}));

        // Reorder: B up.
        panel.selectPoint(1);
        click(&panel, "teachUp");
        QCOMPARE(names(panel.document()), (QStringList{QStringLiteral("B"), QStringLiteral("P1")}));
        QCOMPARE(panel.selectedPoint(), 0);
        click(&panel, "teachDown");
        QCOMPARE(names(panel.document()), (QStringList{QStringLiteral("P1"), QStringLiteral("B")}));

        // A point a program moves to cannot be deleted; renaming it follows into the program.
        QVERIFY(panel.editor()->addProgram(QStringLiteral("pick")));
        QVERIFY(panel.editor()->addStep(0, ProgramStep::move(QStringLiteral("B"), 0.5)));
        QVERIFY(model->setData(model->index(1, PointTableModel::Name), QStringLiteral("drop"), Qt::EditRole));
        QCOMPARE(panel.document().programs[0].steps[0].point, QStringLiteral("drop"));
        panel.selectPoint(1);
        click(&panel, "teachDelete");
        QCOMPARE(panel.document().points.size(), std::size_t(2));
        QVERIFY2(panel.statusText().contains(QLatin1String("used by program pick")), qPrintable(panel.statusText()));
        panel.selectPoint(0);
        click(&panel, "teachDelete");
        QCOMPARE(names(panel.document()), QStringList{QStringLiteral("drop")});
        const teach::TeachDocument final = panel.document();

        // Undo with Ctrl+Z brings P1 back, Ctrl+Shift+Z deletes it again.
        panel.activateWindow();
        panel.setFocus();
        QTest::keyClick(&panel, Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(names(panel.document()), (QStringList{QStringLiteral("P1"), QStringLiteral("drop")}));
        QTest::keyClick(&panel, Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(panel.document() == final);

        // The undo button all the way back to the empty document, redo all the way forward.
        int undos = 0;
        while (child<QToolButton>(&panel, "teachUndo")->isEnabled() && undos < 50) {
            click(&panel, "teachUndo");
            ++undos;
        }
        QCOMPARE(undos, stack->count());
        QVERIFY(panel.document().points.empty() && panel.document().programs.empty());
        QCOMPARE(model->rowCount(), 0);
        while (child<QToolButton>(&panel, "teachRedo")->isEnabled())
            click(&panel, "teachRedo");
        QVERIFY(panel.document() == final);
        QCOMPARE(model->rowCount(), 1);
    }

    void programSteps_addReorderEdit_andUndo()
    {
        TeachPanel panel;
        panel.show();
        QVERIFY(QTest::qWaitForWindowExposed(&panel));
        ProgramPanel *programs = panel.programPanel();
        StepTableModel *steps = programs->stepModel();
        panel.setMeasured({0.0, 0.0, -0.7, 0.0});
        click(&panel, "teachRecord");
        click(programs, "programNew");
        QCOMPARE(panel.document().programs.size(), std::size_t(1));
        QCOMPARE(programs->selectedProgram(), 0);
        auto *kind = child<QComboBox>(programs, "stepKind");
        for (int k = 0; k < 4; ++k) {
            kind->setCurrentIndex(k);
            click(programs, "stepAdd");
        }
        const auto &s = panel.document().programs[0].steps;
        QCOMPARE(s.size(), std::size_t(4));
        QCOMPARE(s[0].kind, ProgramStep::Move);
        QCOMPARE(s[0].point, QStringLiteral("P1"));
        QCOMPARE(s[3].kind, ProgramStep::Conveyor);
        QCOMPARE(steps->data(steps->index(0, StepTableModel::Speed), Qt::DisplayRole).toString(), QStringLiteral("50 %"));

        // Edit: wait 0.2 s, vacuum off by its check box, speed 80 %; a negative wait and 150 % refused.
        QVERIFY(steps->setData(steps->index(2, StepTableModel::Value), QStringLiteral("0.2"), Qt::EditRole));
        QCOMPARE(panel.document().programs[0].steps[2].seconds, 0.2);
        QVERIFY(!steps->setData(steps->index(2, StepTableModel::Value), QStringLiteral("-1"), Qt::EditRole));
        QVERIFY2(programs->statusText().contains(QLatin1String("seconds = -1")), qPrintable(programs->statusText()));
        QVERIFY(steps->setData(steps->index(1, StepTableModel::Value), int(Qt::Unchecked), Qt::CheckStateRole));
        QVERIFY(!panel.document().programs[0].steps[1].on);
        QVERIFY(steps->setData(steps->index(0, StepTableModel::Speed), QStringLiteral("80"), Qt::EditRole));
        QCOMPARE(panel.document().programs[0].steps[0].speed, 0.8);
        QVERIFY(!steps->setData(steps->index(0, StepTableModel::Speed), QStringLiteral("150"), Qt::EditRole));
        QVERIFY(!steps->setData(steps->index(0, StepTableModel::Value), QStringLiteral("nowhere"), Qt::EditRole));
        QVERIFY2(programs->statusText().contains(QLatin1String("no such point")), qPrintable(programs->statusText()));

        // Reorder and remove with the buttons; undo restores.
        const auto before = panel.document();
        programs->findChild<QTableView *>(QStringLiteral("programSteps"))->selectRow(3);
        click(programs, "stepUp");
        QCOMPARE(panel.document().programs[0].steps[2].kind, ProgramStep::Conveyor);
        QCOMPARE(programs->selectedStep(), 2);
        click(programs, "stepRemove");
        QCOMPARE(panel.document().programs[0].steps.size(), std::size_t(3));
        QCOMPARE(panel.document().programs[0].steps[2].kind, ProgramStep::Wait);
        panel.editor()->undoStack()->undo();
        panel.editor()->undoStack()->undo();
        QVERIFY(panel.document() == before);

        // Without a cell nothing runs.
        QVERIFY(!child(programs, "programRun")->isEnabled());
        QVERIFY(!child(programs, "programStop")->isEnabled());
        QVERIFY(!child(&panel, "teachGoTo")->isEnabled());
    }

    void saveAndLoad_roundTrip_errorsShown()
    {
        QTemporaryDir dir;
        TeachPanel panel;
        panel.setMeasured({0.01, 0.02, -0.7, 0.3});
        panel.recordPoint();
        panel.setMeasured({-0.0312345678, 0.0, -0.75, 0.0});
        panel.recordPoint();
        panel.editor()->addProgram(QStringLiteral("cycle"));
        panel.editor()->addStep(0, ProgramStep::move(QStringLiteral("P2"), 0.4));
        panel.editor()->addStep(0, ProgramStep::vacuum(true));
        panel.editor()->addStep(0, ProgramStep::wait(0.25));
        panel.editor()->addStep(0, ProgramStep::conveyor(0.1));
        const QString path = dir.filePath(QStringLiteral("cell.teach.json"));
        QCOMPARE(panel.saveTo(path), QString());

        TeachPanel other;
        QCOMPARE(other.loadFrom(path), QString());
        QVERIFY(other.document() == panel.document());
        QCOMPARE(other.pointModel()->rowCount(), 2);
        QCOMPARE(other.programPanel()->stepModel()->rowCount(), 4);
        other.editor()->undoStack()->undo(); // loading is an edit too
        QVERIFY(other.document().points.empty());

        // A broken file: reported, the document unchanged.
        QFile broken(dir.filePath(QStringLiteral("broken.json")));
        QVERIFY(broken.open(QIODevice::WriteOnly));
        broken.write(R"({"format": "deltapick-teach", "version": 1, "points": [{"name": "A", "x": 0, "y": 0, "z": -0.7, "phi": "x"}]})");
        broken.close();
        const QString why = panel.loadFrom(broken.fileName());
        QVERIFY2(why.contains(QLatin1String("points[0].phi = \"x\": must be a number")), qPrintable(why));
        QVERIFY(panel.statusText().contains(QLatin1String("Not loaded")));
        QCOMPARE(panel.document().points.size(), std::size_t(2));

        // An unwritable path (a folder): reported, the saved file intact.
        QVERIFY(!panel.saveTo(dir.path()).isEmpty());
        QVERIFY(panel.statusText().startsWith(QLatin1String("Not saved")));
        QVERIFY(teach::loadTeachFile(path).document == panel.document());
    }

    void reachColumn_followsTheAttachedRobot()
    {
        TeachPanel panel;
        const kinematics::DeltaKinematics kin;
        const auto env = kinematics::WorkspaceEnvelope::compute(kin);
        panel.setMeasured(kin.homePose());
        panel.recordPoint();
        kinematics::Pose far = kin.homePose();
        far.x = 1.5;
        panel.setMeasured(far);
        panel.recordPoint();
        panel.attach(nullptr, kin, env);
        PointTableModel *m = panel.pointModel();
        QCOMPARE(m->data(m->index(0, PointTableModel::Reach), Qt::DisplayRole).toString(), QStringLiteral("✓"));
        QCOMPARE(m->data(m->index(1, PointTableModel::Reach), Qt::DisplayRole).toString(), QStringLiteral("✗"));
        const QString tip = m->data(m->index(1, PointTableModel::Reach), Qt::ToolTipRole).toString();
        QVERIFY2(tip.contains(QLatin1String("outside the workspace")), qPrintable(tip));
        panel.selectPoint(1);
        QVERIFY2(panel.previewText().contains(QLatin1String("not reachable")), qPrintable(panel.previewText()));
        panel.selectPoint(0);
        QVERIFY2(panel.previewText().contains(QStringLiteral("1500.0 mm, Δφ 0.0° from here; reachable")), qPrintable(panel.previewText()));
        panel.detach();
        QCOMPARE(m->data(m->index(0, PointTableModel::Reach), Qt::DisplayRole).toString(), QStringLiteral("–"));
    }
};

QTEST_MAIN(TestTeachPanel)
#include "test_teach_panel.moc"
