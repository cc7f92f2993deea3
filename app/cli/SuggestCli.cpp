// SuggestCli: argument handling and output of `stringsculpt-cli suggest` (see SuggestCli.h).
#include "SuggestCli.h"

#include "CliArguments.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <physics/SuggestHooks.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;
constexpr const char* kUsage =
    "stringsculpt-cli suggest FILE --out FIXED.sculpt [--json] [--max-new-hooks K]";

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

int runSuggestCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments a;
    if (!app::cli::parseFileArguments(args, {"--json"}, {"--out", "--max-new-hooks"}, kUsage, &a,
                                      err))
        return kExitUsage;
    if (!a.values.contains("--out")) {
        err << "usage: " << kUsage << "\n";
        err.flush();
        return kExitUsage;
    }
    physics::SuggestHooksOptions options;
    if (a.values.contains("--max-new-hooks")) {
        bool ok = false;
        options.maxNewHooks = a.values.value("--max-new-hooks").toInt(&ok);
        if (!ok || options.maxNewHooks < 0 || options.maxNewHooks > 100) {
            err << "suggest: --max-new-hooks needs a whole number from 0 to 100\n";
            err.flush();
            return kExitUsage;
        }
    }
    model::Document document;
    if (!app::cli::loadOrReport(document, a.file, err))
        return kExitUsage;

    const physics::SuggestHooksResult r = physics::suggestHooks(document, options);
    const QString outPath = a.values.value("--out");
    bool written = false;
    if (r.ok) {
        QString error;
        if (!model::SculptFile::writeFile(outPath, r.data, &error)) {
            err << outPath << ": cannot write: " << error << "\n";
            err.flush();
            return kExitFailed;
        }
        written = true;
    }

    if (a.flags.contains("--json")) {
        QJsonObject o;
        o["file"] = QFileInfo(a.file).fileName();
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
    out.flush();
    return r.ok ? kExitOk : kExitFailed;
}
