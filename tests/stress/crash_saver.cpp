// crash_saver: the child process of tst_stress_crash_consistency. It builds a large document
// (freehand loops of many points: megabytes of .sculpt) and then, until it is killed, makes one
// edit after another and alternately autosaves and saves each version through app::DocumentFiles
// — the editor's own File code: Save (atomic, with a .bak of the previous version) and the
// recovery file of autosave.
//
// Usage: crash_saver FOLDER   (saves FOLDER/work.sculpt)
// Before each step it prints one line, flushed, so that the killer knows what may be on disk:
//   ref N         FOLDER/ref-N.sculpt holds the exact bytes of version N (the last 8 are kept)
//   autosave N    writing version N to the recovery file …  autosaved N   … done
//   save N        saving version N to work.sculpt …         saved N       … done
//   pid P         (first line) the process id, which names the recovery file session-P.sculpt
// Exit status 1 (and a line "error …") when a save fails: that is a failure of the test too.
#include "Builders.h"
#include "CrashSaverNames.h"

#include "src/DocumentFiles.h"

#include <model/Document.h>
#include <model/SculptFile.h>

#include <QApplication>
#include <QFile>
#include <QSaveFile>
#include <QWidget>

#include <cstdio>

namespace {

void say(const char* what, qint64 n) {
    std::printf("%s %lld\n", what, static_cast<long long>(n));
    std::fflush(stdout);
}

bool writeRef(const QString& folder, int n, const QByteArray& bytes) {
    QSaveFile file(crashsaver::refPath(folder, n));
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size() || !file.commit())
        return false;
    QFile::remove(crashsaver::refPath(folder, n - 8));
    return true;
}

} // namespace

int main(int argc, char** argv) {
    QApplication application(argc, argv);
    QCoreApplication::setOrganizationName(crashsaver::kApplicationName);
    QCoreApplication::setApplicationName(crashsaver::kApplicationName);
    if (argc != 2) {
        std::fprintf(stderr, "usage: crash_saver FOLDER\n");
        return 2;
    }
    const QString folder = QString::fromLocal8Bit(argv[1]);
    model::Document document;
    QWidget window; // the dialogs' parent (never shown: nothing here asks)
    app::DocumentFiles files(document, &window);
    files.setAutosaveInterval(0); // autosaves happen here, when this loop says so
    testbuild::ringsInARow(document, crashsaver::kLoops, crashsaver::kLoopPoints);
    say("pid", QCoreApplication::applicationPid());
    const QString work = folder + QStringLiteral("/work.sculpt");
    for (int n = 1;; ++n) {
        testbuild::addRing(document, 50, {60.0 * n, 400, 300}); // version n
        if (!writeRef(folder, n, model::SculptFile::write(document.data()))) {
            std::printf("error cannot write the reference of version %d\n", n);
            return 1;
        }
        say("ref", n);
        QString error;
        if (n % 2 == 1) {
            say("autosave", n);
            if (!files.autosaveNow(&error)) {
                std::printf("error %s\n", qPrintable(error));
                return 1;
            }
            say("autosaved", n);
        } else {
            say("save", n);
            if (!files.saveTo(work, &error)) {
                std::printf("error %s\n", qPrintable(error));
                return 1;
            }
            say("saved", n);
        }
    }
}
