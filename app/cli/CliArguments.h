// CliArguments: the argument shape most stringsculpt-cli subcommands share — one FILE, on/off
// flags ("--json") and options with a value ("--out PATH"), each at most once.
#pragma once

#include <QMap>
#include <QString>
#include <QStringList>
#include <QTextStream>

namespace model {
class Document;
}

namespace app::cli {

struct FileArguments {
    QString file;
    QStringList flags;             // the flags given, in order
    QMap<QString, QString> values; // option -> value
};

/// Parses args against the allowed flags and valued options. On anything else (an unknown
/// option, a second FILE, a missing FILE or value, an option given twice) prints
/// "usage: <usage>" to err and returns false.
bool parseFileArguments(const QStringList& args, const QStringList& flags,
                        const QStringList& valued, const QString& usage, FileArguments* parsed,
                        QTextStream& err);

/// Loads `file` into `document`; on failure prints "FILE: <first problem>" to err and returns false
/// (the caller exits with 2, bad input). The one way the subcommands report an unreadable file.
bool loadOrReport(model::Document& document, const QString& file, QTextStream& err);

} // namespace app::cli
