// Command: what every stringsculpt-cli subcommand is. A command declares its arguments once, in a
// table (CommandSpec: the positional argument and the options, each with its value name and help);
// the parser (QCommandLineParser underneath), the synopsis, `stringsculpt-cli help NAME` and
// `NAME --help` are all generated from that table, so they cannot disagree. One ExitCode for every
// command, one way to word a usage error and one way to report a file that cannot be loaded.
// Qt Core only (this is the headless CLI library, stringsculpt_cli: no Widgets, no VTK).
#pragma once

#include <QMap>
#include <QString>
#include <QStringList>
#include <QTextStream>

#include <vector>

namespace model {
class Document;
}

namespace app::cli {

/// The exit status of every command (README "Exit status", docs/ARCHITECTURE.md).
enum class ExitCode : int {
    Ok = 0,       ///< done (check: stable)
    Failed = 1,   ///< the work failed: cannot write, no server answered, hooks cannot fix it…
    Unstable = 1, ///< check: the sculpture does not hold (the command itself worked)
    Usage = 2,    ///< bad usage: unknown option, missing argument, a value out of range
    BadInput = 2, ///< an input that cannot be used: a missing, unreadable or invalid file
};

constexpr int toInt(ExitCode code) {
    return static_cast<int>(code);
}

/// One option of a command, written `--name VALUE` (or `--name` when valueName is empty).
struct Option {
    QStringList names{}; ///< without the dashes; the first is shown, the others are aliases
    QString valueName{}; ///< "PATH", "iso|front|top|side"…; empty: an on/off flag
    QString help{};      ///< one line for `help NAME`
    bool required = false;
    QString group{}; ///< options sharing a group are alternatives: at most one, shown [--a | --b]

    QString name() const { return names.value(0); }
};

/// The positional argument (at most one): FILE, MESH… An empty name: the command takes none.
struct Positional {
    QString name{};
    QString help{};
    bool required = true;
};

struct CommandSpec {
    QString name{};    ///< "check"
    QString summary{}; ///< one line: what it does (the overall help prints it under the synopsis)
    Positional positional{};
    std::vector<Option> options{};
    QStringList details{}; ///< more text for `help NAME` (output, limits…), joined and wrapped
    QString exitStatus{};  ///< "0 stable, 1 unstable, 2 bad input or usage"
    bool needsGuiApplication = false; ///< paints (fonts): runs under a QGuiApplication

    const Option* option(const QString& name) const;
};

/// "check FILE [--json] [--simulate SECONDS]": one line, in the table's order.
QString synopsis(const CommandSpec& spec);
/// `prefix` and the synopsis, broken into lines of at most `width` columns, continuation lines
/// indented by `indent` spaces (a token, such as "[--view iso|front|top|side]", is never split).
QString wrappedSynopsis(const CommandSpec& spec, const QString& prefix, int width, int indent);
/// The words of `text` on lines of at most `width` columns; the first line starts at column
/// `firstColumn` (what precedes it is the caller's), the others with `indent` spaces.
QString wordWrap(const QString& text, int width, int indent = 0, int firstColumn = 0);
/// `stringsculpt-cli help NAME` / `NAME --help`: usage, summary, arguments, options, exit status.
QString helpText(const CommandSpec& spec);

/// What the parser found: the positional argument and the options given (by their first name).
struct ParsedArguments {
    QString positional;
    QMap<QString, QString> values; ///< valued options
    QStringList flags;             ///< flags given
    bool help = false;             ///< -h / --help
};

/// Parses args (what follows the command name) against the table. On a usage error (an unknown
/// option, a missing value, an option given twice, a second positional argument, a missing required
/// option or positional, two options of one group) returns false with `why` (one line).
bool parseArguments(const CommandSpec& spec, const QStringList& args, ParsedArguments* parsed,
                    QString* why);

/// A parsed command line as the command's run() sees it, with the streams and the one way to
/// report.
class Invocation {
public:
    Invocation(const CommandSpec& spec, ParsedArguments parsed, QTextStream& out, QTextStream& err);

    const CommandSpec& spec() const { return spec_; }
    const QString& positional() const { return parsed_.positional; }
    /// A flag or a valued option given. `name` must be one of the table's (checked: an undeclared
    /// name is a programming error, reported on stderr and treated as not given).
    bool isSet(const QString& name) const;
    /// A valued option's value (empty when not given).
    QString value(const QString& name) const;
    QTextStream& out() const { return out_; }
    QTextStream& err() const { return err_; }

    /// "usage: stringsculpt-cli SYNOPSIS (WHY)" on stderr; ExitCode::Usage. For what the table
    /// cannot say itself (two options that do not go together…); the parser reports the rest.
    ExitCode usageError(const QString& why) const;
    /// "stringsculpt-cli NAME: MESSAGE" on stderr; returns `code`.
    ExitCode fail(ExitCode code, const QString& message) const;
    /// "stringsculpt-cli NAME: warning: MESSAGE" on stderr.
    void warn(const QString& message) const;

    /// Optional numeric options: true when not given or a number in [low, high] (written to
    /// *target); otherwise false, and "stringsculpt-cli NAME: --OPTION needs …" has been reported.
    bool number(const QString& name, double low, double high, double* target) const;
    bool integer(const QString& name, int low, int high, int* target) const;
    /// As number(), worded for a physical quantity: "--OPTION 'TEXT' is not WHAT (LOW..HIGH)",
    /// e.g. what = "a length in mm".
    bool quantity(const QString& name, double low, double high, const QString& what,
                  double* target) const;

private:
    bool declared(const QString& name) const;

    const CommandSpec& spec_;
    ParsedArguments parsed_;
    QTextStream& out_;
    QTextStream& err_;
};

/// One subcommand: its table and its work.
class Command {
public:
    virtual ~Command() = default;
    virtual const CommandSpec& spec() const = 0;
    virtual ExitCode run(const Invocation& invocation) const = 0;
};

/// Parses args against the command's table, prints its help for --help, reports usage errors,
/// runs it. What the dispatcher does for `stringsculpt-cli NAME args…`; the tests call it too.
int runCommand(const Command& command, const QStringList& args, QTextStream& out, QTextStream& err);

/// Loads `file` into `document`. On failure prints one line to err and returns false (the caller
/// exits with ExitCode::BadInput), the document untouched:
///   "FILE: cannot open: no such file" / "…: not a readable file" / "…: <first problem>
///   (and N more problems; see stringsculpt-cli validate)". The one way every command words it.
bool loadOrReport(model::Document& document, const QString& file, QTextStream& err);

/// The same first check loadOrReport makes (missing, a folder, unreadable), for commands that
/// read the file otherwise (validate): false with the same one line on err.
bool readableOrReport(const QString& file, QTextStream& err);

} // namespace app::cli
