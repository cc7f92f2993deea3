// bench_model: the model's speed on the large example (50 hoops, ~5,000 strings): loading, saving,
// and the interactive case — moving one hoop (a merged MoveHoopCommand drag step) and recomputing
// everything derived that changed (world holes and strings; no re-sweep), render excluded.
// Prints key=value lines, the headline move_hoop_update_ms last. --smoke: one quick iteration.
// --file PATH benchmarks another file.
#include <model/Document.h>
#include <model/commands/HoopCommands.h>

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QTemporaryDir>
#include <QTextStream>
#include <algorithm>
#include <vector>

namespace {

double median(std::vector<double> values) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0 : values[values.size() / 2];
}

double percentile(std::vector<double> values, double p) {
    std::sort(values.begin(), values.end());
    return values.empty() ? 0.0
                          : values[std::min(values.size() - 1, size_t(p * double(values.size())))];
}

double msSince(const QElapsedTimer& timer) {
    return double(timer.nsecsElapsed()) / 1e6;
}

} // namespace

int main(int argc, char** argv) {
    QCoreApplication app(argc, argv);
    QTextStream out(stdout), err(stderr);
    const QStringList args = app.arguments();
    const bool smoke = args.contains("--smoke");
    QString path =
        QStringLiteral(STRINGSCULPT_SOURCE_DIR_DEFAULT "/resources/examples/large.sculpt");
    if (qEnvironmentVariableIsSet("STRINGSCULPT_SOURCE_DIR"))
        path = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/large.sculpt";
    if (const int i = int(args.indexOf("--file")); i >= 0 && i + 1 < args.size())
        path = args[i + 1];

    const int loads = smoke ? 1 : 10;
    const int moves = smoke ? 1 : 2000;

    model::Document document;
    std::vector<double> loadMs;
    for (int i = 0; i < loads; ++i) {
        QElapsedTimer timer;
        timer.start();
        QString error;
        if (!document.load(path, &error)) {
            err << path << ": " << error << "\n";
            return 1;
        }
        loadMs.push_back(msSince(timer));
    }

    QElapsedTimer timer;
    timer.start();
    document.updateDerived(); // sweeps every hoop, places every hole and string
    const double initialUpdateMs = msSince(timer);

    QTemporaryDir dir;
    std::vector<double> saveMs;
    for (int i = 0; i < loads; ++i) {
        timer.restart();
        QString error;
        if (!document.save(dir.filePath("large.sculpt"), &error)) {
            err << error << "\n";
            return 1;
        }
        saveMs.push_back(msSince(timer));
    }

    const model::HoopId hoop = document.hoops()[document.hoops().size() / 2].id;
    const quint64 buildsBefore = document.solidBuildCount();
    model::Pose pose = document.hoop(hoop)->pose;
    std::vector<double> moveMs;
    for (int i = 0; i < moves; ++i) {
        pose.position.x() += (i % 2 ? -0.5 : 0.5);
        pose.position.z() += 0.01;
        timer.restart();
        document.undoStack().push(new model::MoveHoopCommand(document, hoop, pose, 1));
        document.updateDerived();
        moveMs.push_back(msSince(timer));
    }

    out << "file=" << path << "\n";
    out << "hoops=" << document.hoops().size() << "\n";
    out << "strings=" << document.stringCount() << "\n";
    out << "load_ms=" << median(loadMs) << "\n";
    out << "initial_update_ms=" << initialUpdateMs << "\n";
    out << "save_ms=" << median(saveMs) << "\n";
    out << "solid_rebuilds_during_moves=" << (document.solidBuildCount() - buildsBefore) << "\n";
    out << "move_hoop_update_p95_ms=" << percentile(moveMs, 0.95) << "\n";
    out << "move_hoop_update_ms=" << median(moveMs) << "\n";
    return 0;
}
