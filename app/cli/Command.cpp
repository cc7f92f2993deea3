// Command: the table-driven parser, synopsis and help of every subcommand (see Command.h).
#include "Command.h"

#include <model/Document.h>

#include <QCommandLineParser>
#include <QFileInfo>

#include <algorithm>
#include <cmath>

namespace app::cli {

namespace {

/// The control characters of a message that quotes the command line (a newline, a tab, a NUL in
/// an argument) shown as escapes, so that the message stays one line (a fuzz_cli finding: an
/// argument with a newline broke "unexpected argument '…'" in two).
QString printable(const QString& text) {
    QString out;
    out.reserve(text.size());
    for (const QChar c : text) {
        const char16_t u = c.unicode();
        if (u == u'\n')
            out += QStringLiteral("\\n");
        else if (u == u'\r')
            out += QStringLiteral("\\r");
        else if (u == u'\t')
            out += QStringLiteral("\\t");
        else if (u < 0x20 || u == 0x7f || (u >= 0x80 && u < 0xa0) || u == 0x2028 || u == 0x2029)
            out += QStringLiteral("\\u%1").arg(unsigned(u), 4, 16, QLatin1Char('0'));
        else
            out += c;
    }
    return out;
}

QString dashed(const QString& name) {
    return (name.size() == 1 ? QStringLiteral("-") : QStringLiteral("--")) + name;
}

QString optionText(const Option& o) {
    return o.valueName.isEmpty() ? dashed(o.name()) : dashed(o.name()) + ' ' + o.valueName;
}

/// The synopsis as tokens that wrapping never splits: the name, the positional, one per option
/// (or per group of alternatives).
QStringList synopsisTokens(const CommandSpec& spec) {
    QStringList tokens{spec.name};
    if (!spec.positional.name.isEmpty())
        tokens << (spec.positional.required ? spec.positional.name
                                            : '[' + spec.positional.name + ']');
    for (size_t i = 0; i < spec.options.size(); ++i) {
        const Option& o = spec.options[i];
        if (o.group.isEmpty()) {
            tokens << (o.required ? optionText(o) : '[' + optionText(o) + ']');
            continue;
        }
        if (i > 0 && spec.options[i - 1].group == o.group)
            continue; // already written with the group's first option
        QStringList alternatives;
        for (size_t k = i; k < spec.options.size() && spec.options[k].group == o.group; ++k)
            alternatives << optionText(spec.options[k]);
        tokens << '[' + alternatives.join(QStringLiteral(" | ")) + ']';
    }
    return tokens;
}

QString canonicalName(const CommandSpec& spec, const QString& used) {
    for (const Option& o : spec.options)
        if (o.names.contains(used))
            return o.name();
    return used;
}

void printUsage(const CommandSpec& spec, const QString& why, QTextStream& err) {
    err << "usage: stringsculpt-cli " << synopsis(spec) << " (" << why << ")\n";
    err.flush();
}

} // namespace

const Option* CommandSpec::option(const QString& name) const {
    for (const Option& o : options)
        if (o.names.contains(name))
            return &o;
    return nullptr;
}

QString synopsis(const CommandSpec& spec) {
    return synopsisTokens(spec).join(' ');
}

QString wordWrap(const QString& text, int width, int indent, int firstColumn) {
    QString result;
    QString line;
    int column = firstColumn;
    for (const QString& word : text.split(' ', Qt::SkipEmptyParts)) {
        if (!line.isEmpty() && column + line.size() + 1 + word.size() > width) {
            result += line + '\n' + QString(indent, ' ');
            line.clear();
            column = indent;
        }
        if (!line.isEmpty())
            line += ' ';
        line += word;
    }
    return result + line;
}

QString wrappedSynopsis(const CommandSpec& spec, const QString& prefix, int width, int indent) {
    QString text;
    QString line = prefix;
    bool empty = true; // nothing but the prefix or the indent on this line yet
    for (const QString& token : synopsisTokens(spec)) {
        if (!empty && line.size() + 1 + token.size() > width) {
            text += line + '\n';
            line = QString(indent, ' ');
            empty = true;
        }
        if (!empty)
            line += ' ';
        line += token;
        empty = false;
    }
    return text + line;
}

QString helpText(const CommandSpec& spec) {
    constexpr int kWidth = 100;
    const QString usage = QStringLiteral("Usage: stringsculpt-cli ");
    QString text = wrappedSynopsis(spec, usage, kWidth, usage.size()) + "\n\n";
    text += wordWrap(spec.summary, kWidth) + "\n";

    std::vector<std::pair<QString, QString>> rows; // left column, help
    if (!spec.positional.name.isEmpty())
        rows.emplace_back(spec.positional.name,
                          spec.positional.help + (spec.positional.required
                                                      ? QString()
                                                      : QStringLiteral(" (optional)")));
    const size_t arguments = rows.size();
    for (const Option& o : spec.options) {
        QStringList names;
        for (const QString& n : o.names)
            names << dashed(n);
        QString left = names.join(QStringLiteral(", "));
        if (!o.valueName.isEmpty())
            left += ' ' + o.valueName;
        QString help = o.help;
        if (o.required)
            help += QStringLiteral(" (required)");
        rows.emplace_back(left, help);
    }
    rows.emplace_back(QStringLiteral("-h, --help"), QStringLiteral("this help"));
    int column = 0;
    for (const auto& [left, help] : rows)
        column = std::max(column, static_cast<int>(left.size()));
    column = std::min(column, 30) + 4;
    for (size_t i = 0; i < rows.size(); ++i) {
        if (i == 0 && arguments > 0)
            text += QStringLiteral("\nArguments:\n");
        if (i == arguments)
            text += QStringLiteral("\nOptions:\n");
        const QString left = "  " + rows[i].first;
        text += left.size() + 2 > column ? left + '\n' + QString(column, ' ')
                                         : left.leftJustified(column);
        text += wordWrap(rows[i].second, kWidth, column, column) + '\n';
    }
    if (!spec.details.isEmpty())
        text += '\n' + wordWrap(spec.details.join(' '), kWidth) + '\n';
    if (!spec.exitStatus.isEmpty())
        text +=
            '\n' + wordWrap(QStringLiteral("Exit status: %1.").arg(spec.exitStatus), kWidth) + '\n';
    return text;
}

bool parseArguments(const CommandSpec& spec, const QStringList& args, ParsedArguments* parsed,
                    QString* why) {
    auto refuse = [why](const QString& text) {
        *why = printable(text);
        return false;
    };
    QCommandLineParser parser;
    parser.setSingleDashWordOptionMode(QCommandLineParser::ParseAsCompactedShortOptions);
    std::vector<QCommandLineOption> options;
    options.reserve(spec.options.size());
    for (const Option& o : spec.options) {
        options.emplace_back(o.names, o.help, o.valueName);
        parser.addOption(options.back());
    }
    const QCommandLineOption help(QStringList{QStringLiteral("h"), QStringLiteral("help")},
                                  QStringLiteral("this help"));
    parser.addOption(help);
    if (!parser.parse(QStringList{QStringLiteral("stringsculpt-cli")} + args)) {
        const QStringList unknown = parser.unknownOptionNames();
        if (!unknown.isEmpty())
            return refuse(QStringLiteral("unknown option '%1'").arg(dashed(unknown.first())));
        QString text = parser.errorText().trimmed();
        if (text.endsWith('.'))
            text.chop(1);
        if (!text.isEmpty())
            text[0] = text[0].toLower();
        return refuse(text.isEmpty() ? QStringLiteral("cannot parse the arguments") : text);
    }
    if (parser.isSet(help)) {
        parsed->help = true;
        return true;
    }
    // Each option at most once (an alias counts as its option).
    QStringList seen;
    for (const QString& used : parser.optionNames()) {
        const QString name = canonicalName(spec, used);
        if (seen.contains(name))
            return refuse(QStringLiteral("%1 is given twice").arg(dashed(name)));
        seen << name;
    }
    const QStringList positional = parser.positionalArguments();
    if (spec.positional.name.isEmpty() && !positional.isEmpty())
        return refuse(QStringLiteral("unexpected argument '%1'").arg(positional.first()));
    if (positional.size() > 1)
        return refuse(QStringLiteral("unexpected argument '%1' (one %2 at a time)")
                          .arg(positional[1], spec.positional.name));
    if (!spec.positional.name.isEmpty() && spec.positional.required && positional.isEmpty())
        return refuse(QStringLiteral("%1 is required").arg(spec.positional.name));
    QMap<QString, QString> groupMember; // group -> the option given
    for (size_t i = 0; i < spec.options.size(); ++i) {
        const Option& o = spec.options[i];
        const bool given = parser.isSet(options[i]);
        if (!given) {
            if (o.required)
                return refuse(QStringLiteral("%1 is required").arg(optionText(o)));
            continue;
        }
        if (!o.group.isEmpty()) {
            if (groupMember.contains(o.group))
                return refuse(QStringLiteral("%1 and %2 cannot be given together")
                                  .arg(dashed(groupMember.value(o.group)), dashed(o.name())));
            groupMember.insert(o.group, o.name());
        }
        if (o.valueName.isEmpty())
            parsed->flags << o.name();
        else
            parsed->values.insert(o.name(), parser.value(options[i]));
    }
    parsed->positional = positional.value(0);
    return true;
}

Invocation::Invocation(const CommandSpec& spec, ParsedArguments parsed, QTextStream& out,
                       QTextStream& err)
    : spec_(spec), parsed_(std::move(parsed)), out_(out), err_(err) {}

bool Invocation::declared(const QString& name) const {
    if (spec_.option(name))
        return true;
    err_ << "stringsculpt-cli " << spec_.name << ": internal error: option '--" << name
         << "' is not in the command's table\n";
    err_.flush();
    return false;
}

bool Invocation::isSet(const QString& name) const {
    if (!declared(name))
        return false;
    const QString canonical = spec_.option(name)->name();
    return parsed_.flags.contains(canonical) || parsed_.values.contains(canonical);
}

QString Invocation::value(const QString& name) const {
    if (!declared(name))
        return {};
    return parsed_.values.value(spec_.option(name)->name());
}

ExitCode Invocation::usageError(const QString& why) const {
    printUsage(spec_, why, err_);
    return ExitCode::Usage;
}

ExitCode Invocation::fail(ExitCode code, const QString& message) const {
    err_ << "stringsculpt-cli " << spec_.name << ": " << printable(message) << "\n";
    err_.flush();
    return code;
}

void Invocation::warn(const QString& message) const {
    err_ << "stringsculpt-cli " << spec_.name << ": warning: " << printable(message) << "\n";
    err_.flush();
}

bool Invocation::number(const QString& name, double low, double high, double* target) const {
    if (!isSet(name))
        return true;
    bool ok = false;
    const double v = value(name).toDouble(&ok);
    if (ok && std::isfinite(v) && v >= low && v <= high) {
        *target = v;
        return true;
    }
    fail(ExitCode::Usage, QStringLiteral("--%1 needs a number from %2 to %3, not '%4'")
                              .arg(name)
                              .arg(low)
                              .arg(high)
                              .arg(value(name)));
    return false;
}

bool Invocation::quantity(const QString& name, double low, double high, const QString& what,
                          double* target) const {
    if (!isSet(name))
        return true;
    bool ok = false;
    const double v = value(name).toDouble(&ok);
    if (ok && std::isfinite(v) && v >= low && v <= high) {
        *target = v;
        return true;
    }
    fail(ExitCode::Usage, QStringLiteral("--%1 '%2' is not %3 (%4..%5)")
                              .arg(name, value(name), what)
                              .arg(low)
                              .arg(high));
    return false;
}

bool Invocation::integer(const QString& name, int low, int high, int* target) const {
    if (!isSet(name))
        return true;
    bool ok = false;
    const int v = value(name).toInt(&ok);
    if (ok && v >= low && v <= high) {
        *target = v;
        return true;
    }
    fail(ExitCode::Usage, QStringLiteral("--%1 needs a whole number from %2 to %3, not '%4'")
                              .arg(name)
                              .arg(low)
                              .arg(high)
                              .arg(value(name)));
    return false;
}

int runCommand(const Command& command, const QStringList& args, QTextStream& out,
               QTextStream& err) {
    const CommandSpec& spec = command.spec();
    ParsedArguments parsed;
    QString why;
    if (!parseArguments(spec, args, &parsed, &why)) {
        printUsage(spec, why, err);
        return toInt(ExitCode::Usage);
    }
    if (parsed.help) {
        out << helpText(spec);
        out.flush();
        return toInt(ExitCode::Ok);
    }
    const Invocation invocation(spec, std::move(parsed), out, err);
    const ExitCode code = command.run(invocation);
    out.flush();
    err.flush();
    return toInt(code);
}

bool readableOrReport(const QString& file, QTextStream& err) {
    const QFileInfo info(file);
    QString why;
    if (!info.exists())
        why = QStringLiteral("no such file");
    else if (info.isDir() || !info.isReadable())
        why = QStringLiteral("not a readable file");
    if (why.isEmpty())
        return true;
    err << printable(file) << ": cannot open: " << printable(why) << "\n";
    err.flush();
    return false;
}

bool loadOrReport(model::Document& document, const QString& file, QTextStream& err) {
    if (!readableOrReport(file, err))
        return false;
    QString error;
    if (document.load(file, &error))
        return true;
    const QStringList problems = error.split('\n', Qt::SkipEmptyParts);
    QString first = problems.value(0, QStringLiteral("not a sculpture file"));
    if (first.startsWith(QLatin1String("cannot open: ")))
        first = first.mid(13);
    err << printable(file) << ": cannot open: " << printable(first);
    if (problems.size() > 1)
        err << " (and " << problems.size() - 1 << " more problems; see stringsculpt-cli validate)";
    err << "\n";
    err.flush();
    return false;
}

} // namespace app::cli
