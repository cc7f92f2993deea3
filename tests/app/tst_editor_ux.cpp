// The editor as a newcomer meets it, in a real window with real events (issue #16): the wheel over
// an unfocused Properties field scrolls instead of editing, each field edit is one named undo step,
// the Stereo menu ticks the mode the view shows after a refusal, Delete and the arrows act on the
// selection with the Outliner focused, a file that is not a sculpture gets one plain sentence with
// the details behind a button, a small new part is framed, the start panel of the empty scene,
// Ctrl+Shift+S, F1's list, and F11 giving back the camera it found.
#include "Builders.h"
#include "actions/EditActions.h"
#include "actions/HelpActions.h"
#include "actions/ViewActions.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/OutlinerDock.h"
#include "docks/PropertiesDock.h"
#include "model/Document.h"
#include "src/Docks.h"
#include "src/DocumentFiles.h"
#include "src/PreferencesDialog.h"
#include "src/StartPanel.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"
#include "views/ViewportWidget.h"

#include <QAbstractButton>
#include <QActionGroup>
#include <QApplication>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLineEdit>
#include <QMenu>
#include <QMessageBox>
#include <QPushButton>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QTreeView>
#include <QUndoStack>
#include <QtTest>

namespace {

/// Closes the next modal dialog or message box as soon as it shows.
void closeNextModal() {
    QTimer::singleShot(50, [] {
        if (QWidget* modal = QApplication::activeModalWidget())
            modal->close();
        else
            closeNextModal();
    });
}

} // namespace

