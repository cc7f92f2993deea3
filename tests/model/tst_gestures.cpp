// Gestures and undo steps, one rule for every command that merges (model/Gesture.h): the commands
// of one gesture merge into one step that takes the newest text; two gestures never merge; a
// command without a gesture (id 0, a panel field edit) is always a step of its own — it used to be
// the default that merged X, then Y, then a rotation typed into the Properties panel.
#include "Builders.h"
#include "model/Document.h"
#include "model/Gesture.h"
#include "model/commands/HookCommands.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/SectorCommands.h"

#include <QUndoStack>
#include <QtTest>

class TestGestures : public QObject {
    Q_OBJECT
private slots:
    void editsWithoutAGestureAreStepsOfTheirOwn() {
        model::Document d;
        const model::HoopId hoop = testbuild::addRing(d, 200, {0, 0, 300});
        const int before = d.undoStack().count();
        for (int i = 1; i <= 3; ++i) {
            model::Pose pose = d.hoop(hoop)->pose;
            pose.position.x() = 10.0 * i;
            d.undoStack().push(new model::MoveHoopCommand(d, hoop, pose, 0));
        }
        QCOMPARE(d.undoStack().count(), before + 3);
        Eigen::Isometry3d lift = Eigen::Isometry3d::Identity();
        lift.translate(Eigen::Vector3d(0, 0, 5));
        d.undoStack().push(new model::TransformSculptureCommand(d, lift, 0));
        d.undoStack().push(new model::TransformSculptureCommand(d, lift, 0));
        QCOMPARE(d.undoStack().count(), before + 5);
    }

    void oneGestureIsOneStepNamedByItsLastCommand() {
        model::Document d;
        const model::HoopId hoop = testbuild::addRing(d, 200, {0, 0, 300});
        const int before = d.undoStack().count();
        const quint64 drag = model::newGesture();
        QVERIFY(drag != 0);
        QVERIFY(model::newGesture() != drag);
        for (int degrees = 10; degrees <= 40; degrees += 10) {
            model::Pose pose = d.hoop(hoop)->pose;
            pose.rotation = Eigen::Quaterniond(
                Eigen::AngleAxisd(degrees * testbuild::kDeg, Eigen::Vector3d::UnitY()));
            auto* command = new model::MoveHoopCommand(d, hoop, pose, drag);
            command->setText(QStringLiteral("Rotate '%1' %2° about local y")
                                 .arg(d.hoop(hoop)->name)
                                 .arg(degrees));
            d.undoStack().push(command);
        }
        QCOMPARE(d.undoStack().count(), before + 1);
        QVERIFY(d.undoStack().text(before).endsWith(QStringLiteral("40° about local y")));
        // A second gesture on the same hoop is a second step.
        model::Pose pose = d.hoop(hoop)->pose;
        pose.position.z() = 500;
        d.undoStack().push(new model::MoveHoopCommand(d, hoop, pose, model::newGesture()));
        QCOMPARE(d.undoStack().count(), before + 2);
        QVERIFY(d.undoStack().text(before + 1).startsWith(QStringLiteral("Move ")));
        d.undoStack().undo();
        d.undoStack().undo();
        QVERIFY(d.hoop(hoop)->pose.rotation.isApprox(Eigen::Quaterniond::Identity()));
    }

    void sectorAndHookDragsMergeTheSameWay() {
        model::Document d;
        const model::HoopId hoop = testbuild::addRing(d, 200, {0, 0, 300});
        const model::SectorId sector = testbuild::addSector(d, hoop, 8, 0.0, 0.25);
        const int before = d.undoStack().count();
        const quint64 drag = model::newGesture();
        for (double end : {0.3, 0.35, 0.4}) {
            model::Sector s = *d.sector(sector);
            s.end = end;
            d.undoStack().push(new model::EditSectorCommand(d, s, drag));
        }
        QCOMPARE(d.undoStack().count(), before + 1);
        model::Sector s = *d.sector(sector);
        s.anchorCount = 12;
        d.undoStack().push(new model::EditSectorCommand(d, s)); // a field edit: its own step
        QCOMPARE(d.undoStack().count(), before + 2);
        d.undoStack().undo();
        d.undoStack().undo();
        QCOMPARE(d.sector(sector)->end, 0.25);
    }
};

QTEST_GUILESS_MAIN(TestGestures)
#include "tst_gestures.moc"
