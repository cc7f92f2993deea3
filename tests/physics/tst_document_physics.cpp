// Tests of the document adapter (physics/DocumentPhysics.h): unit conversion and mass properties
// from the swept solid, known tensions through the document (one hook: m·g; two hooks at ±θ:
// m·g / (2 cos θ); vertical strings: equal shares), unsupported hoops by name, and the map back
// from physics cables to stringing + string index and hooks.
#include "DocumentScenes.h"

#include <physics/DocumentPhysics.h>

#include <QTest>

using namespace physics;

namespace {

bool near(double a, double b, double rel, double abs = 0.0) {
    return std::abs(a - b) <= std::max(abs, rel * std::max(std::abs(a), std::abs(b)));
}

} // namespace

class TestDocumentPhysics : public QObject {
    Q_OBJECT
private slots:
    void massAndInertiaFromTheSweptSolid() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.bodies.size(), size_t(1));
        QCOMPARE(map.bodies.size(), size_t(1));
        QCOMPARE(map.bodies[0], model::HoopId(1));
        const sweep::MassProperties mp = doc.solid(model::HoopId(1)).massProperties(1.2 / 1000.0);
        const Body& b = scene.bodies[0];
        QVERIFY(near(b.mass, mp.mass / 1000.0, 1e-12));
        // A torus of R = 100, r = 3 mm at 1.2 g/cm³: 2π R · π r² · ρ ≈ 21.3 g.
        const double torus = 2 * std::numbers::pi * 100 * std::numbers::pi * 9 * 1.2e-3;
        QVERIFY2(near(mp.mass, torus, 0.01), qPrintable(QString::number(mp.mass)));
        const Eigen::Isometry3d t = doc.hoopTransform(model::HoopId(1));
        QVERIFY((b.com - (t * mp.centerOfMass) / 1000.0).norm() < 1e-12);
        QVERIFY((b.com - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-5);
        const Eigen::Matrix3d expected = t.linear() * mp.inertia * t.linear().transpose() * 1e-9;
        QVERIFY((b.inertiaWorld - expected).norm() <= 1e-9 * expected.norm());
        // Upright ring in the xz plane: its axis is y, I_axis = m(R² + ¾a²).
        const double iAxis = b.mass * (0.1 * 0.1 + 0.75 * 0.003 * 0.003);
        QVERIFY2(near(b.inertiaWorld(1, 1), iAxis, 0.01),
                 qPrintable(QString::number(b.inertiaWorld(1, 1))));
        QVERIFY(!b.collision.empty());
        for (const Capsule& c : b.collision) {
            QVERIFY(near(c.radius, 0.003, 0.4)); // about the tube radius, in metres
            QVERIFY(std::abs((c.a - Eigen::Vector3d(0, 0, 0.5)).norm() - 0.1) < 0.005);
        }
        QVERIFY(scene.gravity.isApprox(Eigen::Vector3d(0, 0, -9.81)));
        QVERIFY(scene.hasGround);
        QCOMPARE(scene.groundHeight, 0.0);
        QVERIFY(validate(scene).empty());
    }

    void oneHookCarriesTheWeight() {
        model::Document doc;
        doc.reset(docscenes::oneHook());
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.cables.size(), size_t(1));
        QCOMPARE(map.cableOf(model::HookId(2)), 0);
        const Cable& c = scene.cables[0];
        QCOMPARE(c.bodyB, kWorld);
        QVERIFY((c.anchorA - Eigen::Vector3d(0, 0, 0.6)).norm() < 1e-12);
        QVERIFY((c.anchorB - Eigen::Vector3d(0, 0, 0.9)).norm() < 1e-12);
        QVERIFY(near(c.restLength, 0.3, 1e-12));
        const double mass = doc.solid(model::HoopId(1)).massProperties(1.2e-3).mass / 1000.0;
        const double weight = mass * 9.81;
        const StaticAnalysis a = analyse(scene);
        QVERIFY(a.canHangAsDesigned);
        QVERIFY(near(a.cables[0].designTension, weight, 1e-9));
        QVERIFY(near(a.cables[0].elasticTension, weight, 1e-6));
        const DocumentVerdict v = reportStatic(doc, map, scene, a);
        QVERIFY2(v.stable, qPrintable(v.reasons.join("; ")));
        QCOMPARE(v.hooks.size(), size_t(1));
        QCOMPARE(v.hooks[0].name, QString("Hook"));
        QVERIFY(near(v.hooks[0].tensionN, weight, 1e-6));
        QCOMPARE(v.hoops[0].name, QString("Pendant"));
        QVERIFY(near(v.hoops[0].massG, mass * 1000.0, 1e-12));
        // Sag of a 300 mm cord of EA 2000 N: m·g·L/EA.
        QVERIFY(near(v.hoops[0].staticDisplacementMm, weight * 300.0 / 2000.0, 0.01));
    }

    void twoSymmetricHooks_data() {
        QTest::addColumn<double>("theta");
        QTest::newRow("10") << 10.0;
        QTest::newRow("30") << 30.0;
        QTest::newRow("60") << 60.0;
    }

    void twoSymmetricHooks() {
        QFETCH(double, theta);
        model::Document doc;
        doc.reset(docscenes::vHooks(theta));
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.cables.size(), size_t(2));
        const double weight =
            doc.solid(model::HoopId(1)).massProperties(1.2e-3).mass / 1000.0 * 9.81;
        const StaticAnalysis a = analyse(scene);
        QVERIFY(a.canHangAsDesigned);
        const double expected = weight / (2.0 * std::cos(theta * docscenes::kDeg));
        for (int j = 0; j < 2; ++j)
            QVERIFY2(near(a.cables[size_t(j)].designTension, expected, 1e-9),
                     qPrintable(
                         QString("%1 vs %2").arg(a.cables[size_t(j)].designTension).arg(expected)));
        const DocumentVerdict v = reportStatic(doc, map, scene, a);
        QCOMPARE(v.hooks[0].name, QString("Left hook"));
        QCOMPARE(v.hooks[1].name, QString("Right hook"));
        QVERIFY(near(v.hooks[0].tensionN, expected, 0.01));
    }

    void unsupportedHoopIsNamed() {
        model::Document doc;
        doc.reset(docscenes::twoRings(12, false));
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        const DocumentVerdict v = reportStatic(doc, map, scene, analyse(scene));
        QVERIFY(v.valid);
        QVERIFY(!v.stable);
        QVERIFY(!v.canHangAsDesigned);
        QCOMPARE(v.hoops.size(), size_t(2));
        QVERIFY(v.hoops[0].connectedToWorld && v.hoops[0].hangsAsDesigned);
        QVERIFY(!v.hoops[1].connectedToWorld);
        QCOMPARE(v.hoops[1].name, QString("Bottom ring"));
        QVERIFY(near(v.hoops[1].residualFraction, 1.0, 1e-9));
        QVERIFY(near(v.hoops[1].residualN, v.hoops[1].weightN, 1e-9));
        QVERIFY(v.reasons.join(" ").contains("Bottom ring"));
    }

    void sidewaysStringsCannotHold() {
        model::Document doc;
        doc.reset(docscenes::cannotHangAsDrawn());
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.cables.size(), size_t(8 + 3));
        for (int k = 0; k < 8; ++k) { // the strings are horizontal
            const Cable& c = scene.cables[size_t(map.cableOf(model::StringingId(5), k))];
            QVERIFY(std::abs(c.anchorA.z() - c.anchorB.z()) < 1e-9);
        }
        const DocumentVerdict v = reportStatic(doc, map, scene, analyse(scene));
        QVERIFY(!v.stable);
        QVERIFY(v.hoops[0].hangsAsDesigned);
        QVERIFY(v.hoops[1].connectedToWorld);
        QVERIFY(!v.hoops[1].hangsAsDesigned);
        QVERIFY(near(v.hoops[1].residualFraction, 1.0, 1e-6));
        QVERIFY(v.reasons.first().contains("Side ring"));
        QVERIFY(v.reasons.first().contains("cannot hang as drawn"));
    }

    void mapBackToStringsAndHooks_data() {
        QTest::addColumn<bool>("reverse");
        QTest::newRow("top to bottom") << false;
        QTest::newRow("bottom to top") << true;
    }

    void mapBackToStringsAndHooks() {
        QFETCH(bool, reverse);
        const int n = 12;
        model::Document doc;
        doc.reset(docscenes::twoRings(n, true, reverse));
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.cables.size(), size_t(n + 3));
        QCOMPARE(map.cables.size(), scene.cables.size());
        const model::StringingId sid(5);
        const std::vector<model::StringSegment>& strings = doc.strings(sid);
        QCOMPARE(int(strings.size()), n);
        const int fromBody = reverse ? 1 : 0, toBody = reverse ? 0 : 1;
        for (int k = 0; k < n; ++k) {
            const int j = map.cableOf(sid, k);
            QVERIFY(j >= 0);
            QCOMPARE(map.cables[size_t(j)].kind, CableSource::Kind::String);
            const Cable& c = scene.cables[size_t(j)];
            QCOMPARE(c.bodyA, fromBody);
            QCOMPARE(c.bodyB, toBody);
            QVERIFY((c.anchorA - strings[size_t(k)].a / 1000.0).norm() < 1e-12);
            QVERIFY((c.anchorB - strings[size_t(k)].b / 1000.0).norm() < 1e-12);
            QCOMPARE(c.EA, 2000.0);
            QCOMPARE(c.breakingLoad, 100.0);
        }
        for (quint64 h = 6; h <= 8; ++h)
            QCOMPARE(map.cables[size_t(map.cableOf(model::HookId(h)))].hook, model::HookId(h));

        const StaticAnalysis a = analyse(scene);
        const DocumentVerdict v = reportStatic(doc, map, scene, a);
        QVERIFY2(v.stable, qPrintable(v.reasons.join("; ")));
        const double g = 9.81;
        const double m1 = doc.solid(model::HoopId(1)).massProperties(1.2e-3).mass / 1000.0;
        const double m2 = doc.solid(model::HoopId(2)).massProperties(1.2e-3).mass / 1000.0;
        QCOMPARE(v.stringings.size(), size_t(1));
        const StringingReport& s = v.stringings[0];
        QCOMPARE(s.id, sid);
        QCOMPARE(s.name, QString("Drop"));
        QCOMPARE(s.stringCount, n);
        QCOMPARE(int(s.tensionsN.size()), n);
        for (int k = 0; k < n; ++k) {
            const int j = map.cableOf(sid, k);
            QCOMPARE(s.tensionsN[size_t(k)], a.cables[size_t(j)].elasticTension);
            QVERIFY2(near(s.tensionsN[size_t(k)], m2 * g / n, 1e-3),
                     qPrintable(QString("%1 vs %2").arg(s.tensionsN[size_t(k)]).arg(m2 * g / n)));
        }
        QCOMPARE(s.slackCount, 0);
        QVERIFY(near(s.peakTensionN, m2 * g / n, 1e-3));
        QVERIFY(s.peakStringIndex >= 0 && s.peakStringIndex < n);
        QVERIFY(near(s.utilisation, s.peakTensionN / 100.0, 1e-12));
        QCOMPARE(v.hooks.size(), size_t(3));
        for (const HookReport& h : v.hooks)
            QVERIFY(near(h.tensionN, (m1 + m2) * g / 3, 1e-3));
        QCOMPARE(v.hoops[1].id, model::HoopId(2));
        QVERIFY(v.hoops[1].staticDisplacementMm >
                v.hoops[0].staticDisplacementMm); // the sag adds up
    }

    void stringsThatCannotBeModelledAreLeftOut() {
        model::DocumentData d = docscenes::twoRings(12);
        d.sectors.push_back(
            testbuild::data::sector(9, "Other half", model::HoopId(1), 6, 0.0, 0.5));
        d.stringings.push_back(
            testbuild::data::stringing(10, "Internal", model::SectorId(3), model::SectorId(9)));
        d.nextId = 11;
        model::Document doc;
        doc.reset(d);
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        QCOMPARE(scene.cables.size(), size_t(12 + 3));
        QVERIFY(map.warnings.join(" ").contains("Internal"));
        QVERIFY(validate(scene).empty());
        const DocumentVerdict v = reportStatic(doc, map, scene, analyse(scene));
        QCOMPARE(v.stringings.size(), size_t(2));
        QCOMPARE(v.stringings[1].stringCount, 0);
        QVERIFY(v.warnings.join(" ").contains("Internal"));
    }

    void hookRestLength() {
        model::Document doc;
        doc.reset(docscenes::oneHook(300.0));
        model::Hook h = doc.hooks()[0];
        h.lengthMm = 290.0; // 10 mm shorter than drawn: it lifts the hoop
        doc.replaceHook(h);
        Scene scene = sceneFromDocument(doc);
        QVERIFY(near(scene.cables[0].restLength, 0.29, 1e-12));
        const StaticAnalysis a = analyse(scene);
        QVERIFY(a.bodies[0].displacement.z() > 0.009); // pulled up by about 10 mm (less the sag)
        AdapterOptions o;
        o.hookRestLengthFromDocument = false;
        scene = sceneFromDocument(doc, o);
        QVERIFY(scene.cables[0].restLength <= 0.0);
    }

    void groundAndGravityFromTheScene() {
        model::DocumentData d = docscenes::oneHook();
        d.scene.gravityMmPerS2 = Vec3Of(0, 0, -1000);
        d.scene.groundHeightMm = 450.0; // cuts through the ring: left out
        model::Document doc;
        doc.reset(d);
        AdapterMap map;
        Scene scene = sceneFromDocument(doc, {}, &map);
        QVERIFY(scene.gravity.isApprox(Eigen::Vector3d(0, 0, -1.0)));
        QVERIFY(!scene.hasGround);
        QVERIFY(map.warnings.join(" ").contains("ground"));
        d.scene.groundHeightMm = 100.0;
        doc.reset(d);
        scene = sceneFromDocument(doc, {}, &map);
        QVERIFY(scene.hasGround);
        QVERIFY(near(scene.groundHeight, 0.1, 1e-12));
    }

    void posesInMillimetres() {
        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.rotate(Eigen::AngleAxisd(0.1, Eigen::Vector3d::UnitZ()));
        delta.pretranslate(Eigen::Vector3d(0.001, 0.002, -0.003));
        Eigen::Isometry3d design = Eigen::Isometry3d::Identity();
        design.translation() = Eigen::Vector3d(100, 0, 500);
        const Eigen::Vector3d local(10, 20, 30);
        const Eigen::Vector3d worldMm = currentHoopTransform(design, delta) * local;
        const Eigen::Vector3d expected = (delta * ((design * local) / 1000.0)) * 1000.0;
        QVERIFY((worldMm - expected).norm() < 1e-9);
        QVERIFY((deltaToMillimetres(delta).translation() - Eigen::Vector3d(1, 2, -3)).norm() <
                1e-12);
    }

private:
    static model::Vec3 Vec3Of(double x, double y, double z) { return model::Vec3(x, y, z); }
};

QTEST_GUILESS_MAIN(TestDocumentPhysics)
#include "tst_document_physics.moc"
