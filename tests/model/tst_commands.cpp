// tst_commands: every command's do / undo / redo with the whole document (its serialised bytes)
// compared each time; merging of drag steps; macros; refusal of invalid edits; and the property
// test — 1,000 random commands, undo all gives back the initial document byte for byte, redo all
// the final one.
#include "TestDocuments.h"

#include <model/DocumentItemModel.h>
#include <model/UndoMacro.h>
#include <model/commands/RemoveHoopCommand.h>
#include <model/commands/SceneCommands.h>

#include <QAbstractItemModelTester>
#include <QRandomGenerator>
#include <QTest>

using namespace model;
using testbuild::push;
using testdocs::bytes;

class TestCommands : public QObject {
    Q_OBJECT
private:
    Document d;
    testbuild::Sample s;

    /// Pushes the command and checks: it changed the document, undo restores it, redo redoes it.
    void checkDoUndoRedo(QUndoCommand* command) {
        const QByteArray before = bytes(d);
        const int count = d.undoStack().count();
        d.undoStack().push(command);
        const QByteArray after = bytes(d);
        QCOMPARE(d.undoStack().count(), count + 1);
        QVERIFY(after != before);
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
        d.undoStack().redo();
        QCOMPARE(bytes(d), after);
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
        d.undoStack().redo();
        QCOMPARE(bytes(d), after);
    }

private slots:
    void init() {
        d.reset({});
        s = testbuild::stackedRings(d);
    }

