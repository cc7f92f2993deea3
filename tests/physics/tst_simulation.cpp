// tst_simulation.cpp — the Bullet simulation against the static solution and its own
// invariants: settled pose and tensions equal the elastic equilibrium, independence of the
// substep rate, no energy growth with the stiffest cable, divergence reported (not NaN),
// contacts, budget and reset.
#include "physics/DocumentPhysics.h"
#include "physics/Simulation.h"
#include "physics/StaticAnalysis.h"

#include "PhysicsTestScenes.h"

#include <QtTest>

#include <cmath>

using namespace physics;
using namespace physics::testscenes;

namespace {

SimulationOptions quickSettling(double hz = 1000.0) {
    SimulationOptions o;
    o.substepHz = hz;
    o.linearDamping = 0.9;
    o.angularDamping = 0.9;
    return o;
}

// Settles the scene and checks it against the elastic equilibrium: every COM within 1 mm,
// every taut cable's tension within 2 % (nearly slack ones within 0.01 % of the weight).
void compareWithStatics(const Scene& scene, double poseTolerance = 1e-3,
                        double tensionTolerance = 0.02) {
    const StaticAnalysis a = analyse(scene);
    QVERIFY(a.elastic.converged);
    Simulation sim(scene, quickSettling());
    QVERIFY(sim.isValid());
    const SettleResult r = sim.settle();
    QVERIFY2(r.settled, r.reason.c_str());
    double worstPose = 0.0, worstTension = 0.0;
    for (int i = 0; i < sim.bodyCount(); ++i) {
        const double err =
            (sim.displacement(i) - a.bodies[static_cast<size_t>(i)].displacement).norm();
        worstPose = std::max(worstPose, err);
        QVERIFY2(err < poseTolerance,
                 qPrintable(QString("body %1 off by %2 mm").arg(i).arg(err * 1e3)));
    }
    for (int j = 0; j < sim.cableCount(); ++j) {
        const double expected = a.cables[static_cast<size_t>(j)].elasticTension;
        const double got = sim.tension(j);
        // Nearly slack cables (below 0.01 % of the weight) are compared absolutely.
        if (expected < 1e-4 * a.totalWeight) {
            QVERIFY2(std::abs(got - expected) < 1e-4 * a.totalWeight,
                     qPrintable(QString("cable %1: %2 N vs %3 N").arg(j).arg(got).arg(expected)));
            continue;
        }
        worstTension = std::max(worstTension, std::abs(got - expected) / expected);
        QVERIFY2(std::abs(got - expected) <= tensionTolerance * expected,
                 qPrintable(QString("cable %1: %2 N vs %3 N").arg(j).arg(got).arg(expected)));
    }
    qInfo("settled in %.2f s simulated (%.3f s wall); sag %.3f mm; vs statics: pose %.4f mm, "
          "tension %.3f %%",
          r.timeToSettle, r.wallSeconds, a.elastic.maxDisplacement * 1e3, worstPose * 1e3,
          worstTension * 100.0);
}

} // namespace

