// tst_document: the Document's derived geometry and its cache (moving a hoop does not sweep it
// again; shape edits do, once), the change signals naming the right ids, the outliner item model
// (structure, renaming through the undo stack, QAbstractItemModelTester) and the bounding box.
#include "TestDocuments.h"

#include <model/DocumentItemModel.h>
#include <model/commands/RemoveHoopCommand.h>
#include <model/commands/SceneCommands.h>

#include <QAbstractItemModelTester>
#include <QSignalSpy>
#include <QTest>

#include <numbers>

using namespace model;
using testbuild::push;

namespace {
template <class Id> QList<quint64> idsIn(const QSignalSpy& spy) {
    QList<quint64> ids;
    for (const QList<QVariant>& call : spy)
        ids << call.at(0).value<Id>().value;
    return ids;
}
} // namespace

class TestDocument : public QObject {
    Q_OBJECT
private slots:
    void anchorsLieOnTheHoop() {
        Document d;
        const auto s = testbuild::stackedRings(d);
        const std::vector<Vec3>& holes = d.anchorPoints(s.sectors[0]); // A: 300 mm at z = 600
        QCOMPARE(holes.size(), size_t(12));
        for (const Vec3& p : holes) {
            const double radius = Eigen::Vector2d(p.x(), p.y()).norm();
            QVERIFY2(std::abs(radius - 150.0) <= 3.01, qPrintable(QString::number(radius)));
            QVERIFY(std::abs(p.z() - 600.0) <= 3.01);
        }
        // Hole i is in the middle of cell i: 15 degrees, then every 30 degrees.
        const Vec3 a = d.localAnchorPoints(s.sectors[0])[0],
                   b = d.localAnchorPoints(s.sectors[0])[1];
        QVERIFY(std::abs(std::atan2(a.y(), a.x()) - std::numbers::pi / 12) < 1e-3);
        QVERIFY(std::abs(std::atan2(b.y(), b.x()) - 3 * std::numbers::pi / 12) < 1e-3);
        // Reverse direction numbers from the other end.
        Sector reversed = *d.sector(s.sectors[0]);
        reversed.direction = SectorDirection::Reverse;
        push<EditSectorCommand>(d, reversed);
        QVERIFY((d.localAnchorPoints(s.sectors[0])[0] - d.localAnchorPoints(s.sectors[0]).back())
                    .norm() > 1);
        QVERIFY((d.localAnchorPoints(s.sectors[0]).back() - a).norm() < 1e-9);
    }

    void stringsJoinTheRightHoles() {
        Document d;
        const auto s = testbuild::stackedRings(d);
        const std::vector<StringSegment>& strings = d.strings(s.stringings[0]); // shifted k = 3
        QCOMPARE(strings.size(), size_t(12));
        for (const StringSegment& string : strings) {
            QCOMPARE(string.holes.to, (string.holes.from + 3) % 12);
            QVERIFY((string.a - d.anchorPoints(s.sectors[0])[string.holes.from]).norm() < 1e-12);
            QVERIFY((string.b - d.anchorPoints(s.sectors[1])[string.holes.to]).norm() < 1e-12);
            QVERIFY(std::abs(string.length - (string.b - string.a).norm()) < 1e-12);
        }
        QCOMPARE(d.stringCount(), 12 + 8);
        QVERIFY(d.totalStringLength() > 20 * 150);
        QCOMPARE(d.hookAttachmentPoint(s.hooks[0]), Vec3(-150, 0, 600));
    }

    void movingAHoopDoesNotSweepItAgain() {
        Document d;
        const auto s = testbuild::stackedRings(d);
        d.updateDerived();
        const quint64 builds = d.solidBuildCount();
        QCOMPARE(builds, quint64(3));
        const Vec3 before = d.strings(s.stringings[0])[0].b;
        Pose pose = d.hoop(s.hoops[1])->pose;
        pose.position.z() += 50;
        push<MoveHoopCommand>(d, s.hoops[1], pose, 0);
        d.updateDerived();
        QCOMPARE(d.solidBuildCount(), builds);
        QVERIFY((d.strings(s.stringings[0])[0].b - before - Vec3(0, 0, 50)).norm() < 1e-9);
        push<TransformSculptureCommand>(d, Eigen::Isometry3d(Eigen::Translation3d(1, 2, 3)), 0);
        push<RecolourHoopCommand>(d, s.hoops[1], QColor("#000000"));
        d.updateDerived();
        QCOMPARE(d.solidBuildCount(), builds);
        // A shape edit sweeps that hoop once, and only that one.
        HoopShape shape = d.hoop(s.hoops[1])->shape;
        shape.curve.width = shape.curve.height = 260;
        push<EditHoopShapeCommand>(d, s.hoops[1], shape);
        d.updateDerived();
        d.updateDerived();
        QCOMPARE(d.solidBuildCount(), builds + 1);
        QVERIFY(d.solidError(s.hoops[1]).isEmpty());
    }

