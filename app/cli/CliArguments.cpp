// One FILE plus flags and valued options (see CliArguments.h).
#include "CliArguments.h"

#include <model/Document.h>

namespace app::cli {

bool parseFileArguments(const QStringList& args, const QStringList& flags,
                        const QStringList& valued, const QString& usage, FileArguments* parsed,
                        QTextStream& err) {
    auto refuse = [&] {
        err << "usage: " << usage << "\n";
        return false;
    };
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (flags.contains(arg)) {
            parsed->flags << arg;
        } else if (valued.contains(arg)) {
            if (i + 1 >= args.size() || parsed->values.contains(arg))
                return refuse();
            parsed->values.insert(arg, args[++i]);
        } else if (arg.startsWith(QLatin1String("--")) || !parsed->file.isEmpty()) {
            return refuse();
        } else {
            parsed->file = arg;
        }
    }
    return parsed->file.isEmpty() ? refuse() : true;
}

bool loadOrReport(model::Document& document, const QString& file, QTextStream& err) {
    QString error;
    if (document.load(file, &error))
        return true;
    err << file << ": " << error.split('\n').value(0, QStringLiteral("cannot load")) << "\n";
    err.flush();
    return false;
}

} // namespace app::cli
