// Soak (issue #20): a real editor window edited at random for a while — hoops added, moved,
// recoloured and deleted, undo and redo, static checks and short simulations — in rounds of 40
// steps (STRINGSCULPT_SOAK_STEPS) that each start from the same document and replay the same
// random steps. Measured after a round, with the same document in the editor, the process must
// not grow: after the warm-up rounds, resident memory grows by at most 5 % (plus 4 MB for allocator
// noise), and the open file descriptors and threads come back to what they were. The default
// suite runs it for 2 minutes; ./scripts/soak MINUTES runs it longer (STRINGSCULPT_SOAK_SECONDS;
// STRINGSCULPT_SOAK_SEED repeats a run, STRINGSCULPT_SOAK_KINDS limits the kinds of step); the
// figures are printed as key=value lines (docs/RELIABILITY.md).
#include "Builders.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "src/Edits.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QRandomGenerator>
#include <QSettings>
#include <QTemporaryDir>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <malloc.h>
#include <unistd.h>

namespace {

double residentMb() {
    QFile statm(QStringLiteral("/proc/self/statm"));
    if (!statm.open(QIODevice::ReadOnly))
        return 0;
    const QList<QByteArray> fields = statm.readAll().split(' ');
    return fields.size() > 1 ? fields[1].toDouble() * double(sysconf(_SC_PAGESIZE)) / 1048576.0 : 0;
}

int entries(const char* dir) {
    return int(
        QDir(QString::fromLatin1(dir)).entryList(QDir::NoDotAndDotDot | QDir::AllEntries).size());
}

} // namespace

class TestSoak : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void randomEditingDoesNotGrow() {
        const int seconds = qEnvironmentVariableIntValue("STRINGSCULPT_SOAK_SECONDS") > 0
                                ? qEnvironmentVariableIntValue("STRINGSCULPT_SOAK_SECONDS")
                                : 120;
        const quint32 seed = qEnvironmentVariableIsSet("STRINGSCULPT_SOAK_SEED")
                                 ? qEnvironmentVariable("STRINGSCULPT_SOAK_SEED").toUInt()
                                 : QRandomGenerator::global()->generate();
        qInfo("soak_seed=%u", seed);
        // Every round replays the same steps (the generator restarts from the seed): the GL
        // driver's caches (llvmpipe compiles a shader variant for each new combination of state
        // it meets, and keeps it) fill in the warm-up, so what grows afterwards is memory the
        // same work keeps taking again — a leak — not a cache meeting new states
        // (docs/RELIABILITY.md, "Soak").
        QRandomGenerator random(seed);
        app::MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        model::Document& d = window.document();
        // A bounded history, as a long session has: memory must plateau, not follow the stack.
        d.undoStack().setUndoLimit(60);
        QString error;
        QVERIFY2(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                     QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                                 &error),
                 qPrintable(error));
        d.undoStack().setUndoLimit(60);

        auto pickHoop = [&]() -> model::HoopId {
            if (d.hoops().empty())
                return {};
            return d.hoops()[random.bounded(int(d.hoops().size()))].id;
        };
        // STRINGSCULPT_SOAK_KINDS (digits 0-9, default all) limits the steps to some kinds, to
        // find which kind of work a growth comes with; the random sequence stays the same.
        const QString kinds = qEnvironmentVariableIsSet("STRINGSCULPT_SOAK_KINDS")
                                  ? qEnvironmentVariable("STRINGSCULPT_SOAK_KINDS")
                                  : QStringLiteral("0123456789");
        auto step = [&] {
            const int kind = random.bounded(10);
            if (!kinds.contains(QChar(u'0' + kind))) {
                QTest::qWait(5);
                return;
            }
            switch (kind) {
            case 0:
                if (d.hoops().size() < 40)
                    testbuild::addRing(d, 80 + random.bounded(300.0),
                                       {random.bounded(600.0) - 300, random.bounded(600.0) - 300,
                                        100 + random.bounded(500.0)});
                break;
            case 1: {
                const model::HoopId id = pickHoop();
                if (!id)
                    break;
                model::Pose pose = d.hoop(id)->pose;
                const quint64 drag = model::newGesture();
                for (int i = 0; i < 5; ++i) {
                    pose.position +=
                        model::Vec3(random.bounded(4.0) - 2, random.bounded(4.0) - 2, 0);
                    d.undoStack().push(new model::MoveHoopCommand(d, id, pose, drag));
                    QCoreApplication::processEvents();
                }
                break;
            }
            case 2: {
                const model::HoopId id = pickHoop();
                if (id)
                    d.undoStack().push(new model::RecolourHoopCommand(
                        d, id, QColor::fromRgb(random.generate() & 0xffffff)));
                break;
            }
            case 3: {
                const model::HoopId id = pickHoop();
                if (id && d.hoops().size() > 3)
                    app::edits::deleteItems(d, {views::SelectionItem::hoop(id)});
                break;
            }
            case 4:
            case 5:
                if (d.undoStack().canUndo())
                    d.undoStack().undo();
                break;
            case 6:
                if (d.undoStack().canRedo())
                    d.undoStack().redo();
                break;
            case 7:
                window.session().checkNow();
                break;
            case 8:
                if (random.bounded(4) == 0) {
                    window.session().startSimulation();
                    QTest::qWait(150 + int(random.bounded(200)));
                    window.session().physics().cancel();
                }
                break;
            case 9: {
                const model::HoopId id = pickHoop();
                if (id)
                    window.selection().select(views::SelectionItem::hoop(id));
                else
                    window.selection().clear();
                break;
            }
            }
            QTest::qWait(5);
        };

        const model::DocumentData original = d.data();
        // The end of a round: no simulation running, the original document back (a fresh undo
        // stack), the views and the check caught up; then the figures.
        auto endRound = [&] {
            window.session().physics().cancel();
            QTRY_VERIFY_WITH_TIMEOUT(window.session().physics().simulationState() ==
                                         physics::PhysicsRunner::SimulationState::Idle,
                                     5000);
            window.selection().clear();
            d.reset(original);
            d.undoStack().setUndoLimit(60);
            QTest::qWait(400);
            malloc_trim(0);
        };
        QElapsedTimer clock;
        clock.start();
        const qint64 total = qint64(seconds) * 1000;
        const int stepsPerRound = qEnvironmentVariableIntValue("STRINGSCULPT_SOAK_STEPS") > 0
                                      ? qEnvironmentVariableIntValue("STRINGSCULPT_SOAK_STEPS")
                                      : 40;
        const int warmUpRounds = 4;
        double baseMb = 0;
        int baseFds = 0;
        int baseThreads = 0;
        quint64 steps = 0;
        double peakMb = 0;
        int round = 0;
        while (clock.elapsed() < total || round <= warmUpRounds) {
            random.seed(seed);
            for (int i = 0; i < stepsPerRound; ++i) {
                step();
                ++steps;
                if (steps % 50 == 0)
                    peakMb = std::max(peakMb, residentMb());
            }
            endRound();
            ++round;
            qInfo("soak_round_%d_rss_mb=%.1f fds=%d threads=%d", round, residentMb(),
                  entries("/proc/self/fd"), entries("/proc/self/task"));
            if (round == warmUpRounds) {
                baseMb = residentMb();
                baseFds = entries("/proc/self/fd");
                baseThreads = entries("/proc/self/task");
            }
        }
        const double endMb = residentMb();
        const int endFds = entries("/proc/self/fd");
        const int endThreads = entries("/proc/self/task");
        qInfo("soak_seconds=%d", seconds);
        qInfo("soak_rounds=%d", round);
        qInfo("soak_steps=%llu", static_cast<unsigned long long>(steps));
        qInfo("soak_hoops_at_end=%d", int(d.hoops().size()));
        qInfo("soak_peak_rss_mb=%.1f", peakMb);
        qInfo("soak_fds=%d->%d", baseFds, endFds);
        qInfo("soak_threads=%d->%d", baseThreads, endThreads);
        qInfo("soak_rss_growth_percent=%.2f", 100.0 * (endMb - baseMb) / baseMb);
        qInfo("soak_rss_mb=%.1f->%.1f", baseMb, endMb);
        QVERIFY(steps > 100);
