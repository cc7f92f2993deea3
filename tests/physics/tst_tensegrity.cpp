// tst_tensegrity: prestress, the honest self-stress count, form-finding and ground support, on
// known answers — the Kenner/Snelson prism self-stresses only at a twist of 90° + 180°/n.
#include "PhysicsTestScenes.h"

#include <model/Document.h>
#include <physics/DocumentPhysics.h>
#include <physics/FormFinding.h>
#include <physics/StaticAnalysis.h>
#include <physics/TensegrityTemplate.h>

#include <QRandomGenerator>
#include <QtTest>

#include "PrismTwist.h"

#include <cmath>
#include <numbers>

using namespace physics;

namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

PrismOptions thinPrism(int struts, double twistDeg = 0.0, bool formFind = true) {
    PrismOptions o;
    o.struts = struts;
    o.strutDiameterMm = 0.01; // holes 0.005 mm off the nodes, as in the issue
    o.twistDeg = twistDeg;
    o.formFind = formFind;
    return o;
}

std::unique_ptr<model::Document> documentOf(const PrismResult& prism) {
    auto d = std::make_unique<model::Document>();
    d->reset(prism.data);
    return d;
}

double twistOf(const model::Document& d) {
    return testsupport::prismTwistDeg(d);
}

StaticAnalysis staticsOf(const model::Document& d) {
    return analyseDocument(d).statics;
}

} // namespace

class TensegrityTest : public QObject {
    Q_OBJECT
private slots:
    void formFindingReachesTheTwist_data() {
        QTest::addColumn<int>("struts");
        QTest::addColumn<double>("offsetDeg");
        for (int n = 3; n <= 8; ++n)
            QTest::newRow(qPrintable(QStringLiteral("%1 struts +15").arg(n))) << n << 15.0;
        QTest::newRow("3 struts -20") << 3 << -20.0;
        QTest::newRow("3 struts +20") << 3 << 20.0;
        QTest::newRow("4 struts -20") << 4 << -20.0;
        QTest::newRow("4 struts +20") << 4 << 20.0;
    }
    void formFindingReachesTheTwist() {
        QFETCH(int, struts);
        QFETCH(double, offsetDeg);
        const double expected = selfStressedTwistDeg(struts);
        const PrismResult off = makeTensegrityPrism(thinPrism(struts, expected + offsetDeg, false));
        QVERIFY2(off.ok, qPrintable(off.message));
        auto d = documentOf(off);
        QVERIFY(std::abs(twistOf(*d) - (expected + offsetDeg)) < 0.5);
        const DocumentFormFind form = findForm(*d);
        QVERIFY2(form.ok, qPrintable(form.message));
        applyForm(*d, form);
        QVERIFY2(
            std::abs(twistOf(*d) - expected) < 0.1,
            qPrintable(QStringLiteral("twist %1, expected %2").arg(twistOf(*d)).arg(expected)));
        QVERIFY(form.residual <= 1e-9);
        // One undo step puts it back.
        d->undoStack().undo();
        QVERIFY(std::abs(twistOf(*d) - (expected + offsetDeg)) < 0.5);
    }

    void realStrutsBalanceToPrecision() {
        PrismOptions o; // 12 mm struts, holes on their surface
        o.struts = 3;
        o.twistDeg = selfStressedTwistDeg(3) + 10.0;
        o.formFind = false;
        const PrismResult off = makeTensegrityPrism(o);
        QVERIFY(off.ok);
        auto d = documentOf(off);
        const DocumentFormFind form = findForm(*d);
        QVERIFY2(form.ok, qPrintable(form.message));
        QVERIFY(form.residual <= 1e-9);
        applyForm(*d, form);
        // Check the balance independently: zero gravity, the analysis' own wrench residual.
        model::Scene scene = d->scene();
        scene.gravityMmPerS2.setZero();
        model::DocumentData data = d->data();
        data.scene = scene;
        d->reset(data);
        const StaticAnalysis a = staticsOf(*d);
        QVERIFY(a.elastic.converged);
        QVERIFY2(a.elastic.maxDisplacement < 1e-6,
                 qPrintable(QString::number(a.elastic.maxDisplacement)));
        QCOMPARE(a.selfStressStates, 1);
        QVERIFY(a.tensegrityPrestress);
    }

