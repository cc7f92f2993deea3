// The editor's entry: application object, command line, optional one-shot screenshot.
#include "app/GuiMain.h"

#include "Docks.h"
#include "DocumentFiles.h"
#include "app/MainWindow.h"
#include "app/Version.h"
#include "docks/PhysicsDock.h"
#include "model/Document.h"
#include "views/SceneView.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QCommandLineParser>
#include <QElapsedTimer>
#include <QImageWriter>
#include <QMessageBox>
#include <QSaveFile>
#include <QTimer>

#include <cstdio>

namespace app {

namespace {

void printError(const QString& message) {
    std::fprintf(stderr, "stringsculpt: %s\n", qPrintable(message));
}

// Waits until the viewport has drawn a frame (or a timeout), then saves the whole window.
int takeScreenshot(MainWindow& window, const QString& path) {
    QElapsedTimer timer;
    timer.start();
    // The views have drawn and the background physics check (tension colours) has arrived.
    auto ready = [&window] {
        const PhysicsDock* physics = window.docks().physics();
        return window.viewport()->frameCount() > 0 && physics->hasVerdict() &&
               physics->verdict().hoops.size() == window.document().hoops().size();
    };
    while (!ready() && timer.elapsed() < 8000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    QApplication::processEvents();
    QApplication::processEvents();
    const QPixmap shot = window.grab();
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly)) {
        printError(QStringLiteral("cannot write '%1': %2").arg(path, out.errorString()));
        return 1;
    }
    if (!shot.save(&out, "PNG") || !out.commit()) {
        printError(QStringLiteral("cannot write '%1': %2").arg(path, out.errorString()));
        return 1;
    }
    return 0;
}

} // namespace

int runGui(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication::setAttribute(Qt::AA_ShareOpenGLContexts);
    QApplication application(argc, argv);
    QApplication::setOrganizationName(applicationName());
    QApplication::setApplicationName(applicationName());
    QApplication::setApplicationVersion(applicationVersion());

    QCommandLineParser parser;
    parser.setApplicationDescription(QStringLiteral("StringSculpt — string sculpture editor"));
    parser.addHelpOption();
    parser.addVersionOption();
    QCommandLineOption screenshot(QStringLiteral("screenshot"),
                                  QStringLiteral("Render once, save the main window to PNG, quit."),
                                  QStringLiteral("PNG"));
    parser.addOption(screenshot);
    parser.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Sculpture to open."),
                                 QStringLiteral("[FILE]"));
    parser.process(application);

    const QStringList files = parser.positionalArguments();
    if (files.size() > 1) {
        printError(QStringLiteral("only one FILE can be opened at a time"));
        return 2;
    }
    const bool screenshotMode = parser.isSet(screenshot);
    QString screenshotPath = parser.value(screenshot);
    if (screenshotMode && !screenshotPath.endsWith(QStringLiteral(".png"), Qt::CaseInsensitive)) {
        printError(QStringLiteral("--screenshot needs a .png path, got '%1'").arg(screenshotPath));
        return 2;
    }

    if (const QString problem = views::openGLProblem(); !problem.isEmpty()) {
        printError(problem);
        if (!screenshotMode)
            QMessageBox::critical(nullptr, QStringLiteral("StringSculpt"),
                                  QStringLiteral("StringSculpt cannot start: %1.").arg(problem));
        return 1;
    }

    MainWindow window;
    if (!screenshotMode)
        window.restoreWindowState();

    if (!files.isEmpty()) {
        QString error;
        QString details;
        if (!window.files().open(files.front(), &error, &details)) {
            printError(details.isEmpty() ? error : error + QLatin1Char('\n') + details);
            if (screenshotMode)
                return 2;
            QTimer::singleShot(0, &window, [&window, error, details] {
                QMessageBox box(QMessageBox::Warning, QStringLiteral("Open Sculpture"), error,
                                QMessageBox::Ok, &window);
                box.setDetailedText(details);
                box.exec();
            });
        }
    }

    window.show();
    if (!screenshotMode)
        QTimer::singleShot(0, &window, [&window] { window.files().offerRecovery(); });
    if (screenshotMode)
        return takeScreenshot(window, screenshotPath);
    return application.exec();
}

} // namespace app
