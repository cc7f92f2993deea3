// PatternCli: `pattern` (see PatternCli.h).
#include "PatternCli.h"

#include <model/Document.h>
#include <model/PatternFormula.h>
#include <model/PatternLibrary.h>
#include <model/Patterns.h>
#include <model/SculptFile.h>
#include <model/commands/StringingCommands.h>

#include <QRegularExpression>

namespace app::cli {

namespace {

/// The formula's line with the error and a caret under its column (tabs kept so it lines up).
QString caretView(const QString& text, const model::FormulaError& error) {
    if (error.position < 0)
        return {};
    const QStringList lines = text.split(QLatin1Char('\n'));
    const QString line = lines.value(error.line - 1);
    QString pad;
    for (int k = 0; k < error.column - 1 && k < line.size(); ++k)
        pad += line[k] == QLatin1Char('\t') ? QLatin1Char('\t') : QLatin1Char(' ');
    return QStringLiteral("    %1\n    %2^\n").arg(line, pad);
}

ExitCode formulaFailed(const Invocation& in, const QString& text, const model::FormulaError& error,
                       const QString& what) {
    in.err() << "stringsculpt-cli pattern: " << what << ": " << error.toString() << "\n"
             << caretView(text, error);
    return ExitCode::BadInput;
}

bool parseParameters(const QString& text, QMap<QString, int>* out, QString* why) {
    if (text.isEmpty())
        return true;
    static const QRegularExpression item(QStringLiteral("^\\s*([A-Za-z_][A-Za-z0-9_]*)\\s*=\\s*"
                                                        "(-?\\d{1,10})\\s*$"));
    for (const QString& piece : text.split(QLatin1Char(','))) {
        const QRegularExpressionMatch m = item.match(piece);
        bool ok = false;
        const qlonglong value = m.hasMatch() ? m.captured(2).toLongLong(&ok) : 0;
        if (!m.hasMatch() || !ok || value < std::numeric_limits<int>::min() ||
            value > std::numeric_limits<int>::max()) {
            *why = QStringLiteral("--param needs KEY=INTEGER[,KEY=INTEGER…], not \"%1\"")
                       .arg(piece.trimmed());
            return false;
        }
        out->insert(m.captured(1), int(value));
    }
    return true;
}

bool parsePairs(const QString& text, std::vector<model::AnchorPair>* out, QString* why) {
    static const QRegularExpression item(QStringLiteral("^\\s*(\\d{1,9})\\s*:\\s*(\\d{1,9})\\s*$"));
    if (text.trimmed().isEmpty())
        return true; // no pairs: an empty drawn pattern
    const QStringList pieces = text.split(QLatin1Char(','));
    for (qsizetype k = 0; k < pieces.size(); ++k) {
        const QRegularExpressionMatch m = item.match(pieces[k]);
        if (!m.hasMatch()) {
            *why = QStringLiteral("--pairs needs FROM:TO[,FROM:TO…] (hole numbers from 0); pair "
                                  "%1 is \"%2\"")
                       .arg(k + 1)
                       .arg(pieces[k].trimmed());
            return false;
        }
        out->push_back({m.captured(1).toInt(), m.captured(2).toInt()});
    }
    if (out->size() > size_t(model::kMaxStringsPerStringing)) {
        *why = QStringLiteral("--pairs: more than %1 pairs").arg(model::kMaxStringsPerStringing);
        return false;
    }
    return true;
}

const model::Stringing* findStringing(const model::Document& document, const QString& id) {
    bool numeric = false;
    const qulonglong value = id.toULongLong(&numeric);
    for (const model::Stringing& s : document.stringings())
        if ((numeric && s.id.value == value) || (!numeric && s.name == id))
            return &s;
    return nullptr;
}

QString parametersText(const QMap<QString, int>& parameters) {
    QStringList list;
    for (auto it = parameters.begin(); it != parameters.end(); ++it)
        list << QStringLiteral("%1=%2").arg(it.key()).arg(it.value());
    return list.join(QLatin1Char(','));
}

void listPatterns(const Invocation& in, const model::PatternLibrary& library) {
    QTextStream& out = in.out();
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    out << "Built-in patterns:\n";
    for (const QString& name : registry.names()) {
        const model::PatternDefinition* def = registry.find(name);
        out << "  " << name << " — " << def->displayName << ": " << def->description << "\n";
        for (const model::PatternParameter& p : def->parameters)
            out << "      parameter " << p.key << " (" << p.label << "), default " << p.defaultValue
                << ", in [" << p.minimum << ", " << p.maximum << "]\n";
        const QString formula = model::builtInFormula(name);
        if (!formula.isEmpty()) {
            out << "      formula:\n";
            for (const QString& line : formula.trimmed().split(QLatin1Char('\n')))
                out << "        " << line << "\n";
        }
    }
    QStringList problems;
    const QList<model::LibraryPattern> entries = library.entries(&problems);
    out << "Library patterns (" << library.directory() << "):";
    out << (entries.isEmpty() ? " none\n" : "\n");
    for (const model::LibraryPattern& p : entries) {
        out << "  " << p.name << " — ";
        switch (p.spec.kind) {
        case model::PatternKind::BuiltIn:
            out << "built-in " << p.spec.name;
            break;
        case model::PatternKind::Formula:
            out << "formula";
            break;
        case model::PatternKind::Drawn:
            out << "drawn, " << p.spec.pairs.size() << " pairs";
            break;
        }
        if (!p.spec.parameters.isEmpty())
            out << " (" << parametersText(p.spec.parameters) << ")";
        if (!p.description.isEmpty())
            out << ": " << p.description;
        out << "\n";
        if (p.spec.kind == model::PatternKind::Formula) {
            const model::PatternFormula f = model::PatternFormula::parse(p.spec.formula);
            for (const model::FormulaParameter& parameter : f.parameters())
                out << "      parameter " << parameter.key << " in " << parameter.rangeText
                    << (parameter.defaultIsConstant
                            ? QStringLiteral(", default %1").arg(parameter.defaultValue)
                            : QString())
                    << "\n";
            out << "      formula:\n";
            for (const QString& line : p.spec.formula.trimmed().split(QLatin1Char('\n')))
                out << "        " << line << "\n";
        }
    }
    for (const QString& problem : problems)
        in.warn(QStringLiteral("skipped %1").arg(problem));
}

} // namespace

const CommandSpec& PatternCommand::spec() const {
    static const CommandSpec spec{
        .name = "pattern",
        .summary = "sets a stringing's pattern (formula, drawn pairs, built-in or library), or "
                   "lists the patterns",
        .positional = {.name = "FILE", .help = "the .sculpt file", .required = false},
        .options =
            {
                {.names = {"stringing"},
                 .valueName = "ID",
                 .help = "the stringing to change: its id or its name"},
                {.names = {"formula"},
                 .valueName = "TEXT",
                 .help = "a formula pattern, e.g. \"j = (2*i) mod m\" (docs/PATTERNS.md)",
                 .group = "rule"},
                {.names = {"pairs"},
                 .valueName = "LIST",
                 .help = "a drawn pattern: FROM:TO hole pairs, e.g. \"0:1,2:3,5:5\"",
                 .group = "rule"},
                {.names = {"name"},
                 .valueName = "NAME",
                 .help = "a built-in pattern or one of the library",
                 .group = "rule"},
                {.names = {"param"},
                 .valueName = "K=V[,K=V…]",
                 .help = "the pattern's integer parameters, e.g. k=3 or k=3,s=2"},
                {.names = {"out"}, .valueName = "OUT", .help = "where to write the document"},
                {.names = {"save-as"},
                 .valueName = "NAME",
                 .help = "also save the pattern in the library under NAME"},
                {.names = {"library-dir"},
                 .valueName = "DIR",
                 .help = "the pattern library's folder (default: $STRINGSCULPT_PATTERN_DIR, else "
                         "the user's data folder)"},
                {.names = {"list"},
                 .help = "list the built-in patterns (parameters, formula) and the library's"},
            },
        .details = {"With FILE: --stringing, one of --formula, --pairs and --name, and --out are "
                    "needed; the pattern is checked for the stringing's sectors before anything "
                    "is written. A bad formula is printed with a caret under the place of the "
                    "error. Without FILE: --list, or --save-as with --formula, --pairs or --name "
                    "to add a pattern to the library."},
        .exitStatus = "0 done, 1 cannot write, 2 bad input or usage (a bad formula; nothing "
                      "written)",
    };
    return spec;
}

ExitCode PatternCommand::run(const Invocation& in) const {
    const model::PatternLibrary library(in.isSet("library-dir")
                                            ? in.value("library-dir")
                                            : model::PatternLibrary::defaultDirectory());
    const bool hasFile = !in.positional().isEmpty();
    const bool hasRule = in.isSet("formula") || in.isSet("pairs") || in.isSet("name");
    if (in.isSet("list")) {
        if (hasFile || hasRule || in.isSet("stringing") || in.isSet("out") || in.isSet("save-as"))
            return in.usageError("--list takes no FILE and no other option but --library-dir");
        listPatterns(in, library);
        return ExitCode::Ok;
    }
    if (!hasRule)
        return in.usageError("give --formula, --pairs or --name (or --list)");
    if (hasFile && (!in.isSet("stringing") || !in.isSet("out")))
        return in.usageError("with FILE, --stringing and --out are needed");
    if (!hasFile && (in.isSet("stringing") || in.isSet("out")))
        return in.usageError("--stringing and --out need FILE");
    if (!hasFile && !in.isSet("save-as"))
        return in.usageError("give FILE (with --stringing and --out) or --save-as");

    QMap<QString, int> parameters;
    QString why;
    if (!parseParameters(in.value("param"), &parameters, &why))
        return in.usageError(why);

    // The pattern.
    model::PatternSpec spec;
    const QString saveAs = in.value("save-as").trimmed();
    if (in.isSet("formula")) {
        spec.kind = model::PatternKind::Formula;
        spec.name = saveAs.isEmpty() ? QStringLiteral("custom") : saveAs;
        spec.formula = in.value("formula");
        model::FormulaError error;
        model::PatternFormula::parse(spec.formula, &error);
        if (error.isError())
            return formulaFailed(in, spec.formula, error, QStringLiteral("bad formula"));
        spec.parameters = parameters;
    } else if (in.isSet("pairs")) {
        spec.kind = model::PatternKind::Drawn;
        spec.name = saveAs.isEmpty() ? QStringLiteral("custom") : saveAs;
        if (!parsePairs(in.value("pairs"), &spec.pairs, &why))
            return in.usageError(why);
        if (!parameters.isEmpty())
            return in.usageError("--param: a drawn pattern has no parameters");
    } else {
        const QString name = in.value("name");
        const model::PatternRegistry& registry = model::PatternRegistry::instance();
        if (registry.find(name)) {
            spec.name = name;
        } else {
            QStringList problems;
            bool found = false;
            for (const model::LibraryPattern& p : library.entries(&problems)) {
                if (p.name == name) {
                    spec = p.spec;
                    found = true;
                    break;
                }
            }
            if (!found)
                return in.fail(ExitCode::BadInput,
                               QStringLiteral("no pattern \"%1\": not built in (%2) and not in "
                                              "the library (%3); see pattern --list")
                                   .arg(name, registry.names().join(", "), library.directory()));
        }
        for (auto it = parameters.begin(); it != parameters.end(); ++it)
            spec.parameters.insert(it.key(), it.value());
    }
    if (const QString problem = model::PatternRegistry::instance().check(spec); !problem.isEmpty())
        return in.fail(ExitCode::BadInput, QStringLiteral("bad pattern: %1").arg(problem));

    // Applied to the stringing, checked for its sectors, written.
    if (hasFile) {
        model::Document document;
        if (!loadOrReport(document, in.positional(), in.err()))
            return ExitCode::BadInput;
        const model::Stringing* stringing = findStringing(document, in.value("stringing"));
        if (!stringing)
            return in.fail(ExitCode::BadInput,
                           QStringLiteral("%1: no stringing with id or name \"%2\"")
                               .arg(in.positional(), in.value("stringing")));
        const model::StringingId id = stringing->id;
        const model::Sector* from = document.sector(stringing->from);
        const model::Sector* to = document.sector(stringing->to);
        const int n = from ? from->anchorCount : 0, m = to ? to->anchorCount : 0;
        const model::PatternEvaluation evaluation = model::evaluatePattern(spec, n, m);
        if (evaluation.error.isError()) {
            if (spec.kind == model::PatternKind::Formula)
                return formulaFailed(
                    in, spec.formula, evaluation.error,
                    QStringLiteral("the formula fails for %1 and %2 holes").arg(n).arg(m));
            return in.fail(ExitCode::BadInput, evaluation.error.toString());
        }
        if (evaluation.skippedPairs > 0)
            in.warn(QStringLiteral("%1 pair(s) lie outside the sectors' %2 and %3 holes: kept in "
                                   "the file, not strung")
                        .arg(evaluation.skippedPairs)
                        .arg(n)
                        .arg(m));
        auto* command = new model::SetStringingPatternCommand(document, id, spec);
        if (!command->problems().isEmpty()) {
            const QString problems = command->problems().join("; ");
            delete command;
            return in.fail(ExitCode::BadInput, problems);
        }
        document.undoStack().push(command);
        QString error;
        if (!model::SculptFile::writeFile(in.value("out"), document.data(), &error))
            return in.fail(ExitCode::Failed, error);
        const model::Stringing* changed = document.stringing(id);
        in.out() << (changed->name.isEmpty() ? QStringLiteral("stringing %1").arg(id.value)
                                             : changed->name)
                 << ": " << model::patternLabel(changed->pattern) << ", " << evaluation.pairs.size()
                 << " strings -> " << in.value("out") << "\n";
    }
    if (!saveAs.isEmpty()) {
        model::LibraryPattern pattern{saveAs, QString(), spec};
        model::PatternLibrary writable(library.directory());
        QString error;
        if (!writable.save(pattern, &error))
            return in.fail(ExitCode::Failed, error);
        in.out() << "saved \"" << saveAs << "\" in " << library.directory() << "\n";
    }
    return ExitCode::Ok;
}

} // namespace app::cli

int runPatternCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::PatternCommand(), args, out, err);
}
