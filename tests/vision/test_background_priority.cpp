// Background work (rendering, detection) runs at a lower priority than the control loop, for its own
// thread only.
#include "core/vision/background_priority.h"

#include <QTest>

#include <algorithm>
#include <thread>

using namespace deltapick;

class TestBackgroundPriority : public QObject
{
    Q_OBJECT

private slots:
    void lowering_changesTheCallingThreadOnly()
    {
#if defined(__linux__)
        const int mine = vision::currentThreadNice();
        int before = 0, after = 0;
        bool ok = false;
        std::thread worker([&] {
            before = vision::currentThreadNice();
            ok = vision::lowerCurrentThreadPriority();
            after = vision::currentThreadNice();
        });
        worker.join();
        QVERIFY(ok);
        QCOMPARE(before, mine);
        QCOMPARE(after, std::min(19, before + vision::kBackgroundNice));
        QCOMPARE(vision::currentThreadNice(), mine); // this thread and the process are untouched
#else
        QSKIP("per-thread priorities are Linux only");
#endif
    }

    void aNonPositiveIncrement_changesNothing()
    {
        int before = 0, after = 0;
        bool ok = true;
        std::thread worker([&] {
            before = vision::currentThreadNice();
            ok = vision::lowerCurrentThreadPriority(0);
            after = vision::currentThreadNice();
        });
        worker.join();
        QVERIFY(!ok);
        QCOMPARE(after, before);
    }
};

QTEST_APPLESS_MAIN(TestBackgroundPriority)
#include "test_background_priority.moc"