    void unsweepableShapeReportsAnError() {
        Document d;
        Hoop hoop = testbuild::smallRing(100, {0, 0, 0});
        hoop.shape.curve.kind = sweep::CurveSpec::Kind::Polyline;
        hoop.shape.curve.points = {{0, 0, 0}, {0, 0, 0}};
        const HoopId id = push<AddHoopCommand>(d, hoop)->hoopId();
        QVERIFY(d.hoop(id));
        QVERIFY(!d.solidError(id).isEmpty());
        QVERIFY(d.solid(id).length() > 0); // a stand-in solid, never a crash
    }

    void signalsNameTheIds() {
        Document d;
        const auto s = testbuild::stackedRings(d);
        QSignalSpy pose(&d, &Document::hoopPoseChanged),
            geometry(&d, &Document::hoopGeometryChanged),
            appearance(&d, &Document::hoopAppearanceChanged),
            material(&d, &Document::hoopMaterialChanged), sector(&d, &Document::sectorChanged),
            stringing(&d, &Document::stringingChanged), hook(&d, &Document::hookChanged),
            hoopAdded(&d, &Document::hoopAdded), hoopRemoved(&d, &Document::hoopRemoved),
            sectorRemoved(&d, &Document::sectorRemoved),
            stringingRemoved(&d, &Document::stringingRemoved),
            hookRemoved(&d, &Document::hookRemoved), scene(&d, &Document::sceneChanged),
            reset(&d, &Document::documentReset), sectorAdded(&d, &Document::sectorAdded),
            stringingAdded(&d, &Document::stringingAdded), hookAdded(&d, &Document::hookAdded);

        push<MoveHoopCommand>(d, s.hoops[1], Pose{}, 0);
        QCOMPARE(idsIn<HoopId>(pose), QList<quint64>{s.hoops[1].value});
        QCOMPARE(idsIn<SectorId>(sector), (QList<quint64>{s.sectors[1].value, s.sectors[2].value}));
        QCOMPARE(idsIn<StringingId>(stringing),
                 (QList<quint64>{s.stringings[0].value, s.stringings[1].value}));
        QVERIFY(geometry.isEmpty() && hook.isEmpty());
        pose.clear();
        sector.clear();
        stringing.clear();

        push<MoveHoopCommand>(d, s.hoops[0], Pose{}, 0);
        QCOMPARE(idsIn<HookId>(hook), (QList<quint64>{s.hooks[0].value, s.hooks[1].value}));
        hook.clear();
        sector.clear();
        pose.clear();

        push<EditHoopProfileCommand>(d, s.hoops[2], sweep::ProfileSpec{});
        QCOMPARE(idsIn<HoopId>(geometry), QList<quint64>{s.hoops[2].value});
        QCOMPARE(idsIn<SectorId>(sector), QList<quint64>{s.sectors[3].value});
        QVERIFY(pose.isEmpty());
        push<RecolourHoopCommand>(d, s.hoops[2], QColor("#123456"));
        QCOMPARE(idsIn<HoopId>(appearance), QList<quint64>{s.hoops[2].value});
        push<EditHoopMaterialCommand>(d, s.hoops[2], 7.8);
        QCOMPARE(idsIn<HoopId>(material), QList<quint64>{s.hoops[2].value});
        stringing.clear();
        push<SetStringingPatternCommand>(d, s.stringings[1],
                                         PatternSpec{"basic", {}, PatternKind::BuiltIn, {}, {}});
        QCOMPARE(idsIn<StringingId>(stringing), QList<quint64>{s.stringings[1].value});
        push<EditSceneCommand>(d, Scene{Vec3(0, 0, -1), 5});
        QCOMPARE(scene.count(), 1);

        const SectorId added = testbuild::addSector(d, s.hoops[2], 4);
        QCOMPARE(idsIn<SectorId>(sectorAdded), QList<quint64>{added.value});
        const StringingId strung = testbuild::addStringing(d, added, s.sectors[0]);
        QCOMPARE(idsIn<StringingId>(stringingAdded), QList<quint64>{strung.value});
        Hook h;
        h.hoop = s.hoops[2];
        const HookId hung = push<AddHookCommand>(d, h)->hookId();
        QCOMPARE(idsIn<HookId>(hookAdded), QList<quint64>{hung.value});

        push<RemoveHoopCommand>(d, s.hoops[2]);
        QCOMPARE(idsIn<HoopId>(hoopRemoved), QList<quint64>{s.hoops[2].value});
        QCOMPARE(idsIn<SectorId>(sectorRemoved), (QList<quint64>{s.sectors[3].value, added.value}));
        QCOMPARE(idsIn<HookId>(hookRemoved), QList<quint64>{hung.value});
        d.undoStack().undo();
        QCOMPARE(idsIn<HoopId>(hoopAdded), QList<quint64>{s.hoops[2].value});
        d.reset({});
        QCOMPARE(reset.count(), 1);
        Q_UNUSED(stringingRemoved);
    }

