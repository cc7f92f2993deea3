// tst_verdict.cpp — the combined judgement: a sound design is stable; an unsupported body, an
// overloaded cable or a sag beyond tolerance each make it fail with a reason and figures.
#include "physics/Verdict.h"

#include "PhysicsTestScenes.h"

#include <QtTest>

using namespace physics;
using namespace physics::testscenes;

namespace {
VerdictOptions quick() {
    VerdictOptions o;
    o.simulation.linearDamping = 0.9;
    o.simulation.angularDamping = 0.9;
    o.settle.maxSeconds = 10.0;
    return o;
}
} // namespace

class TestVerdict : public QObject {
    Q_OBJECT
private slots:
    void soundDesignIsStable() {
        const Verdict v = checkStability(makeHoopStack(4, 60, 2000.0), quick());
        QVERIFY2(v.stable, summarise(v).c_str());
        QVERIFY(v.reasons.empty());
        QVERIFY(v.canHangAsDesigned && v.settled && !v.diverged);
        QVERIFY(v.maxDisplacement < 1e-3);
        QCOMPARE(v.bodies.size(), size_t(4));
        QCOMPARE(v.cables.size(), size_t(60)); // 6 hooks + 3 pairs × 18
        QVERIFY(v.peakTension > 0.0 && v.peakTensionCable >= 0);
        // The top hooks carry everything: 4 hoops × 50 g on 6 hooks.
        QVERIFY(v.peakTension >= 4 * 0.05 * kG / 6 * 0.99);
        for (const CableVerdict& c : v.cables)
            QVERIFY(c.utilisation < 1.0 && !c.overloaded);
        QVERIFY(v.timeToSettle > 0.0);
        QVERIFY(v.contacts.empty());
    }
    void unsupportedBodyFails() {
        Scene s = singleHook();
        s.bodies.push_back(makeRod("loose", 0.2, {0.5, 0, -0.2}, {0.5, 0, 0}, 0.004));
        VerdictOptions o = quick();
        o.settle.maxSeconds = 1.0;
        const Verdict v = checkStability(s, o);
        QVERIFY(!v.stable);
        QVERIFY(!v.canHangAsDesigned);
        QVERIFY(!v.bodies[1].hangsAsDesigned);
        QVERIFY(!v.bodies[1].withinTolerance); // it fell
        QVERIFY(!v.reasons.empty());
    }
    void overloadedCableFails() {
        Scene s = singleHook(0.5);
        s.cables[0].breakingLoad = 3.0; // < m g = 4.9 N
        const Verdict v = checkStability(s, quick());
        QVERIFY(!v.stable);
        QVERIFY(v.cables[0].overloaded);
        QVERIFY(v.cables[0].utilisation > 1.0);
        QVERIFY(v.statics.overloadedCables.size() == 1);
    }
    void sagBeyondToleranceFails() {
        // A soft string: 24.5 mm of stretch against 5 mm allowed.
        const Verdict v = checkStability(singleHook(0.5, 0.5, 100.0), quick());
        QVERIFY(!v.stable);
        QVERIFY(v.settled);
        QVERIFY(std::abs(v.maxDisplacement - 0.0245) < 5e-4);
        QVERIFY(std::abs(v.bodies[0].staticDisplacement - 0.0245) < 5e-4);
    }
};

QTEST_APPLESS_MAIN(TestVerdict)
#include "tst_verdict.moc"
