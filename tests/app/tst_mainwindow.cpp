// The editor window starts, shows its menus, toolbar and viewport, answers its shortcuts, saves
// its window state, and closes cleanly; `stringsculpt --screenshot` writes the whole window.
#include "app/MainWindow.h"
#include "views/SurfaceFormat.h"
#include "views/SceneView.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QApplication>
#include <QMenuBar>
#include <QProcess>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QToolBar>
#include <QUndoStack>
#include <QtTest>

class TestMainWindow : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void hasMenusToolbarAndStatusBar();
    void viewShortcutsChangeTheCamera();
    void refusesMissingFileClearly();
    void savesWindowStateOnClose();
    void presentationModeIsFullScreenWithOneViewAndTurntable();
    void screenshotWritesTheWholeWindow();
    void screenshotRefusesBadArguments();

private:
    QTemporaryDir settingsDir_;
};

void TestMainWindow::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
    QCoreApplication::setApplicationName(QStringLiteral("StringSculptTest"));
}

void TestMainWindow::hasMenusToolbarAndStatusBar() {
    app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QStringList titles;
    for (QAction* action : window.menuBar()->actions())
        titles << action->text().remove(QLatin1Char('&'));
    QCOMPARE(titles, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"), QStringLiteral("View"),
                                  QStringLiteral("Tools"), QStringLiteral("Help")}));
    QVERIFY(window.findChild<QToolBar*>(QStringLiteral("MainToolBar")));
    QVERIFY(window.statusBar()->isVisible());
    QVERIFY(window.centralWidget() == &window.viewLayout());
    QCOMPARE(window.viewLayout().views().size(), 4);
    QVERIFY(window.viewport() == window.viewLayout().views().front());
    // Undo/Redo are wired to the undo stack: disabled while it is empty.
    bool foundUndo = false;
    for (QAction* action : window.findChildren<QAction*>()) {
        if (action->shortcut() == QKeySequence(QKeySequence::Undo)) {
            foundUndo = true;
            QVERIFY(!action->isEnabled());
        }
    }
    QVERIFY(foundUndo);
    QVERIFY(window.undoStack()->count() == 0);
    QTRY_VERIFY(window.viewport()->frameCount() > 0);
}

void TestMainWindow::viewShortcutsChangeTheCamera() {
    app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.activateWindow();
    QVERIFY(QTest::qWaitForWindowActive(&window));
    window.viewport()->setFocus();
    QTest::keyClick(window.viewport(), Qt::Key_7);
    QCOMPARE(window.viewport()->cameraPreset(), views::CameraPreset::Top);
    QTest::keyClick(window.viewport(), Qt::Key_1);
    QCOMPARE(window.viewport()->cameraPreset(), views::CameraPreset::Front);
    QTest::keyClick(window.viewport(), Qt::Key_5);
    QVERIFY(window.viewport()->parallelProjection());
    QTest::keyClick(window.viewport(), Qt::Key_5);
    QVERIFY(!window.viewport()->parallelProjection());
}

void TestMainWindow::refusesMissingFileClearly() {
    app::MainWindow window;
    QString error;
    QVERIFY(!window.openFile(QStringLiteral("/nonexistent/thing.sculpt"), &error));
    QVERIFY(error.contains(QStringLiteral("no such file")));
    QVERIFY(!error.contains(QLatin1Char('\n')));
}

void TestMainWindow::savesWindowStateOnClose() {
    {
        app::MainWindow window;
        window.resize(900, 640);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.close());
    }
    QSettings settings;
    QVERIFY(!settings.value(QStringLiteral("window/geometry")).toByteArray().isEmpty());
    QVERIFY(!settings.value(QStringLiteral("window/state")).toByteArray().isEmpty());
    app::MainWindow restored;
    restored.restoreWindowState();
    QCOMPARE(restored.size(), QSize(900, 640));
}

void TestMainWindow::presentationModeIsFullScreenWithOneViewAndTurntable() {
    app::MainWindow window;
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    window.setPresentationMode(true);
    QVERIFY(window.viewLayout().isSingleView());
    QVERIFY(window.isFullScreen() || window.windowState() & Qt::WindowFullScreen);
    QVERIFY(!window.menuBar()->isVisible());
    for (QToolBar* bar : window.findChildren<QToolBar*>())
        QVERIFY(!bar->isVisible());
    // The turntable turns the camera.
    auto* view = window.viewLayout().views().front();
    const QImage first = view->grabFramebuffer();
    QTest::qWait(300);
    QVERIFY(view->grabFramebuffer() != first);
    QTest::keyClick(&window, Qt::Key_Escape);
    QVERIFY(!window.viewLayout().isSingleView());
    QVERIFY(window.menuBar()->isVisible());
}

void TestMainWindow::screenshotWritesTheWholeWindow() {
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("shot.png"));
    QProcess process;
    process.start(qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt"),
                  {QStringLiteral("--screenshot"), png});
    QVERIFY(process.waitForFinished(120000));
    QVERIFY2(process.exitCode() == 0, process.readAllStandardError().constData());
    const QImage image(png);
    QCOMPARE(image.size(), QSize(1280, 800));
    // The 3D view in the middle is rendered (not black, not uniform).
    const QRgb mid = image.pixel(640, 420);
    QVERIFY(qRed(mid) + qGreen(mid) + qBlue(mid) > 150);
    QSet<QRgb> colours;
    for (int y = 100; y < 700; y += 5)
        for (int x = 100; x < 1180; x += 5)
            colours.insert(image.pixel(x, y));
    QVERIFY(colours.size() > 50);
}

void TestMainWindow::screenshotRefusesBadArguments() {
    QProcess process;
    const QString bin = qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt");
    process.start(bin, {QStringLiteral("--screenshot"), QStringLiteral("/tmp/shot.jpg")});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 2);
    QVERIFY(process.readAllStandardError().contains(".png"));
    process.start(bin, {QStringLiteral("--screenshot"), QStringLiteral("/tmp/shot.png"),
                        QStringLiteral("/nonexistent/file.sculpt")});
    QVERIFY(process.waitForFinished(60000));
    QCOMPARE(process.exitCode(), 2);
    QVERIFY(process.readAllStandardError().contains("no such file"));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestMainWindow test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_mainwindow.moc"
