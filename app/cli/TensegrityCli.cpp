// TensegrityCli: `formfind` and `tensegrity` (see TensegrityCli.h).
#include "TensegrityCli.h"

#include "CliArguments.h"

#include <model/Document.h>
#include <model/SculptFile.h>
#include <physics/FormFinding.h>
#include <physics/TensegrityTemplate.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace {

constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;
constexpr int kExitUsage = 2;
constexpr const char* kFormFindUsage = "stringsculpt-cli formfind FILE --out OUT.sculpt [--json]";
constexpr const char* kTensegrityUsage =
    "stringsculpt-cli tensegrity --struts N [--radius MM] [--height MM] [--strut-diameter MM] "
    "[--pretension N] "
    "[--standing|--hanging] [--twist DEG] [--no-form-find] --out FILE";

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

bool save(const model::DocumentData& data, const QString& path, QTextStream& err) {
    QString error;
    if (!model::SculptFile::writeFile(path, data, &error)) {
        err << path << ": cannot write: " << error << "\n";
        err.flush();
        return false;
    }
    return true;
}

} // namespace

int runFormFindCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    app::cli::FileArguments a;
    if (!app::cli::parseFileArguments(args, {"--json"}, {"--out"}, kFormFindUsage, &a, err))
        return kExitUsage;
    if (!a.values.contains("--out")) {
        err << "usage: " << kFormFindUsage << "\n";
        err.flush();
        return kExitUsage;
    }
    model::Document document;
    if (!app::cli::loadOrReport(document, a.file, err))
        return kExitUsage;
    const physics::DocumentFormFind form = physics::findForm(document);
    if (a.flags.contains("--json"))
        out << QJsonDocument(toJson(form)).toJson(QJsonDocument::Compact) << "\n";
    else
        writeText(form, out);
    out.flush();
    if (!form.ok)
        return kExitFailed;
    physics::applyForm(document, form);
    return save(document.data(), a.values.value("--out"), err) ? kExitOk : kExitFailed;
}

int runTensegrityCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    // No FILE argument (parseFileArguments wants one): the options are read here.
    physics::PrismOptions o;
    QString outPath;
    bool standingGiven = false, hangingGiven = false;
    auto usage = [&]() {
        err << "usage: " << kTensegrityUsage << "\n";
        err.flush();
        return kExitUsage;
    };
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (arg == "--standing") {
            standingGiven = true;
            continue;
        }
        if (arg == "--hanging") {
            hangingGiven = true;
            continue;
        }
        if (arg == "--no-form-find") {
            o.formFind = false;
            continue;
        }
        if (i + 1 >= args.size())
            return usage();
        const QString value = args[++i];
        bool ok = true;
        if (arg == "--out")
            outPath = value;
        else if (arg == "--struts")
            o.struts = value.toInt(&ok);
        else if (arg == "--radius")
            o.radiusMm = value.toDouble(&ok);
        else if (arg == "--height")
            o.heightMm = value.toDouble(&ok);
        else if (arg == "--strut-diameter")
            o.strutDiameterMm = value.toDouble(&ok);
        else if (arg == "--pretension")
            o.pretensionN = value.toDouble(&ok);
        else if (arg == "--twist")
            o.twistDeg = value.toDouble(&ok);
        else
            return usage();
        if (!ok) {
            err << "tensegrity: " << arg << " needs a number, not \"" << value << "\"\n";
            err.flush();
            return kExitUsage;
        }
    }
    if (outPath.isEmpty() || (standingGiven && hangingGiven))
        return usage();
    o.standing = !hangingGiven;
    const QString problem = physics::checkPrismOptions(o);
    if (!problem.isEmpty()) {
        err << "tensegrity: " << problem << "\n";
        err.flush();
        return kExitUsage;
    }
    const physics::PrismResult prism = physics::makeTensegrityPrism(o);
    out << prism.message << "\n";
    out.flush();
    if (!prism.ok)
        return kExitFailed;
    return save(prism.data, outPath, err) ? kExitOk : kExitFailed;
}
