// tst_static.cpp — the static analysis against cases with known answers: one hook, the symmetric
// V, a necessarily slack cable, unsupported bodies, the tensegrity prism's self-stress, elastic
// sag and stability.
#include "StaticKernels.h"
#include "physics/DocumentPhysics.h"
#include "physics/SceneBuilders.h"
#include "physics/StaticAnalysis.h"

#include "PhysicsTestScenes.h"

#include <QtTest>

#include <numbers>

using namespace physics;
using namespace physics::testscenes;

namespace {
bool near(double a, double b, double relTol) {
    return std::abs(a - b) <= relTol * std::max(std::abs(b), 1e-12);
}
} // namespace

class TestStatic : public QObject {
    Q_OBJECT
private slots:
    void oneHookCarriesTheWeight() {
        const double m = 0.5;
        const StaticAnalysis a = analyse(singleHook(m));
        QVERIFY(a.errors.empty());
        QVERIFY(a.canHangAsDesigned);
        QVERIFY(near(a.cables[0].designTension, m * kG, 1e-9));
        QVERIFY(near(a.cables[0].elasticTension, m * kG, 1e-9));
        QCOMPARE(a.rank, 1);
        QCOMPARE(a.selfStressStates, 0);
        QCOMPARE(a.mechanisms, 5);
        QVERIFY(a.stability.evaluated && a.stability.stable);
        QCOMPARE(a.stability.zeroModes, 1); // free spin about the cable
    }
    void elasticSagOfOneHook() {
        // t = EA (L − L0) / L0 = m g  ⇒  sag = m g L0 / EA, straight down.
        const double m = 0.5, L = 0.5, EA = 500.0;
        const StaticAnalysis a = analyse(singleHook(m, L, EA));
        QVERIFY(a.elastic.solved && a.elastic.converged);
        const Eigen::Vector3d d = a.bodies[0].displacement;
        QVERIFY(near(-d.z(), m * kG * L / EA, 1e-9));
        QVERIFY(std::hypot(d.x(), d.y()) < 1e-12);
        QVERIFY(a.bodies[0].rotationAngle < 1e-9);
    }
    void symmetricVTension_data() {
        QTest::addColumn<double>("degrees");
        QTest::newRow("10") << 10.0;
        QTest::newRow("30") << 30.0;
        QTest::newRow("60") << 60.0;
    }
    void symmetricVTension() {
        QFETCH(double, degrees);
        const double theta = degrees * std::numbers::pi / 180.0, m = 0.4;
        const StaticAnalysis a = analyse(symmetricV(theta, m));
        QVERIFY(a.canHangAsDesigned);
        const double expected = m * kG / (2.0 * std::cos(theta));
        QVERIFY2(near(a.cables[0].designTension, expected, 1e-9),
                 qPrintable(QString::number(a.cables[0].designTension)));
        QVERIFY(near(a.cables[1].designTension, expected, 1e-9));
        // Stiff wires: the elastic tensions barely differ from the rigid ones (the sag steepens
        // the cables slightly: −0.23 % at 60°).
        QVERIFY2(near(a.cables[0].elasticTension, expected, 5e-3),
                 qPrintable(QString::number(a.cables[0].elasticTension / expected - 1.0)));
        QVERIFY(a.stability.stable);
    }
    void sidewaysCableMustBeSlack() {
        // Two vertical hooks carry the bar; a third cable pulls sideways and has nothing to
        // oppose it: NNLS must give it exactly zero.
        Scene s = symmetricV(0.0);
        s.cables.push_back(makeCable(0, {0.1, 0, 0}, kWorld, {0.4, 0, 0}, 5000.0));
        const StaticAnalysis a = analyse(s);
        QVERIFY(a.canHangAsDesigned);
        QCOMPARE(a.cables[2].designTension, 0.0);
        QVERIFY(a.cables[2].slackInDesign);
        QCOMPARE(a.slackCablesInDesign, 1);
        QVERIFY(near(a.cables[0].designTension, 0.4 * kG / 2.0, 1e-9));
        QVERIFY(a.elastic.converged);
        QVERIFY(a.cables[2].elasticTension < 1e-6);
    }
    void disconnectedBodyIsUnsupported() {
        Scene s = singleHook(0.5);
        s.bodies.push_back(makeRod("loose", 0.2, {0.5, 0, -0.2}, {0.5, 0, 0}, 0.004));
        const StaticAnalysis a = analyse(s);
        QVERIFY(!a.canHangAsDesigned);
        QCOMPARE(a.unsupportedBodies.size(), size_t(1));
        QCOMPARE(a.unsupportedBodies[0], 1);
        QVERIFY(!a.bodies[1].connectedToWorld);
        QVERIFY(a.bodies[0].hangsAsDesigned);
        QVERIFY(near(a.bodies[1].residualForce, 0.2 * kG, 1e-9));
        QVERIFY(near(a.bodies[1].residualFraction, 1.0, 1e-9));
        QVERIFY(!a.elastic.solved); // it would fall: no elastic equilibrium
    }
    void offCentreSingleHookCannotHangAsDrawn() {
        // A horizontal bar held at one end: the force balances but the torque cannot.
        Scene s;
        s.bodies.push_back(makeRod("bar", 0.4, {0, 0, 0}, {0.2, 0, 0}, 0.004));
        s.cables.push_back(makeCable(0, {0, 0, 0}, kWorld, {0, 0, 0.3}, 5000.0));
        const StaticAnalysis a = analyse(s);
        QVERIFY(!a.canHangAsDesigned);
        QCOMPARE(a.unsupportedBodies.size(), size_t(1));
        QVERIFY(a.bodies[0].connectedToWorld);
        QVERIFY(a.bodies[0].residualTorque > 0.01);
        // The elastic solve finds where it really hangs: rotated until the COM is under the hook.
        QVERIFY(a.elastic.converged);
        QVERIFY(std::abs(a.bodies[0].rotationAngle - std::numbers::pi / 2) < 1e-6);
    }
    void tensegrityPrismSelfStress() {
        const StaticAnalysis at150 = analyse(tensegrityPrism(150.0 * std::numbers::pi / 180.0));
        const StaticAnalysis at120 = analyse(tensegrityPrism(120.0 * std::numbers::pi / 180.0));
        QVERIFY(at150.errors.empty());
        QCOMPARE(at150.selfStressStates, 1);
        QCOMPARE(at120.selfStressStates, 0);
        // Maxwell's rule: cables − 6·bodies = selfStress − mechanisms.
        QCOMPARE(9 - 18, at150.selfStressStates - at150.mechanisms);
        QCOMPARE(9 - 18, at120.selfStressStates - at120.mechanisms);
    }
    void prestressedPrismIsStable() {
        // Cables cut 1 % short at the 150° twist: a prestressed equilibrium right next to the
        // design, every cable taut, stable; zero modes = 6 rigid-body motions + 3 strut spins.
        Scene s = tensegrityPrism(150.0 * std::numbers::pi / 180.0);
        for (Cable& c : s.cables)
            c.restLength = 0.99 * designLength(c);
        const StaticAnalysis a = analyse(s);
        QVERIFY(a.elastic.converged);
        QVERIFY(a.elastic.maxDisplacement < 1e-4);
        QCOMPARE(a.elastic.slackCables, 0);
        QVERIFY(a.stability.stable);
        QCOMPARE(a.stability.zeroModes, 9);
        // By symmetry: the three bottom, three top and three side cables carry equal tensions.
        for (int k = 1; k < 3; ++k)
            for (int type = 0; type < 3; ++type)
                QVERIFY(near(a.cables[static_cast<size_t>(3 * k + type)].elasticTension,
                             a.cables[static_cast<size_t>(type)].elasticTension, 1e-6));
    }
    void indeterminateRingSharesTheLoadEqually() {
        // Three equal hooks at 120°: by symmetry each carries a third (elastic solve); NNLS also
        // balances.
        const double m = 0.05;
        const StaticAnalysis a = analyse(ringOnHooks(3, m));
        QVERIFY(a.canHangAsDesigned);
        for (int j = 0; j < 3; ++j)
            QVERIFY(near(a.cables[static_cast<size_t>(j)].elasticTension, m * kG / 3.0, 1e-6));
        QVERIFY(a.stability.stable);
        // Six hooks: statically indeterminate (self-stress), the elastic solve still shares
        // equally.
        const StaticAnalysis b = analyse(ringOnHooks(6, m));
        QVERIFY(b.selfStressStates == 3);
        for (int j = 0; j < 6; ++j)
            QVERIFY(near(b.cables[static_cast<size_t>(j)].elasticTension, m * kG / 6.0, 1e-6));
    }
    void hangingFromBelowTheCentreIsUnstable() {
        // The rod stands on its lower end, held by a cable from there up to a hook: it balances
        // as drawn, but the stiffness has a negative direction (it topples).
        Scene s;
        s.bodies.push_back(makeRod("rod", 0.5, {0, 0, 0}, {0, 0, 0.2}, 0.004));
        s.cables.push_back(makeCable(0, {0, 0, 0}, kWorld, {0, 0, 0.5}, 5000.0));
        StaticOptions o;
        o.solveElastic = false;
        const StaticAnalysis a = analyse(s, o);
        QVERIFY(a.canHangAsDesigned);
        QVERIFY(a.stability.evaluated);
        QVERIFY(!a.stability.stable);
        QVERIFY(a.stability.negativeModes >= 1);
    }
    void emptySceneIsHarmless() {
        const StaticAnalysis a = analyse(Scene{});
        QVERIFY(a.errors.empty());
        QVERIFY(a.canHangAsDesigned);
        QCOMPARE(a.rank, 0);
    }
    void separateGroupsAreAnalysedAsOne() {
        // Three independent sculptures in one scene (a hoop stack, a ring on hooks, an off-centre
        // hook that cannot hang as drawn), moved apart: the merged analysis of the groups must be
        // what each gives alone, indices mapped back.
        std::vector<Scene> pieces = {makeHoopStack(4, 12), testscenes::ringOnHooks(),
                                     testscenes::symmetricV(0.6)};
        Scene all;
        std::vector<int> firstBody, firstCable;
        for (size_t k = 0; k < pieces.size(); ++k) {
            const Eigen::Vector3d shift(3.0 * double(k), 0, 0);
            firstBody.push_back(int(all.bodies.size()));
            firstCable.push_back(int(all.cables.size()));
            for (Body b : pieces[k].bodies) {
                b.com += shift;
                for (Capsule& c : b.collision) {
                    c.a += shift;
                    c.b += shift;
                }
                all.bodies.push_back(b);
            }
            for (Cable c : pieces[k].cables) {
                c.anchorA += shift;
                c.anchorB += shift;
                c.bodyA += firstBody[k];
                if (c.bodyB != kWorld)
                    c.bodyB += firstBody[k];
                all.cables.push_back(c);
            }
        }
        const StaticAnalysis merged = analyse(all);
        QVERIFY(merged.errors.empty());
        int rank = 0, mechanisms = 0, selfStress = 0, negative = 0;
        bool canHang = true, stable = true;
        double weight = 0.0;
        for (size_t k = 0; k < pieces.size(); ++k) {
            const StaticAnalysis alone = analyse(pieces[k]);
            rank += alone.rank;
            mechanisms += alone.mechanisms;
            selfStress += alone.selfStressStates;
            negative += alone.stability.negativeModes;
            canHang = canHang && alone.canHangAsDesigned;
            stable = stable && alone.stability.stable;
            weight += alone.totalWeight;
            for (size_t j = 0; j < alone.cables.size(); ++j) {
                const CableStatic& m = merged.cables[size_t(firstCable[k]) + j];
                QVERIFY2(std::abs(m.designTension - alone.cables[j].designTension) <=
                             1e-6 * (1 + alone.cables[j].designTension),
                         qPrintable(QStringLiteral("piece %1 cable %2: %3 vs %4")
                                        .arg(k)
                                        .arg(j)
                                        .arg(m.designTension)
                                        .arg(alone.cables[j].designTension)));
                QVERIFY(std::abs(m.elasticTension - alone.cables[j].elasticTension) <=
                        1e-6 * (1 + alone.cables[j].elasticTension));
            }
            for (size_t i = 0; i < alone.bodies.size(); ++i)
                QCOMPARE(merged.bodies[size_t(firstBody[k]) + i].hangsAsDesigned,
                         alone.bodies[i].hangsAsDesigned);
        }
        QCOMPARE(merged.rank, rank);
        QCOMPARE(merged.mechanisms, mechanisms);
        QCOMPARE(merged.selfStressStates, selfStress);
        QCOMPARE(merged.stability.negativeModes, negative);
        QCOMPARE(merged.canHangAsDesigned, canHang);
        QCOMPARE(merged.stability.stable, stable);
        QVERIFY(std::abs(merged.totalWeight - weight) < 1e-9 * weight);
        QVERIFY(merged.elastic.solved);
        QVERIFY(merged.peakTensionCable >= 0);
        QCOMPARE(merged.cables[size_t(merged.peakTensionCable)].elasticTension, merged.peakTension);
        // A body that falls freely anywhere switches the elastic solve off everywhere, as before.
        Body loose = all.bodies.front();
        loose.com += Eigen::Vector3d(0, 5, 0);
        all.bodies.push_back(loose);
        const StaticAnalysis falling = analyse(all);
        QVERIFY(!falling.elastic.solved);
        QVERIFY(!falling.canHangAsDesigned);
        QCOMPARE(falling.unsupportedBodies.back(), int(all.bodies.size()) - 1);
    }
    void sparseRankAgreesWithDense() {
        // Big groups get their rank from the sparse inertia of the scaled Gram matrix instead of a
        // dense LDLT: both must give the same rank, self-stress and mechanism counts on cases with
        // known deficiencies (prism self-stress, indeterminate rings, free spins, a duplicated
        // cable, a body with no cable at all, which is a zero block of A).
        std::vector<std::pair<const char*, Scene>> cases = {
            {"one hook", singleHook()},
            {"V", symmetricV(0.6)},
            {"prism 150", tensegrityPrism(150.0 * std::numbers::pi / 180.0)},
            {"prism 120", tensegrityPrism(120.0 * std::numbers::pi / 180.0)},
            {"ring 3", ringOnHooks(3, 0.05)},
            {"ring 6", ringOnHooks(6, 0.05)},
            {"stack 4", makeHoopStack(4, 12)},
            {"stack 30", makeHoopStack(30, 600)},
            {"stack 260", makeHoopStack(260, 5200)}, // 1,560 rows: above the dense limit
        };
        Scene duplicated = makeHoopStack(6, 40);
        duplicated.cables.push_back(duplicated.cables[3]);
        duplicated.cables.push_back(duplicated.cables[10]);
        cases.emplace_back("duplicated cables", duplicated);
        Scene withLoose = makeHoopStack(5, 30);
        Body loose = withLoose.bodies.front();
        loose.com += Eigen::Vector3d(0, 5, 0);
        for (Capsule& c : loose.collision) {
            c.a += Eigen::Vector3d(0, 5, 0);
            c.b += Eigen::Vector3d(0, 5, 0);
        }
        withLoose.bodies.push_back(loose);
        cases.emplace_back("loose body", withLoose);
        for (auto [name, scene] : cases) {
            // Methods compared at the bare relative tolerance (1e-6): at the physical one (3e-4
            // here) a 260-hoop stack has singular values close to the threshold, where
            // SuiteSparseQR's dead-column test and the SVD differ by a few (1557 and 1553 of 1560).
            scene.fabricationTolerance = 0.0;
            StaticOptions dense, sparse, automatic;
            dense.rankMethod = StaticOptions::RankMethod::Dense;
            sparse.rankMethod = StaticOptions::RankMethod::Sparse;
            dense.solveElastic = sparse.solveElastic = automatic.solveElastic = false;
            const StaticAnalysis d = analyse(scene, dense);
            const StaticAnalysis s = analyse(scene, sparse);
            const StaticAnalysis a = analyse(scene, automatic);
            QVERIFY2(d.errors.empty(), name);
            QVERIFY2(d.rank > 0, name);
            QVERIFY2(s.rank == d.rank, qPrintable(QStringLiteral("%1: sparse rank %2, dense %3")
                                                      .arg(name)
                                                      .arg(s.rank)
                                                      .arg(d.rank)));
            QCOMPARE(s.selfStressStates, d.selfStressStates);
            QCOMPARE(s.mechanisms, d.mechanisms);
            QCOMPARE(a.rank, d.rank);
        }
        // The known counts, whichever method.
        StaticOptions sparse;
        sparse.rankMethod = StaticOptions::RankMethod::Sparse;
        QCOMPARE(
            analyse(tensegrityPrism(150.0 * std::numbers::pi / 180.0), sparse).selfStressStates, 1);
        QCOMPARE(analyse(ringOnHooks(6, 0.05), sparse).selfStressStates, 3);
        QCOMPARE(analyse(singleHook(), sparse).mechanisms, 5);
        QCOMPARE(analyse(duplicated, sparse).selfStressStates,
                 analyse(makeHoopStack(6, 40), sparse).selfStressStates + 2);
    }
    void invalidSceneIsReported() {
        Scene s = singleHook();
        s.bodies[0].mass = -1.0;
        s.cables[0].bodyB = 7;
        const StaticAnalysis a = analyse(s);
        QCOMPARE(a.errors.size(), size_t(2));
    }
    // The rank methods factorise A·Q, A narrowed group by group by an orthogonal Q (Rank.cpp,
    // compressColumns: 100 strings between two hoops become 12 columns). The singular values are
    // A's own: the same rank, σ_max and smallest singular value as the SVD of the whole A.
    void narrowedMatrixKeepsTheSingularValues() {
        std::vector<Scene> scenes{makeHoopStack(5, 120, 300.0), makeHoopStack(30, 900),
                                  ringOnHooks(3)};
        model::Document large;
        QString error;
        QVERIFY2(large.load(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", ".") +
                                "/resources/examples/large.sculpt",
                            &error),
                 qPrintable(error));
        scenes.push_back(sceneFromDocument(large));
        for (const Scene& scene : scenes) {
            const double Lc = characteristicLength(scene);
            const auto A = detail::equilibriumMatrix(scene, detail::PoseState::design(scene), Lc);
            StaticOptions dense;
            dense.rankMethod = StaticOptions::RankMethod::Dense;
            for (double tol : {1e-6, 1e-3}) {
                const detail::RankInfo full = detail::rankBySvd(A, tol);
                const detail::RankInfo narrowed = detail::equilibriumRank(A, tol, dense);
                QCOMPARE(narrowed.rank, full.rank);
                QVERIFY(std::abs(narrowed.largest - full.largest) <= 1e-10 * full.largest);
                QVERIFY2(std::abs(narrowed.smallestRelative - full.smallestRelative) <=
                             1e-9 + 1e-6 * full.smallestRelative,
                         qPrintable(QString("%1 vs %2")
                                        .arg(narrowed.smallestRelative)
                                        .arg(full.smallestRelative)));
            }
        }
    }
};

QTEST_APPLESS_MAIN(TestStatic)
#include "tst_static.moc"