    void boundsCoverHoopsStringsAndHooks() {
        Document d;
        testbuild::stackedRings(d);
        const Eigen::AlignedBox3d box = d.bounds();
        QVERIFY(!box.isEmpty());
        QVERIFY(std::abs(box.max().z() - 900.0) < 1e-9); // the hooks
        QVERIFY(std::abs(box.min().z() - 197.0) < 0.25); // bottom ring minus half the profile
        QVERIFY(std::abs(box.max().x() - 153.0) < 0.25); // top ring plus half the profile
        QVERIFY(Document().bounds().isEmpty());
    }

    void itemModelShowsTheTreeAndRenames() {
        Document d;
        DocumentItemModel model(&d);
        QAbstractItemModelTester tester(&model,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        const auto s = testbuild::stackedRings(d);
        QCOMPARE(model.rowCount(), 3);
        const QModelIndex hoops = model.index(DocumentItemModel::HoopsGroup, 0);
        QCOMPARE(model.rowCount(hoops), 3);
        const QModelIndex b = model.index(1, 0, hoops);
        QCOMPARE(model.rowCount(b), 2); // B's two sectors
        QCOMPARE(model.data(model.index(1, 0, b), DocumentItemModel::IdRole).toULongLong(),
                 s.sectors[2].value);
        QCOMPARE(model.parent(model.index(1, 0, b)), b);
        QCOMPARE(model.rowCount(model.index(DocumentItemModel::StringingsGroup, 0)), 2);
        QCOMPARE(model.rowCount(model.index(DocumentItemModel::HooksGroup, 0)), 2);
        QCOMPARE(model.data(b).toString(), QString("Ring 200"));
        QCOMPARE(model.data(b, Qt::DecorationRole).value<QColor>(), QColor("#33cc33"));

        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        const int steps = d.undoStack().count();
        QVERIFY(model.setData(b, "Middle"));
        QCOMPARE(d.hoop(s.hoops[1])->name, QString("Middle"));
        QCOMPARE(d.undoStack().count(), steps + 1);
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.at(0).at(0).toModelIndex(), b);
        d.undoStack().undo();
        QCOMPARE(model.data(b).toString(), QString("Ring 200"));
        QCOMPARE(model.indexOf(ItemId(s.sectors[1])), model.index(0, 0, b));
        QVERIFY(model.flags(b) & Qt::ItemIsEditable);
        QVERIFY(!(model.flags(hoops) & Qt::ItemIsEditable));

        QSignalSpy resets(&model, &QAbstractItemModel::modelReset);
        QSignalSpy removed(&model, &QAbstractItemModel::rowsRemoved);
        QSignalSpy inserted(&model, &QAbstractItemModel::rowsInserted);
        push<RemoveHoopCommand>(d, s.hoops[1]);
        QCOMPARE(model.rowCount(hoops), 2);
        QCOMPARE(removed.count(), 1 + 2 + 1); // stringing s2-s3, B's two sectors, B
        d.undoStack().undo();
        QCOMPARE(model.rowCount(hoops), 3);
        QCOMPARE(inserted.count(), 4);
        QCOMPARE(resets.count(), 0); // row by row: views keep selection and expansion
        QCOMPARE(model.rowCount(model.index(1, 0, hoops)), 2);
        Sector moved = *d.sector(s.sectors[2]);
        moved.hoop = s.hoops[0];
        push<EditSectorCommand>(d, moved);
        QCOMPARE(model.rowCount(model.index(0, 0, hoops)), 2);
        QCOMPARE(model.rowCount(model.index(1, 0, hoops)), 1);
        QCOMPARE(model.parent(model.indexOf(ItemId(s.sectors[2]))), model.index(0, 0, hoops));
        while (d.undoStack().canUndo())
            d.undoStack().undo(); // the tester checks every step
        QCOMPARE(model.rowCount(hoops), 0);
        QCOMPARE(resets.count(), 0);
        d.reset({});
        QCOMPARE(resets.count(), 1);
    }
};

QTEST_GUILESS_MAIN(TestDocument)
#include "tst_document.moc"
