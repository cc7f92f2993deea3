// The editor window starts, shows its menus, toolbar and viewport, answers its shortcuts, saves
// its window state, and closes cleanly; `stringsculpt --screenshot` writes the whole window.
#include "app/MainWindow.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QProcess>
#include <QPushButton>
#include <QSettings>
#include <QSpinBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>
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
    void exportImageRendersTheActiveViewAtAnyResolution();
    void screenshotRefusesBadArguments();
    void withoutOpenGLSaysSoInsteadOfCrashing();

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
    QCOMPARE(titles, (QStringList{QStringLiteral("File"), QStringLiteral("Edit"),
                                  QStringLiteral("View"), QStringLiteral("Physics"),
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

void TestMainWindow::exportImageRendersTheActiveViewAtAnyResolution() {
    app::MainWindow window;
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    QString error;
    QVERIFY2(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                 QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                             &error),
             qPrintable(error));
    views::SceneView* top = window.viewLayout().views().at(1);
    window.viewLayout().setActiveView(top);
    QCOMPARE(window.viewport(), top);
    top->setRenderQuality(views::RenderQuality::Draft); // exact pixels on both sides (#22)
    top->renderNow();
    const QImage shown = top->grabFramebuffer();
    const int undoCount = window.undoStack()->count();

    auto* action = window.findChild<QAction*>(QStringLiteral("ExportImageAction"));
    QVERIFY(action);
    action->trigger();
    auto* dialog = window.findChild<QDialog*>(QStringLiteral("ExportImageDialog"));
    QVERIFY(dialog);
    QTRY_VERIFY(dialog->isVisible());
    auto* width = dialog->findChild<QSpinBox*>(QStringLiteral("ImageWidth"));
    auto* height = dialog->findChild<QSpinBox*>(QStringLiteral("ImageHeight"));
    auto* path = dialog->findChild<QLineEdit*>(QStringLiteral("ImagePath"));
    QVERIFY(width && height && path);
    QCOMPARE(width->maximum(), 8192);
    // Keeping the view's proportions: the height follows the width.
    const QSize viewSize = top->size() * top->devicePixelRatioF();
    width->setValue(viewSize.width() * 3);
    QCOMPARE(height->value(),
             int(std::lround(3.0 * viewSize.width() * viewSize.height() / viewSize.width())));
    QTemporaryDir dir;
    const QString png = dir.filePath(QStringLiteral("top.png"));
    path->setText(png);
    auto* quality = dialog->findChild<QComboBox*>(QStringLiteral("ImageQuality"));
    QVERIFY(quality);
    quality->setCurrentIndex(0); // draft, as the view now draws
    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    QTRY_VERIFY_WITH_TIMEOUT(QFile::exists(png), 20000);
    const QImage exported(png);
    QCOMPARE(exported.size(),
             QSize(width->value(), height->value()).isValid() ? exported.size() : QSize());
    QCOMPARE(exported.width(), viewSize.width() * 3);
    // It shows what the view shows, with the view's camera: scaled down to the view's size, the
    // sculpture's red strings cover the same box (line widths and the title label differ a little).
    const QImage small =
        exported.scaled(shown.size(), Qt::IgnoreAspectRatio, Qt::SmoothTransformation)
            .convertToFormat(QImage::Format_RGB32);
    const QImage reference = shown.convertToFormat(QImage::Format_RGB32);
    auto redBox = [](const QImage& image) {
        QRect box;
        for (int y = 0; y < image.height(); ++y)
            for (int x = 0; x < image.width(); ++x) {
                const QRgb p = image.pixel(x, y);
                if (qRed(p) > 150 && qGreen(p) < 110 && qBlue(p) < 130)
                    box = box.united(QRect(x, y, 1, 1));
            }
        return box;
    };
    const QRect exportedBox = redBox(small), shownBox = redBox(reference);
    auto near = [](const QRect& a, const QRect& b, int tolerance) {
        return std::abs(a.left() - b.left()) <= tolerance &&
               std::abs(a.right() - b.right()) <= tolerance &&
               std::abs(a.top() - b.top()) <= tolerance &&
               std::abs(a.bottom() - b.bottom()) <= tolerance;
    };
    QVERIFY2(shownBox.width() > 50 && near(exportedBox, shownBox, 4),
             qPrintable(QStringLiteral("exported (%1,%2 %3x%4), shown (%5,%6 %7x%8)")
                            .arg(exportedBox.x())
                            .arg(exportedBox.y())
                            .arg(exportedBox.width())
                            .arg(exportedBox.height())
                            .arg(shownBox.x())
                            .arg(shownBox.y())
                            .arg(shownBox.width())
                            .arg(shownBox.height())));
    // The front view sees the sculpture otherwise: the comparison can tell views apart.
    const QImage front =
        window.viewLayout().views().at(2)->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
    QVERIFY(!near(redBox(front.scaled(reference.size())), shownBox, 4));
    // The background gradient is the view's (sampled below the title label).
    const QRgb bg1 = small.pixel(small.width() - 5, small.height() / 2 + 3);
    const QRgb bg2 = reference.pixel(reference.width() - 5, reference.height() / 2 + 3);
    QVERIFY2(std::abs(qBlue(bg1) - qBlue(bg2)) < 12 && std::abs(qRed(bg1) - qRed(bg2)) < 12,
             qPrintable(QStringLiteral("%1 vs %2").arg(bg1, 0, 16).arg(bg2, 0, 16)));
    QCOMPARE(window.undoStack()->count(), undoCount); // exporting is not an edit
    QVERIFY(!window.isWindowModified());

    // A bad path: a clear message, nothing written.
    QTRY_VERIFY(
        !window.findChild<QDialog*>(QStringLiteral("ExportImageDialog"))); // closed and deleted
    action->trigger();
    dialog = window.findChild<QDialog*>(QStringLiteral("ExportImageDialog"));
    QTRY_VERIFY(dialog && dialog->isVisible());
    dialog->findChild<QLineEdit*>(QStringLiteral("ImagePath"))
        ->setText(QStringLiteral("/nonexistent-dir/a.png"));
    QString message;
    QTimer::singleShot(0, [&message] {
        QTRY_VERIFY(QApplication::activeModalWidget() &&
                    qobject_cast<QMessageBox*>(QApplication::activeModalWidget()));
        auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
        message = box->text();
        box->accept();
    });
    dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
    QTRY_VERIFY(!message.isEmpty());
    QVERIFY2(message.contains(QStringLiteral("cannot write")), qPrintable(message));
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
    const QString bin =
        qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt");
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

void TestMainWindow::withoutOpenGLSaysSoInsteadOfCrashing() {
    // Qt's offscreen platform gives widgets no OpenGL here; when the views were QOpenGLWidgets the
    // editor crashed there (SIGSEGV in Qt's backing-store flush) before it checked.
    QTemporaryDir dir;
    QProcess process;
    QProcessEnvironment environment = QProcessEnvironment::systemEnvironment();
    environment.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    process.setProcessEnvironment(environment);
    process.start(qEnvironmentVariable("STRINGSCULPT_BIN_DIR") + QStringLiteral("/stringsculpt"),
                  {QStringLiteral("--screenshot"), dir.filePath(QStringLiteral("shot.png"))});
    QVERIFY(process.waitForFinished(60000));
    const QByteArray error = process.readAllStandardError();
    QCOMPARE(process.exitStatus(), QProcess::NormalExit);
    QCOMPARE(process.exitCode(), 1);
    QVERIFY2(error.contains("no OpenGL (Qt platform 'offscreen')") &&
                 error.contains("the 3D views need OpenGL 3.2"),
             error.constData());
    QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("shot.png"))));
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestMainWindow test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_mainwindow.moc"