    void addHoop() { checkDoUndoRedo(new AddHoopCommand(d, testbuild::smallRing(150, {1, 2, 3}))); }
    void removeHoop() { checkDoUndoRedo(new RemoveHoopCommand(d, s.hoops[1])); }
    void moveHoop() {
        Pose pose;
        pose.position = {10, 20, 30};
        pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3, Vec3::UnitZ()));
        checkDoUndoRedo(new MoveHoopCommand(d, s.hoops[2], pose, 0));
    }
    void transformSculpture() {
        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.rotate(Eigen::AngleAxisd(0.5, Vec3::UnitZ()));
        delta.pretranslate(Vec3(5, 0, 0));
        checkDoUndoRedo(new TransformSculptureCommand(d, delta, 0));
        QCOMPARE(d.hook(s.hooks[0])->position.x(), 5 + std::cos(0.5) * -150.0);
    }
    void editHoopShape() {
        HoopShape shape = d.hoop(s.hoops[0])->shape;
        shape.curve.kind = sweep::CurveSpec::Kind::RegularPolygon;
        shape.curve.sides = 5;
        checkDoUndoRedo(new EditHoopShapeCommand(d, s.hoops[0], shape));
    }
    void editHoopProfile() {
        sweep::ProfileSpec profile;
        profile.kind = sweep::ProfileSpec::Kind::Rectangle;
        profile.width = 10;
        profile.height = 4;
        checkDoUndoRedo(new EditHoopProfileCommand(d, s.hoops[0], profile));
        QCOMPARE(d.hoop(s.hoops[0])->shape.curve.width, 300.0);
    }
    void recolourHoop() {
        checkDoUndoRedo(new RecolourHoopCommand(d, s.hoops[0], QColor("#abcdef")));
    }
    void editHoopMaterial() { checkDoUndoRedo(new EditHoopMaterialCommand(d, s.hoops[0], 2.7)); }
    void addSector() {
        Sector sector;
        sector.hoop = s.hoops[2];
        sector.anchorCount = 5;
        checkDoUndoRedo(new AddSectorCommand(d, sector));
    }
    void editSector() {
        Sector sector = *d.sector(s.sectors[1]);
        sector.anchorCount = 30;
        sector.sideDeg = 90;
        sector.direction = SectorDirection::Reverse;
        checkDoUndoRedo(new EditSectorCommand(d, sector));
    }
    void removeSector() {
        checkDoUndoRedo(new RemoveSectorCommand(d, s.sectors[1]));
        QVERIFY(!d.stringing(s.stringings[0])); // its stringing went with it
    }
    void addStringing() {
        Stringing stringing;
        stringing.from = s.sectors[0];
        stringing.to = s.sectors[3];
        stringing.pattern.name = "h";
        checkDoUndoRedo(new AddStringingCommand(d, stringing));
    }
    void removeStringing() { checkDoUndoRedo(new RemoveStringingCommand(d, s.stringings[0])); }
    void editStringing() {
        Stringing stringing = *d.stringing(s.stringings[0]);
        stringing.to = s.sectors[3];
        checkDoUndoRedo(new EditStringingCommand(d, stringing));
    }
    void setStringingPattern() {
        checkDoUndoRedo(new SetStringingPatternCommand(
            d, s.stringings[0], PatternSpec{"step", {{"s", 5}}, PatternKind::BuiltIn, {}, {}}));
        QCOMPARE(d.stringing(s.stringings[0])->pattern.parameters.value("s"), 5);
    }
    void recolourStringing() {
        checkDoUndoRedo(new RecolourStringingCommand(d, s.stringings[1], QColor("#102030")));
    }
    void editStringMaterial() {
        checkDoUndoRedo(new EditStringMaterialCommand(d, s.stringings[1], {1.0, 5000, 300}));
    }
    void addHook() {
        Hook hook;
        hook.hoop = s.hoops[2];
        hook.position = {0, 0, 1000};
        checkDoUndoRedo(new AddHookCommand(d, hook));
    }
    void editHook() {
        Hook hook = *d.hook(s.hooks[0]);
        hook.lengthMm = 123;
        checkDoUndoRedo(new EditHookCommand(d, hook));
    }
    void removeHook() { checkDoUndoRedo(new RemoveHookCommand(d, s.hooks[0])); }
    void editScene() {
        Scene scene;
        scene.groundHeightMm = -50;
        scene.gravityMmPerS2 = {0, 0, -1000};
        checkDoUndoRedo(new EditSceneCommand(d, scene));
    }
    void rename() {
        checkDoUndoRedo(new RenameCommand(d, s.hoops[0], "Top"));
        checkDoUndoRedo(new RenameCommand(d, s.sectors[0], "Rim"));
        checkDoUndoRedo(new RenameCommand(d, s.stringings[0], "Waist"));
        checkDoUndoRedo(new RenameCommand(d, s.hooks[0], "Left hook"));
    }

    void dragStepsMerge() {
        const QByteArray before = bytes(d);
        const int count = d.undoStack().count();
        Pose pose = d.hoop(s.hoops[1])->pose;
        for (int step = 0; step < 10; ++step) {
            pose.position.x() += 1.5;
            push<MoveHoopCommand>(d, s.hoops[1], pose, 7);
        }
        QCOMPARE(d.undoStack().count(), count + 1);
        QCOMPARE(d.hoop(s.hoops[1])->pose.position.x(), 15.0);
        push<MoveHoopCommand>(d, s.hoops[1], pose, 8); // next gesture: a new step
        push<MoveHoopCommand>(d, s.hoops[2], pose, 8); // other hoop: a new step
        QCOMPARE(d.undoStack().count(), count + 3);
        d.undoStack().undo();
        d.undoStack().undo();
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);

        Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
        delta.translate(Vec3(0, 1, 0));
        for (int step = 0; step < 5; ++step)
            push<TransformSculptureCommand>(d, delta, 3);
        QCOMPARE(d.undoStack().count(), count + 1);
        QCOMPARE(d.hook(s.hooks[1])->position.y(), 5.0);
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
    }

    void macroIsOneStep() {
        const QByteArray before = bytes(d);
        const int count = d.undoStack().count();
        {
            UndoMacro macro(d.undoStack(), "Add ring with holes");
            const HoopId hoop =
                push<AddHoopCommand>(d, testbuild::smallRing(120, {0, 0, 0}))->hoopId();
            const SectorId sector = testbuild::addSector(d, hoop, 6);
            testbuild::addStringing(d, s.sectors[0], sector);
        }
        QCOMPARE(d.undoStack().count(), count + 1);
        const QByteArray after = bytes(d);
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
        d.undoStack().redo();
        QCOMPARE(bytes(d), after);
    }

    void invalidEditsAreRefused() {
        const QByteArray before = bytes(d);
        const int count = d.undoStack().count();
        Sector sector;
        sector.hoop = HoopId(9999);
        auto* add = new AddSectorCommand(d, sector);
        QVERIFY(add->isObsolete());
        QVERIFY(add->problems().join(' ').contains("no hoop with id 9999"));
        d.undoStack().push(add); // dropped without effect
        sector = *d.sector(s.sectors[0]);
        sector.anchorCount = -4;
        d.undoStack().push(new EditSectorCommand(d, sector));
        d.undoStack().push(new MoveHoopCommand(d, HoopId(424242), {}, 0));
        d.undoStack().push(new RemoveHoopCommand(d, HoopId(424242)));
        d.undoStack().push(new EditHoopMaterialCommand(d, s.hoops[0], -1));
        d.undoStack().push(new SetStringingPatternCommand(
            d, s.stringings[0], PatternSpec{"nope", {}, PatternKind::BuiltIn, {}, {}}));
        Stringing loop = *d.stringing(s.stringings[0]);
        loop.to = loop.from;
        d.undoStack().push(new EditStringingCommand(d, loop));
        QCOMPARE(d.undoStack().count(), count);
        QCOMPARE(bytes(d), before);
    }

    void eraserRejoinsInOrderOfAddition() {
        // Sample: A (s0), B (s1, s2), C (s3); stringings s0-s1 and s2-s3.
        const QByteArray before = bytes(d);
        const StringingId inner =
            testbuild::addStringing(d, s.sectors[1], s.sectors[2]); // both on B
        auto* remove = new RemoveHoopCommand(d, s.hoops[1]);
        d.undoStack().push(remove);
        // s0 lost s1: the next remaining hoop after B is C, its first sector s3 -> s0-s3.
        QCOMPARE(d.stringings().size(), size_t(1));
        const Stringing& survivor = d.stringings()[0];
        QCOMPARE(survivor.id, s.stringings[0]);
        QCOMPARE(survivor.from, s.sectors[0]);
        QCOMPARE(survivor.to, s.sectors[3]);
        QCOMPARE(survivor.pattern.name, QString("shifted")); // pattern, colour, material kept
        // s3 lost s2: next after B skipping C (its own hoop) is A -> s3-s0, already strung:
        // removed.
        QCOMPARE(remove->rejoined().size(), size_t(1));
        QCOMPARE(remove->removedStringings(), (std::vector<StringingId>{s.stringings[1], inner}));
        QVERIFY(!d.sector(s.sectors[1]) && !d.sector(s.sectors[2]));
        QCOMPARE(d.hooks().size(), size_t(2)); // hooks of A stay
        d.undoStack().undo();
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
    }

    void eraserRemovesHooksAndWrapsAround() {
        // Delete A (first hoop): s0-s1 keeps s1 on B; next after A skipping B is C -> s1-s3.
        const QByteArray before = bytes(d);
        d.undoStack().push(new RemoveHoopCommand(d, s.hoops[0]));
        QVERIFY(d.hooks().empty());
        QCOMPARE(d.stringings().size(), size_t(2));
        QCOMPARE(d.stringing(s.stringings[0])->from, s.sectors[3]);
        QCOMPARE(d.stringing(s.stringings[0])->to, s.sectors[1]);
        // Delete C (last hoop): s1-s3 keeps s1 on B; after C wrapping, skipping B: nothing ->
        // removed.
        d.undoStack().push(new RemoveHoopCommand(d, s.hoops[2]));
        QCOMPARE(d.stringings().size(), size_t(0));
        d.undoStack().undo();
        d.undoStack().undo();
        QCOMPARE(bytes(d), before);
    }

    void thousandRandomCommandsUndoAndRedoExactly() {
        QRandomGenerator random(20240611);
        const QByteArray initial = bytes(d);
        DocumentItemModel outline(&d); // follows every step row by row; the tester checks it
        QAbstractItemModelTester tester(&outline,
                                        QAbstractItemModelTester::FailureReportingMode::QtTest);
        auto pick = [&](const auto& list) { return list[random.bounded(int(list.size()))].id; };
        for (int step = 0; step < 1000; ++step) {
            const int kind = random.bounded(20);
            const bool haveHoops = !d.hoops().empty(), haveSectors = d.sectors().size() >= 2;
            QUndoCommand* command = nullptr;
            if (kind == 0 || !haveHoops) {
                command =
                    new AddHoopCommand(d, testbuild::smallRing(100 + random.bounded(400),
                                                               {random.bounded(500.0), 0, 300}));
            } else if (kind == 1 && d.hoops().size() > 2) {
                command = new RemoveHoopCommand(d, pick(d.hoops()));
            } else if (kind == 2 || kind == 3) {
                Pose pose = d.hoop(pick(d.hoops()))->pose;
                pose.position += Vec3(random.bounded(10.0), random.bounded(10.0), 0.1);
                pose.rotation =
                    pose.rotation * Eigen::Quaterniond(Eigen::AngleAxisd(0.1, Vec3::UnitX()));
                command = new MoveHoopCommand(d, pick(d.hoops()), pose, random.bounded(3));
            } else if (kind == 4) {
                Eigen::Isometry3d delta = Eigen::Isometry3d::Identity();
                delta.rotate(Eigen::AngleAxisd(random.bounded(1.0), Vec3::UnitZ()));
                command = new TransformSculptureCommand(d, delta, random.bounded(2));
            } else if (kind == 5) {
                const Hoop* h = d.hoop(pick(d.hoops()));
                HoopShape shape = h->shape;
                shape.curve.width = 50 + random.bounded(300.0);
                command = new EditHoopShapeCommand(d, h->id, shape);
            } else if (kind == 6) {
                command = new RecolourHoopCommand(d, pick(d.hoops()),
                                                  QColor::fromRgb(random.generate() & 0xffffff));
            } else if (kind == 7) {
                command =
                    new EditHoopMaterialCommand(d, pick(d.hoops()), 0.5 + random.bounded(5.0));
            } else if (kind == 8 || kind == 9) {
                Sector sector;
                sector.hoop = pick(d.hoops());
                sector.anchorCount = 1 + random.bounded(40);
                sector.start = random.bounded(1.0);
                sector.end = random.bounded(1.0);
                command = new AddSectorCommand(d, sector);
            } else if (kind == 10 && !d.sectors().empty()) {
                Sector sector = *d.sector(pick(d.sectors()));
                sector.anchorCount = 1 + random.bounded(40);
                command = new EditSectorCommand(d, sector);
            } else if (kind == 11 && !d.sectors().empty()) {
                command = new RemoveSectorCommand(d, pick(d.sectors()));
            } else if ((kind == 12 || kind == 13) && haveSectors) {
                Stringing stringing;
                stringing.from = pick(d.sectors());
                stringing.to = pick(d.sectors());
                const QStringList names = PatternRegistry::instance().names();
                stringing.pattern.name = names[random.bounded(int(names.size()))];
                command = new AddStringingCommand(d, stringing);
            } else if (kind == 14 && !d.stringings().empty()) {
                command = new SetStringingPatternCommand(d, pick(d.stringings()),
                                                         {"shifted", {{"k", random.bounded(9)}}});
            } else if (kind == 15 && !d.stringings().empty()) {
                command = new RemoveStringingCommand(d, pick(d.stringings()));
            } else if (kind == 16) {
                Hook hook;
                hook.hoop = pick(d.hoops());
                hook.position = {random.bounded(100.0), 0, 900};
                command = new AddHookCommand(d, hook);
            } else if (kind == 17 && !d.hooks().empty()) {
                command =
                    random.bounded(2)
                        ? static_cast<QUndoCommand*>(new RemoveHookCommand(d, pick(d.hooks())))
                        : new EditHookCommand(d, [&] {
                              Hook h = *d.hook(pick(d.hooks()));
                              h.lengthMm = 10 + random.bounded(100.0);
                              return h;
                          }());
            } else if (kind == 18) {
                Scene scene = d.scene();
                scene.groundHeightMm = random.bounded(100.0);
                command = new EditSceneCommand(d, scene);
            } else {
                command = new RenameCommand(d, pick(d.hoops()), QString::number(step));
            }
            d.undoStack().push(command);
        }
        const QByteArray final = bytes(d);
        QVERIFY(final != initial);
        QVERIFY(d.undoStack().count() > 500);
        // The sample itself was built by commands: undo those too, then redo everything.
        const int sampleSteps =
            int(s.hoops.size() + s.sectors.size() + s.stringings.size() + s.hooks.size());
        const int total = d.undoStack().count();
        while (d.undoStack().index() > sampleSteps)
            d.undoStack().undo();
        QCOMPARE(bytes(d), initial);
        while (d.undoStack().index() < total)
            d.undoStack().redo();
        QCOMPARE(bytes(d), final);
        QCOMPARE(outline.rowCount(outline.index(DocumentItemModel::HoopsGroup, 0)),
                 int(d.hoops().size()));
        QCOMPARE(outline.rowCount(outline.index(DocumentItemModel::StringingsGroup, 0)),
                 int(d.stringings().size()));
    }
};

QTEST_GUILESS_MAIN(TestCommands)
#include "tst_commands.moc"