    void selfStressOnlyAtTheTwist_data() {
        QTest::addColumn<int>("struts");
        QTest::addColumn<double>("twistDeg");
        QTest::addColumn<int>("selfStress");
        QTest::newRow("3 at 150") << 3 << 150.0 << 1;
        QTest::newRow("3 at 135") << 3 << 135.0 << 0;
        QTest::newRow("3 at 160") << 3 << 160.0 << 0;
        QTest::newRow("4 at 135") << 4 << 135.0 << 1;
        QTest::newRow("4 at 150") << 4 << 150.0 << 0; // once −1 (rank from the Gram matrix)
        QTest::newRow("4 at 120") << 4 << 120.0 << 0;
        QTest::newRow("6 at 120") << 6 << 120.0 << 1;
        QTest::newRow("6 at 110") << 6 << 110.0 << 0;
    }
    void selfStressOnlyAtTheTwist() {
        QFETCH(int, struts);
        QFETCH(double, twistDeg);
        QFETCH(int, selfStress);
        const PrismResult prism = makeTensegrityPrism(thinPrism(struts, twistDeg, false));
        QVERIFY(prism.ok);
        auto d = documentOf(prism);
        const StaticAnalysis a = staticsOf(*d);
        QCOMPARE(a.selfStressStates, selfStress);
        QVERIFY(a.mechanisms >= 0 && a.mechanisms <= 6 * struts);
        if (selfStress == 1) {
            QVERIFY(a.smallestSingularValue < a.rankToleranceUsed);
            QVERIFY(a.tensegrityPrestressEvaluated);
            QVERIFY(a.tensegrityPrestress);
        } else {
            QVERIFY(a.smallestSingularValue > 10.0 * a.rankToleranceUsed);
        }
    }

    void sparseAndDenseRankAgree() {
        for (double twist : {150.0, 135.0}) {
            const Scene s = testscenes::tensegrityPrism(twist * kDeg);
            StaticOptions dense, sparse;
            dense.rankMethod = StaticOptions::RankMethod::Dense;
            sparse.rankMethod = StaticOptions::RankMethod::Sparse;
            QCOMPARE(analyse(s, sparse).selfStressStates, analyse(s, dense).selfStressStates);
        }
    }

    void doublingThePretensionDoublesTheTensions() {
        const PrismResult prism = makeTensegrityPrism(PrismOptions{});
        QVERIFY2(prism.ok, qPrintable(prism.message));
        model::DocumentData data = prism.data;
        data.scene.gravityMmPerS2.setZero();
        model::Document d;
        d.reset(data);
        const StaticAnalysis once = staticsOf(d);
        for (model::Stringing& s : data.stringings)
            s.material.pretensionN *= 2.0;
        d.reset(data);
        const StaticAnalysis twice = staticsOf(d);
        QVERIFY(once.elastic.converged && twice.elastic.converged);
        QVERIFY(twice.elastic.maxDisplacement < 1e-9);
        QCOMPARE(once.cables.size(), twice.cables.size());
        for (size_t j = 0; j < once.cables.size(); ++j) {
            QVERIFY(once.cables[j].elasticTension > 1.0);
            QVERIFY(
                std::abs(twice.cables[j].elasticTension - 2.0 * once.cables[j].elasticTension) <=
                1e-6 * once.cables[j].elasticTension);
        }
    }

    void standingPrismHoldsOnlyWithPrestress() {
        const PrismResult prism = makeTensegrityPrism(PrismOptions{});
        QVERIFY(prism.ok);
        auto d = documentOf(prism);
        const DocumentVerdict v = analyseDocument(*d);
        QVERIFY2(v.stable, qPrintable(v.reasons.join("; ")));
        QCOMPARE(static_cast<int>(v.statics.standingBodies.size()), 3);
        QCOMPARE(v.standing.size(), 3);
        double reaction = 0.0, weight = 0.0;
        for (const HoopReport& h : v.hoops) {
            QVERIFY(h.standsOnGround);
            reaction += h.groundReactionN;
            weight += h.weightN;
        }
        QVERIFY(std::abs(reaction - weight) <
                1e-3 * weight + 1e-6); // the ground carries the weight

        // The simulation agrees: it settles within 1 mm of the design.
        VerdictOptions options;
        options.settle.maxSeconds = 10.0;
        options.maxDisplacement = 0.001;
        const DocumentVerdict simulated = checkDocument(*d, {}, options);
        QVERIFY2(simulated.stable, qPrintable(simulated.reasons.join("; ")));
        QVERIFY(simulated.maxDisplacementMm <= 1.0);

        // Without the prestress it does not stand.
        model::DocumentData loose = prism.data;
        for (model::Stringing& s : loose.stringings)
            s.material.pretensionN = 0.0;
        d->reset(loose);
        QVERIFY(!analyseDocument(*d).stable);
    }

