// Live HSV tuning: a slider move publishes a new DetectorSettings revision and changes the mask on a
// synthetic frame; parameters the validator refuses are not published; Revert restores; Save writes
// the detector parameter file.
#include "ui/settings/hsv_tuning_widget.h"

#include "core/vision/detector_params_io.h"

#include <QColor>
#include <QPainter>
#include <QSignalSpy>
#include <QSlider>
#include <QTemporaryDir>
#include <QTest>

using namespace deltapick;
using deltapick::ui::HsvTuningWidget;
using Bound = HsvTuningWidget::Bound;

namespace {

/// 200×100: a pure red square (60×60, H 0, S 255, V 255), a darker red one (60×60, V ≈ 180) on grey.
QImage syntheticFrame()
{
    QImage image(200, 100, QImage::Format_RGB32);
    image.fill(QColor(128, 128, 128));
    QPainter p(&image);
    p.fillRect(QRect(10, 20, 60, 60), QColor(255, 0, 0));
    p.fillRect(QRect(120, 20, 60, 60), QColor(180, 0, 0));
    return image;
}

int whitePixels(const QImage &mask)
{
    int n = 0;
    for (int y = 0; y < mask.height(); ++y) {
        const uchar *line = mask.constScanLine(y);
        for (int x = 0; x < mask.width(); ++x)
            n += line[x] == 255 ? 1 : 0;
    }
    return n;
}

} // namespace

class TestHsvTuning : public QObject
{
    Q_OBJECT

private slots:
    void sliderPublishes_andChangesTheMask_revertRestores()
    {
        auto settings = std::make_shared<vision::DetectorSettings>();
        HsvTuningWidget w(settings, QString());
        QCOMPARE(w.currentClass(), 0);
        QCOMPARE(settings->snapshot().params->classes[0].name, QStringLiteral("red"));
        QVERIFY(w.maskImage().isNull());
        w.setFrame(syntheticFrame());
        const int both = whitePixels(w.maskImage());
        QCOMPARE(both, 2 * 60 * 60);
        QCOMPARE(w.maskImage().format(), QImage::Format_Grayscale8);
        QVERIFY(!w.preview().isNull());

        QSignalSpy published(&w, &HsvTuningWidget::paramsPublished);
        const std::uint64_t before = settings->revision();
        w.slider(Bound::ValMin)->setValue(200); // the darker square (V ≈ 180) drops out
        QCOMPARE(published.size(), 1);
        QVERIFY(settings->revision() > before);
        QCOMPARE(published.at(0).at(0).toULongLong(), settings->revision());
        QCOMPARE(settings->snapshot().params->classes[0].range.valMin, 200);
        QCOMPARE(whitePixels(w.maskImage()), 60 * 60);
        QVERIFY(w.problems().isEmpty());

        const std::uint64_t afterMove = settings->revision();
        w.revert();
        QVERIFY(settings->revision() > afterMove);
        QCOMPARE(settings->snapshot().params->classes[0].range.valMin, vision::defaultDetectorParams().classes[0].range.valMin);
        QCOMPARE(w.slider(Bound::ValMin)->value(), vision::defaultDetectorParams().classes[0].range.valMin);
        QCOMPARE(whitePixels(w.maskImage()), both);
    }

    void refusedParameters_areNotPublished()
    {
        auto settings = std::make_shared<vision::DetectorSettings>();
        HsvTuningWidget w(settings, QString());
        w.setFrame(syntheticFrame());
        const std::uint64_t before = settings->revision();
        w.slider(Bound::HueMax)->setValue(30); // red 170..30 overlaps yellow 20..35
        QCOMPARE(settings->revision(), before);
        QVERIFY2(w.problems().contains(QStringLiteral("overlaps")), qPrintable(w.problems()));
        QCOMPARE(settings->snapshot().params->classes[0].range.hueMax, vision::defaultDetectorParams().classes[0].range.hueMax);
        QCOMPARE(w.editedParams().classes[0].range.hueMax, 30); // the preview shows what is being edited
        w.slider(Bound::HueMax)->setValue(12);
        QVERIFY(settings->revision() > before);
        QVERIFY(w.problems().isEmpty());
    }

    void otherClass_editsItsOwnRange()
    {
        auto settings = std::make_shared<vision::DetectorSettings>();
        HsvTuningWidget w(settings, QString());
        w.setFrame(syntheticFrame());
        w.setCurrentClass(1); // green: nothing green in the frame
        QCOMPARE(whitePixels(w.maskImage()), 0);
        QCOMPARE(w.slider(Bound::HueMin)->value(), vision::defaultDetectorParams().classes[1].range.hueMin);
        w.slider(Bound::SatMin)->setValue(100);
        QCOMPARE(settings->snapshot().params->classes[1].range.satMin, 100);
        QCOMPARE(settings->snapshot().params->classes[0].range.satMin, vision::defaultDetectorParams().classes[0].range.satMin);
    }

    void save_writesTheParameterFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("detector-params.json"));
        auto settings = std::make_shared<vision::DetectorSettings>();
        HsvTuningWidget w(settings, path);
        QSignalSpy saved(&w, &HsvTuningWidget::paramsSaved);
        w.slider(Bound::ValMin)->setValue(150);
        QVERIFY(w.save());
        QCOMPARE(saved.size(), 1);
        const vision::ParamsLoadResult r = vision::loadParams(path);
        QVERIFY2(r.ok, qPrintable(r.errors.join(QLatin1Char('\n'))));
        QCOMPARE(r.params.classes[0].range.valMin, 150);
        w.slider(Bound::ValMin)->setValue(160);
        w.revert(); // back to the saved state, not the start
        QCOMPARE(settings->snapshot().params->classes[0].range.valMin, 150);

        HsvTuningWidget broken(settings, dir.filePath(QStringLiteral("detector-params.json/inside")));
        QVERIFY(!broken.save());
        QVERIFY(!broken.problems().isEmpty());
    }
};

QTEST_MAIN(TestHsvTuning)
#include "test_hsv_tuning.moc"