#ifndef STRINGSCULPT_SANITIZED_BUILD // ASan's quarantine and TSan's shadow memory grow by design
        QVERIFY2(
            endMb <= baseMb * 1.05 + 4.0,
            qPrintable(QStringLiteral("resident memory %1 MB -> %2 MB").arg(baseMb).arg(endMb)));
#endif
        QVERIFY2(endFds <= baseFds + 2,
                 qPrintable(QStringLiteral("file descriptors %1 -> %2").arg(baseFds).arg(endFds)));
        QVERIFY2(endThreads <= baseThreads + 2,
                 qPrintable(QStringLiteral("threads %1 -> %2").arg(baseThreads).arg(endThreads)));
        d.undoStack().setClean();
    }

private:
    QTemporaryDir settings_;
};

int main(int argc, char** argv) {
    // Mesa's llvmpipe (the software GL of the headless machines) rasterizes on worker threads and
    // keeps the per-frame memory of its in-flight scenes for each context; how much it keeps grows
    // with how far those threads fall behind, i.e. with the machine's load — 10-50 MB over two
    // minutes on the shared build machine, allocated inside VTK's draw calls (heaptrack,
    // docs/RELIABILITY.md "Soak"). Rasterizing on the calling thread measures the program, not
    // the load. (No effect on a hardware driver; set LP_NUM_THREADS to override.)
    if (!qEnvironmentVariableIsSet("LP_NUM_THREADS"))
        qputenv("LP_NUM_THREADS", "0");
    // Qt Test's watchdog ends a test function after 5 minutes; a soak runs for as long as asked.
    if (!qEnvironmentVariableIsSet("QTEST_FUNCTION_TIMEOUT")) {
        const qint64 seconds =
            std::max(120, qEnvironmentVariableIntValue("STRINGSCULPT_SOAK_SECONDS"));
        qputenv("QTEST_FUNCTION_TIMEOUT", QByteArray::number((seconds + 900) * 1000));
    }
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestSoak test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_soak.moc"