    void hangingPrismHangsAsDrawn() {
        PrismOptions o;
        o.standing = false;
        const PrismResult prism = makeTensegrityPrism(o);
        QVERIFY2(prism.ok, qPrintable(prism.message));
        auto d = documentOf(prism);
        QCOMPARE(static_cast<int>(d->hooks().size()), 3);
        const DocumentVerdict v = analyseDocument(*d);
        QVERIFY2(v.stable, qPrintable(v.reasons.join("; ")));
        QVERIFY(v.canHangAsDesigned);
        QVERIFY(v.statics.standingBodies.empty());
    }

    void noFormNearbyChangesNothing() {
        // Two rings joined by one string: no prestressed balance exists.
        model::DocumentData data;
        model::Document d;
        const PrismResult prism = makeTensegrityPrism(thinPrism(3));
        data = prism.data;
        data.stringings.resize(1); // one string left: nothing can balance it
        d.reset(data);
        const DocumentFormFind form = findForm(d);
        QVERIFY(!form.ok);
        QVERIFY(form.message.contains("Nothing was changed"));
        QVERIFY(form.parts.empty());

        // A hanging sculpture without pretension: there is no prestress to balance.
        model::Document rings;
        QString error;
        QVERIFY(rings.load(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                               "/resources/examples/hyperboloid.sculpt",
                           &error));
        const DocumentFormFind none = findForm(rings);
        QVERIFY(!none.ok);
        QVERIFY2(none.message.startsWith("No string has a pretension"), qPrintable(none.message));
        QVERIFY(none.message.contains("Properties"));
    }

    void groundSupportHoldsABlock() {
        // A horizontal rod lying on the ground stands; lifted 1 mm it falls.
        Scene s;
        s.hasGround = true;
        s.bodies.push_back(makeRod("rod", 0.2, {-0.1, 0, 0.004}, {0.1, 0, 0.004}, 0.004));
        StaticAnalysis a = analyse(s);
        QVERIFY(a.canHangAsDesigned);
        QCOMPARE(static_cast<int>(a.standingBodies.size()), 1);
        QVERIFY(std::abs(a.bodies[0].groundReaction - 0.2 * 9.81) < 1e-6);
        QVERIFY(a.stability.stable);
        s.bodies[0] = makeRod("rod", 0.2, {-0.1, 0, 0.005}, {0.1, 0, 0.005}, 0.004);
        a = analyse(s);
        QVERIFY(!a.canHangAsDesigned);
        QVERIFY(a.standingBodies.empty());
    }

    void frictionLimitsALeaningRod() {
        // A rod leaning at 45°, its foot on the ground, its top held by a string 10° off the
        // vertical: the ground must push back sideways with about 0.27 of its normal force.
        Scene s;
        s.hasGround = true;
        const double r = 0.004;
        const Eigen::Vector3d foot(0, 0, r), top(0.2, 0, 0.2 + r);
        s.bodies.push_back(makeRod("rod", 0.2, foot, top, r));
        s.cables.push_back(makeCable(
            0, top, kWorld,
            top + 0.3 * Eigen::Vector3d(std::sin(10 * kDeg), 0, std::cos(10 * kDeg)), 2000.0));
        StaticOptions options;
        options.solveElastic = false;
        s.groundFriction = 1.0;
        const StaticAnalysis held = analyse(s, options);
        QVERIFY(held.canHangAsDesigned);
        QCOMPARE(static_cast<int>(held.standingBodies.size()), 1);
        s.groundFriction = 0.1;
        QVERIFY(!analyse(s, options).canHangAsDesigned);
    }

