// The Physics panel as a designer reads it, in a real window: the one-line headline, the top
// problems with their causes and fixes, the parts table sorted by distance from holding (a click
// selects and frames the part; erase and undo update it), text that wraps instead of scrolling
// sideways, "nothing to check" for an empty scene, no figures from an elastic solve that did not
// converge, and Physics → Make It Hang previewed and applied as one undo step.
#include "actions/PhysicsActions.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/PhysicsDock.h"
#include "model/Document.h"
#include "model/commands/RemoveHoopCommand.h"
#include "physics/TensegrityTemplate.h"
#include "src/Docks.h"
#include "src/DocumentFiles.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeWidget>
#include <QUndoStack>
#include <QtTest>

namespace {

QString example(const char* name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + QLatin1String(name);
}

} // namespace

class TestVerdictPanel : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void headlineProblemsAndPartsTable() {
        app::MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(example("cannot_hang_as_drawn.sculpt"), &error));
        app::PhysicsDock* dock = window.docks().physics();
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent() &&
                                     dock->partsTable()->topLevelItemCount() == 2,
                                 10000);
        // One line of plain words, then the problems with a fix each.
        QVERIFY2(
            dock->verdictText().startsWith(QStringLiteral("Unstable: Side ring must swing or tip")),
            qPrintable(dock->verdictText()));
        QVERIFY(!dock->verdictText().contains(QLatin1Char('\n')));
        QVERIFY2(
            dock->problemsText().startsWith(QStringLiteral("1. Side ring cannot hang as drawn")),
            qPrintable(dock->problemsText()));
        QVERIFY(dock->problemsText().contains(QStringLiteral("Fix:")));
        // The part farthest from holding comes first; a click selects it.
        QTreeWidget* table = dock->partsTable();
        QCOMPARE(table->topLevelItem(0)->text(0), QStringLiteral("Side ring"));
        QVERIFY(table->topLevelItem(0)->text(1).contains(QStringLiteral("cannot hang")));
        const QRect row = table->visualItemRect(table->topLevelItem(0));
        QTest::mouseClick(table->viewport(), Qt::LeftButton, {}, row.center());
        const model::HoopId side = window.document().hoops()[1].id;
        QCOMPARE(window.selection().currentHoop(), side);
        // Details hold the full figures.
        QVERIFY(dock->detailsText().contains(QStringLiteral("Can hang as drawn: no")));

        // Erase the part: its row leaves at once; undo brings it back with the next check.
        window.document().undoStack().push(new model::RemoveHoopCommand(window.document(), side));
        for (int i = 0; i < table->topLevelItemCount(); ++i)
            QVERIFY(table->topLevelItem(i)->text(0) != QStringLiteral("Side ring"));
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent(), 10000);
        QCOMPARE(table->topLevelItemCount(), 1);
        window.document().undoStack().undo();
        QTRY_VERIFY_WITH_TIMEOUT(
            window.session().verdictCurrent() && table->topLevelItemCount() == 2, 10000);
        window.document().undoStack().setClean();
    }

    void textWrapsInsteadOfScrollingSideways() {
        app::MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(example("cannot_hang_as_drawn.sculpt"), &error));
        app::PhysicsDock* dock = window.docks().physics();
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent() && dock->hasVerdict(), 10000);
        QTest::qWait(50);
        QScrollArea* scroll = dock->scrollArea();
        QCOMPARE(scroll->horizontalScrollBarPolicy(), Qt::ScrollBarAlwaysOff);
        const int width = scroll->viewport()->width();
        QVERIFY(scroll->widget()->width() <= width);
        if (const QString dir = qEnvironmentVariable("STRINGSCULPT_SCREENSHOT_DIR"); !dir.isEmpty())
            window.grab().save(dir + "/verdict_panel.png");
        for (const char* name : {"PhysicsVerdict", "PhysicsProblems"}) {
            auto* label = dock->findChild<QLabel*>(QLatin1String(name));
            QVERIFY(label);
            QVERIFY2(label->geometry().right() <= width, name);
            // Long text takes several lines rather than one wide one.
            QVERIFY(label->height() > 2 * label->fontMetrics().height());
        }
    }

    void afterASimulationTextWrapsAndAxesAreReadable() {
        app::MainWindow window;
        window.resize(1280, 800);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(example("cannot_hang_as_drawn.sculpt"), &error));
        app::PhysicsDock* dock = window.docks().physics();
        dock->raise();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent(), 10000);
        dock->startSimulation();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictSimulated(), 60000);
        QTest::qWait(100);
        QVERIFY2(dock->verdictText().startsWith(QStringLiteral("Unstable")),
                 qPrintable(dock->verdictText()));
        QVERIFY(dock->verdictText().endsWith(QStringLiteral("(simulated)")));
        QScrollArea* scroll = dock->scrollArea();
        QVERIFY(!scroll->horizontalScrollBar()->isVisible());
        QVERIFY(scroll->widget()->width() <= scroll->viewport()->width());
        auto* label = dock->findChild<QLabel*>(QStringLiteral("PhysicsVerdict"));
        QVERIFY(label->geometry().right() <= scroll->viewport()->width());
        // The charts are at least as wide as the panel gives them, so their axis labels fit.
        for (QWidget* chart : scroll->widget()->findChildren<QWidget*>())
            if (chart->inherits("QChartView"))
                QVERIFY(chart->width() >= 100);
        if (const QString dir = qEnvironmentVariable("STRINGSCULPT_SCREENSHOT_DIR");
            !dir.isEmpty()) {
            scroll->verticalScrollBar()->setValue(scroll->verticalScrollBar()->maximum());
            QTest::qWait(50);
            window.grab().save(dir + "/verdict_after_simulation.png");
        }
        window.document().undoStack().setClean();
    }

    void emptySceneHasNothingToCheck() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        app::PhysicsDock* dock = window.docks().physics();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent(), 10000);
        QVERIFY2(dock->verdictText().startsWith(QStringLiteral("Nothing to check")),
                 qPrintable(dock->verdictText()));
        QVERIFY(!dock->verdictText().contains(QStringLiteral("Stable")));
        QCOMPARE(dock->partsTable()->topLevelItemCount(), 0);
    }

    void noFiguresFromASolveThatDidNotConverge() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // A prism 15° off its twist, not form-found: uniform pretension, no balance near.
        physics::PrismOptions o;
        o.twistDeg = 135.0;
        o.formFind = false;
        const physics::PrismResult prism = physics::makeTensegrityPrism(o);
        QVERIFY(window.files().newFromData(prism.data));
        app::PhysicsDock* dock = window.docks().physics();
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent() &&
                                     dock->partsTable()->topLevelItemCount() == 3,
                                 10000);
        QVERIFY(window.session().verdict().statics.elastic.solved);
        QVERIFY(!window.session().verdict().statics.elastic.converged);
        QVERIFY2(dock->detailsText().contains(QStringLiteral("did not converge")),
                 qPrintable(dock->detailsText()));
        QVERIFY(!dock->detailsText().contains(QStringLiteral("Largest sag")));
        QCOMPARE(dock->partsTable()->topLevelItem(0)->text(2), QStringLiteral("–"));
    }

    void makeItHangIsPreviewedAndOneUndoStep() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY(window.openFile(example("cannot_hang_as_drawn.sculpt"), &error));
        model::Document& d = window.document();
        const size_t hooksBefore = d.hooks().size();
        // Cancel in the preview: nothing changes.
        QTimer::singleShot(0, this, [] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            QVERIFY(box);
            QCOMPARE(box->objectName(), QStringLiteral("MakeItHangPreview"));
            QVERIFY2(box->informativeText().contains(QStringLiteral("Afterwards: Stable")),
                     qPrintable(box->informativeText()));
            box->button(QMessageBox::Cancel)->click();
        });
        QVERIFY(!window.physicsActions().makeItHang());
        QCOMPARE(d.hooks().size(), hooksBefore);
        QCOMPARE(d.undoStack().count(), 0);
        // Apply: one undo step, and the check then says it hangs.
        QTimer::singleShot(0, this, [] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            QVERIFY(box);
            for (QAbstractButton* b : box->buttons())
                if (b->text() == QStringLiteral("Apply"))
                    b->click();
        });
        QVERIFY(window.physicsActions().makeItHang());
        QCOMPARE(d.undoStack().count(), 1);
        QCOMPARE(d.undoStack().text(0), QStringLiteral("Make it hang"));
        QVERIFY(d.hooks().size() > hooksBefore);
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent(), 10000);
        QVERIFY2(window.session().verdict().stable,
                 qPrintable(window.docks().physics()->verdictText()));
        d.undoStack().undo();
        QCOMPARE(d.hooks().size(), hooksBefore);
        d.undoStack().setClean();
    }

private:
    QTemporaryDir settings_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestVerdictPanel test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_verdict_panel.moc"
