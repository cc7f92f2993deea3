// CheckCli: argument handling and output of `stringsculpt-cli check` (see CheckCli.h).
#include "CheckCli.h"

#include <model/Document.h>
#include <physics/DocumentPhysics.h>

#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace {

constexpr int kExitStable = 0;
constexpr int kExitUnstable = 1;
constexpr int kExitError = 2;
constexpr const char* kUsage = "stringsculpt-cli check FILE [--json] [--simulate SECONDS]";

QString num(double v, int decimals = 2) { return QString::number(v, 'f', decimals); }

/// JSON numbers must be finite.
double finite(double v) { return std::isfinite(v) ? v : 1e308; }

QJsonObject toJson(const physics::DocumentVerdict& v, bool simulated)
{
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
        j["static_displacement_mm"] = finite(h.staticDisplacementMm);
        j["static_rotation_deg"] = finite(h.staticRotationDeg);
        j["displacement_mm"] = finite(h.displacementMm);
        j["rotation_deg"] = finite(h.rotationDeg);
        j["within_tolerance"] = h.withinTolerance;
        j["stands_on_ground"] = h.standsOnGround;
        if (h.standsOnGround) {
            QJsonArray points;
            for (const Eigen::Vector3d& p : h.groundPointsMm) points.append(QJsonArray{p.x(), p.y(), p.z()});
            j["ground_points_mm"] = points;
            j["ground_reaction_n"] = finite(h.groundReactionN);
        }
        hoops.append(j);
        if ((!h.hangsAsDesigned && !h.heldByPrestress) || !h.connectedToWorld) unsupported.append(h.name);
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
    for (const physics::StringingReport& s : v.stringings) peak = std::max(peak, s.peakTensionN);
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
    for (const physics::ContactReport& c : v.contacts) contacts.append(QJsonArray{c.aName, c.bName});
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
    if (s.selfStressStates > 0 && s.tensegrityPrestressEvaluated) st["tensegrity_prestress"] = s.tensegrityPrestress;
    else if (s.selfStressStates > 0) st["tensegrity_prestress"] = QJsonValue(QJsonValue::Null);
    else st["tensegrity_prestress"] = false;
    st["standing"] = QJsonArray::fromStringList(v.standing);
    st["slack_in_design"] = s.slackCablesInDesign;
    st["elastic_solved"] = s.elastic.solved;
    st["elastic_converged"] = s.elastic.converged;
    st["elastic_iterations"] = s.elastic.iterations;
    st["max_displacement_mm"] = finite(s.elastic.maxDisplacement * 1000.0);
    st["max_rotation_deg"] = finite(s.elastic.maxRotation * 180.0 / std::numbers::pi);
    st["stability_evaluated"] = s.stability.evaluated;
    st["stability_stable"] = s.stability.stable;
    st["negative_modes"] = s.stability.negativeModes;
    st["zero_modes"] = s.stability.zeroModes;
    st["peak_tension_n"] = finite(s.peakTension);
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
            for (const std::string& s2 : v.verdict.reasons) r << QString::fromStdString(s2);
            return r;
        }());
        o["simulation"] = sim;
    }
    return o;
}

