// CheckCli: the table, the work and the output of `stringsculpt-cli check` (see CheckCli.h).
#include "CheckCli.h"

#include <model/Document.h>
#include <physics/Diagnosis.h>
#include <physics/DocumentPhysics.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace app::cli {

namespace {

QString num(double v, int decimals = 2) {
    return QString::number(v, 'f', decimals);
}

/// JSON numbers must be finite.
double finite(double v) {
    return std::isfinite(v) ? v : 1e308;
}

QJsonArray idsAndNames(const std::vector<model::HoopId>& ids, const QStringList& names) {
    QJsonArray a;
    for (size_t i = 0; i < ids.size(); ++i)
        a.append(QJsonObject{{"id", static_cast<qint64>(ids[i].value)},
                             {"name", i < static_cast<size_t>(names.size())
                                          ? names[static_cast<qsizetype>(i)]
                                          : QString()}});
    return a;
}

QJsonObject diagnosisJson(const physics::Diagnosis& d) {
    QJsonObject o;
    o["headline"] = d.headline;
    o["empty"] = d.empty;
    o["elastic_figures_valid"] = d.elasticFiguresValid;
    QJsonArray problems;
    for (const physics::Problem& p : d.problems) {
        QJsonObject j;
        j["cause"] = physics::causeId(p.cause);
        j["blocking"] = p.blocking;
        j["summary"] = p.summary;
        j["text"] = p.text;
        j["suggestion"] = p.suggestion;
        j["parts"] = idsAndNames(p.parts, p.partNames);
        QJsonArray strings;
        for (const physics::StringGroup& g : p.strings) {
            QJsonArray indices;
            for (int k : g.indices)
                indices.append(k);
            strings.append(QJsonObject{{"stringing_id", static_cast<qint64>(g.stringing.value)},
                                       {"stringing", g.name},
                                       {"count", g.count},
                                       {"indices", indices}});
        }
        j["strings"] = strings;
        QJsonArray hooks;
        for (size_t i = 0; i < p.hooks.size(); ++i)
            hooks.append(QJsonObject{{"id", static_cast<qint64>(p.hooks[i].value)},
                                     {"name", i < static_cast<size_t>(p.hookNames.size())
                                                  ? p.hookNames[static_cast<qsizetype>(i)]
                                                  : QString()}});
        j["hooks"] = hooks;
        problems.append(j);
    }
    o["problems"] = problems;
    QJsonArray parts;
    for (const physics::PartDistance& r : d.partsByDistance) {
        QJsonObject j;
        j["id"] = static_cast<qint64>(r.id.value);
        j["name"] = r.name;
        j["status"] = r.status;
        j["holds"] = r.holds;
        j["residual_n"] = finite(r.residualN);
        j["residual_fraction"] = finite(r.residualFraction);
        j["residual_torque_nm"] = finite(r.residualTorqueNm);
        j["displacement_mm"] =
            r.displacementMm ? QJsonValue(finite(*r.displacementMm)) : QJsonValue(QJsonValue::Null);
        j["rotation_deg"] =
            r.rotationDeg ? QJsonValue(finite(*r.rotationDeg)) : QJsonValue(QJsonValue::Null);
        parts.append(j);
    }
    o["parts_by_distance"] = parts;
    return o;
}

QJsonObject toJson(const physics::DocumentVerdict& v, bool simulated) {
    QJsonObject o;
    o["stable"] = v.stable;
    o["reasons"] = QJsonArray::fromStringList(v.reasons);
    o["warnings"] = QJsonArray::fromStringList(v.warnings);
    o["can_hang_as_drawn"] = v.canHangAsDesigned;

    QJsonArray hoops;
    QJsonArray unsupported;
    for (const physics::HoopReport& h : v.hoops) {
        QJsonObject j;
        j["id"] = static_cast<qint64>(h.id.value);
        j["name"] = h.name;
        j["mass_g"] = finite(h.massG);
        j["weight_n"] = finite(h.weightN);
        j["connected"] = h.connectedToWorld;
        j["hangs_as_drawn"] = h.hangsAsDesigned;
        j["held_by_prestress"] = h.heldByPrestress;
        j["residual_n"] = finite(h.residualN);
        j["residual_fraction"] = finite(h.residualFraction);
        j["residual_torque_nm"] = finite(h.residualTorqueNm);
        // An elastic solve that did not converge gives no figures (null), not wrong ones.
        const bool staticKnown = v.elasticConverged || !v.statics.elastic.solved;
        const QJsonValue none(QJsonValue::Null);
        j["static_displacement_mm"] =
            staticKnown ? QJsonValue(finite(h.staticDisplacementMm)) : none;
        j["static_rotation_deg"] = staticKnown ? QJsonValue(finite(h.staticRotationDeg)) : none;
        j["displacement_mm"] =
            staticKnown || h.simulated ? QJsonValue(finite(h.displacementMm)) : none;
        j["rotation_deg"] = staticKnown || h.simulated ? QJsonValue(finite(h.rotationDeg)) : none;
        j["within_tolerance"] = h.withinTolerance;
        j["stands_on_ground"] = h.standsOnGround;
        if (h.standsOnGround) {
            QJsonArray points;
            for (const Eigen::Vector3d& p : h.groundPointsMm)
                points.append(QJsonArray{p.x(), p.y(), p.z()});
            j["ground_points_mm"] = points;
            j["ground_reaction_n"] = finite(h.groundReactionN);
        }
        hoops.append(j);
        if ((!h.hangsAsDesigned && !h.heldByPrestress) || !h.connectedToWorld)
            unsupported.append(h.name);
    }
    o["hoops"] = hoops;
    o["unsupported_hoops"] = unsupported;

    QJsonArray stringings;
    int overloaded = 0;
    for (const physics::StringingReport& s : v.stringings) {
        QJsonObject j;
        j["id"] = static_cast<qint64>(s.id.value);
        j["name"] = s.name;
        j["count"] = s.stringCount;
        j["slack"] = s.slackCount;
        j["peak_tension_n"] = finite(s.peakTensionN);
        j["peak_string"] = s.peakStringIndex;
        j["breaking_load_n"] = finite(s.breakingLoadN);
        j["utilisation"] = finite(s.utilisation);
        j["overloaded"] = s.overloadedCount;
        overloaded += s.overloadedCount;
        stringings.append(j);
    }
    QJsonObject strings;
    strings["count"] = v.stringCount;
    strings["slack"] = v.slackStrings;
    strings["overloaded"] = overloaded;
    double peak = 0.0;
    for (const physics::StringingReport& s : v.stringings)
        peak = std::max(peak, s.peakTensionN);
    strings["peak_tension_n"] = finite(peak);
    strings["stringings"] = stringings;
    o["strings"] = strings;

    QJsonArray hooks;
    for (const physics::HookReport& h : v.hooks) {
        QJsonObject j;
        j["id"] = static_cast<qint64>(h.id.value);
        j["name"] = h.name;
        j["tension_n"] = finite(h.tensionN);
        j["peak_tension_n"] = finite(h.peakTensionN);
        j["breaking_load_n"] = finite(h.breakingLoadN);
        j["slack"] = h.slack;
        hooks.append(j);
    }
    o["hooks"] = hooks;

    QJsonArray contacts;
    for (const physics::ContactReport& c : v.contacts)
        contacts.append(QJsonArray{c.aName, c.bName});
    o["contacts"] = contacts;

    const physics::StaticAnalysis& s = v.statics;
    QJsonObject st;
    st["stable"] = v.staticStable;
    st["can_hang_as_drawn"] = s.canHangAsDesigned;
    st["prestressed"] = s.prestressed;
    st["held_as_drawn"] = s.heldAsDesigned;
    st["residual_n"] = finite(s.residualForce);
    st["total_weight_n"] = finite(s.totalWeight);
    st["rank"] = s.rank;
    st["self_stress_states"] = s.selfStressStates;
    st["mechanisms"] = s.mechanisms;
    st["smallest_singular_value"] = finite(s.smallestSingularValue);
    st["smallest_singular_value_exact"] = s.smallestSingularValueExact;
    st["rank_tolerance"] = finite(s.rankToleranceUsed);
    if (s.selfStressStates > 0 && s.tensegrityPrestressEvaluated)
        st["tensegrity_prestress"] = s.tensegrityPrestress;
    else if (s.selfStressStates > 0)
        st["tensegrity_prestress"] = QJsonValue(QJsonValue::Null);
    else
        st["tensegrity_prestress"] = false;
    st["standing"] = QJsonArray::fromStringList(v.standing);
    st["slack_in_design"] = s.slackCablesInDesign;
    st["elastic_solved"] = s.elastic.solved;
    st["elastic_converged"] = s.elastic.converged;
    st["elastic_iterations"] = s.elastic.iterations;
    if (s.elastic.converged || !s.elastic.solved) {
        st["max_displacement_mm"] = finite(s.elastic.maxDisplacement * 1000.0);
        st["max_rotation_deg"] = finite(s.elastic.maxRotation * 180.0 / std::numbers::pi);
    } else { // not results
        st["max_displacement_mm"] = QJsonValue(QJsonValue::Null);
        st["max_rotation_deg"] = QJsonValue(QJsonValue::Null);
    }
    st["elastic_residual_n"] = finite(s.elastic.residualForce);
    st["stability_evaluated"] = s.stability.evaluated;
    st["stability_stable"] = s.stability.stable;
    st["negative_modes"] = s.stability.negativeModes;
    st["zero_modes"] = s.stability.zeroModes;
    st["peak_tension_n"] =
        finite(s.elastic.converged || !s.elastic.solved ? s.peakTension : v.peakTensionN);
    st["solve_ms"] = finite(s.solveMilliseconds);
    o["static"] = st;

    if (simulated) {
        QJsonObject sim;
        sim["stable"] = v.verdict.stable;
        sim["settled"] = v.settled;
        sim["diverged"] = v.diverged;
        sim["time_to_settle_s"] = finite(v.timeToSettle);
        sim["simulated_s"] = finite(v.simulatedSeconds);
        sim["wall_s"] = finite(v.wallSeconds);
        sim["max_displacement_mm"] = finite(v.maxDisplacementMm);
        sim["max_rotation_deg"] = finite(v.maxRotationDeg);
        sim["peak_tension_n"] = finite(v.verdict.peakTension);
        sim["slack"] = v.verdict.slackCables;
        sim["reasons"] = QJsonArray::fromStringList([&] {
            QStringList r;
            for (const std::string& s2 : v.verdict.reasons)
                r << QString::fromStdString(s2);
            return r;
        }());
        o["simulation"] = sim;
    }
    return o;
}

/// The first line: "STABLE: <headline>" or "UNSTABLE: <headline>" (machine-parseable prefix).
QString firstLine(const physics::DocumentVerdict& v, const physics::Diagnosis& d) {
    QString rest = d.headline;
    for (const char* prefix : {"Stable: ", "Unstable: "})
        if (rest.startsWith(QLatin1String(prefix)))
            rest = rest.mid(static_cast<int>(qstrlen(prefix)));
    return (v.stable ? QStringLiteral("STABLE: ") : QStringLiteral("UNSTABLE: ")) + rest;
}

void writeDiagnosis(const physics::Diagnosis& d, QTextStream& out) {
    const int shown = std::min<int>(3, static_cast<int>(d.problems.size()));
    if (shown > 0) {
        out << "Problems (" << shown << " of " << d.problems.size() << ", most important first):\n";
        for (int i = 0; i < shown; ++i) {
            const physics::Problem& p = d.problems[static_cast<size_t>(i)];
            out << "  " << i + 1 << ". [" << physics::causeId(p.cause)
                << (p.blocking ? "" : ", advice") << "] " << p.text
                << "\n     Suggestion: " << p.suggestion << "\n";
        }
        for (size_t i = static_cast<size_t>(shown); i < d.problems.size(); ++i)
            out << "  " << i + 1 << ". [" << physics::causeId(d.problems[i].cause) << "] "
                << d.problems[i].summary << "\n";
    }
    constexpr int kRows = 10;
    out << "Parts by distance from holding (" << d.partsByDistance.size() << "):\n";
    int row = 0;
    for (const physics::PartDistance& r : d.partsByDistance) {
        if (++row > kRows) {
            out << "  ... " << d.partsByDistance.size() - kRows << " more (--json lists all)\n";
            break;
        }
        out << "  " << r.name << ": " << r.status << "; residual " << num(r.residualN, 3) << " N ("
            << num(100.0 * r.residualFraction, 1) << " % of its weight), torque "
            << num(1000.0 * r.residualTorqueNm, 2) << " N·mm";
        if (r.displacementMm)
            out << "; moves " << num(*r.displacementMm, 2) << " mm, "
                << num(r.rotationDeg.value_or(0.0), 2) << "°";
        out << "\n";
    }
}

void writeText(const physics::DocumentVerdict& v, const physics::Diagnosis& d, bool simulated,
               QTextStream& out) {
    out << firstLine(v, d) << "\n";
    writeDiagnosis(d, out);
    if (!v.reasons.isEmpty()) {
        out << "Reasons (" << v.reasons.size() << "):\n";
        for (const QString& r : v.reasons)
            out << "  " << r << "\n";
    }

    const bool staticKnown = v.elasticConverged || !v.statics.elastic.solved;
    out << "Hoops (" << v.hoops.size() << "):\n";
    for (const physics::HoopReport& h : v.hoops) {
        out << "  " << h.name << ": " << num(h.massG, 1) << " g; ";
        if (staticKnown)
            out << "static sag " << num(h.staticDisplacementMm, 3) << " mm, rotation "
                << num(h.staticRotationDeg, 3) << " deg";
        else
            out << "static sag - (the elastic solve did not converge)";
        if (simulated)
            out << "; settled " << num(h.displacementMm, 3) << " mm, rotation "
                << num(h.rotationDeg, 3) << " deg";
        if (!h.connectedToWorld)
            out << "; NOT HELD";
        else if (h.heldByPrestress)
            out << "; held by its prestress";
        else if (!h.hangsAsDesigned)
            out << "; CANNOT HANG AS DRAWN";
        out << "\n";
    }
    out << "Stringings (" << v.stringings.size() << "):\n";
    for (const physics::StringingReport& s : v.stringings) {
        out << "  " << s.name << ": " << s.stringCount << " strings, peak tension "
            << num(s.peakTensionN, 3) << " N of " << num(s.breakingLoadN, 1) << " N breaking load ("
            << num(100.0 * s.utilisation, 1) << " %), " << s.slackCount << " slack";
        if (s.overloadedCount > 0)
            out << ", " << s.overloadedCount << " OVERLOADED";
        out << "\n";
    }
    out << "Hooks (" << v.hooks.size() << "):\n";
    for (const physics::HookReport& h : v.hooks)
        out << "  " << h.name << ": " << num(h.tensionN, 3) << " N" << (h.slack ? " (slack)" : "")
            << "\n";
    out << "Slack strings: " << v.slackStrings << " of " << v.stringCount << "\n";
    QStringList unsupported;
    for (const physics::HoopReport& h : v.hoops)
        if ((!h.hangsAsDesigned && !h.heldByPrestress) || !h.connectedToWorld)
            unsupported << QStringLiteral("%1 (residual %2 N, %3 % of its weight, torque %4 N·mm)")
                               .arg(h.name, num(h.residualN, 3), num(100.0 * h.residualFraction, 1),
                                    num(1000.0 * h.residualTorqueNm, 2));
    out << "Unsupported hoops: "
        << (unsupported.isEmpty() ? QStringLiteral("none") : unsupported.join(", ")) << "\n";
    QStringList contacts;
    for (const physics::ContactReport& c : v.contacts)
        contacts << c.aName + " - " + c.bName;
    out << "Contacts: "
        << (simulated ? (contacts.isEmpty() ? QStringLiteral("none") : contacts.join(", "))
                      : QStringLiteral("(run with --simulate)"))
        << "\n";
    const physics::StaticAnalysis& s = v.statics;
    out << "Static: " << (v.staticStable ? "stable" : "unstable") << "; can hang as drawn "
        << (s.canHangAsDesigned ? "yes" : "no") << "; elastic equilibrium "
        << (s.elastic.solved ? (s.elastic.converged ? "converged" : "did not converge")
                             : "not solved")
        << " in " << s.elastic.iterations << " iterations; stiffness "
        << (s.stability.evaluated ? (s.stability.stable ? "positive" : "NEGATIVE")
                                  : "not evaluated")
        << " (" << s.stability.negativeModes << " negative, " << s.stability.zeroModes
        << " zero modes); self-stress " << s.selfStressStates << ", mechanisms " << s.mechanisms
        << " (smallest singular value " << QString::number(s.smallestSingularValue, 'g', 3)
        << " of the largest"
        << (s.selfStressStates > 0 && s.tensegrityPrestressEvaluated
                ? (s.tensegrityPrestress
                       ? QStringLiteral("; a self-stress has every string in tension")
                       : QStringLiteral("; no self-stress has every string in tension"))
                : QString())
        << "); " << num(s.solveMilliseconds, 1) << " ms\n";
    for (const QString& line : v.standing)
        out << "Standing: " << line << "\n";
    if (simulated) {
        out << "Simulation: " << (v.verdict.stable ? "stable" : "unstable") << "; "
            << (v.diverged  ? QStringLiteral("diverged")
                : v.settled ? QStringLiteral("settled after %1 s").arg(num(v.timeToSettle, 3))
                            : QStringLiteral("did not settle"))
            << " (simulated " << num(v.simulatedSeconds, 2) << " s in " << num(v.wallSeconds, 2)
            << " s); time to settle "
            << (v.settled ? num(v.timeToSettle, 3) + " s" : QStringLiteral("-")) << "\n";
    }
    for (const QString& w : v.warnings)
        out << "Warning: " << w << "\n";
}

} // namespace