class TestEditorUx : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void init() {
        window_ = std::make_unique<app::MainWindow>();
        window_->resize(1280, 800);
        window_->show();
        QVERIFY(QTest::qWaitForWindowExposed(window_.get()));
    }
    void cleanup() {
        window_->document().undoStack().setClean(); // no "save changes?" prompt
        window_.reset();
    }

    void wheelOverAnUnfocusedFieldScrollsThePanel() {
        model::Document& d = window_->document();
        const model::HoopId hoop = testbuild::addRing(d, 200, {-17, 0, 300});
        window_->selection().select(views::SelectionItem::hoop(hoop));
        app::PropertiesDock* properties = window_->docks().properties();
        properties->show();
        properties->raise();
        auto* x = qobject_cast<QDoubleSpinBox*>(properties->field(QStringLiteral("X")));
        QVERIFY(x);
        QTRY_VERIFY(x->isVisible());
        QVERIFY(!x->hasFocus());
        const int steps = d.undoStack().count();
        const QPoint centre = x->rect().center();
        for (int i = 0; i < 3; ++i) {
            QWheelEvent wheel(centre, x->mapToGlobal(centre), QPoint(), QPoint(0, -120),
                              Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
            QApplication::sendEvent(x, &wheel);
        }
        QCOMPARE(d.hoop(hoop)->pose.position.x(), -17.0);
        QCOMPARE(d.undoStack().count(), steps);
        QCOMPARE(x->value(), -17.0);
        // Once the user clicks into the field, the wheel is the field's.
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        QTest::mouseClick(x, Qt::LeftButton, {}, QPoint(8, x->height() / 2));
        QTRY_VERIFY(x->hasFocus());
        QWheelEvent wheel(centre, x->mapToGlobal(centre), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(x, &wheel);
        QCOMPARE(d.hoop(hoop)->pose.position.x(), -16.0);
        // A focused field keeps its arrow keys: Up steps the value, it does not nudge the hoop.
        QTest::keyClick(x, Qt::Key_Up);
        QCOMPARE(d.hoop(hoop)->pose.position.x(), -15.0);
        QCOMPARE(d.hoop(hoop)->pose.position.y(), 0.0);
    }

    void eachFieldEditIsOneNamedUndoStep() {
        model::Document& d = window_->document();
        model::Hoop ring = testbuild::circle(200, {0, 0, 300});
        ring.name = QStringLiteral("Ring 2");
        const model::HoopId hoop = testbuild::addHoop(d, ring);
        window_->selection().select(views::SelectionItem::hoop(hoop));
        app::PropertiesDock* properties = window_->docks().properties();
        auto field = [properties](const char* label) {
            return qobject_cast<QDoubleSpinBox*>(properties->field(QString::fromUtf8(label)));
        };
        QVERIFY(field("X") && field("Y") && field("Rotation Z"));
        const int before = d.undoStack().count();
        field("X")->setValue(-20);
        field("Y")->setValue(35);
        field("Rotation Z")->setValue(40);
        QCOMPARE(d.undoStack().count(), before + 3);
        QCOMPARE(d.undoStack().text(before), QStringLiteral("Set X of 'Ring 2' to −20.0 mm"));
        QCOMPARE(d.undoStack().text(before + 1), QStringLiteral("Set Y of 'Ring 2' to 35.0 mm"));
        QVERIFY2(d.undoStack().text(before + 2).startsWith(QStringLiteral("Set Rotation Z of")),
                 qPrintable(d.undoStack().text(before + 2)));
        // Undo takes them back one at a time.
        d.undoStack().undo();
        QCOMPARE(d.hoop(hoop)->pose.position.y(), 35.0);
        d.undoStack().undo();
        QCOMPARE(d.hoop(hoop)->pose.position.y(), 0.0);
        QCOMPARE(d.hoop(hoop)->pose.position.x(), -20.0);
        d.undoStack().undo();
        QCOMPARE(d.hoop(hoop)->pose.position.x(), 0.0);
    }

    void stereoMenuShowsTheModeTheViewShows() {
        QActionGroup* group = window_->viewActions().stereoGroup();
        auto action = [group](views::StereoMode mode) {
            for (QAction* a : group->actions())
                if (views::StereoMode(a->data().toInt()) == mode)
                    return a;
            return static_cast<QAction*>(nullptr);
        };
        views::SceneView* view = window_->viewport();
        QVERIFY(action(views::StereoMode::Off)->isChecked());
        action(views::StereoMode::SideBySide)->trigger();
        QCOMPARE(view->stereoMode(), views::StereoMode::SideBySide);
        QVERIFY(action(views::StereoMode::SideBySide)->isChecked());
        // Quad-buffer stereo needs a stereo visual, which Xvfb does not offer: it is refused with
        // a message, the view keeps side by side, and so does the menu.
        closeNextModal();
        action(views::StereoMode::QuadBuffer)->trigger();
        QCOMPARE(action(views::StereoMode::QuadBuffer)->isChecked(),
                 view->stereoMode() == views::StereoMode::QuadBuffer);
        if (view->stereoMode() != views::StereoMode::QuadBuffer) {
            QCOMPARE(view->stereoMode(), views::StereoMode::SideBySide);
            QVERIFY(action(views::StereoMode::SideBySide)->isChecked());
            QVERIFY(!action(views::StereoMode::Off)->isChecked());
        }
        action(views::StereoMode::Off)->trigger();
        QCOMPARE(view->stereoMode(), views::StereoMode::Off);
    }

    void deleteAndArrowsInTheOutlinerActOnTheSelection() {
        model::Document& d = window_->document();
        model::Hoop first = testbuild::circle(200, {0, 0, 300});
        first.name = QStringLiteral("First");
        model::Hoop second = testbuild::circle(150, {300, 0, 300});
        second.name = QStringLiteral("Second");
        const model::HoopId a = testbuild::addHoop(d, first);
        const model::HoopId b = testbuild::addHoop(d, second);
        QTreeView* tree = window_->docks().outliner()->tree();
        window_->docks().outliner()->show();
        window_->docks().outliner()->raise();
        QTRY_VERIFY(tree->isVisible());
        // Click the row of hoop a twice (selected, then clicked again): no rename starts.
        const QModelIndexList found =
            tree->model()->match(tree->model()->index(0, 0), Qt::DisplayRole, d.hoop(a)->name, 1,
                                 Qt::MatchExactly | Qt::MatchRecursive);
        QVERIFY(!found.isEmpty());
        const QModelIndex row = found.front();
        QVERIFY(row.isValid());
        tree->scrollTo(row);
        const QPoint p = tree->visualRect(row).center();
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, p);
        QTRY_VERIFY(window_->selection().hoops().contains(a));
        QTest::qWait(QApplication::doubleClickInterval() + 50);
        QTest::mouseClick(tree->viewport(), Qt::LeftButton, {}, p);
        QTest::qWait(50);
        for (QLineEdit* editor : tree->findChildren<QLineEdit*>())
            QVERIFY(!editor->isVisible()); // no rename started
        window_->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window_.get()));
        tree->setFocus();
        QTRY_VERIFY(tree->hasFocus());
        // The arrow nudges the selected hoop (10 mm along +X), it does not move the current row.
        const double x = d.hoop(a)->pose.position.x();
        QTest::keyClick(tree, Qt::Key_Right);
        QCOMPARE(d.hoop(a)->pose.position.x(), x + 10.0);
        QTest::keyClick(tree, Qt::Key_PageUp, Qt::ShiftModifier);
        QCOMPARE(d.hoop(a)->pose.position.z(), 400.0);
        QVERIFY(window_->selection().hoops().contains(a));
        // Delete removes the hoop, not the text of its name.
        QTest::keyClick(tree, Qt::Key_Delete);
        QVERIFY(!d.hoop(a));
        QVERIFY(d.hoop(b));
        d.undoStack().undo();
        QVERIFY(d.hoop(a));
    }

    void aFileThatIsNotASculptureSaysSoPlainly() {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("x.sculpt"));
        QFile::copy(QStringLiteral("/etc/passwd"), path);
        QString error, details;
        QVERIFY(!window_->files().open(path, &error, &details));
        QCOMPARE(error, QStringLiteral("“x.sculpt” is not a StringSculpt sculpture, or it is "
                                       "damaged."));
        QVERIFY2(details.contains(QStringLiteral("JSON")), qPrintable(details));
        QFile hello(dir.filePath(QStringLiteral("hello.sculpt")));
        QVERIFY(hello.open(QIODevice::WriteOnly));
        hello.write("{\"hello\":1}");
        hello.close();
        QVERIFY(!window_->files().open(hello.fileName(), &error, &details));
        QVERIFY(
            error.endsWith(QStringLiteral("is not a StringSculpt sculpture, or it is damaged.")));
        QVERIFY2(details.contains(QStringLiteral("format")), qPrintable(details));
        // The message box says the sentence and keeps the list behind "Show Details…".
        QString shownText, shownDetails;
        QTimer::singleShot(100, [&] {
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            if (!box)
                return;
            shownText = box->text();
            shownDetails = box->detailedText();
            box->close();
        });
        QVERIFY(!window_->files().openOrShow(path));
        QCOMPARE(shownText,
                 error.replace(QStringLiteral("hello.sculpt"), QStringLiteral("x.sculpt")));
        QVERIFY(shownDetails.contains(QStringLiteral("JSON")));
        QVERIFY(window_->document().hoops().empty()); // the work is untouched
    }

    void aSmallNewPartIsFramed() {
        model::Document& d = window_->document();
        testbuild::addRing(d, 2000, {0, 0, 1000}); // a big part sets the scale
        window_->viewLayout().zoomAllToFit();
        const model::HoopId small = testbuild::addRing(d, 12, {600, 400, 1400});
        views::SceneView* view = window_->viewport();
        auto projectedSize = [&] {
            double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
            for (double dx : {-6.0, 6.0})
                for (double dy : {-6.0, 6.0}) {
                    const QPointF p = view->project(Eigen::Vector3d(600 + dx, 400 + dy, 1400));
                    x0 = std::min(x0, p.x());
                    x1 = std::max(x1, p.x());
                    y0 = std::min(y0, p.y());
                    y1 = std::max(y1, p.y());
                }
            return std::max(x1 - x0, y1 - y0);
        };
        QTRY_VERIFY2(projectedSize() > 0.1 * std::min(view->width(), view->height()),
                     qPrintable(QString::number(projectedSize())));
        QVERIFY(d.hoop(small));
    }

    void theEmptySceneOffersAStart() {
        app::StartPanel& start = window_->startPanel();
        QTRY_VERIFY(start.isVisible());
        auto* example = start.findChild<QPushButton*>(QStringLiteral("Example hyperboloid"));
        QVERIFY(example);
        example->click();
        QVERIFY(!window_->document().hoops().empty());
        QVERIFY(window_->files().currentPath().isEmpty()); // an untitled copy
        QVERIFY(!start.isVisible());
        window_->document().undoStack().setClean();
        QVERIFY(window_->files().newFromData({}));
        QTRY_VERIFY(start.isVisible());
    }

    void shortcutsAndF1() {
        QCOMPARE(window_->files().saveAsAction()->shortcut(),
                 QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_S));
        const QString help = window_->helpActions().shortcutsText();
        for (const char* expected : {"Paint (P)", "Tongs (T)", "Shift+drag", "Wheel", "Ctrl+Z"})
            QVERIFY2(help.contains(QLatin1String(expected)), expected);
    }

    void trackballIsAPreference() {
        QCOMPARE(window_->viewLayout().orbitStyle(), views::OrbitStyle::Turntable);
        app::PreferencesDialog dialog(window_->files(), &window_->viewLayout(), window_.get());
        dialog.orbitStyle()->setCurrentIndex(1);
        dialog.apply();
        QCOMPARE(window_->viewLayout().orbitStyle(), views::OrbitStyle::Trackball);
        app::MainWindow next; // the next start keeps it
        QCOMPARE(next.viewLayout().orbitStyle(), views::OrbitStyle::Trackball);
        dialog.orbitStyle()->setCurrentIndex(0);
        dialog.apply();
        QCOMPARE(window_->viewLayout().orbitStyle(), views::OrbitStyle::Turntable);
    }

    void presentationModeGivesTheCameraBack() {
        views::SceneView* main = window_->viewLayout().views().front();
        const views::CameraState before = main->cameraState();
        window_->setPresentationMode(true);
        QTest::qWait(400); // the turntable turns the view
        QVERIFY((main->cameraState().position - before.position).norm() > 1e-6);
        window_->setPresentationMode(false);
        QVERIFY((main->cameraState().position - before.position).norm() < 1e-6);
        QVERIFY((main->cameraState().viewUp - before.viewUp).norm() < 1e-6);
    }

private:
    QTemporaryDir settings_;
    std::unique_ptr<app::MainWindow> window_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestEditorUx test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_editor_ux.moc"
