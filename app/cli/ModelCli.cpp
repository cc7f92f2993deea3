// ModelCli: the tables and the work of `stringsculpt-cli info` and `validate` (see ModelCli.h).
#include "ModelCli.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <model/SculptSummary.h>

#include <QJsonDocument>

namespace app::cli {

const CommandSpec& InfoCommand::spec() const {
    static const CommandSpec spec{
        .name = "info",
        .summary = "counts, total string length, bounding box",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options = {{.names = {"json"}, .help = "one JSON object instead of text"}},
        .exitStatus = "0 done, 2 bad input or usage",
    };
    return spec;
}

ExitCode InfoCommand::run(const Invocation& in) const {
    model::Document document;
    if (!loadOrReport(document, in.positional(), in.err()))
        return ExitCode::BadInput;
    const model::SculptSummary summary = model::SculptSummary::of(document);
    if (in.isSet("json"))
        in.out() << QJsonDocument(summary.toJson()).toJson(QJsonDocument::Compact) << "\n";
    else
        in.out() << summary.toText();
    return ExitCode::Ok;
}

const CommandSpec& ValidateCommand::spec() const {
    static const CommandSpec spec{
        .name = "validate",
        .summary = "exit 0 when valid, 2 with the errors",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .details = {"Prints \"FILE: valid (H hoops, S stringings)\", or every problem found, one "
                    "per line."},
        .exitStatus = "0 valid, 2 invalid, unreadable or bad usage",
    };
    return spec;
}

ExitCode ValidateCommand::run(const Invocation& in) const {
    const QString& file = in.positional();
    if (!readableOrReport(file, in.err()))
        return ExitCode::BadInput;
    const model::SculptFile::ReadResult result = model::SculptFile::readFile(file);
    if (!result.ok) {
        for (const QString& problem : result.errors)
            in.err() << file << ": " << problem << "\n";
        return ExitCode::BadInput;
    }
    in.out() << file << ": valid (" << result.data.hoops.size() << " hoops, "
             << result.data.stringings.size() << " stringings)\n";
    return ExitCode::Ok;
}

} // namespace app::cli

int runInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::InfoCommand(), args, out, err);
}

int runValidateCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::ValidateCommand(), args, out, err);
}