void writeText(const physics::DocumentVerdict& v, bool simulated, QTextStream& out)
{
    if (v.stable) out << "STABLE\n";
    else out << "UNSTABLE: " << v.reasons.join(QStringLiteral("; ")) << "\n";

    out << "Hoops (" << v.hoops.size() << "):\n";
    for (const physics::HoopReport& h : v.hoops) {
        out << "  " << h.name << ": " << num(h.massG, 1) << " g; static sag " << num(h.staticDisplacementMm, 3)
            << " mm, rotation " << num(h.staticRotationDeg, 3) << " deg";
        if (simulated) out << "; settled " << num(h.displacementMm, 3) << " mm, rotation " << num(h.rotationDeg, 3) << " deg";
        if (!h.connectedToWorld) out << "; NOT HELD";
        else if (h.heldByPrestress) out << "; held by its prestress";
        else if (!h.hangsAsDesigned) out << "; CANNOT HANG AS DRAWN";
        out << "\n";
    }
    out << "Stringings (" << v.stringings.size() << "):\n";
    for (const physics::StringingReport& s : v.stringings) {
        out << "  " << s.name << ": " << s.stringCount << " strings, peak tension " << num(s.peakTensionN, 3)
            << " N of " << num(s.breakingLoadN, 1) << " N breaking load (" << num(100.0 * s.utilisation, 1)
            << " %), " << s.slackCount << " slack";
        if (s.overloadedCount > 0) out << ", " << s.overloadedCount << " OVERLOADED";
        out << "\n";
    }
    out << "Hooks (" << v.hooks.size() << "):\n";
    for (const physics::HookReport& h : v.hooks)
        out << "  " << h.name << ": " << num(h.tensionN, 3) << " N" << (h.slack ? " (slack)" : "") << "\n";
    out << "Slack strings: " << v.slackStrings << " of " << v.stringCount << "\n";
    QStringList unsupported;
    for (const physics::HoopReport& h : v.hoops)
        if ((!h.hangsAsDesigned && !h.heldByPrestress) || !h.connectedToWorld)
            unsupported << QStringLiteral("%1 (residual %2 N, %3 % of its weight, torque %4 N·mm)")
                               .arg(h.name, num(h.residualN, 3), num(100.0 * h.residualFraction, 1),
                                    num(1000.0 * h.residualTorqueNm, 2));
    out << "Unsupported hoops: " << (unsupported.isEmpty() ? QStringLiteral("none") : unsupported.join(", ")) << "\n";
    QStringList contacts;
    for (const physics::ContactReport& c : v.contacts) contacts << c.aName + " - " + c.bName;
    out << "Contacts: " << (simulated ? (contacts.isEmpty() ? QStringLiteral("none") : contacts.join(", "))
                                      : QStringLiteral("(run with --simulate)"))
        << "\n";
    const physics::StaticAnalysis& s = v.statics;
    out << "Static: " << (v.staticStable ? "stable" : "unstable") << "; can hang as drawn "
        << (s.canHangAsDesigned ? "yes" : "no") << "; elastic equilibrium "
        << (s.elastic.solved ? (s.elastic.converged ? "converged" : "did not converge") : "not solved") << " in "
        << s.elastic.iterations << " iterations; stiffness "
        << (s.stability.evaluated ? (s.stability.stable ? "positive" : "NEGATIVE") : "not evaluated") << " ("
        << s.stability.negativeModes << " negative, " << s.stability.zeroModes << " zero modes); self-stress "
        << s.selfStressStates << ", mechanisms " << s.mechanisms << " (smallest singular value "
        << QString::number(s.smallestSingularValue, 'g', 3) << " of the largest"
        << (s.selfStressStates > 0 && s.tensegrityPrestressEvaluated
                ? (s.tensegrityPrestress ? QStringLiteral("; a self-stress has every string in tension")
                                         : QStringLiteral("; no self-stress has every string in tension"))
                : QString())
        << "); " << num(s.solveMilliseconds, 1) << " ms\n";
    for (const QString& line : v.standing) out << "Standing: " << line << "\n";
    if (simulated) {
        out << "Simulation: " << (v.verdict.stable ? "stable" : "unstable") << "; "
            << (v.diverged ? QStringLiteral("diverged")
                           : v.settled ? QStringLiteral("settled after %1 s").arg(num(v.timeToSettle, 3))
                                       : QStringLiteral("did not settle"))
            << " (simulated " << num(v.simulatedSeconds, 2) << " s in " << num(v.wallSeconds, 2)
            << " s); time to settle " << (v.settled ? num(v.timeToSettle, 3) + " s" : QStringLiteral("-")) << "\n";
    }
    for (const QString& w : v.warnings) out << "Warning: " << w << "\n";
}

} // namespace

int runCheckCommand(const QStringList& args, QTextStream& out, QTextStream& err)
{
    QString file;
    bool json = false;
    double simulateSeconds = 0.0;
    bool simulate = false;
    for (int i = 0; i < args.size(); ++i) {
        const QString& arg = args[i];
        if (arg == "--json") {
            json = true;
        } else if (arg == "--simulate") {
            bool ok = false;
            simulateSeconds = i + 1 < args.size() ? args[i + 1].toDouble(&ok) : 0.0;
            if (!ok || !(simulateSeconds > 0.0) || simulateSeconds > 3600.0) {
                err << "check: --simulate needs a number of seconds in (0, 3600]\n";
                err.flush();
                return kExitError;
            }
            simulate = true;
            ++i;
        } else if (arg.startsWith("--") || !file.isEmpty()) {
            err << "usage: " << kUsage << "\n";
            err.flush();
            return kExitError;
        } else {
            file = arg;
        }
    }
    if (file.isEmpty()) {
        err << "usage: " << kUsage << "\n";
        err.flush();
        return kExitError;
    }

    model::Document document;
    QString error;
    if (!document.load(file, &error)) {
        const QStringList problems = error.split('\n', Qt::SkipEmptyParts);
        err << file << ": " << (problems.isEmpty() ? QStringLiteral("cannot load") : problems.first());
        if (problems.size() > 1) err << " (and " << problems.size() - 1 << " more problems)";
        err << "\n";
        err.flush();
        return kExitError;
    }

    physics::AdapterMap map;
    const physics::Scene scene = physics::sceneFromDocument(document, {}, &map);
    physics::DocumentVerdict verdict;
    if (simulate) {
        physics::VerdictOptions options;
        options.settle.maxSeconds = simulateSeconds;
        // A design that keeps swinging must not hang the command: cap the wall time.
        options.settle.wallClockBudget = std::max(60.0, 4.0 * simulateSeconds);
        verdict = physics::reportVerdict(document, map, scene, physics::checkStability(scene, options));
    } else {
        verdict = physics::reportStatic(document, map, scene, physics::analyse(scene));
    }
    if (!verdict.valid) {
        QStringList problems = verdict.reasons;
        problems.removeAll(QStringLiteral("invalid scene"));
        err << file << ": cannot analyse: " << (problems.isEmpty() ? QStringLiteral("invalid scene") : problems.join("; "))
            << "\n";
        err.flush();
        return kExitError;
    }

    if (json) {
        QJsonObject o = toJson(verdict, simulate);
        o["file"] = QFileInfo(file).fileName();
        out << QJsonDocument(o).toJson(QJsonDocument::Compact) << "\n";
    } else {
        writeText(verdict, simulate, out);
    }
    out.flush();
    return verdict.stable ? kExitStable : kExitUnstable;
}
