// Issue #19: "check while editing" never blocks a drag. In a real window on large.sculpt (50 hoops,
// 5,047 strings) with the live check on, a drag of a hoop — bursts of moves 16 ms apart with
// pauses longer than the debounce between them, so that checks are requested in the middle of the
// drag and their results come back while it goes on — is measured: the gaps of a 1 ms timer (the
// event-loop stall) with the live check on and off, the wall time of each move's push, and the
// CPU time the session's live-check handlers take on the UI thread (copying the document's data
// for a request, an edit's bookkeeping, a result's delivery): at most 5 ms each. Only verdicts of
// the document as it is are shown; results whose document was edited after their request are
// dropped; the last verdict, after the drag, is current. For comparison the test also times what
// the UI thread did per check before (the Scene and the diagnosis built there).
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "model/Gesture.h"
#include "model/commands/HoopCommands.h"
#include "physics/Diagnosis.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include <algorithm>
#include <ctime>
#include <vector>

namespace {

QString example(const char* name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + QLatin1String(name);
}

double percentile(std::vector<double> values, double p) {
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    return values[std::min(values.size() - 1, size_t(p * double(values.size())))];
}

double threadCpuMs() {
    timespec t{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
    return double(t.tv_sec) * 1e3 + double(t.tv_nsec) / 1e6;
}

struct DragFigures {
    std::vector<double> gapsMs; // between ticks of the 1 ms timer
    std::vector<double> pushMs; // wall time of each move's push (every observer of the edit)
    int edits = 0;
};

/// Drags `hoop` in `bursts` bursts of `moves` moves (16 ms apart, one gesture), with `pauseMs`
/// between bursts, while a 1 ms timer ticks; returns when the last move is pushed.
DragFigures drag(model::Document& doc, model::HoopId hoop, int bursts, int moves, int pauseMs) {
    DragFigures f;
    QElapsedTimer clock;
    clock.start();
    qint64 last = clock.nsecsElapsed();
    QTimer tick;
    tick.setTimerType(Qt::PreciseTimer);
    tick.setInterval(1);
    QObject::connect(&tick, &QTimer::timeout, [&] {
        const qint64 now = clock.nsecsElapsed();
        f.gapsMs.push_back(double(now - last) / 1e6);
        last = now;
    });
    tick.start();
    const quint64 gesture = model::newGesture();
    model::Pose pose = doc.hoop(hoop)->pose;
    for (int b = 0; b < bursts; ++b) {
        for (int m = 0; m < moves; ++m) {
            pose.position += model::Vec3(0.5, -0.25, 0.1);
            QElapsedTimer push;
            push.start();
            doc.undoStack().push(new model::MoveHoopCommand(doc, hoop, pose, gesture));
            f.pushMs.push_back(double(push.nsecsElapsed()) / 1e6);
            ++f.edits;
            QTest::qWait(16);
        }
        if (b + 1 < bursts)
            QTest::qWait(pauseMs);
    }
    tick.stop();
    return f;
}

} // namespace

class TestLiveCheck : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void dragOnLargeSculptureIsNotBlocked() {
        app::MainWindow window;
        window.resize(1024, 640); // the four views: every move is drawn in each
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY2(window.openFile(example("large.sculpt"), &error), qPrintable(error));
        app::EditorSession& session = window.session();
        model::Document& doc = window.document();
        QVERIFY(doc.stringCount() > 5000);
        QVERIFY(session.liveCheck());
        QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 60000);
        const model::HoopId hoop = doc.hoops()[doc.hoops().size() / 2].id;

        // What the UI thread did per check before issue #19: the Scene built for the request,
        // and again with the diagnosis when the result came.
        double beforeMs = 0.0;
        {
            const double t0 = threadCpuMs();
            physics::AdapterMap map;
            const physics::Scene scene = physics::sceneFromDocument(doc, {}, &map);
            const physics::DocumentNames names = physics::DocumentNames::of(doc);
            const physics::Scene again = physics::sceneFromDocument(doc, {});
            const physics::Diagnosis diagnosis =
                physics::diagnose(doc, map, again, session.verdict());
            beforeMs = threadCpuMs() - t0;
            QVERIFY(!scene.bodies.empty() && !names.hoops.empty() && !diagnosis.headline.isEmpty());
        }

        // Baseline: the same drag with the live check off (the views' own cost of each move).
        session.setLiveCheck(false);
        QTest::qWait(50);
        const DragFigures off = drag(doc, hoop, 3, 15, 220);

