// The editor on a 1024×768 projector (issue #23): the window opens within the screen's available
// area (maximised when the screen is smaller than its default size), its minimum size fits, the
// panels that can be tall scroll, and the Physics panel's verdict headline and Simulate button are
// on the screen and not clipped by the panel's scroll area, without scrolling.
// The test needs a screen of that size: unless STRINGSCULPT_SMALL_SCREEN is set it starts itself
// again under `xvfb-run -a -s "-screen 0 1024x768x24"` (its own X server, also when ctest runs
// under another xvfb-run) and returns that run's exit status.
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/PhysicsDock.h"
#include "src/Docks.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QDockWidget>
#include <QLabel>
#include <QPushButton>
#include <QScreen>
#include <QScrollArea>
#include <QScrollBar>
#include <QSettings>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QtTest>

#include <cstdlib>
#include <filesystem>
#include <string>
#include <sys/wait.h>

namespace {

const QSize kScreen(1024, 768);

QString example(const char* name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + QLatin1String(name);
}

QRect globalRect(const QWidget* w) {
    return QRect(w->mapToGlobal(QPoint(0, 0)), w->size());
}

/// Shown whole: visible, on the screen, inside the scroll area's viewport and not clipped by it.
QString wholeOnScreen(const QWidget* w, const QScrollArea* scroll, const QRect& screen) {
    if (!w->isVisible())
        return QStringLiteral("%1 is hidden").arg(w->objectName());
    const QRect g = globalRect(w);
    if (!screen.contains(g))
        return QStringLiteral("%1 at %2,%3 %4×%5 is off the screen")
            .arg(w->objectName())
            .arg(g.x())
            .arg(g.y())
            .arg(g.width())
            .arg(g.height());
    if (!globalRect(scroll->viewport()).contains(g))
        return QStringLiteral("%1 is below the panel's fold").arg(w->objectName());
    if (w->visibleRegion().boundingRect() != w->rect())
        return QStringLiteral("%1 is clipped").arg(w->objectName());
    return QString();
}

} // namespace

class TestSmallScreen : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
        QVERIFY(QGuiApplication::primaryScreen());
        QCOMPARE(QGuiApplication::primaryScreen()->geometry().size(), kScreen);
    }

    void windowOpensWithinTheScreen() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        const QRect available = window.screen()->availableGeometry();
        QVERIFY2(available.contains(window.frameGeometry()),
                 qPrintable(QStringLiteral("%1,%2 %3×%4")
                                .arg(window.frameGeometry().x())
                                .arg(window.frameGeometry().y())
                                .arg(window.frameGeometry().width())
                                .arg(window.frameGeometry().height())));
        QVERIFY(window.windowState() & Qt::WindowMaximized);
        QVERIFY(window.minimumSizeHint().width() <= available.width());
        QVERIFY(window.minimumSizeHint().height() <= available.height());
        // The status bar and the right-hand panels are on the screen.
        QVERIFY(available.contains(globalRect(window.statusBar())));
        for (QDockWidget* dock : window.findChildren<QDockWidget*>())
            if (dock->isVisible() && !dock->visibleRegion().isEmpty()) // not a tab behind another
                QVERIFY2(available.contains(globalRect(dock)),
                         qPrintable(QStringLiteral("%1 at %2,%3 %4×%5 (minimum %6×%7)")
                                        .arg(dock->objectName())
                                        .arg(globalRect(dock).x())
                                        .arg(globalRect(dock).y())
                                        .arg(dock->width())
                                        .arg(dock->height())
                                        .arg(dock->minimumSizeHint().width())
                                        .arg(dock->minimumSizeHint().height())));
        // The panels that can be tall scroll.
        for (const char* name : {"PropertiesDock", "PhysicsDock"}) {
            auto* dock = window.findChild<QDockWidget*>(QLatin1String(name));
            QVERIFY2(dock && qobject_cast<QScrollArea*>(dock->widget()), name);
        }
    }

    void verdictAndSimulateAreVisibleWithoutScrolling() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY2(window.openFile(example("hyperboloid.sculpt"), &error), qPrintable(error));
        QTRY_VERIFY_WITH_TIMEOUT(window.session().verdictCurrent(), 15000);
        app::PhysicsDock* dock = window.docks().physics();
        QVERIFY(dock->isVisible());
        QCOMPARE(dock->scrollArea()->verticalScrollBar()->value(), 0);
        const QRect screen = window.screen()->availableGeometry();
        QTRY_VERIFY(!dock->verdictText().isEmpty() && dock->verdictText() != "Checking…");
        const QString headline = wholeOnScreen(dock->verdictLabel(), dock->scrollArea(), screen);
        QVERIFY2(headline.isEmpty(), qPrintable(headline));
        const QString simulate = wholeOnScreen(dock->simulateButton(), dock->scrollArea(), screen);
        QVERIFY2(simulate.isEmpty(), qPrintable(simulate));
        // Simulate works from there.
        QTest::mouseClick(dock->simulateButton(), Qt::LeftButton);
        QTRY_VERIFY_WITH_TIMEOUT(dock->energySamples() > 0, 10000);
        window.session().physics().cancel();
    }

private:
    QTemporaryDir settings_;
};

int main(int argc, char** argv) {
    if (qEnvironmentVariable("STRINGSCULPT_SMALL_SCREEN") != QLatin1String("1")) {
        // Again under an X server with a 1024×768 screen of its own.
        setenv("STRINGSCULPT_SMALL_SCREEN", "1", 1);
        std::string command = "xvfb-run -a -s '-screen 0 1024x768x24' '" +
                              std::filesystem::read_symlink("/proc/self/exe").string() + "'";
        for (int i = 1; i < argc; ++i)
            command += " '" + std::string(argv[i]) + "'";
        const int status = std::system(command.c_str());
        if (status == -1 || !WIFEXITED(status)) {
            fprintf(stderr, "cannot run: %s\n", command.c_str());
            return 1;
        }
        return WEXITSTATUS(status);
    }
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestSmallScreen test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_small_screen.moc"