const CommandSpec& CheckCommand::spec() const {
    static const CommandSpec spec{
        .name = "check",
        .summary = "does it hang? exit 0 stable, 1 unstable",
        .positional = {.name = "FILE", .help = "the .sculpt file"},
        .options =
            {
                {.names = {"json"},
                 .help = "one JSON object (figures, problems, parts_by_distance) instead of text"},
                {.names = {"simulate"},
                 .valueName = "SECONDS",
                 .help = "also settle a Bullet simulation for up to SECONDS, in (0, 3600]; both "
                         "must pass"},
            },
        .details =
            {"The first line is \"STABLE: <headline>\" or \"UNSTABLE: <headline>\", then the three "
             "most",
             "important problems with their cause and suggested fix, the parts by how far each is "
             "from",
             "holding, and the figures. An empty scene prints \"Nothing to check: the scene is "
             "empty\"."},
        .exitStatus = "0 stable (or an empty scene), 1 unstable, 2 bad input or usage",
    };
    return spec;
}

ExitCode CheckCommand::run(const Invocation& in) const {
    QTextStream& out = in.out();
    const QString& file = in.positional();
    const bool json = in.isSet("json");
    const bool simulate = in.isSet("simulate");
    double simulateSeconds = 0.0;
    if (simulate) {
        bool ok = false;
        simulateSeconds = in.value("simulate").toDouble(&ok);
        if (!ok || !(simulateSeconds > 0.0) || simulateSeconds > 3600.0)
            return in.fail(ExitCode::Usage,
                           QStringLiteral("--simulate needs a number of seconds in (0, 3600]"));
    }

    model::Document document;
    if (!loadOrReport(document, file, in.err()))
        return ExitCode::BadInput;

    physics::AdapterMap map;
    const physics::Scene scene = physics::sceneFromDocument(document, {}, &map);
    if (document.hoops().empty()) {
        // Nothing to hang: neither stable nor unstable. Exit 0 (the command itself worked).
        if (json) {
            QJsonObject o{
                {"file", QFileInfo(file).fileName()},
                {"stable", false},
                {"empty", true},
                {"headline", QStringLiteral("Nothing to check: the scene is empty")},
                {"reasons", QJsonArray{QStringLiteral("nothing to check: the scene is empty")}},
                {"problems", QJsonArray{}},
                {"parts_by_distance", QJsonArray{}}};
            out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
        } else {
            out << "Nothing to check: the scene is empty\n";
        }
        return ExitCode::Ok;
    }

    physics::DocumentVerdict verdict;
    if (simulate) {
        physics::VerdictOptions options;
        options.settle.maxSeconds = simulateSeconds;
        // A design that keeps swinging must not hang the command: cap the wall time.
        options.settle.wallClockBudget = std::max(60.0, 4.0 * simulateSeconds);
        verdict =
            physics::reportVerdict(document, map, scene, physics::checkStability(scene, options));
    } else {
        verdict = physics::reportStatic(document, map, scene, physics::analyse(scene));
    }
    if (!verdict.valid) {
        QStringList problems = verdict.reasons;
        problems.removeAll(QStringLiteral("invalid scene"));
        in.err() << file << ": cannot analyse: "
                 << (problems.isEmpty() ? QStringLiteral("invalid scene") : problems.join("; "))
                 << "\n";
        return ExitCode::BadInput;
    }

    const physics::Diagnosis diagnosis = physics::diagnose(document, map, scene, verdict);
    if (json) {
        QJsonObject o = toJson(verdict, simulate);
        o["file"] = QFileInfo(file).fileName();
        const QJsonObject d = diagnosisJson(diagnosis);
        for (auto it = d.begin(); it != d.end(); ++it)
            o[it.key()] = it.value();
        out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
    } else {
        writeText(verdict, diagnosis, simulate, out);
    }
    return verdict.stable ? ExitCode::Ok : ExitCode::Unstable;
}

} // namespace app::cli

int runCheckCommand(const QStringList& args, QTextStream& out, QTextStream& err) {
    return app::cli::runCommand(app::cli::CheckCommand(), args, out, err);
}
