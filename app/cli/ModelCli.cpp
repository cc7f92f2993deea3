// ModelCli: argument handling and output of `stringsculpt-cli info` and `validate` (see ModelCli.h).
#include "ModelCli.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <model/SculptSummary.h>

#include <QJsonDocument>

namespace {

constexpr int kExitInvalid = 2;

/// The one FILE argument (plus allowed flags); prints usage and returns false otherwise.
bool parseFileArgument(const QStringList& args, const QStringList& flags, const QString& usage, QString* file,
                       QStringList* setFlags, QTextStream& err)
{
    for (const QString& arg : args) {
        if (flags.contains(arg)) {
            *setFlags << arg;
        } else if (arg.startsWith("--") || !file->isEmpty()) {
            err << "usage: " << usage << "\n";
            return false;
        } else {
            *file = arg;
        }
    }
    if (file->isEmpty()) {
        err << "usage: " << usage << "\n";
        return false;
    }
    return true;
}

} // namespace

int runInfoCommand(const QStringList& args, QTextStream& out, QTextStream& err)
{
    QString file;
    QStringList flags;
    if (!parseFileArgument(args, {"--json"}, "stringsculpt-cli info FILE [--json]", &file, &flags, err))
        return kExitInvalid;
    model::Document document;
    QString error;
    if (!document.load(file, &error)) {
        for (const QString& problem : error.split('\n')) err << file << ": " << problem << "\n";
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

int runValidateCommand(const QStringList& args, QTextStream& out, QTextStream& err)
{
    QString file;
    QStringList flags;
    if (!parseFileArgument(args, {}, "stringsculpt-cli validate FILE", &file, &flags, err)) return kExitInvalid;
    const model::SculptFile::ReadResult result = model::SculptFile::readFile(file);
    if (!result.ok) {
        for (const QString& problem : result.errors) err << file << ": " << problem << "\n";
        err.flush();
        return kExitInvalid;
    }
    out << file << ": valid (" << result.data.hoops.size() << " hoops, " << result.data.stringings.size()
        << " stringings)\n";
    out.flush();
    return 0;
}