class TestSimulation : public QObject {
    Q_OBJECT
private slots:
    void oneHookSettlesAtTheElasticSag() {
        const double m = 0.5, L = 0.5, EA = 100.0; // soft: 24.5 mm of stretch
        const Scene s = singleHook(m, L, EA);
        compareWithStatics(s);
        Simulation sim(s, quickSettling());
        QVERIFY(sim.settle().settled);
        QVERIFY(std::abs(-sim.displacement(0).z() - m * kG * L / EA) < 1e-4);
        QVERIFY(std::abs(sim.tension(0) - m * kG) < 0.01 * m * kG);
    }
    void symmetricVAgreesWithStatics() {
        compareWithStatics(symmetricV(30.0 * std::numbers::pi / 180.0, 0.4, 0.1, 0.3, 200.0));
    }
    void ringOnSixHooksAgreesWithStatics() {
        compareWithStatics(ringOnHooks(6, 0.05, 0.1, 0.3, 30.0));
    }
    void hoopStackAgreesWithStatics() { compareWithStatics(makeHoopStack(5, 120, 300.0)); }
    void slackCableStaysSlack() {
        // Two vertical hooks carry the bar; a sideways cable has nothing to oppose it and must
        // carry (almost) nothing in the simulation either.
        Scene s = symmetricV(0.0, 0.4, 0.1, 0.3, 200.0);
        s.cables.push_back(makeCable(0, {0.1, 0, 0}, kWorld, {0.4, 0, 0}, 200.0));
        compareWithStatics(s);
        Simulation sim(s, quickSettling());
        QVERIFY(sim.settle().settled);
        QVERIFY(sim.tension(2) < 1e-3); // statics: 0.18 mN (the sag stretches it by 14 µm)
    }
    void prestressedPrismHoldsItsShape() {
        Scene s = tensegrityPrism(150.0 * std::numbers::pi / 180.0);
        for (Cable& c : s.cables)
            c.restLength = 0.99 * designLength(c);
        compareWithStatics(s);
    }
    void offCentreHookSwingsToTheStaticPose() {
        // Cannot hang as drawn: the bar swings down until its COM is under the hook (large
        // rotation).
        Scene s;
        s.bodies.push_back(makeRod("bar", 0.4, {0, 0, 0}, {0.2, 0, 0}, 0.004));
        s.cables.push_back(makeCable(0, {0, 0, 0}, kWorld, {0, 0, 0.3}, 2000.0));
        compareWithStatics(s);
    }
    void settledStateDoesNotDependOnTheSubstep() {
        // Stated tolerance: 0.05 mm and 0.5 % between 500 Hz, 1 kHz and 2 kHz.
        const Scene s = ringOnHooks(6, 0.05, 0.1, 0.3, 30.0);
        std::vector<Eigen::Vector3d> reference;
        std::vector<double> referenceTension;
        for (double hz : {1000.0, 500.0, 2000.0}) {
            Simulation sim(s, quickSettling(hz));
            QVERIFY(sim.settle().settled);
            if (reference.empty()) {
                for (int i = 0; i < sim.bodyCount(); ++i)
                    reference.push_back(sim.displacement(i));
                for (int j = 0; j < sim.cableCount(); ++j)
                    referenceTension.push_back(sim.tension(j));
                continue;
            }
            double poseDiff = 0.0, tensionDiff = 0.0;
            for (int i = 0; i < sim.bodyCount(); ++i) {
                poseDiff = std::max(
                    poseDiff, (sim.displacement(i) - reference[static_cast<size_t>(i)]).norm());
                QVERIFY((sim.displacement(i) - reference[static_cast<size_t>(i)]).norm() < 5e-5);
            }
            for (int j = 0; j < sim.cableCount(); ++j) {
                const double ref = referenceTension[static_cast<size_t>(j)];
                tensionDiff = std::max(tensionDiff, std::abs(sim.tension(j) - ref) / ref);
                QVERIFY(std::abs(sim.tension(j) - ref) <= 0.005 * ref);
            }
            qInfo("%.0f Hz vs 1 kHz: pose %.5f mm, tension %.4f %%", hz, poseDiff * 1e3,
                  tensionDiff * 100.0);
        }
    }
    void stiffestCableDoesNotGainEnergy() {
        // 20 g ring on three 5,000 N wires (k ≈ 17 kN/m; ω·h > 2 for an explicit spring at 1 kHz),
        // no damping anywhere, kicked sideways and twisted: total energy never exceeds the start.
        Scene s = ringOnHooks(3, 0.02, 0.1, 0.3, 5000.0);
        for (Cable& c : s.cables)
            c.dampingRatio = 0.0;
        SimulationOptions o;
        o.linearDamping = 0.0;
        o.angularDamping = 0.0;
        Simulation sim(s, o);
        sim.setVelocity(0, {0.2, 0.1, 0.3}, {1.0, -2.0, 3.0});
        const double e0 = sim.energy().total();
        QVERIFY(e0 > 0.0);
        double maxEnergy = e0;
        for (int k = 0; k < 3000; ++k) {
            QCOMPARE(sim.step(1e-3), StepStatus::Ok);
            maxEnergy = std::max(maxEnergy, sim.energy().total());
        }
        qInfo("energy: start %.4g J, max %.6f × start, after 3 s %.4f × start", e0, maxEnergy / e0,
              sim.energy().total() / e0);
        QVERIFY2(maxEnergy <= e0 * 1.001,
                 qPrintable(QString("energy grew to %1 × the start").arg(maxEnergy / e0)));
        QVERIFY(sim.energy().total() < e0);
    }
    void absurdSetupIsReportedAsDiverged() {
        // A milligram body on a 5 m, 10⁹ N wire cut to 1 % of its length: flung at absurd speed.
        // (The implicit cables never blow up by themselves: they can at most snap a body to the
        // rest length within one substep, so the speed limit is what catches this.)
        Scene s = singleHook(1e-6, 5.0, 1e9);
        s.cables[0].restLength = 0.05;
        Simulation sim(s);
        const SettleResult r = sim.settle();
        QVERIFY(r.diverged);
        QVERIFY(!r.settled);
        QVERIFY(sim.diverged());
        QVERIFY(r.reason.find("diverged") != std::string::npos);
        QVERIFY(!std::isnan(r.maxDisplacement) && !std::isnan(r.maxSpeed) &&
                !std::isnan(r.kineticEnergy));
        QCOMPARE(sim.step(0.1), StepStatus::Diverged); // stays stopped
        sim.reset();
        QVERIFY(!sim.diverged());
        QVERIFY(sim.displacement(0).norm() < 1e-6);
        // Absurd gravity: diverged as well, with finite figures.
        Scene g = singleHook();
        g.gravity = Eigen::Vector3d(0, 0, -1e12);
        Simulation fall(g);
        const SettleResult rg = fall.settle();
        QVERIFY(rg.diverged);
        QVERIFY(!std::isnan(rg.maxDisplacement) && !std::isnan(rg.maxSpeed) &&
                !std::isnan(rg.kineticEnergy));
    }
    void invalidSceneIsRejected() {
        Scene s = singleHook();
        s.bodies[0].mass = std::nan("");
        Simulation sim(s);
        QVERIFY(!sim.isValid());
        QVERIFY(!sim.errors().empty());
        QCOMPARE(sim.step(0.1), StepStatus::Invalid);
    }
    void emptySceneIsHarmless() {
        Simulation sim(Scene{});
        QVERIFY(sim.isValid());
        QCOMPARE(sim.step(0.1), StepStatus::Ok);
        QVERIFY(sim.settle().settled);
    }
    void groundContactIsReported() {
        // An unsupported ring falls onto the ground and rests there.
        Scene s;
        s.bodies.push_back(
            makeRing("ring", 0.05, {0, 0, 0.05}, Eigen::Vector3d::UnitZ(), 0.1, 0.003));
        s.hasGround = true;
        Simulation sim(s, quickSettling());
        QCOMPARE(sim.step(1.0), StepStatus::Ok);
        const auto contacts = sim.contacts();
        QCOMPARE(contacts.size(), size_t(1));
        QCOMPARE(contacts[0].bodyA, 0);
        QCOMPARE(contacts[0].bodyB, kWorld);
        QVERIFY(std::abs(sim.comPosition(0).z() - 0.003) < 1e-3);
    }
    void ringDroppedFromHighLandsOnTheGround() {
        // Far above the ground its pair with the ground is switched off (Simulation.cpp,
        // updateGroundPairs) and must come back on in time: the ring lands and rests on it.
        Scene s;
        s.bodies.push_back(
            makeRing("ring", 0.05, {0, 0, 0.6}, Eigen::Vector3d::UnitZ(), 0.1, 0.003));
        s.hasGround = true;
        Simulation sim(s, quickSettling());
        QCOMPARE(sim.step(0.2), StepStatus::Ok);
        QVERIFY(sim.contacts().empty()); // still falling: 0.2 m down after 0.2 s
        QCOMPARE(sim.step(2.0), StepStatus::Ok);
        const auto contacts = sim.contacts();
        QCOMPARE(contacts.size(), size_t(1));
        QCOMPARE(contacts[0].bodyB, kWorld);
        QVERIFY2(std::abs(sim.comPosition(0).z() - 0.003) < 1e-3,
                 qPrintable(QString::number(sim.comPosition(0).z())));
    }
    // The large example (50 rings, 5,096 strings, 6 hooks) settles where the statics says it
    // hangs: every ring within 1 mm, every taut string within 2 % of its elastic tension.
    void largeExampleAgreesWithStatics() {
        model::Document d;
        QString error;
        QVERIFY2(d.load(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", ".") +
                            "/resources/examples/large.sculpt",
                        &error),
                 qPrintable(error));
        const Scene scene = sceneFromDocument(d);
        QVERIFY(scene.cables.size() > 5000);
        compareWithStatics(scene);
    }
    void hoopContactIsReportedAndDesignOverlapIgnored() {
        // Two rings hang side by side 2 mm apart; the first is pushed into the second.
        Scene s = ringOnHooks(3, 0.05, 0.1, 0.3, 300.0);
        Scene other = ringOnHooks(3, 0.05, 0.1, 0.3, 300.0);
        const Eigen::Vector3d shift(0.2 + 2 * 0.002 + 0.002, 0, 0);
        Body b = other.bodies[0];
        b.com += shift;
        for (Capsule& c : b.collision) {
            c.a += shift;
            c.b += shift;
        }
        s.bodies.push_back(b);
        for (Cable c : other.cables) {
            c.bodyA = 1;
            c.anchorA += shift;
            c.anchorB += shift;
            s.cables.push_back(c);
        }
        {
            Simulation sim(s, quickSettling());
            QVERIFY(sim.designOverlaps().empty());
            sim.setVelocity(0, {0.3, 0, 0}, Eigen::Vector3d::Zero());
            QCOMPARE(sim.step(0.3), StepStatus::Ok);
            const auto ever = sim.contactsEver();
            QCOMPARE(ever.size(), size_t(1));
            QCOMPARE(ever[0].bodyA, 0);
            QCOMPARE(ever[0].bodyB, 1);
        }
        // Interlocked at the design (overlapping tubes): the pair is reported once and ignored.
        Scene linked = s;
        const Eigen::Vector3d back(-0.006, 0, 0);
        linked.bodies[1].com += back;
        for (Capsule& c : linked.bodies[1].collision) {
            c.a += back;
            c.b += back;
        }
        for (size_t j = 3; j < linked.cables.size(); ++j) {
            linked.cables[j].anchorA += back;
            linked.cables[j].anchorB += back;
        }
        Simulation sim(linked, quickSettling());
        QCOMPARE(sim.designOverlaps().size(), size_t(1));
        QVERIFY(sim.settle().settled);
        QVERIFY(sim.displacement(0).norm() < 1e-3);
    }
    void wallClockBudgetStopsEarly() {
        Simulation sim(makeHoopStack(10, 300));
        QCOMPARE(sim.step(1000.0, 0.05), StepStatus::BudgetExceeded);
        QVERIFY(sim.time() < 1000.0);
    }
    void resetReturnsToTheDesign() {
        Simulation sim(singleHook(0.5, 0.5, 100.0));
        sim.step(0.5);
        QVERIFY(sim.displacement(0).norm() > 1e-3);
        QVERIFY(sim.peakTension(0) > 0.0);
        sim.reset();
        QCOMPARE(sim.time(), 0.0);
        QVERIFY(sim.displacement(0).norm() < 1e-6); // the design pose, in Bullet's float precision
        QCOMPARE(sim.peakTension(0), 0.0);
        QVERIFY(sim.pose(0).isApprox(Eigen::Isometry3d::Identity(), 1e-6));
    }
};

QTEST_APPLESS_MAIN(TestSimulation)
#include "tst_simulation.moc"
