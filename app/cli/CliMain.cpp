// stringsculpt-cli: one table of subcommands, each implemented in its own file.
#include "app/CliMain.h"

#include "BuildSheetCli.h"
#include "CheckCli.h"
#include "ImportCli.h"
#include "InputCli.h"
#include "InterchangeCli.h"
#include "ModelCli.h"
#include "RenderCommand.h"
#include "SuggestCli.h"
#include "TensegrityCli.h"
#include "app/Version.h"

#include <QCoreApplication>
#include <QGuiApplication>
#include <QTextStream>

#include <cstdio>
#include <functional>
#include <memory>

namespace app {

namespace {

QtMessageHandler previousHandler = nullptr;

/// A headless QGuiApplication warns about XDG_RUNTIME_DIR on stderr; errors must stay one line.
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR")))
        return;
    if (previousHandler)
        previousHandler(type, context, message);
}

using SubcommandFn = std::function<int(const QStringList&, QTextStream&, QTextStream&)>;

struct Subcommand {
    const char* name;
    const char* synopsis;
    SubcommandFn run;
};

const std::vector<Subcommand>& subcommands() {
    static const std::vector<Subcommand> table = {
        {"render",
         "render [FILE] --out PNG [--size WxH | --width W --height H] [--view iso|front|top|side]\n"
         "         [--transparent] [--no-grid] [--turntable N]   images up to 8192 px a side",
         &cli::runRenderCommand},
        {"info", "info FILE [--json]            counts, total string length, bounding box",
         &runInfoCommand},
        {"validate", "validate FILE                 exit 0 when valid, 2 with the errors",
         &runValidateCommand},
        {"check",
         "check FILE [--json] [--simulate SECONDS]   does it hang? exit 0 stable, 1 unstable",
         &runCheckCommand},
        {"suggest",
         "suggest FILE --out FIXED.sculpt [--json] [--max-new-hooks K]   changes only hooks "
         "(moves, re-ties,\n"
         "                                 up to K new, default 3) so that it hangs as drawn and "
         "is stable;\n"
         "                                 exit 1: hooks cannot do it (the cause and the fix are "
         "printed)",
         &runSuggestCommand},
        {"formfind",
         "formfind FILE --out OUT.sculpt [--json]   moves the parts to the nearest pose where the\n"
         "                                 strings' prestress balances with every string taut; "
         "exit 1: none nearby",
         &runFormFindCommand},
        {"tensegrity",
         "tensegrity --struts N [--radius MM] [--height MM] [--strut-diameter MM] [--pretension "
         "N]\n"
         "         [--standing|--hanging] [--twist DEG] [--no-form-find] --out FILE\n"
         "                                 a self-stressed tensegrity prism (3-12 struts)",
         &runTensegrityCommand},
        {"buildsheet",
         "buildsheet FILE --out DIR [--knot-allowance MM] [--with-physics] [--no-views]",
         &cli::runBuildSheetCommand},
        {"export",
         "export FILE --out PATH [--format obj|stl|ply|ply-ascii|glb|3ds|x3d] [--strings "
         "tubes|lines|none] [--scale S]\n"
         "                                 mesh file of the sculpture (format from --out's "
         "extension by default;\n"
         "                                 millimetres, glb in metres; --scale S: file units per "
         "mm)",
         &runExportCommand},
        {"import",
         "import MESH --out FILE.sculpt [--into FILE.sculpt] [--units mm|cm|m|in] [--scale S]\n"
         "         [--name N] [--colour #RRGGBB] [--density G/CM3] [--at X,Y,Z] [--keep-position]\n"
         "                                 a closed mesh file as a rigid part of a sculpture",
         &cli::runImportCommand},
        {"meshinfo",
         "meshinfo FILE [--units mm|cm|m|in]   triangles, closed yes/no, bounds, volume of a mesh "
         "file",
         &runMeshInfoCommand},
        {"natnet-sim",
         "natnet-sim [--port P] [--rate HZ] [--version X.Y] [--script FILE] [--duration S]",
         &runNatnetSimCommand},
        {"natnet-listen", "natnet-listen --server ADDR [--port P] [--frames N] [--json]",
         &runNatnetListenCommand},
    };
    return table;
}

void printHelp(QTextStream& out) {
    out << "Usage: stringsculpt-cli <command> [arguments]\n"
        << "       stringsculpt-cli --version | --help\n\n"
        << "Commands:\n";
    for (const Subcommand& c : subcommands())
        out << "  " << c.synopsis << "\n";
    out << "\nExit status: 0 success, 1 the work failed, 2 bad input or usage.\n"
        << "Rendering needs an X display (run under xvfb-run on a headless machine).\n";
}

} // namespace

int runCli(int argc, char** argv) {
    // buildsheet paints PDFs (fonts): it needs a QGuiApplication. Qt's offscreen platform keeps it
    // headless; the summary's views are rendered by VTK on the X display itself.
    std::unique_ptr<QCoreApplication> application;
    if (argc > 1 && qstrcmp(argv[1], "buildsheet") == 0) {
        qputenv("QT_QPA_PLATFORM", "offscreen");
        previousHandler = qInstallMessageHandler(quietHandler);
        application = std::make_unique<QGuiApplication>(argc, argv);
    } else {
        application = std::make_unique<QCoreApplication>(argc, argv);
    }
    QCoreApplication::setApplicationName(QStringLiteral("stringsculpt-cli"));
    QCoreApplication::setApplicationVersion(applicationVersion());
    QTextStream out(stdout);
    QTextStream err(stderr);

    QStringList args = QCoreApplication::arguments();
    args.removeFirst();
    if (args.isEmpty()) {
        printHelp(err);
        return 2;
    }
    const QString command = args.takeFirst();
    if (command == QLatin1String("--help") || command == QLatin1String("-h") ||
        command == QLatin1String("help")) {
        printHelp(out);
        return 0;
    }
    if (command == QLatin1String("--version") || command == QLatin1String("-v")) {
        out << "stringsculpt-cli " << applicationVersion() << "\n";
        return 0;
    }
    for (const Subcommand& c : subcommands()) {
        if (command == QLatin1String(c.name))
            return c.run(args, out, err);
    }
    err << "stringsculpt-cli: unknown command '" << command << "' (see stringsculpt-cli --help)\n";
    return 2;
}

} // namespace app
