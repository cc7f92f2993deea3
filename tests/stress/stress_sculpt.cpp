// stress_sculpt: the editor's libraries on a 1,000-hoop / 100,000-string sculpture.
//   stress_sculpt --generate FILE [--hoops N] [--strings M]   writes the sculpture and exits
//   stress_sculpt [FILE] [--out DIR] [--hoops N] [--strings M] [--one-piece] [--no-analysis]
// Without FILE the sculpture is generated into a temporary folder first. Then, each step timed:
// load, render offscreen (views::renderToPng, needs X), move a hoop through a command, undo, save,
// reload the saved file, export (OBJ with string tubes, STL), and the static analysis
// (physics::analyseDocument). Prints key=value lines (seconds, strings, peak memory from getrusage
// ru_maxrss) and exits 1 when a step fails. The sculpture: towers of 10 rings on a square grid; in
// each tower the top ring hangs from three hooks and every ring below hangs from the one above by
// vertical strings (pattern "basic"), the strings spread evenly so that the total is exactly M.
// --one-piece joins the towers' bottom rings by 4 strings each, so that the physics sees one group
// of bodies instead of independent ones.
#include "Builders.h"
#include "StressSculpture.h"
#include "interchange/Export.h"
#include "model/Document.h"
#include "model/SculptFile.h"
#include "model/commands/HoopCommands.h"
#include "physics/DocumentPhysics.h"
#include "views/OffscreenRenderer.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QTemporaryDir>
#include <QUndoStack>

#include <sys/resource.h>

#include <cmath>
#include <cstdio>
#include <numbers>

namespace {

constexpr int kRingsPerTower = testbuild::kStressRingsPerTower;

double peakMemoryMb() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_maxrss) / 1024.0; // Linux: kilobytes
}

void print(const char* key, double value) {
    std::printf("%s=%.6g\n", key, value);
}

