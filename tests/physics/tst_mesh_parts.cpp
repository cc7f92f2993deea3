// tst_mesh_parts: imported mesh parts in the physics adapter — a swept ring's own mesh, imported
// as a mesh part, hangs exactly like the swept ring (same mass, centre of mass, inertia, hook
// tension, static verdict); a mesh block hangs from a hook with tension m·g and settles in the
// simulation; a detailed mesh's collision cover is capped and the adapter says so.
#include "DocumentScenes.h"

#include <physics/DocumentPhysics.h>
#include <physics/Verdict.h>
#include <sweep/MeshSolid.h>

#include <QTest>

using namespace physics;

namespace {

bool near(double a, double b, double rel) {
    return std::abs(a - b) <= rel * std::max(std::abs(a), std::abs(b));
}

/// Box of size a x b x c centred on the origin, 12 outward triangles.
sweep::TriangleMesh boxMesh(double a, double b, double c) {
    sweep::TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        m.positions.push_back(float((i & 1) ? a / 2 : -a / 2));
        m.positions.push_back(float((i & 2) ? b / 2 : -b / 2));
        m.positions.push_back(float((i & 4) ? c / 2 : -c / 2));
    }
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

} // namespace

class TestMeshParts : public QObject {
    Q_OBJECT
private slots:
    void meshOfASweptRingHangsLikeTheRing() {
        model::Document swept;
        swept.reset(docscenes::oneHook());
        model::DocumentData data = docscenes::oneHook();
        data.hoops[0].shape.mesh =
            std::make_shared<const sweep::TriangleMesh>(swept.solid(model::HoopId(1)).mesh());
        model::Document meshed;
        meshed.reset(data);
        QVERIFY(meshed.solid(model::HoopId(1)).isMesh());

        AdapterMap mapA, mapB;
        const Scene a = sceneFromDocument(swept, {}, &mapA);
        const Scene b = sceneFromDocument(meshed, {}, &mapB);
        QVERIFY2(mapB.warnings.isEmpty(), qPrintable(mapB.warnings.join("; ")));
        QCOMPARE(b.bodies.size(), size_t(1));
        QCOMPARE(b.bodies[0].mass, a.bodies[0].mass);
        QVERIFY((b.bodies[0].com - a.bodies[0].com).norm() == 0.0);
        QVERIFY((b.bodies[0].inertiaWorld - a.bodies[0].inertiaWorld).norm() == 0.0);
        QVERIFY(!b.bodies[0].collision.empty());
        QVERIFY(b.bodies[0].collision.size() <= sweep::kMaxMeshCollisionPrimitives);
        QVERIFY(validate(b).empty());

        const DocumentVerdict va = analyseDocument(swept), vb = analyseDocument(meshed);
        QVERIFY2(vb.stable, qPrintable(vb.reasons.join("; ")));
        QVERIFY(vb.canHangAsDesigned);
        QCOMPARE(vb.hooks.size(), size_t(1));
        QVERIFY(near(vb.hooks[0].tensionN, va.hooks[0].tensionN, 1e-12));
        QVERIFY(near(vb.hoops[0].massG, va.hoops[0].massG, 1e-12));
        QVERIFY(near(vb.hoops[0].staticDisplacementMm, va.hoops[0].staticDisplacementMm, 1e-9));
    }

    void meshBlockOnAHook() {
        // A 40 x 40 x 40 mm block at 1.2 g/cm^3 (76.8 g), centre at z 500, hung from its top
        // face's centre by a 300 mm hook.
        model::DocumentData data;
        model::Hoop block;
        block.id = model::HoopId(1);
        block.name = "Block";
        block.shape.mesh = std::make_shared<const sweep::TriangleMesh>(boxMesh(40, 40, 40));
        block.pose.position = model::Vec3(0, 0, 500);
        data.hoops.push_back(block);
        data.hooks.push_back(
            testbuild::data::hook(2, "Hook", model::HoopId(1), {0, 0, 820}, {0, 0, 20}, 300));
        data.nextId = 3;
        model::Document doc;
        doc.reset(data);
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, {}, &map);
        const Body& body = scene.bodies[0];
        QVERIFY(near(body.mass, 0.0768, 1e-6));
        QVERIFY((body.com - Eigen::Vector3d(0, 0, 0.5)).norm() < 1e-9);
        const double iBox = body.mass * (0.04 * 0.04 + 0.04 * 0.04) / 12;
        QVERIFY(near(body.inertiaWorld(0, 0), iBox, 1e-6) &&
                near(body.inertiaWorld(2, 2), iBox, 1e-6));
        QVERIFY(scene.hasGround);

        const DocumentVerdict v = analyseDocument(doc);
        QVERIFY2(v.stable, qPrintable(v.reasons.join("; ")));
        QVERIFY(near(v.hooks[0].tensionN, body.mass * 9.81, 1e-6));

        VerdictOptions options;
        options.settle.maxSeconds = 3.0;
        const DocumentVerdict settled = checkDocument(doc, {}, options);
        QVERIFY2(settled.stable, qPrintable(settled.reasons.join("; ")));
        QVERIFY(settled.simulated);
    }

    void detailedMeshCoverIsCappedWithAWarning() {
        sweep::CurveSpec c;
        c.width = 200;
        sweep::ProfileSpec p;
        p.width = 6;
        p.segments = 64;
        sweep::SweepOptions o;
        o.chordTolerance = 0.01;
        model::DocumentData data = docscenes::oneHook();
        data.hoops[0].shape.mesh =
            std::make_shared<const sweep::TriangleMesh>(sweep::HoopSolid::build(c, p, o).mesh());
        model::Document doc;
        doc.reset(data);
        AdapterOptions fine;
        fine.collisionDeviationMm = 0.05;
        AdapterMap map;
        const Scene scene = sceneFromDocument(doc, fine, &map);
        QVERIFY(scene.bodies[0].collision.size() <= sweep::kMaxMeshCollisionPrimitives);
        QCOMPARE(map.warnings.size(), 1);
        QVERIFY2(map.warnings[0].startsWith("Pendant: a mesh part of") &&
                     map.warnings[0].contains("more than the 0.05 mm asked"),
                 qPrintable(map.warnings[0]));
    }
};

QTEST_GUILESS_MAIN(TestMeshParts)
#include "tst_mesh_parts.moc"
