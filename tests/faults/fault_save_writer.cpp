// Helper process of test_fault_matrix_files: saves the configuration, the camera intrinsics (the first
// step of the calibration store) and, when this build has core/teach, a teach file into DIR, again and
// again, alternating between two versions of each (variant 0 and 1, see save_variants.h). Prints
// "ready" once every file exists, then keeps saving until it is killed (at most 60 s).
#include "save_variants.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTextStream>

#include <cstdio>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    const QStringList args = QCoreApplication::arguments();
    if (args.size() != 2) {
        std::fprintf(stderr, "usage: fault_save_writer DIR\n");
        return 2;
    }
    const QString dir = args.at(1);
    QElapsedTimer wall;
    wall.start();
    bool announced = false;
    for (int i = 0; wall.elapsed() < 60000; ++i) {
        const int variant = i % 2;
        const QString why = faultmatrix::saveAll(dir, variant);
        if (!why.isEmpty()) {
            std::fprintf(stderr, "fault_save_writer: %s\n", qPrintable(why));
            return 1;
        }
        if (!announced) {
            std::fprintf(stdout, "ready\n");
            std::fflush(stdout);
            announced = true;
        }
    }
    return 0;
}
