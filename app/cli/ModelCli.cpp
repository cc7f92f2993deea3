// ModelCli: argument handling and output of `stringsculpt-cli info` and `validate` (see
// ModelCli.h).
#include "ModelCli.h"

#include "CliArguments.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <model/SculptSummary.h>

#include <QJsonDocument>

namespace {

constexpr int kExitInvalid = 2;

} // namespace

int runInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments parsed;
    if (!app::cli::parseFileArguments(args, {"--json"}, {}, "stringsculpt-cli info FILE [--json]",
                                      &parsed, err))
        return kExitInvalid;
    const QString& file = parsed.file;
    const QStringList& flags = parsed.flags;
    model::Document document;
    QString error;
    if (!document.load(file, &error)) {
        for (const QString& problem : error.split('\n'))
            err << file << ": " << problem << "\n";
        err.flush();
        return kExitInvalid;
    }
    const model::SculptSummary summary = model::SculptSummary::of(document);
    if (flags.contains("--json"))
        out << QJsonDocument(summary.toJson()).toJson(QJsonDocument::Compact) << "\n";
    else
        out << summary.toText();
    out.flush();
    return 0;
}

int runValidateCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments parsed;
    if (!app::cli::parseFileArguments(args, {}, {}, "stringsculpt-cli validate FILE", &parsed, err))
        return kExitInvalid;
    const QString& file = parsed.file;
    const model::SculptFile::ReadResult result = model::SculptFile::readFile(file);
    if (!result.ok) {
        for (const QString& problem : result.errors)
            err << file << ": " << problem << "\n";
        err.flush();
        return kExitInvalid;
    }
    out << file << ": valid (" << result.data.hoops.size() << " hoops, "
        << result.data.stringings.size() << " stringings)\n";
    out.flush();
    return 0;
}
