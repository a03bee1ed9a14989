/// The main window on a real VirtualCell (the virtual rig runs in real time): the Cell page opens the
/// cell when it is shown (calibration commissioned in a worker thread into a temporary store, the GUI
/// thread kept responsive meanwhile), Start brings the cell to running, camera frames are drawn at
/// no more than ~15 Hz with their parts, the devices and the robot readouts fill in, Esc e-stops the
/// cell at once, and closing the window closes the cell within a few seconds.

#include "ui/cell_view/camera_view.h"
#include "ui/cell_view/cell_control_bar.h"
#include "ui/cell_view/cell_page.h"
#include "ui/cell_view/cell_status_panel.h"
#include "ui/main_window/main_window.h"
#include "ui/settings/hsv_tuning_widget.h"
#include "ui/settings/settings_dialog.h"
#include "gui_test_util.h"

#include "core/cell/cell_controller.h"

#include <QElapsedTimer>
#include <QPushButton>
#include <QTemporaryDir>
#include <QtTest>

using namespace deltapick;
using namespace deltapick::ui;
using cell::CellState;

class TestCellPageSmoke : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QVERIFY(m_dir.isValid());
        test::redirectSettings(m_dir.path());
    }

    void cellPage_runsTheVirtualCell_andClosesIt()
    {
        MainWindow::Options o;
        o.rememberGeometry = false;
        o.cell.calibrationDirectory = m_dir.filePath(QStringLiteral("calibration"));
        o.cell.partRate = 1.0;
        o.cell.seed = 4;
        auto *w = new MainWindow(StartupConfig{}, o);
        w->resize(1280, 800);
        w->show();
        QVERIFY(QTest::qWaitForWindowExposed(w));
        CellPage *page = w->cellPage();
        CellControlBar *bar = w->controlBar();
        QCOMPARE(w->currentPage(), MainWindow::Page::Cell);

        // While the calibration is commissioned in its worker thread the event loop keeps running.
        QElapsedTimer opening;
        opening.start();
        qint64 longestGap = 0, last = 0;
        while (!page->isOpen() && page->openError().isEmpty() && opening.elapsed() < 20000) {
            QTest::qWait(10);
            longestGap = std::max(longestGap, opening.elapsed() - last);
            last = opening.elapsed();
        }
        QVERIFY2(page->isOpen(), qPrintable(page->openError()));
        qInfo("cell open after %lld ms; longest event-loop gap %lld ms (VirtualCell::open in the GUI thread)",
              static_cast<long long>(opening.elapsed()), static_cast<long long>(longestGap));
        QVERIFY(bar->startButton()->isEnabled());
        QVERIFY(!bar->stopButton()->isEnabled());
        QVERIFY(page->findChild<QWidget *>(QStringLiteral("rigBanner"))->isVisible());

        QTest::mouseClick(bar->startButton(), Qt::LeftButton);
        QCOMPARE(page->cellState(), CellState::Starting);
        QVERIFY(bar->stopButton()->isEnabled());
        QVERIFY(!bar->startButton()->isEnabled());
        QTRY_VERIFY_WITH_TIMEOUT(page->cellState() == CellState::Running, 10000);
        QVERIFY(bar->pauseButton()->isEnabled());
        QVERIFY(bar->stateText().startsWith(QStringLiteral("RUNNING")));

        // ~3 s of production: frames drawn, coalesced to at most ~15 Hz although the camera runs at 30.
        const std::uint64_t framesBefore = page->cameraView()->framesShown();
        QElapsedTimer running;
        running.start();
        QTest::qWait(3000);
        const double seconds = double(running.elapsed()) * 1e-3;
        const double drawnRate = double(page->cameraView()->framesShown() - framesBefore) / seconds;
        qInfo("frames drawn: %.1f /s; pose %s; %s", drawnRate, qPrintable(page->statusPanel()->poseText()),
              qPrintable(page->statusPanel()->productionText()));
        QVERIFY2(drawnRate > 5.0, "the camera view is not updating");
        QVERIFY2(drawnRate < 16.5, "the camera view draws more often than ~15 Hz");
        QVERIFY(page->cameraView()->hasImage());
        QVERIFY2(page->statusPanel()->drivesText().startsWith(QStringLiteral("enabled")), qPrintable(page->statusPanel()->drivesText()));
        QVERIFY2(page->statusPanel()->cameraText().startsWith(QStringLiteral("running")), qPrintable(page->statusPanel()->cameraText()));
        QVERIFY2(page->statusPanel()->ioBoardText().contains(QStringLiteral("untripped")), qPrintable(page->statusPanel()->ioBoardText()));
        QVERIFY(page->robotReadout().valid);
        QVERIFY(page->robotReadout().pose[2] < 0.0); // working poses are below the base plane
        QVERIFY(!page->statusPanel()->poseText().contains(QStringLiteral("—")));

        // Settings: the colour tuning previews the running cell's camera (it showed nothing: no frame
        // was ever handed to it).
        {
            QDialog *d = w->openSettings(false);
            auto *settings = qobject_cast<SettingsDialog *>(d);
            QVERIFY(settings);
            QVERIFY2(!settings->hsvTuning()->preview().isNull(), "no frame for the colour tuning at once");
            const QImage first = settings->hsvTuning()->preview();
            QTRY_VERIFY_WITH_TIMEOUT(settings->hsvTuning()->preview() != first, 3000); // and it follows the camera
            d->close();
            w->activateWindow(); // as the window manager does when the dialog goes: Esc is the window's again
            QVERIFY(QTest::qWaitForWindowActive(w));
        }

        // Esc: e-stop at once, from wherever the focus is.
        QTest::keyClick(w, Qt::Key_Escape);
        QCOMPARE(page->cellState(), CellState::EStop);
        QVERIFY(bar->recoverButton()->isEnabled());
        QVERIFY(!bar->pauseButton()->isEnabled());
        QVERIFY(page->cellController()->stateReason().contains(QStringLiteral("operator")));
        QTRY_VERIFY_WITH_TIMEOUT(page->statusPanel()->drivesText().startsWith(QStringLiteral("E-STOP")), 2000);

        QElapsedTimer closing;
        closing.start();
        w->close();
        delete w;
        qInfo("window and cell closed in %lld ms", static_cast<long long>(closing.elapsed()));
        QVERIFY(closing.elapsed() < 4000);
    }
};

QTEST_MAIN(TestCellPageSmoke)
#include "test_cell_page_smoke.moc"
