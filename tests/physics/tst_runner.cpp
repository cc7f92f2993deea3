// Tests of physics::PhysicsRunner in a QCoreApplication event loop: the static result arrives
// asynchronously and superseded requests are dropped; simulation frames arrive (rate-limited),
// pause / resume / step / reset / cancel work, divergence is reported, and the settled pose agrees
// with the static (elastic) solution.
#include "DocumentScenes.h"

#include <physics/PhysicsRunner.h>

#include <QElapsedTimer>
#include <QSignalSpy>
#include <QTest>

using namespace physics;

namespace {

/// A soft hook (EA 100 N on 300 mm) so that the sag is visible: about 0.6 mm for the 21 g ring.
SimulationRunOptions softFast() {
    SimulationRunOptions o;
    o.adapter.hookStiffnessEaN = 100.0;
    o.realTime = false;
    o.verdict.settle.maxSeconds = 20.0;
    return o;
}

/// Keeps running: never at rest by the speed criterion, long time limit.
SimulationRunOptions endless() {
    SimulationRunOptions o = softFast();
    o.realTime = true;
    o.verdict.settle.speedTolerance = 0.0;
    o.verdict.settle.maxSeconds = 1e6;
    return o;
}

SimulationFrame lastFrame(const QSignalSpy& spy) {
    return spy.last().first().value<SimulationFrame>();
}

/// Waits (up to 10 s) until no signal has arrived for 300 ms: robust on a loaded machine.
void waitForQuiet(QSignalSpy& spy) {
    for (int i = 0; i < 33; ++i) {
        const int before = spy.count();
        QTest::qWait(300);
        if (spy.count() == before)
            return;
    }
}

} // namespace

class TestRunner : public QObject {
    Q_OBJECT
private slots:
    void staticResultArrivesAsynchronously() {
        model::Document doc;
        doc.reset(docscenes::twoRings(12));
        PhysicsRunner runner;
        QSignalSpy spy(&runner, &PhysicsRunner::staticAnalysisReady);
        const quint64 gen = runner.requestStaticAnalysis(doc);
        QCOMPARE(gen, quint64(1));
        QCOMPARE(spy.count(), 0); // not synchronous: it comes through the event loop
        QTRY_COMPARE(spy.count(), 1);
        const StaticResult r = spy.first().first().value<StaticResult>();
        QCOMPARE(r.generation, gen);
        QVERIFY2(r.verdict.stable, qPrintable(r.verdict.reasons.join("; ")));
        QVERIFY(r.map);
        QCOMPARE(r.map->bodies.size(), size_t(2));
        QCOMPARE(r.verdict.stringings[0].tensionsN.size(), size_t(12));
        QCOMPARE(r.verdict.hoops[1].name, QString("Bottom ring"));
        QVERIFY(!runner.staticBusy());
    }

    void staleRequestsAreDropped() {
        model::Document doc;
        doc.reset(docscenes::twoRings(12));
        PhysicsRunner runner;
        QSignalSpy spy(&runner, &PhysicsRunner::staticAnalysisReady);
        quint64 last = 0;
        for (int i = 0; i < 5; ++i) {
            model::Hoop h = doc.hoops()[1];
            doc.setHoopDensity(h.id, 1.0 + i); // an edit, then a request, as after each edit
            last = runner.requestStaticAnalysis(doc);
        }
        QCOMPARE(last, quint64(5));
        QTRY_VERIFY(!runner.staticBusy() && spy.count() >= 1);
        QTRY_COMPARE(runner.droppedStaticResults(), 4);
        QCOMPARE(spy.count(), 1); // only the latest
        const StaticResult r = spy.first().first().value<StaticResult>();
        QCOMPARE(r.generation, quint64(5));
        const double m2 = doc.solid(model::HoopId(2)).massProperties(5.0e-3).mass;
        QVERIFY(std::abs(r.verdict.hoops[1].massG - m2) < 1e-9 * m2); // density 5: the last edit

        // A request after an unsupported edit reports the hoop.
        doc.reset(docscenes::twoRings(12, false));
        runner.requestStaticAnalysis(doc);
        QTRY_COMPARE(spy.count(), 2);
        const StaticResult u = spy.last().first().value<StaticResult>();
        QVERIFY(!u.verdict.stable);
        QVERIFY(u.verdict.reasons.join(" ").contains("Bottom ring"));
    }

