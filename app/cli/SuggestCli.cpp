// SuggestCli: the table, the work and the output of `stringsculpt-cli suggest` (see SuggestCli.h).
#include "SuggestCli.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <physics/SuggestHooks.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace app::cli {

namespace {

QJsonArray vec(const Eigen::Vector3d& v) {
    return QJsonArray{v.x(), v.y(), v.z()};
}

QJsonObject hookJson(const model::Hook& h, const model::Document& document) {
    return QJsonObject{{"id", static_cast<qint64>(h.id.value)},
                       {"name", h.name},
                       {"hoop_id", static_cast<qint64>(h.hoop.value)},
                       {"position_mm", vec(h.position)},
                       {"local_point_mm", vec(h.localPoint)},
                       {"tie_point_mm", vec(document.hoopTransform(h.hoop) * h.localPoint)},
                       {"length_mm", h.lengthMm}};
}

QString kindName(physics::HookChange::Kind k) {
    switch (k) {
    case physics::HookChange::Kind::Added:
        return QStringLiteral("added");
    case physics::HookChange::Kind::Moved:
        return QStringLiteral("moved");
    case physics::HookChange::Kind::Lengthened:
        return QStringLiteral("length");
    }
    return {};
}

} // namespace

const CommandSpec& SuggestCommand::spec() const {
    static const CommandSpec spec{
        .name = "suggest",
        .summary = "\"make it hang\": changes only hooks (moves, re-ties, up to K new) so that it "
                   "hangs as drawn and is stable",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "FIXED.sculpt",
                 .help = "where to write the fixed design (also when it already held)",
                 .required = true},
                {.names = {"json"}, .help = "one JSON object instead of text"},
                {.names = {"max-new-hooks"},
                 .valueName = "K",
                 .help = "add at most K new hooks, 0..100; default 3"},
            },
        .details = {"Parts and strings are never changed. When hooks cannot do it, the cause and "
                    "the change",
                    "that would are printed and nothing is written."},
        .exitStatus = "0 written, 1 hooks cannot do it, 2 bad input or usage",
    };
    return spec;
}

ExitCode SuggestCommand::run(const Invocation& in) const {
    QTextStream& out = in.out();
    physics::SuggestHooksOptions options;
    if (in.isSet("max-new-hooks")) {
        bool ok = false;
        options.maxNewHooks = in.value("max-new-hooks").toInt(&ok);
        if (!ok || options.maxNewHooks < 0 || options.maxNewHooks > 100)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--max-new-hooks needs a whole number from 0 to 100"));
    }
    const QString& file = in.positional();
    model::Document document;
    if (!loadOrReport(document, file, in.err()))
        return ExitCode::BadInput;

    const physics::SuggestHooksResult r = physics::suggestHooks(document, options);
    const QString outPath = in.value("out");
    bool written = false;
    if (r.ok) {
        QString error;
        if (!model::SculptFile::writeFile(outPath, r.data, &error))
            return in.fail(ExitCode::Failed,
                           QStringLiteral("cannot write '%1': %2").arg(outPath, error));
        written = true;
    }

    if (in.isSet("json")) {
        QJsonObject o;
        o["file"] = QFileInfo(file).fileName();
        o["out"] = outPath;
        o["ok"] = r.ok;
        o["changed"] = r.changed;
        o["written"] = written;
        o["message"] = r.message;
        o["new_hooks"] = r.newHooks;
        QJsonArray changes;
        model::Document fixed;
        if (r.ok)
            fixed.reset(r.data);
        for (const physics::HookChange& c : r.changes) {
            QJsonObject j{
                {"kind", kindName(c.kind)}, {"text", c.text}, {"hook", hookJson(c.after, fixed)}};
            if (c.kind != physics::HookChange::Kind::Added)
                j["before"] = hookJson(c.before, document);
            changes.append(j);
        }
        o["changes"] = changes;
        o["cause"] =
            r.cause ? QJsonValue(physics::causeId(*r.cause)) : QJsonValue(QJsonValue::Null);
        o["text"] = r.causeText;
        o["suggestion"] = r.suggestion;
        o["before"] = QJsonObject{{"headline", r.before.headline}, {"stable", r.before.stable}};
        o["after"] = QJsonObject{{"headline", r.after.headline}, {"stable", r.after.stable}};
        out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
    } else if (r.ok) {
        out << (r.changed ? "FIXED: " : "UNCHANGED: ") << r.message << " (wrote " << outPath
            << ")\n";
        for (const physics::HookChange& c : r.changes)
            out << "  " << c.text << "\n";
        out << "Before: " << r.before.headline << "\n";
        out << "After: " << r.after.headline << "\n";
    } else {
        out << "CANNOT FIX WITH HOOKS: " << r.message << "\n";
        if (r.cause)
            out << "Cause: " << physics::causeId(*r.cause) << "\n";
        if (!r.causeText.isEmpty())
            out << "Why: " << r.causeText << "\n";
        if (!r.suggestion.isEmpty())
            out << "What would: " << r.suggestion << "\n";
        out << "Nothing was changed; " << outPath << " was not written.\n";
    }
    return r.ok ? ExitCode::Ok : ExitCode::Failed;
}

} // namespace app::cli

int runSuggestCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::SuggestCommand(), args, out, err);
}