struct Steps {
    bool ok = true;
    void fail(const char* step, const QString& why) {
        std::fprintf(stderr, "stress_sculpt: %s failed: %s\n", step, qPrintable(why));
        ok = false;
    }
};

} // namespace

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    QStringList args = QApplication::arguments().mid(1);
    int hoops = 1000, strings = 100000;
    QString generate, file, outDir;
    bool analysis = true, onePiece = false, render = true;
    for (int i = 0; i < args.size(); ++i) {
        const QString a = args[i];
        const bool hasValue = i + 1 < args.size();
        if (a == "--generate" && hasValue)
            generate = args[++i];
        else if (a == "--hoops" && hasValue)
            hoops = args[++i].toInt();
        else if (a == "--strings" && hasValue)
            strings = args[++i].toInt();
        else if (a == "--out" && hasValue)
            outDir = args[++i];
        else if (a == "--no-analysis")
            analysis = false;
        else if (a == "--one-piece")
            onePiece = true;
        else if (a == "--no-render")
            render = false;
        else if (!a.startsWith("--") && file.isEmpty())
            file = a;
        else {
            std::fprintf(stderr,
                         "usage: stress_sculpt [--generate FILE | FILE] [--hoops N] [--strings M] "
                         "[--one-piece] [--out DIR] [--no-render] [--no-analysis]\n");
            return 2;
        }
    }
    if (hoops < kRingsPerTower || strings < hoops) {
        std::fprintf(stderr, "stress_sculpt: need at least %d hoops and as many strings as hoops\n",
                     kRingsPerTower);
        return 2;
    }
    QElapsedTimer clock;
    Steps steps;
    QTemporaryDir temp;
    if (outDir.isEmpty())
        outDir = temp.path();
    QDir().mkpath(outDir);

    if (file.isEmpty()) {
        file = generate.isEmpty() ? outDir + "/stress.sculpt" : generate;
        clock.start();
        const model::DocumentData data = testbuild::stressSculpture(hoops, strings, onePiece);
        QString error;
        if (!model::SculptFile::writeFile(file, data, &error)) {
            std::fprintf(stderr, "stress_sculpt: cannot write %s: %s\n", qPrintable(file),
                         qPrintable(error));
            return 1;
        }
        print("generate_seconds", clock.nsecsElapsed() / 1e9);
        print("file_mb", QFileInfo(file).size() / 1048576.0);
        if (!generate.isEmpty())
            return 0;
    }

    model::Document document;
    clock.start();
    QString error;
    if (!document.load(file, &error))
        steps.fail("load", error);
    print("load_seconds", clock.nsecsElapsed() / 1e9);
    print("hoops", double(document.hoops().size()));
    print("strings", double(document.stringCount()));
    print("peak_rss_mb_after_load", peakMemoryMb());

    if (render) {
        clock.start();
        views::OffscreenRenderRequest request;
        request.outputPng = outDir + "/stress.png";
        request.size = QSize(800, 600);
        request.document = &document;
        if (!views::renderToPng(request, &error))
            steps.fail("render", error);
        print("render_seconds", clock.nsecsElapsed() / 1e9);
        print("peak_rss_mb_after_render", peakMemoryMb());
    }

    // Edit: move the top ring of the middle tower, then undo.
    if (!document.hoops().empty()) {
        const model::Hoop moved = document.hoops()[document.hoops().size() / 2];
        model::Pose pose = moved.pose;
        pose.position += model::Vec3(25, -10, 5);
        clock.start();
        document.undoStack().push(new model::MoveHoopCommand(document, moved.id, pose, 0));
        print("move_seconds", clock.nsecsElapsed() / 1e9);
        if (document.hoop(moved.id)->pose.position != pose.position)
            steps.fail("move", "the hoop did not move");
        clock.start();
        document.undoStack().undo();
        print("undo_seconds", clock.nsecsElapsed() / 1e9);
        if (document.hoop(moved.id)->pose.position != moved.pose.position)
            steps.fail("undo", "the hoop is not back");
    }

    const QString saved = outDir + "/stress-saved.sculpt";
    clock.start();
    if (!document.save(saved, &error))
        steps.fail("save", error);
    print("save_seconds", clock.nsecsElapsed() / 1e9);
    model::Document reloaded;
    if (!reloaded.load(saved, &error) || reloaded.stringCount() != document.stringCount())
        steps.fail("reload", error.isEmpty() ? QStringLiteral("string count differs") : error);

    // Export to meshes: OBJ with every string as a tube, and STL (hoops only). Not glb:
    // Assimp 5.2's glTF 2 writer grows its buffer linearly, so its time is quadratic in the file's
    // size (5 min for this sculpture; docs/INTERCHANGE.md, known limits).
    for (const auto& [name, strings] :
         {std::pair{QStringLiteral("stress.obj"), interchange::StringsAs::Tubes},
          std::pair{QStringLiteral("stress.stl"), interchange::StringsAs::None}}) {
        interchange::ExportOptions options;
        options.strings = strings;
        const QString path = outDir + QLatin1Char('/') + name;
        clock.start();
        if (!interchange::exportDocument(document, options, path, &error)) {
            steps.fail("export", error);
            continue;
        }
        const QString key = QFileInfo(name).suffix();
        print(qPrintable(QStringLiteral("export_%1_seconds").arg(key)), clock.nsecsElapsed() / 1e9);
        print(qPrintable(QStringLiteral("export_%1_mb").arg(key)),
              QFileInfo(path).size() / 1048576.0);
        if (QFileInfo(path).size() < 1024)
            steps.fail("export", QStringLiteral("%1 is nearly empty").arg(name));
    }
    print("peak_rss_mb_after_export", peakMemoryMb());

    if (analysis) {
        clock.start();
        const physics::DocumentVerdict verdict = physics::analyseDocument(document);
        print("analysis_seconds", clock.nsecsElapsed() / 1e9);
        print("analysis_static_ms", verdict.staticMilliseconds);
        print("analysis_strings", verdict.stringCount);
        print("analysis_stable", verdict.stable ? 1 : 0);
        if (verdict.stringCount != document.stringCount())
            steps.fail("analysis", QStringLiteral("analysed %1 strings of %2")
                                       .arg(verdict.stringCount)
                                       .arg(document.stringCount()));
    }
    print("peak_rss_mb", peakMemoryMb());
    print("stress_ok", steps.ok ? 1 : 0);
    return steps.ok ? 0 : 1;
}