    void settledPoseOfTwoRingsAgreesWithStatics() {
        model::Document doc;
        doc.reset(docscenes::twoRings(12));
        SimulationRunOptions o = softFast();
        o.adapter.hookStiffnessEaN = 2000.0;
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, o.adapter, &map);
        const StaticAnalysis statics = analyse(scene);
        QVERIFY(statics.elastic.converged);
        PhysicsRunner runner;
        QSignalSpy frames(&runner, &PhysicsRunner::simulationFrame);
        QSignalSpy finished(&runner, &PhysicsRunner::simulationFinished);
        runner.startSimulation(doc, o);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const SimulationResult r = finished.first().first().value<SimulationResult>();
        QVERIFY2(r.verdict.stable, qPrintable(r.verdict.reasons.join("; ")));
        const SimulationFrame f = lastFrame(frames);
        QCOMPARE(f.hoops, (std::vector<model::HoopId>{model::HoopId(1), model::HoopId(2)}));
        for (size_t i = 0; i < 2; ++i) {
            const double staticMm = statics.bodies[i].displacement.z() * 1000.0;
            const double simMm = f.deltas[i].translation().z();
            QVERIFY2(std::abs(simMm - staticMm) < 0.005 + 0.02 * std::abs(staticMm),
                     qPrintable(QString("hoop %1: simulated %2 mm, static %3 mm")
                                    .arg(i)
                                    .arg(simMm)
                                    .arg(staticMm)));
        }
        // Per-string tensions of the settled state against the static ones, through the map.
        const StringingReport& s = r.verdict.stringings[0];
        for (int k = 0; k < 12; ++k) {
            const double expected =
                statics.cables[size_t(map.cableOf(model::StringingId(5), k))].elasticTension;
            QVERIFY2(std::abs(s.tensionsN[size_t(k)] - expected) < 0.02 * expected,
                     qPrintable(QString("string %1: %2 N vs %3 N")
                                    .arg(k)
                                    .arg(s.tensionsN[size_t(k)])
                                    .arg(expected)));
        }
    }

    void settledPoseAgreesWithStatics() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        const SimulationRunOptions o = softFast();
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, o.adapter, &map);
        const StaticAnalysis statics = analyse(scene);
        QVERIFY(statics.elastic.converged);
        const double sagMm = statics.bodies[0].displacement.z() * 1000.0;
        QVERIFY(sagMm < -0.3); // visibly down

        PhysicsRunner runner;
        QSignalSpy frames(&runner, &PhysicsRunner::simulationFrame);
        QSignalSpy finished(&runner, &PhysicsRunner::simulationFinished);
        const quint64 run = runner.startSimulation(doc, o);
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Running);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Finished);
        const SimulationResult r = finished.first().first().value<SimulationResult>();
        QCOMPARE(r.run, run);
        QVERIFY2(r.verdict.settled, qPrintable(r.verdict.reasons.join("; ")));
        QVERIFY2(r.verdict.stable, qPrintable(r.verdict.reasons.join("; ")));
        QVERIFY(r.verdict.simulated);
        QVERIFY(r.verdict.timeToSettle > 0.0);
        QVERIFY(frames.count() >= 2);
        const SimulationFrame f = lastFrame(frames);
        QCOMPARE(f.run, run);
        QCOMPARE(f.hoops, std::vector<model::HoopId>{model::HoopId(1)});
        QCOMPARE(f.hoopPoses.size(), size_t(1));
        QCOMPARE(f.tensions.size(), size_t(1));
        const double simSag = f.deltas[0].translation().z();
        QVERIFY2(std::abs(simSag - sagMm) < 0.01 + 0.02 * std::abs(sagMm),
                 qPrintable(QString("simulated %1 mm, static %2 mm").arg(simSag).arg(sagMm)));
        // The drawn pose: the design transform moved by the sag.
        const Eigen::Vector3d centre = f.hoopPoses[0].translation();
        QVERIFY(std::abs(centre.z() - (500.0 + simSag)) < 1e-3);
        const double weight = scene.bodies[0].mass * 9.81;
        QVERIFY(std::abs(f.tensions[0] - weight) < 0.02 * weight);
        QVERIFY(std::abs(r.verdict.hooks[0].tensionN - weight) < 0.02 * weight);
        QVERIFY(std::abs(r.verdict.hoops[0].displacementMm - std::abs(sagMm)) <
                0.01 + 0.02 * std::abs(sagMm));
    }

    void framesAreRateLimited() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        SimulationRunOptions o = endless();
        o.realTime = false; // as fast as it goes, but at most 30 frames a second
        PhysicsRunner runner;
        QSignalSpy frames(&runner, &PhysicsRunner::simulationFrame);
        runner.startSimulation(doc, o);
        QElapsedTimer timer;
        timer.start();
        QTest::qWait(1000);
        const int n = frames.count();
        const double seconds = timer.elapsed() / 1000.0;
        runner.cancel();
        QVERIFY(n >= 2);
        QVERIFY2(n <= 30.0 * seconds + 3, qPrintable(QString::number(n)));
        // The simulation ran faster than real time between the frames.
        QVERIFY(lastFrame(frames).time > 0.0);
    }

    void pauseResumeStepResetCancel() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        const SimulationRunOptions o = endless();
        PhysicsRunner runner;
        QSignalSpy frames(&runner, &PhysicsRunner::simulationFrame);
        QSignalSpy states(&runner, &PhysicsRunner::simulationStateChanged);
        QSignalSpy cancelled(&runner, &PhysicsRunner::simulationCancelled);
        QSignalSpy finished(&runner, &PhysicsRunner::simulationFinished);
        const quint64 run = runner.startSimulation(doc, o);
        QTRY_VERIFY(frames.count() >= 5);
        QVERIFY(lastFrame(frames).time > 0.0);

        runner.pause();
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Paused);
        waitForQuiet(frames); // the frame that shows where it stopped may still be on its way
        const int pausedCount = frames.count();
        const double pausedTime = lastFrame(frames).time;
        QTest::qWait(300);
        QCOMPARE(frames.count(), pausedCount);

        runner.step();
        QTRY_COMPARE(frames.count(), pausedCount + 1);
        QVERIFY2(std::abs(lastFrame(frames).time - (pausedTime + o.frameSeconds)) <
                     1.5e-3, // whole 1 ms substeps
                 qPrintable(QString("%1 after %2").arg(lastFrame(frames).time).arg(pausedTime)));
        QTest::qWait(200);
        QCOMPARE(frames.count(), pausedCount + 1); // one frame only

        runner.resume();
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Running);
        QTRY_VERIFY(frames.count() >= pausedCount + 4);
        QVERIFY(lastFrame(frames).time > pausedTime + o.frameSeconds);

        runner.reset();
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Paused);
        QTRY_VERIFY(lastFrame(frames).time == 0.0);
        const SimulationFrame atDesign = lastFrame(frames);
        QVERIFY(atDesign.deltas[0].translation().norm() < 1e-9);
        QVERIFY((atDesign.hoopPoses[0].translation() - Eigen::Vector3d(0, 0, 500)).norm() < 1e-9);
        waitForQuiet(frames);
        const int afterReset = frames.count();
        QTest::qWait(200);
        QCOMPARE(frames.count(), afterReset); // reset leaves it paused
        runner.resume();
        QTRY_VERIFY(frames.count() >= afterReset + 3);

        runner.cancel();
        QCOMPARE(runner.simulationState(), PhysicsRunner::SimulationState::Idle);
        QCOMPARE(cancelled.count(), 1);
        QCOMPARE(cancelled.first().first().toULongLong(), run);
        const int atCancel = frames.count();
        QTest::qWait(300);
        QCOMPARE(frames.count(), atCancel); // nothing from the cancelled run
        QCOMPARE(finished.count(), 0);
        QVERIFY(states.count() >= 5);
    }

    void divergenceIsReported() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        SimulationRunOptions o = softFast();
        o.verdict.simulation.maxSpeed = 1e-4; // any motion at all counts as "diverged"
        PhysicsRunner runner;
        QSignalSpy finished(&runner, &PhysicsRunner::simulationFinished);
        runner.startSimulation(doc, o);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 30000);
        const SimulationResult r = finished.first().first().value<SimulationResult>();
        QVERIFY(r.verdict.diverged);
        QVERIFY(!r.verdict.stable);
        QVERIFY2(r.verdict.reasons.join(" ").contains("simulation diverged"),
                 qPrintable(r.verdict.reasons.join("; ")));
    }

    void unsupportedHoopFalls() {
        model::Document doc;
        doc.reset(docscenes::cannotHangAsDrawn());
        SimulationRunOptions o;
        o.realTime = false;
        o.verdict.settle.maxSeconds = 1.0;
        PhysicsRunner runner;
        QSignalSpy finished(&runner, &PhysicsRunner::simulationFinished);
        runner.startSimulation(doc, o);
        QTRY_COMPARE_WITH_TIMEOUT(finished.count(), 1, 60000);
        const SimulationResult r = finished.first().first().value<SimulationResult>();
        QVERIFY(!r.verdict.stable);
        QVERIFY(r.verdict.reasons.join(" ").contains("Side ring"));
        QVERIFY(r.verdict.hoops[1].displacementMm > 5.0);
    }

    void destroyingARunningRunnerIsSafe() {
        model::Document doc;
        doc.reset(docscenes::twoRings(12));
        auto* runner = new PhysicsRunner;
        runner->requestStaticAnalysis(doc);
        runner->startSimulation(doc, endless());
        QTest::qWait(100);
        delete runner; // joins its workers; pending results are discarded
        QTest::qWait(100);
    }
};

QTEST_GUILESS_MAIN(TestRunner)
#include "tst_runner.moc"