        // With the live check on: every verdict shown describes the document as it is then.
        session.setLiveCheck(true);
        QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 60000);
        int shown = 0, shownStale = 0;
        const auto connection = connect(&session, &app::EditorSession::verdictChanged, this, [&] {
            ++shown;
            shownStale += session.verdictCurrent() ? 0 : 1;
        });
        physics::StaticResult lastResult;
        const auto results =
            connect(&session.physics(), &physics::PhysicsRunner::staticAnalysisReady, this,
                    [&](const physics::StaticResult& r) { lastResult = r; });
        session.resetLiveCheckStats();
        const int runnerDroppedBefore = session.physics().droppedStaticResults();
        // Pauses of 220 ms: the debounce (150 ms) requests a check in each, and its result (the
        // worker needs well over 70 ms for this sculpture) comes back during the next burst.
        const DragFigures on = drag(doc, hoop, 3, 15, 220);
        const app::EditorSession::LiveCheckStats during = session.liveCheckStats();
        QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 60000);
        disconnect(connection);
        disconnect(results);
        const app::EditorSession::LiveCheckStats stats = session.liveCheckStats();
        const int runnerDropped = session.physics().droppedStaticResults() - runnerDroppedBefore;

        qInfo("large.sculpt, %d moves per drag; live check off: gaps median %.2f ms, p95 %.1f ms, "
              "max %.1f ms; push median %.1f ms, max %.1f ms",
              off.edits, percentile(off.gapsMs, 0.5), percentile(off.gapsMs, 0.95),
              percentile(off.gapsMs, 1.0), percentile(off.pushMs, 0.5),
              percentile(off.pushMs, 1.0));
        qInfo("live check on: gaps median %.2f ms, p95 %.1f ms, max %.1f ms; push median %.1f ms, "
              "max %.1f ms",
              percentile(on.gapsMs, 0.5), percentile(on.gapsMs, 0.95), percentile(on.gapsMs, 1.0),
              percentile(on.pushMs, 0.5), percentile(on.pushMs, 1.0));
        qInfo("live-check handlers on the UI thread: %d edits, %d requests, %.3f ms per edit, "
              "longest %.3f ms (CPU); %d results dropped as stale, %d superseded in the runner, %d "
              "shown; panels on a shown verdict: longest %.1f ms; before #19 the UI thread spent "
              "%.1f ms per check",
              stats.edits, stats.requests, stats.handlerMs / std::max(1, stats.edits),
              stats.maxHandlerMs, stats.droppedStale, runnerDropped, stats.delivered,
              stats.maxObserversMs, beforeMs);
        qInfo("on the worker, per check: document and scene %.1f ms, analysis %.1f ms, diagnosis "
              "%.1f ms (wall)",
              lastResult.sceneMilliseconds, lastResult.milliseconds,
              lastResult.diagnosisMilliseconds);

        QCOMPARE(on.edits, 45);
        QVERIFY(stats.edits >= on.edits);
        // The target: at most 5 ms of physics bookkeeping on the UI thread per edit, and no
        // single handler longer than that either.
        QVERIFY2(stats.handlerMs / stats.edits <= 5.0,
                 qPrintable(QString::number(stats.handlerMs)));
        QVERIFY2(stats.maxHandlerMs <= 5.0, qPrintable(QString::number(stats.maxHandlerMs)));
        // Checks were requested during the drag (in its pauses; on a machine whose frames take
        // longer than the 150 ms debounce, between moves too: a request only copies the data).
        QVERIFY(during.requests >= 1);
        // Every request was either shown or dropped, none lost: superseded in the runner (the
        // worker only analyses the latest), or its result dropped here because the document had
        // moved on; nothing stale was shown; the check after the drag was.
        QCOMPARE(runnerDropped + stats.droppedStale + stats.delivered, stats.requests);
        QVERIFY2(stats.droppedStale + runnerDropped >= 1,
                 qPrintable(QStringLiteral("%1 %2").arg(stats.droppedStale).arg(runnerDropped)));
        QCOMPARE(shownStale, 0);
        QVERIFY(shown >= 1);
        QCOMPARE(shown, stats.delivered);
        QCOMPARE(session.verdictRevision(), session.revision());
    }

    void staleResultIsDroppedAndTheNextOneShown() {
        // Deterministic: a check is requested, then the document is edited before its result can
        // come (the event loop has not run): that result is not shown; the check the edit
        // schedules is.
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY2(window.openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
        app::EditorSession& session = window.session();
        model::Document& doc = window.document();
        QTRY_VERIFY_WITH_TIMEOUT(session.verdictCurrent(), 30000);
        session.resetLiveCheckStats();
        int shown = 0, shownStale = 0;
        connect(&session, &app::EditorSession::verdictChanged, this, [&] {
            ++shown;
            shownStale += session.verdictCurrent() ? 0 : 1;
        });
        const model::Hoop first = doc.hoops().front();
        session.checkNow();
        model::Pose pose = first.pose;
        pose.position += model::Vec3(0, 0, 5);
        doc.undoStack().push(new model::MoveHoopCommand(doc, first.id, pose, 0));
        QTRY_VERIFY_WITH_TIMEOUT(shown >= 1 && session.verdictCurrent(), 30000);
        const app::EditorSession::LiveCheckStats stats = session.liveCheckStats();
        QCOMPARE(shownStale, 0);
        QCOMPARE(stats.requests, 2); // checkNow, then the debounced one after the edit
        QCOMPARE(stats.delivered, 1);
        QCOMPARE(stats.droppedStale + session.physics().droppedStaticResults() >= 1, true);
        QCOMPARE(session.verdictRevision(), session.revision());
        // The diagnosis came with the verdict (made on the worker) and describes this document.
        QVERIFY(!session.diagnosis().headline.isEmpty());

        // With the live check off, nothing follows an edit: a result of an older revision is
        // still shown, marked not current (the user asked for it with Check Now).
        session.setLiveCheck(false);
        session.checkNow();
        pose.position += model::Vec3(0, 0, 5);
        doc.undoStack().push(new model::MoveHoopCommand(doc, first.id, pose, 0));
        const int before = shown;
        QTRY_VERIFY_WITH_TIMEOUT(shown > before, 30000);
        QVERIFY(!session.verdictCurrent());
        QVERIFY(session.verdictRevision() < session.revision());
    }

private:
    QTemporaryDir settings_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestLiveCheck test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_live_check.moc"
