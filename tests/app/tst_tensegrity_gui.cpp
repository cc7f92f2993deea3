// The tensegrity workflow in a real window: File → New from Template → Tensegrity Prism… (the
// dialog driven by keys and clicks), Physics → Find Form (animated, one undo step, undone in one),
// the refusal when no form is near, and the Physics panel's teaching view.
#include "actions/PhysicsActions.h"
#include "actions/TemplateActions.h"
#include "app/MainWindow.h"
#include "docks/PhysicsDock.h"
#include "docks/PropertiesDock.h"
#include "docks/SelfStressPlot.h"
#include "model/Document.h"
#include "model/SculptFile.h"
#include "physics/DocumentPhysics.h"
#include "physics/TensegrityTemplate.h"
#include "src/Docks.h"
#include "src/DocumentFiles.h"
#include "src/TensegrityDialog.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include "PrismTwist.h"

#include <cmath>

namespace {

double twistOf(const model::Document& d) {
    return testsupport::prismTwistDeg(d);
}

} // namespace

class TestTensegrityGui : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void newFromTemplateMakesAPrismThatStands() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto* menu = window.menuBar()->findChild<QMenu*>(QStringLiteral("NewFromTemplateMenu"));
        QVERIFY(menu);
        QVERIFY(menu->actions().contains(window.templateActions().tensegrityPrismAction()));
        // Drive the dialog as a user: 4 struts typed in, then Create.
        QTimer::singleShot(0, this, [] {
            auto* dialog = qobject_cast<app::TensegrityDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto* struts = dialog->findChild<QSpinBox*>();
            struts->setFocus();
            struts->selectAll();
            QTest::keyClicks(struts, "4");
            QPushButton* create =
                dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok);
            QTest::mouseClick(create, Qt::LeftButton);
        });
        window.templateActions().tensegrityPrismAction()->trigger();
        model::Document& d = window.document();
        QCOMPARE(int(d.hoops().size()), 4);
        QCOMPARE(int(d.stringings().size()), 12);
        QVERIFY(std::abs(twistOf(d) - 135.0) <
                15.0); // real 12 mm struts: near the thin-strut twist
        QVERIFY(window.files().currentPath().isEmpty());
        app::PhysicsDock* dock = window.docks().physics();
        QTRY_VERIFY_WITH_TIMEOUT(dock->hasVerdict() && dock->verdict().hoops.size() == 4, 10000);
        QVERIFY2(dock->verdict().stable, qPrintable(dock->verdictText()));
        QVERIFY2(dock->verdictText().startsWith(QStringLiteral("Stable: it stands as drawn")),
                 qPrintable(dock->verdictText()));
    }

    void findFormIsOneUndoStep() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        physics::PrismOptions o;
        o.strutDiameterMm = 0.01; // thin struts: the form is at exactly 150°
        o.twistDeg = 165.0;
        o.formFind = false;
        const physics::PrismResult off = physics::makeTensegrityPrism(o);
        QVERIFY(off.ok);
        QVERIFY(window.files().newFromData(off.data));
        model::Document& d = window.document();
        QVERIFY(std::abs(twistOf(d) - 165.0) < 0.5);
        auto* physicsMenu = window.menuBar()->findChild<QMenu*>(QStringLiteral("PhysicsMenu"));
        QVERIFY(physicsMenu &&
                physicsMenu->actions().contains(window.physicsActions().findFormAction()));
        // The keyboard shortcut starts it; the parts glide, then the edit lands.
        const int before = d.undoStack().count();
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(window.viewport(), Qt::Key_F, Qt::ControlModifier | Qt::AltModifier);
        QTRY_VERIFY2_WITH_TIMEOUT(d.undoStack().count() == before + 1,
                                  qPrintable(window.physicsActions().lastMessage()), 5000);
        QCOMPARE(d.undoStack().text(d.undoStack().count() - 1), QStringLiteral("Find form"));
        QVERIFY2(std::abs(twistOf(d) - 150.0) < 0.1, qPrintable(QString::number(twistOf(d))));
        QVERIFY(window.physicsActions().lastMessage().startsWith("Found a prestressed form"));
        d.undoStack().undo();
        QVERIFY(std::abs(twistOf(d) - 165.0) < 0.5);
        d.undoStack().redo();
        QVERIFY(std::abs(twistOf(d) - 150.0) < 0.1);
        d.undoStack().setClean();
    }

    void findFormRefusesWithoutChanging() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                    "/resources/examples/stable_hanging_pair.sculpt",
                                &error));
        const QByteArray before = model::SculptFile::write(window.document().data());
        QTimer::singleShot(0, this, [] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            QVERIFY(box);
            QVERIFY2(box->text().contains("Nothing was changed"), qPrintable(box->text()));
            box->accept();
        });
        QVERIFY(!window.physicsActions().findForm(0));
        QCOMPARE(model::SculptFile::write(window.document().data()), before);
        QCOMPARE(window.document().undoStack().count(), 0);
    }

    void teachingViewShowsTheSelfStressAtTheTwist() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        app::SelfStressPlot* plot = window.docks().physics()->selfStressPlot();
        QVERIFY(plot);
        for (const int struts : {3, 4, 6}) {
            plot->setParameter(0);
            plot->setStruts(struts);
            QTest::mouseClick(plot->findChild<QPushButton*>(QStringLiteral("SelfStressPlotButton")),
                              Qt::LeftButton);
            QVERIFY(plot->curve().size() > 50);
            QVERIFY2(std::abs(plot->minimumAt() - (90.0 + 180.0 / struts)) < 1.0,
                     qPrintable(QString::number(plot->minimumAt())));
        }
        // STRINGSCULPT_SCREENSHOT_DIR: keep a picture of the plot to look at.
        if (const QString dir = qEnvironmentVariable("STRINGSCULPT_SCREENSHOT_DIR");
            !dir.isEmpty()) {
            plot->resize(420, 300);
            plot->grab().save(dir + "/teaching_view.png");
        }
        // A part of the form-found demo: its strings balance where it is (offset 0).
        QString error;
        QVERIFY(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                    "/resources/examples/tensegrity_demo.sculpt",
                                &error));
        window.selection().select(views::SelectionItem::hoop(window.document().hoops().front().id));
        plot->setParameter(1);
        QTest::mouseClick(plot->findChild<QPushButton*>(QStringLiteral("SelfStressPlotButton")),
                          Qt::LeftButton);
        QVERIFY(plot->curve().size() > 50);
        QVERIFY2(std::abs(plot->minimumAt()) < 1.0, qPrintable(QString::number(plot->minimumAt())));
    }

    void pretensionIsAPropertiesField() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                    "/resources/examples/hyperboloid.sculpt",
                                &error));
        model::Document& d = window.document();
        const model::StringingId id = d.stringings().front().id;
        window.selection().select(views::SelectionItem::stringing(id));
        auto* field = qobject_cast<QDoubleSpinBox*>(
            window.docks().properties()->field(QStringLiteral("Pretension")));
        QVERIFY(field);
        QCOMPARE(field->suffix(), QStringLiteral(" N"));
        field->setFocus();
        field->selectAll();
        QTest::keyClicks(field, "12.5");
        QTest::keyClick(field, Qt::Key_Return);
        QCOMPARE(d.stringing(id)->material.pretensionN, 12.5);
        QCOMPARE(d.undoStack().count(), 1);
        // It is the rest length the physics uses: the strings are cut shorter by the stretch.
        physics::AdapterMap map;
        const physics::Scene scene = physics::sceneFromDocument(d, {}, &map);
        const int cable = map.cableOf(id, 0);
        QVERIFY(cable >= 0);
        const double ea = d.stringing(id)->material.stiffnessEaN;
        const double design = d.strings(id).front().length * physics::kMetresPerMm;
        QVERIFY(std::abs(scene.cables[size_t(cable)].restLength - design / (1.0 + 12.5 / ea)) <
                1e-12);
        d.undoStack().undo();
        QCOMPARE(d.stringing(id)->material.pretensionN, 0.0);
        d.undoStack().setClean();
        // Scene settings: fabrication tolerance and ground friction.
        window.selection().clear();
        QVERIFY(window.docks().properties()->field(QStringLiteral("Fabrication tolerance")));
        QVERIFY(window.docks().properties()->field(QStringLiteral("Ground friction")));
    }

private:
    QTemporaryDir settings_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestTensegrityGui test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_tensegrity_gui.moc"
