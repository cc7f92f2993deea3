// Dispatcher: help, version and dispatch of stringsculpt-cli (see Dispatcher.h).
#include "Dispatcher.h"

#include "app/Version.h"

#include <QCoreApplication>
#include <QGuiApplication>

#include <memory>

namespace app::cli {

namespace {

QtMessageHandler previousHandler = nullptr;

/// A headless QGuiApplication warns about XDG_RUNTIME_DIR on stderr; errors must stay one line.
void quietHandler(QtMsgType type, const QMessageLogContext& context, const QString& message) {
    if (message.startsWith(QLatin1String("QStandardPaths: XDG_RUNTIME_DIR")))
        return;
    if (previousHandler)
        previousHandler(type, context, message);
}

const Command* find(const std::vector<const Command*>& commands, const QString& name) {
    for (const Command* c : commands)
        if (c->spec().name == name)
            return c;
    return nullptr;
}

int unknownCommand(const QString& name, QTextStream& err) {
    err << "stringsculpt-cli: unknown command '" << name << "' (see stringsculpt-cli --help)\n";
    err.flush();
    return toInt(ExitCode::Usage);
}

} // namespace

QString overallHelp(const std::vector<const Command*>& commands) {
    constexpr int kWidth = 100;
    QString text = QStringLiteral("Usage: stringsculpt-cli <command> [arguments]\n"
                                  "       stringsculpt-cli help <command>   (or <command> --help)\n"
                                  "       stringsculpt-cli --version | --help\n\n"
                                  "Commands:\n");
    for (const Command* c : commands) {
        text += wrappedSynopsis(c->spec(), QStringLiteral("  "), kWidth, 6) + '\n';
        text += "        " + wordWrap(c->spec().summary, kWidth, 8, 8) + '\n';
    }
    text += QStringLiteral("\nExit status: 0 success, 1 the work failed (check: unstable), 2 bad "
                           "input or usage.\n"
                           "Rendering needs an X display (run under xvfb-run on a headless "
                           "machine).\n");
    return text;
}

int dispatch(int argc, char** argv, const std::vector<const Command*>& commands) {
    // A command that paints PDFs (fonts) needs a QGuiApplication; Qt's offscreen platform keeps it
    // headless (VTK renders on the X display itself).
    const Command* named = argc > 1 ? find(commands, QString::fromLocal8Bit(argv[1])) : nullptr;
    std::unique_ptr<QCoreApplication> application;
    if (named && named->spec().needsGuiApplication) {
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
        err << overallHelp(commands);
        return toInt(ExitCode::Usage);
    }
    const QString command = args.takeFirst();
    if (command == QLatin1String("--help") || command == QLatin1String("-h") ||
        command == QLatin1String("help")) {
        if (command == QLatin1String("help") && !args.isEmpty()) {
            const Command* c = find(commands, args.first());
            if (!c)
                return unknownCommand(args.first(), err);
            out << helpText(c->spec());
            return toInt(ExitCode::Ok);
        }
        out << overallHelp(commands);
        return toInt(ExitCode::Ok);
    }
    if (command == QLatin1String("--version") || command == QLatin1String("-v")) {
        out << "stringsculpt-cli " << applicationVersion() << "\n";
        return toInt(ExitCode::Ok);
    }
    if (const Command* c = find(commands, command))
        return runCommand(*c, args, out, err);
    return unknownCommand(command, err);
}

} // namespace app::cli
