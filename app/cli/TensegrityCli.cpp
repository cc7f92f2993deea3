// TensegrityCli: `formfind` and `tensegrity` (see TensegrityCli.h).
#include "TensegrityCli.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <physics/FormFinding.h>
#include <physics/TensegrityTemplate.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <type_traits>

namespace app::cli {

namespace {

QJsonObject toJson(const physics::DocumentFormFind& f) {
    QJsonObject o;
    o["found"] = f.ok;
    o["message"] = f.message;
    o["iterations"] = f.iterations;
    o["residual"] = std::isfinite(f.residual) ? f.residual : 1e308;
    o["prestress_scale_n"] = f.prestressScaleN;
    o["solve_ms"] = f.milliseconds;
    QJsonArray parts;
    for (const physics::DocumentFormFind::Part& p : f.parts)
        parts.append(QJsonObject{{"id", static_cast<qint64>(p.id.value)},
                                 {"name", p.name},
                                 {"translation_mm", p.translationMm},
                                 {"rotation_deg", p.rotationDeg}});
    o["parts"] = parts;
    QJsonArray stringings;
    for (const physics::DocumentFormFind::StringingTension& s : f.stringings)
        stringings.append(QJsonObject{{"id", static_cast<qint64>(s.id.value)},
                                      {"name", s.name},
                                      {"pretension_n", s.pretensionN}});
    o["stringings"] = stringings;
    QJsonArray hooks;
    for (const model::Hook& h : f.hooks)
        hooks.append(QJsonObject{{"id", static_cast<qint64>(h.id.value)},
                                 {"name", h.name},
                                 {"length_mm", h.lengthMm},
                                 {"pretension_n", h.pretensionN}});
    o["hooks"] = hooks;
    return o;
}

void writeText(const physics::DocumentFormFind& f, QTextStream& out) {
    out << f.message << "\n";
    if (!f.ok)
        return;
    for (const physics::DocumentFormFind::Part& p : f.parts)
        out << "  " << p.name << ": moved " << QString::number(p.translationMm, 'f', 3)
            << " mm, turned " << QString::number(p.rotationDeg, 'f', 3) << " deg\n";
    for (const physics::DocumentFormFind::StringingTension& s : f.stringings)
        out << "  " << s.name << ": " << QString::number(s.pretensionN, 'f', 4) << " N\n";
    for (const model::Hook& h : f.hooks)
        out << "  " << h.name << ": " << QString::number(h.pretensionN, 'f', 4) << " N, "
            << QString::number(h.lengthMm, 'f', 2) << " mm\n";
}

ExitCode save(const model::DocumentData& data, const QString& path, const Invocation& in) {
    QString error;
    if (!model::SculptFile::writeFile(path, data, &error))
        return in.fail(ExitCode::Failed, QStringLiteral("cannot write '%1': %2").arg(path, error));
    return ExitCode::Ok;
}

} // namespace

const CommandSpec& FormFindCommand::spec() const {
    static const CommandSpec spec{
        .name = "formfind",
        .summary = "moves the parts to the nearest pose where the strings' prestress balances with "
                   "every string taut",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"out"},
                 .valueName = "OUT.sculpt",
                 .help = "where to write the form found",
                 .required = true},
                {.names = {"json"}, .help = "one JSON object instead of text"},
            },
        .details = {"Prints how far each part moved and turned and the strings' tensions "
                    "(physics/FormFinding.h)."},
        .exitStatus = "0 found and written, 1 no such form nearby (nothing written), 2 bad input "
                      "or usage",
    };
    return spec;
}

ExitCode FormFindCommand::run(const Invocation& in) const {
    model::Document document;
    if (!loadOrReport(document, in.positional(), in.err()))
        return ExitCode::BadInput;
    const physics::DocumentFormFind form = physics::findForm(document);
    if (in.isSet("json"))
        in.out() << QJsonDocument(toJson(form)).toJson(QJsonDocument::Compact) << "\n";
    else
        writeText(form, in.out());
    in.out().flush();
    if (!form.ok)
        return ExitCode::Failed;
    physics::applyForm(document, form);
    return save(document.data(), in.value("out"), in);
}

const CommandSpec& TensegrityCommand::spec() const {
    static const CommandSpec spec{
        .name = "tensegrity",
        .summary = "a self-stressed Kenner/Snelson tensegrity prism (3-12 struts)",
        .options =
            {
                {.names = {"struts"}, .valueName = "N", .help = "struts, 3..12; default 3"},
                {.names = {"radius"},
                 .valueName = "MM",
                 .help = "radius of the node circles; default 150"},
                {.names = {"height"},
                 .valueName = "MM",
                 .help = "height between them before form-finding; default 260"},
                {.names = {"strut-diameter"}, .valueName = "MM", .help = "default 12"},
                {.names = {"pretension"},
                 .valueName = "N",
                 .help = "prestress scale (geometric mean of the string tensions); default 10"},
                {.names = {"standing"},
                 .help = "stands on the ground (the default)",
                 .group = "support"},
                {.names = {"hanging"},
                 .help = "hangs from hooks above the top nodes",
                 .group = "support"},
                {.names = {"twist"},
                 .valueName = "DEG",
                 .help = "twist of the top polygon before form-finding; default 90 + 180/N"},
                {.names = {"no-form-find"},
                 .help = "leave it at --twist, off its form (for teaching)"},
                {.names = {"out"},
                 .valueName = "FILE",
                 .help = "the .sculpt file to write",
                 .required = true},
            },
        .exitStatus = "0 written, 1 it cannot be made or written, 2 bad input or usage",
    };
    return spec;
}

ExitCode TensegrityCommand::run(const Invocation& in) const {
    physics::PrismOptions o;
    o.formFind = !in.isSet("no-form-find");
    o.standing = !in.isSet("hanging");
    const auto number = [&in](const char* name, auto* target) {
        if (!in.isSet(name))
            return true;
        bool ok = false;
        const QString text = in.value(name);
        if constexpr (std::is_same_v<std::remove_pointer_t<decltype(target)>, int>)
            *target = text.toInt(&ok);
        else
            *target = text.toDouble(&ok);
        if (!ok)
            in.fail(ExitCode::Usage,
                    QStringLiteral("--%1 needs a number, not \"%2\"").arg(name, text));
        return ok;
    };
    if (!number("struts", &o.struts) || !number("radius", &o.radiusMm) ||
        !number("height", &o.heightMm) || !number("strut-diameter", &o.strutDiameterMm) ||
        !number("pretension", &o.pretensionN) || !number("twist", &o.twistDeg))
        return ExitCode::Usage;
    const QString problem = physics::checkPrismOptions(o);
    if (!problem.isEmpty())
        return in.fail(ExitCode::Usage, problem);
    const physics::PrismResult prism = physics::makeTensegrityPrism(o);
    in.out() << prism.message << "\n";
    in.out().flush();
    if (!prism.ok)
        return ExitCode::Failed;
    return save(prism.data, in.value("out"), in);
}

} // namespace app::cli

int runFormFindCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::FormFindCommand(), args, out, err);
}

int runTensegrityCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::TensegrityCommand(), args, out, err);
}