    void tensegrityExamplesHold_data() {
        QTest::addColumn<QString>("file");
        QTest::addColumn<bool>("standing");
        QTest::newRow("tensegrity_demo") << "tensegrity_demo.sculpt" << true;
        QTest::newRow("tensegrity_prism4") << "tensegrity_prism4.sculpt" << true;
        QTest::newRow("tensegrity_hanging") << "tensegrity_hanging.sculpt" << false;
    }
    void tensegrityExamplesHold() {
        QFETCH(QString, file);
        QFETCH(bool, standing);
        model::Document d;
        QString error;
        QVERIFY2(
            d.load(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/" + file,
                   &error),
            qPrintable(error));
        const DocumentVerdict statics = analyseDocument(d);
        QVERIFY2(statics.stable, qPrintable(statics.reasons.join("; ")));
        QVERIFY(statics.statics.prestressed);
        QCOMPARE(statics.slackStrings, 0);
        if (standing) {
            // Standing, the design is the form-found self-stress itself.
            QCOMPARE(statics.statics.selfStressStates, 1);
            QVERIFY(statics.statics.tensegrityPrestress);
        } else {
            // Hanging, the design is the pose the form-found prism hangs in: it hangs exactly as
            // drawn.
            QVERIFY(statics.canHangAsDesigned);
            QVERIFY(statics.maxDisplacementMm < 1e-3);
        }
        QCOMPARE(statics.standing.isEmpty(), !standing);
        VerdictOptions options;
        options.settle.maxSeconds = 20.0;
        const DocumentVerdict simulated = checkDocument(d, {}, options);
        QVERIFY2(simulated.stable, qPrintable(simulated.reasons.join("; ")));
        QVERIFY2(simulated.maxDisplacementMm <= 1.0,
                 qPrintable(QString::number(simulated.maxDisplacementMm)));
    }

    void countsStayInRangeOnRandomScenes() {
        QRandomGenerator rng(1234);
        auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.generateDouble(); };
        int evaluated = 0;
        for (int trial = 0; trial < 2000; ++trial) {
            Scene s;
            s.gravity = trial % 3 == 0 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(0, 0, -9.81);
            s.fabricationTolerance = trial % 5 == 0 ? 0.0 : uniform(0.0, 1e-3);
            const int nb = 1 + static_cast<int>(rng.bounded(4));
            for (int i = 0; i < nb; ++i) {
                const Eigen::Vector3d a(uniform(-0.2, 0.2), uniform(-0.2, 0.2), uniform(0, 0.3));
                const Eigen::Vector3d b =
                    a + Eigen::Vector3d(uniform(-0.2, 0.2), uniform(-0.2, 0.2), uniform(-0.2, 0.2));
                s.bodies.push_back(makeRod("r", uniform(0.01, 1.0), a, b, 0.003));
            }
            const int nc = static_cast<int>(rng.bounded(20));
            for (int j = 0; j < nc; ++j) {
                const int A = static_cast<int>(rng.bounded(nb));
                int B = static_cast<int>(rng.bounded(nb + 1)) - 1;
                if (B == A)
                    B = kWorld;
                const Eigen::Vector3d pa =
                    s.bodies[A].com +
                    Eigen::Vector3d(uniform(-0.1, 0.1), uniform(-0.1, 0.1), uniform(-0.1, 0.1));
                // Some anchors repeat exactly, to make dependent columns.
                const Eigen::Vector3d pb =
                    B == kWorld ? Eigen::Vector3d(uniform(-0.3, 0.3), uniform(-0.3, 0.3), 0.6)
                                : Eigen::Vector3d(s.bodies[B].com +
                                                  Eigen::Vector3d(uniform(-0.1, 0.1),
                                                                  uniform(-0.1, 0.1), 0.05));
                s.cables.push_back(makeCable(A, pa, B, pb, 1000.0));
                if (rng.bounded(4) == 0)
                    s.cables.push_back(s.cables.back());
            }
            StaticOptions options;
            options.solveElastic = false;
            options.rankMethod =
                trial % 2 ? StaticOptions::RankMethod::Sparse : StaticOptions::RankMethod::Dense;
            const StaticAnalysis a = analyse(s, options);
            QVERIFY(a.errors.empty());
            const int cables = static_cast<int>(s.cables.size());
            QVERIFY2(a.selfStressStates >= 0 && a.selfStressStates <= cables,
                     qPrintable(QStringLiteral("trial %1: %2 self-stress states for %3 cables")
                                    .arg(trial)
                                    .arg(a.selfStressStates)
                                    .arg(cables)));
            QVERIFY2(a.mechanisms >= 0 && a.mechanisms <= 6 * nb,
                     qPrintable(QStringLiteral("trial %1: %2 mechanisms for %3 bodies")
                                    .arg(trial)
                                    .arg(a.mechanisms)
                                    .arg(nb)));
            QCOMPARE(a.rank + a.selfStressStates, cables);
            ++evaluated;
        }
        QCOMPARE(evaluated, 2000);
    }
};

QTEST_GUILESS_MAIN(TensegrityTest)
#include "tst_tensegrity.moc"
