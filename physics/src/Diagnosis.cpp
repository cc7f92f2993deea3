// Diagnosis.cpp — plain-words problems, causes and suggestions from a DocumentVerdict (see
// physics/Diagnosis.h). Everything here reads figures the analysis already computed; the only
// extra work is the residual wrench of each part at the drawn pose (from the NNLS tensions), to
// tell a twist about the gravity axis from a part that must swing or tip.
#include "physics/Diagnosis.h"

#include "StaticKernels.h"
#include "physics/Nnls.h"

#include <model/Patterns.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <unordered_map>

namespace physics {

namespace {

constexpr double kDegPerRad = 180.0 / std::numbers::pi;

QString fmt(double value, int decimals = 2) {
    return QString::number(value, 'f', decimals);
}

QString point(const Eigen::Vector3d& p) {
    // Rounded first, then + 0.0: no "-0.0" for a coordinate that is 0 to the shown precision.
    const auto r = [](double v) { return std::round(v * 10.0) / 10.0 + 0.0; };
    const Eigen::Vector3d q(r(p.x()), r(p.y()), r(p.z()));
    return QStringLiteral("(%1, %2, %3) mm").arg(fmt(q.x(), 1), fmt(q.y(), 1), fmt(q.z(), 1));
}

/// "A", "A and B", "A, B, C and 4 more".
QString listNames(const QStringList& names, int shown = 3) {
    if (names.isEmpty())
        return {};
    if (names.size() == 1)
        return names.first();
    if (names.size() <= shown)
        return names.mid(0, names.size() - 1).join(QStringLiteral(", ")) + " and " + names.last();
    return names.mid(0, shown).join(QStringLiteral(", ")) +
           QStringLiteral(" and %1 more").arg(names.size() - shown);
}

/// Residual wrench of each body at the drawn pose, with the NNLS (design) tensions: what the
/// strings and hooks leave unbalanced. Ground reactions are not in it (standing bodies are
/// judged by the analysis' own figures).
struct Wrench {
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d torque = Eigen::Vector3d::Zero(); ///< N·m about the COM
    double armMetres = 0.0;                           ///< RMS distance of its anchors from the COM
};

std::vector<Wrench> residualWrenches(const Scene& scene, const StaticAnalysis& statics) {
    std::vector<Wrench> w(scene.bodies.size());
    std::vector<double> arm2(scene.bodies.size(), 0.0);
    std::vector<int> anchors(scene.bodies.size(), 0);
    for (size_t i = 0; i < scene.bodies.size(); ++i)
        w[i].force = scene.bodies[i].mass * scene.gravity;
    for (size_t j = 0; j < scene.cables.size(); ++j) {
        const Cable& c = scene.cables[j];
        const Eigen::Vector3d d = c.anchorB - c.anchorA;
        if (!(d.norm() > 0.0))
            continue;
        const Eigen::Vector3d n = d.normalized();
        const double t = j < statics.cables.size() ? statics.cables[j].designTension : 0.0;
        const auto add = [&](int body, const Eigen::Vector3d& anchor, const Eigen::Vector3d& f) {
            if (body < 0 || static_cast<size_t>(body) >= w.size())
                return;
            const auto b = static_cast<size_t>(body);
            const Eigen::Vector3d r = anchor - scene.bodies[b].com;
            w[b].force += f;
            w[b].torque += r.cross(f);
            arm2[b] += r.squaredNorm();
            ++anchors[b];
        };
        add(c.bodyA, c.anchorA, t * n);
        if (c.bodyB != kWorld)
            add(c.bodyB, c.anchorB, -t * n);
    }
    for (size_t i = 0; i < w.size(); ++i)
        w[i].armMetres = anchors[i] > 0 ? std::sqrt(arm2[i] / anchors[i]) : 0.0;
    return w;
}

/// Which bodies could hang as drawn if nothing had to balance the torque about the gravity axis:
/// the NNLS of A t = −w again, with each body's torque row about `up` left out (ground supports
/// included). A body that fails the full problem but passes this one is held in every way but the
/// twist about the vertical.
std::vector<char> holdsWithoutTwist(const Scene& scene) {
    const size_t nb = scene.bodies.size();
    std::vector<char> holds(nb, 0);
    if (nb == 0)
        return holds;
    Scene full = scene;
    const std::vector<Cable> supports = detail::groundSupports(scene, StaticOptions{});
    full.cables.insert(full.cables.end(), supports.begin(), supports.end());
    double sum = 0.0;
    int count = 0;
    for (const Cable& c : full.cables) {
        sum += (c.anchorA - scene.bodies[static_cast<size_t>(c.bodyA)].com).squaredNorm();
        ++count;
        if (c.bodyB != kWorld) {
            sum += (c.anchorB - scene.bodies[static_cast<size_t>(c.bodyB)].com).squaredNorm();
            ++count;
        }
    }
    const double Lc = count > 0 && sum > 0.0 ? std::sqrt(sum / count) : 1.0;
    const detail::PoseState design = detail::PoseState::design(scene);
    const Eigen::SparseMatrix<double> A = detail::equilibriumMatrix(full, design, Lc);
    const Eigen::VectorXd w = detail::gravityWrench(scene);
    const Eigen::Vector3d up = upDirection(scene);
    const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
    // P keeps the force rows and the two torque components across the gravity axis.
    std::vector<Eigen::Triplet<double>> p;
    for (size_t i = 0; i < nb; ++i) {
        const auto r = static_cast<int>(5 * i), c = static_cast<int>(6 * i);
        for (int k = 0; k < 3; ++k)
            p.emplace_back(r + k, c + k, 1.0);
        for (int k = 0; k < 3; ++k) {
            p.emplace_back(r + 3, c + 3 + k, e1[k]);
            p.emplace_back(r + 4, c + 3 + k, e2[k]);
        }
    }
    Eigen::SparseMatrix<double> P(static_cast<Eigen::Index>(5 * nb),
                                  static_cast<Eigen::Index>(6 * nb));
    P.setFromTriplets(p.begin(), p.end());
    const Eigen::SparseMatrix<double> PA = P * A;
    const Eigen::VectorXd b = -(P * w);
    NnlsOptions o;
    o.relativeTolerance = 1e-10;
    const NnlsResult nnls = solveNnls(PA, b, o);
    const Eigen::VectorXd r = PA * nnls.x - b;
    const double g = scene.gravity.norm();
    for (size_t i = 0; i < nb; ++i) {
        const double weight = std::max(scene.bodies[i].mass * g, 1e-12);
        const auto o5 = static_cast<Eigen::Index>(5 * i);
        holds[i] = r.segment<3>(o5).norm() <= 1e-6 * weight &&
                   r.segment<2>(o5 + 3).norm() <= 1e-6 * weight;
    }
    return holds;
}

bool isRing(const model::Document& document, model::HoopId id) {
    const model::Hoop* h = document.hoop(id);
    return h && !h->shape.isMesh() && h->shape.curve.kind == sweep::CurveSpec::Kind::Circle;
}

QString patternText(const model::PatternSpec& p) {
    if (p.kind != model::PatternKind::BuiltIn)
        return model::patternLabel(p); // "formula: …", "drawn: …, 12 pairs"
    return p.parameters.contains(QStringLiteral("k"))
               ? QStringLiteral("%1 %2").arg(p.name).arg(p.parameters.value("k"))
               : p.name;
}

/// The crossing change for one leaning stringing, in words.
QString crossingFor(const model::Stringing& s) {
    const QString name = s.name.isEmpty() ? QStringLiteral("stringing %1").arg(s.id.value) : s.name;
    const int k = s.pattern.parameters.value(QStringLiteral("k"), 0);
    const bool builtIn = s.pattern.kind == model::PatternKind::BuiltIn;
    if (builtIn && s.pattern.name == QLatin1String("shifted"))
        return QStringLiteral("%1: shifted %2 → self_reversible %2 (or add a shifted_mirror %2 "
                              "stringing beside it)")
            .arg(name)
            .arg(k);
    if (builtIn && s.pattern.name == QLatin1String("shifted_mirror"))
        return QStringLiteral("%1: shifted_mirror %2 → self_reversible %2 (or add a shifted %2 "
                              "stringing beside it)")
            .arg(name)
            .arg(k);
    return QStringLiteral("%1 (%2): add a stringing that leans the other way beside it (e.g. "
                          "reversed or shifted_mirror)")
        .arg(name, patternText(s.pattern));
}

int rank(ProblemCause c) {
    return static_cast<int>(c);
}

} // namespace

QString causeId(ProblemCause cause) {
    switch (cause) {
    case ProblemCause::EmptyScene:
        return QStringLiteral("empty_scene");
    case ProblemCause::NotHeld:
        return QStringLiteral("not_held");
    case ProblemCause::Twist:
        return QStringLiteral("twist");
    case ProblemCause::MustTurn:
        return QStringLiteral("must_turn");
    case ProblemCause::Overloaded:
        return QStringLiteral("overloaded");
    case ProblemCause::UnstableBalance:
        return QStringLiteral("unstable_balance");
    case ProblemCause::MovesTooFar:
        return QStringLiteral("moves_too_far");
    case ProblemCause::SimulationNotSettled:
        return QStringLiteral("simulation_not_settled");
    case ProblemCause::ElasticNotConverged:
        return QStringLiteral("elastic_not_converged");
    case ProblemCause::Touching:
        return QStringLiteral("touching");
    case ProblemCause::SlackStrings:
        return QStringLiteral("slack_strings");
    case ProblemCause::Other:
        return QStringLiteral("other");
    }
    return QStringLiteral("other");
}

Eigen::Vector3d surfacePointNearestVertical(const model::Document& document, model::HoopId hoop,
                                            const Eigen::Vector3d& comMm, const Eigen::Vector3d& up,
                                            double* offAxisMm) {
    const sweep::TriangleMesh& mesh = document.solid(hoop).mesh();
    const Eigen::Isometry3d t = document.hoopTransform(hoop);
    const Eigen::Vector3d u = up.normalized();
    double nearest = std::numeric_limits<double>::infinity();
    std::vector<std::pair<double, Eigen::Vector3d>> points;
    points.reserve(mesh.vertexCount());
    for (size_t v = 0; v < mesh.vertexCount(); ++v) {
        const Eigen::Vector3d p =
            t * Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                mesh.positions[3 * v + 2]);
        const Eigen::Vector3d d = p - comMm;
        const double off = (d - d.dot(u) * u).norm();
        nearest = std::min(nearest, off);
        points.emplace_back(off, p);
    }
    Eigen::Vector3d best = t * Eigen::Vector3d::Zero();
    double bestHeight = -std::numeric_limits<double>::infinity();
    for (const auto& [off, p] : points) {
        if (off > nearest + 0.5)
            continue;
        if (p.dot(u) > bestHeight) {
            bestHeight = p.dot(u);
            best = p;
        }
    }
    if (offAxisMm)
        *offAxisMm = std::isfinite(nearest) ? nearest : 0.0;
    return best;
}

double stringingLean(const AdapterMap& map, const Scene& scene, model::StringingId stringing) {
    const Eigen::Vector3d up = upDirection(scene);
    double sum = 0.0, sumAbs = 0.0;
    for (size_t j = 0; j < map.cables.size() && j < scene.cables.size(); ++j) {
        if (map.cables[j].kind != CableSource::Kind::String || map.cables[j].stringing != stringing)
            continue;
        const Cable& c = scene.cables[j];
        const Eigen::Vector3d d = c.anchorB - c.anchorA;
        if (!(d.norm() > 0.0) || c.bodyA < 0)
            continue;
        const double tau = (c.anchorA - scene.bodies[static_cast<size_t>(c.bodyA)].com)
                               .cross(d.normalized())
                               .dot(up);
        sum += tau;
        sumAbs += std::abs(tau);
    }
    return sumAbs > 0.0 ? sum / sumAbs : 0.0;
}

Diagnosis diagnose(const model::Document& document, const AdapterMap& map, const Scene& scene,
                   const DocumentVerdict& verdict, const DiagnosisOptions& options) {
    Diagnosis out;
    if (verdict.empty || document.hoops().empty() || map.bodies.empty()) {
        out.empty = true;
        out.stable = false;
        out.headline = QStringLiteral("Nothing to check: the scene is empty");
        Problem p;
        p.cause = ProblemCause::EmptyScene;
        p.blocking = false;
        p.summary = QStringLiteral("the scene is empty");
        p.text = QStringLiteral("The scene has no parts, so there is nothing to hang or to check.");
        p.suggestion = QStringLiteral(
            "Draw a hoop (Paint tool), import a mesh part, or open one of the examples.");
        out.problems.push_back(p);
        return out;
    }
    out.stable = verdict.stable;
    if (!verdict.valid) {
        out.headline =
            QStringLiteral("Cannot check: %1").arg(verdict.reasons.join(QStringLiteral("; ")));
        return out;
    }

    const StaticAnalysis& statics = verdict.statics;
    const bool elasticValid = statics.elastic.solved && statics.elastic.converged;
    out.elasticFiguresValid = elasticValid;
    const bool figuresValid = verdict.simulated || elasticValid; // sag / turn figures are results
    const Eigen::Vector3d up = upDirection(scene);
    const std::vector<Wrench> wrench = residualWrenches(scene, statics);
    const Eigen::AlignedBox3d bounds = document.bounds();
    const double topMm =
        bounds.isEmpty() ? 0.0 : std::max(bounds.min().dot(up), bounds.max().dot(up));
    const double hookTopMm = topMm + options.hookClearanceMm;
    const StaticVerdictOptions& tol = options.tolerances;

    auto bodyIndex = [&](model::HoopId id) { return map.bodyOf(id); };
    auto comMm = [&](int body) {
        return Eigen::Vector3d(scene.bodies[static_cast<size_t>(body)].com / kMetresPerMm);
    };
    auto holds = [](const HoopReport& h) {
        return h.connectedToWorld && (h.hangsAsDesigned || h.heldByPrestress);
    };

    /// Where one vertical hook above the part would hold it, in words.
    auto hookAdvice = [&](const HoopReport& h) -> QString {
        const int b = bodyIndex(h.id);
        if (b < 0)
            return {};
        const Eigen::Vector3d com = comMm(b);
        double off = 0.0;
        const Eigen::Vector3d tie = surfacePointNearestVertical(document, h.id, com, up, &off);
        const Eigen::Vector3d hook = tie + (hookTopMm - tie.dot(up)) * up;
        if (off <= 1.0)
            return QStringLiteral("Hang %1 from a point straight above its centre of mass %2: a "
                                  "vertical hook at %3, "
                                  "tied at %4 (a %5 mm string).")
                .arg(h.name, point(com), point(hook), point(tie), fmt((hook - tie).norm(), 1));
        return QStringLiteral("Hang %1 from points around the vertical through its centre of mass "
                              "%2: its surface "
                              "comes no nearer than %3 mm to that line, so one hook would tilt it "
                              "— e.g. three vertical "
                              "hooks %4 mm above the sculpture, tied around it so that their tie "
                              "points surround "
                              "the centre of mass.")
            .arg(h.name, point(com), fmt(off, 1), fmt(options.hookClearanceMm, 0));
    };
    const QString suggestTool = QStringLiteral(
        " `stringsculpt-cli suggest FILE --out FIXED.sculpt` places hooks like these.");

    // --- Not held --------------------------------------------------------------------------------
    {
        Problem p;
        p.cause = ProblemCause::NotHeld;
        QStringList advice;
        double weight = 0.0;
        for (const HoopReport& h : verdict.hoops) {
            if (h.connectedToWorld)
                continue;
            p.parts.push_back(h.id);
            p.partNames << h.name;
            weight += h.weightN;
            if (advice.size() < 3)
                advice << hookAdvice(h);
        }
        if (!p.parts.empty()) {
            p.weight = weight;
            p.summary =
                p.parts.size() == 1
                    ? QStringLiteral("%1 is not held by anything").arg(p.partNames.first())
                    : QStringLiteral("%1 parts are not held by anything").arg(p.parts.size());
            p.text = QStringLiteral("%1 %2 not held: no string or hook leads from %3 to a hook or "
                                    "the ground, so %4 "
                                    "(%5 N).")
                         .arg(listNames(p.partNames), p.parts.size() == 1 ? "is" : "are",
                              p.parts.size() == 1 ? "it" : "them",
                              p.parts.size() == 1 ? "it falls" : "they fall", fmt(weight, 3));
            p.suggestion =
                QStringLiteral("String %1 to a part that is held, or hang %2 from hooks. ")
                    .arg(p.parts.size() == 1 ? "it" : "them", p.parts.size() == 1 ? "it" : "them") +
                advice.join(' ') + suggestTool;
            out.problems.push_back(p);
        }
    }

    // --- Twist and must-turn
    // -----------------------------------------------------------------------
    std::vector<const HoopReport*> twisting, turning;
    const bool anyFailing =
        std::any_of(verdict.hoops.begin(), verdict.hoops.end(),
                    [&](const HoopReport& h) { return h.connectedToWorld && !holds(h); });
    const std::vector<char> untwisted = anyFailing && scene.gravity.norm() > 0.0
                                            ? holdsWithoutTwist(scene)
                                            : std::vector<char>(scene.bodies.size(), 0);
    for (const HoopReport& h : verdict.hoops) {
        if (!h.connectedToWorld || holds(h))
            continue;
        const int b = bodyIndex(h.id);
        // A twist: it would hang if only the torque about the gravity axis did not have to balance.
        const bool twist = b >= 0 && static_cast<size_t>(b) < untwisted.size() &&
                           untwisted[static_cast<size_t>(b)];
        (twist ? twisting : turning).push_back(&h);
    }
    // The stringings on the twisting parts that lean one way (the ones to cross).
    std::vector<const model::Stringing*> leaning;
    if (!twisting.empty()) {
        for (const model::Stringing& s : document.stringings()) {
            const model::Sector* from = document.sector(s.from);
            const model::Sector* to = document.sector(s.to);
            if (!from || !to)
                continue;
            const bool touches =
                std::any_of(twisting.begin(), twisting.end(), [&](const HoopReport* h) {
                    return h->id == from->hoop || h->id == to->hoop;
                });
            if (touches && std::abs(stringingLean(map, scene, s.id)) >= options.leanCoherence)
                leaning.push_back(&s);
        }
    }
    if (!twisting.empty()) {
        Problem p;
        p.cause = ProblemCause::Twist;
        double maxTorqueNmm = 0.0, maxTurnDeg = 0.0;
        for (const HoopReport* h : twisting) {
            p.parts.push_back(h->id);
            p.partNames << h->name;
            const int b = bodyIndex(h->id);
            maxTorqueNmm = std::max(
                maxTorqueNmm, std::abs(wrench[static_cast<size_t>(b)].torque.dot(up)) * 1000.0);
            if (verdict.simulated) {
                maxTurnDeg = std::max(maxTurnDeg, h->rotationDeg);
            } else if (elasticValid) {
                const Eigen::AngleAxisd aa(statics.bodies[static_cast<size_t>(b)].pose.linear());
                maxTurnDeg =
                    std::max(maxTurnDeg, std::abs(aa.angle() * aa.axis().dot(up)) * kDegPerRad);
            }
        }
        QStringList changes, leaningNames;
        for (const model::Stringing* s : leaning) {
            StringGroup g;
            g.stringing = s->id;
            g.name = s->name.isEmpty() ? QStringLiteral("stringing %1").arg(s->id.value) : s->name;
            const int n = static_cast<int>(document.strings(s->id).size());
            g.count = n;
            for (int k = 0; k < n && k < kMaxListedStrings; ++k)
                g.indices.push_back(k);
            leaningNames << g.name;
            p.strings.push_back(g);
            if (changes.size() < 3)
                changes << crossingFor(*s);
        }
        const bool tower = twisting.size() >= 3;
        const bool rings = std::all_of(twisting.begin(), twisting.end(), [&](const HoopReport* h) {
            return isRing(document, h->id);
        });
        const QString noun = rings ? QStringLiteral("rings") : QStringLiteral("parts");
        const bool one = twisting.size() == 1;
        const QString figure =
            verdict.simulated ? QStringLiteral("%1 up to %2° in the simulation")
                                    .arg(one ? "turns" : "turn", fmt(maxTurnDeg, 0))
            : elasticValid
                ? QStringLiteral("%1 up to %2° about the vertical")
                      .arg(one ? "turns" : "turn", fmt(maxTurnDeg, 0))
                : QStringLiteral("%1 the twist of %2 strings about the vertical (the elastic solve "
                                 "did not converge)")
                      .arg(one ? "cannot resist" : "cannot resist", one ? "its" : "their");
        if (tower)
            p.summary = QStringLiteral("the tower untwists — %1 %2 %3")
                            .arg(twisting.size())
                            .arg(noun, figure);
        else
            p.summary =
                QStringLiteral("%1 untwists — %2 %3")
                    .arg(one ? listNames(p.partNames) : QStringLiteral("the design"),
                         one ? QString() : QStringLiteral("%1 %2").arg(twisting.size()).arg(noun),
                         figure)
                    .replace(QStringLiteral("—  "), QStringLiteral("— "));
        p.weight = maxTorqueNmm;
        p.text =
            QStringLiteral(
                "%1, so the tensions that carry the weight add up to a torque about the vertical "
                "that nothing opposes: strings and hooks that hang straight down cannot resist it. "
                "%2 cannot hang as drawn (they would hang if that torque did not have to balance, "
                "up to %3 N·mm left on one part); %4 turn until the strings stand straight.")
                .arg(leaningNames.isEmpty()
                         ? QStringLiteral(
                               "The strings and hooks on these parts lean around the vertical")
                         : QStringLiteral(
                               "Every string of %1 leans the same way around the vertical")
                               .arg(listNames(leaningNames)),
                     listNames(p.partNames), fmt(maxTorqueNmm, 1),
                     twisting.size() == 1 ? "it would" : "they would");
        if (leaning.empty())
            p.suggestion = QStringLiteral(
                "Add strings that cross the present ones (leaning the other way around the "
                "vertical), so that their torques cancel on every part.");
        else
            p.suggestion =
                QStringLiteral(
                    "Make the strings cross so that their leans cancel on every part: %1.")
                    .arg(changes.join(QStringLiteral("; ")) +
                         (leaning.size() > 3
                              ? QStringLiteral("; the same for the %1 other leaning stringings")
                                    .arg(leaning.size() - 3)
                              : QString()));
        p.suggestion +=
            tower ? QStringLiteral(" Hooks cannot stop a whole tower turning.")
                  : QStringLiteral(
                        " Or hold it against turning with hooks whose strings lean the other way.");
        out.problems.push_back(p);
    }
    for (const HoopReport* h : turning) {
        Problem p;
        p.cause = ProblemCause::MustTurn;
        p.parts.push_back(h->id);
        p.partNames << h->name;
        for (const HookReport& k : verdict.hooks)
            if (k.hoop == h->id) {
                p.hooks.push_back(k.id);
                p.hookNames << k.name;
            }
        p.weight = h->residualFraction;
        p.summary = QStringLiteral("%1 must %2 to hang (residual %3 % of its weight)")
                        .arg(h->name, h->standsOnGround ? "tip" : "swing or tip",
                             fmt(100.0 * h->residualFraction, 1));
        p.text =
            QStringLiteral(
                "%1 cannot %2 as drawn: the strings and hooks that hold it cannot balance its "
                "weight "
                "at the drawn pose (residual %3 N, %4 % of its weight; torque %5 N·mm). Its centre "
                "of "
                "mass is off the line its supports can balance, so it must turn or tip until it is "
                "below them.")
                .arg(h->name, h->standsOnGround ? "stand" : "hang", fmt(h->residualN, 3),
                     fmt(100.0 * h->residualFraction, 1), fmt(1000.0 * h->residualTorqueNm, 2));
        if (figuresValid)
            p.text += QStringLiteral(" %1 it moves %2 mm and turns %3°.")
                          .arg(verdict.simulated ? "In the simulation" : "In the elastic solution",
                               fmt(h->displacementMm, 1), fmt(h->rotationDeg, 1));
        p.suggestion = hookAdvice(*h) + suggestTool;
        out.problems.push_back(p);
    }

    // --- Breaking loads
    // ------------------------------------------------------------------------------
    for (const StringingReport& s : verdict.stringings) {
        if (s.overloadedCount <= 0)
            continue;
        Problem p;
        p.cause = ProblemCause::Overloaded;
        StringGroup g;
        g.stringing = s.id;
        g.name = s.name;
        g.count = s.overloadedCount;
        for (size_t k = 0;
             k < s.tensionsN.size() && g.indices.size() < static_cast<size_t>(kMaxListedStrings);
             ++k)
            if (s.breakingLoadN > 0.0 && s.tensionsN[k] * tol.safetyFactor >= s.breakingLoadN)
                g.indices.push_back(static_cast<int>(k));
        p.strings.push_back(g);
        p.weight = s.utilisation;
        p.summary = QStringLiteral("%1 strings of %2 reach their breaking load")
                        .arg(s.overloadedCount)
                        .arg(s.name);
        p.text = QStringLiteral("%1 of the %2 strings of %3 reach their breaking load: peak %4 N "
                                "against %5 N (%6 %)%7.")
                     .arg(s.overloadedCount)
                     .arg(s.stringCount)
                     .arg(s.name, fmt(s.peakTensionN, 2), fmt(s.breakingLoadN, 1),
                          fmt(100.0 * s.utilisation, 0),
                          elasticValid || verdict.simulated
                              ? QString()
                              : QStringLiteral(" (tensions at the drawn pose)"));
        p.suggestion =
            QStringLiteral(
                "Use a string rated for at least %1 N (1.5 × the peak), or spread the load over "
                "more strings.")
                .arg(fmt(std::ceil(1.5 * s.peakTensionN), 0));
        out.problems.push_back(p);
    }
    for (const HookReport& h : verdict.hooks) {
        if (!(h.breakingLoadN > 0.0) || h.tensionN * tol.safetyFactor < h.breakingLoadN)
            continue;
        Problem p;
        p.cause = ProblemCause::Overloaded;
        p.hooks.push_back(h.id);
        p.hookNames << h.name;
        p.parts.push_back(h.hoop);
        p.partNames << DocumentNames::of(document).hoopName(h.hoop);
        p.weight = h.tensionN / h.breakingLoadN;
        p.summary = QStringLiteral("%1 reaches its breaking load").arg(h.name);
        p.text = QStringLiteral("%1 carries %2 N, at or over the %3 N its cord is taken to hold.")
                     .arg(h.name, fmt(h.tensionN, 2), fmt(h.breakingLoadN, 0));
        p.suggestion = QStringLiteral(
            "Share the load with more hooks, or hang the part from a stronger cord.");
        out.problems.push_back(p);
    }

    // --- Unstable balance, moving too far
    // ---------------------------------------------------------------
    if (statics.stability.evaluated && !statics.stability.stable &&
        (elasticValid || !statics.elastic.solved)) {
        Problem p;
        p.cause = ProblemCause::UnstableBalance;
        p.weight = statics.stability.negativeModes;
        p.summary = QStringLiteral("its rest pose is an unstable balance");
        p.text = QStringLiteral("The pose it comes to rest in is an unstable balance: %1 %2 of "
                                "negative stiffness, so a "
                                "small push makes it tip or turn away.")
                     .arg(statics.stability.negativeModes)
                     .arg(statics.stability.negativeModes == 1 ? "direction" : "directions");
        p.suggestion = QStringLiteral(
            "Tie the hooks above the parts' centres of mass (a part held from below its "
            "centre of mass tips over), or add strings that resist the turn.");
        out.problems.push_back(p);
    }
    if (figuresValid) {
        for (const HoopReport& h : verdict.hoops) {
            if (!holds(h))
                continue; // explained above
            if (h.displacementMm <= tol.maxDisplacementMm && h.rotationDeg <= tol.maxRotationDeg)
                continue;
            Problem p;
            p.cause = ProblemCause::MovesTooFar;
            p.parts.push_back(h.id);
            p.partNames << h.name;
            p.weight = std::max(h.displacementMm / tol.maxDisplacementMm,
                                h.rotationDeg / tol.maxRotationDeg);
            p.summary = QStringLiteral("%1 sags %2 mm").arg(h.name, fmt(h.displacementMm, 1));
            p.text =
                QStringLiteral(
                    "%1 hangs as drawn but its strings stretch: %2 it moves %3 mm and turns %4° "
                    "(allowed %5 mm, %6°).")
                    .arg(h.name, verdict.simulated ? "in the simulation" : "under its load",
                         fmt(h.displacementMm, 2), fmt(h.rotationDeg, 2),
                         fmt(tol.maxDisplacementMm, 1), fmt(tol.maxRotationDeg, 1));
            p.suggestion = QStringLiteral(
                "Use stiffer or more strings between it and its hooks, or shorter hook "
                "strings (a string stretches by tension × length / EA).");
            out.problems.push_back(p);
        }
    }

    // --- Solver status
    // ------------------------------------------------------------------------------
    if (verdict.simulated && (verdict.diverged || !verdict.settled)) {
        Problem p;
        p.cause = ProblemCause::SimulationNotSettled;
        p.summary = verdict.diverged ? QStringLiteral("the simulation diverged")
                                     : QStringLiteral("it is still moving after %1 s of simulation")
                                           .arg(fmt(verdict.simulatedSeconds, 1));
        p.text = verdict.diverged
                     ? QStringLiteral("The simulation diverged (%1): its poses are not a result.")
                           .arg(QString::fromStdString(verdict.verdict.settle.reason))
                     : QStringLiteral("The simulation did not come to rest within %1 s (%2 s of "
                                      "wall time): the parts "
                                      "are still swinging or sliding.")
                           .arg(fmt(verdict.simulatedSeconds, 1), fmt(verdict.wallSeconds, 1));
        p.suggestion =
            verdict.diverged
                ? QStringLiteral(
                      "Fix the problems above first; a diverging run usually means a "
                      "part falls freely or strings are stretched far past their length.")
                : QStringLiteral(
                      "Simulate longer (--simulate SECONDS), or fix the problems above.");
        out.problems.push_back(p);
    }
    if (statics.elastic.solved && !statics.elastic.converged) {
        Problem p;
        p.cause = ProblemCause::ElasticNotConverged;
        p.summary = QStringLiteral("the elastic solve did not converge");
        p.text = QStringLiteral("The elastic solve (where the strings' stretch lets the parts come "
                                "to rest) did not "
                                "converge: a Newton iteration from the drawn pose, each step "
                                "limited to a tenth of the "
                                "sculpture's size and 14°, stopped after %1 iterations with %2 N "
                                "still unbalanced. Its "
                                "sag, turn and tension figures are not results and are not shown; "
                                "the tensions shown "
                                "are the best ones at the drawn pose.")
                     .arg(statics.elastic.iterations)
                     .arg(fmt(statics.elastic.residualForce, 3));
        p.suggestion = QStringLiteral(
            "Fix the problems above first (there is probably no rest pose near the drawn "
            "one); `check --simulate 20` shows where the sculpture comes to rest.");
        out.problems.push_back(p);
    }

    // --- Advice: contacts and slack strings
    // ------------------------------------------------------------
    for (const ContactReport& c : verdict.contacts) {
        const bool ground = !c.b.value;
        if (ground) {
            const auto it = std::find_if(verdict.hoops.begin(), verdict.hoops.end(),
                                         [&](const HoopReport& h) { return h.id == c.a; });
            if (it != verdict.hoops.end() && it->standsOnGround)
                continue; // it stands there by design
        }
        Problem p;
        p.cause = ProblemCause::Touching;
        p.blocking = false;
        p.parts.push_back(c.a);
        p.partNames << c.aName;
        if (!ground) {
            p.parts.push_back(c.b);
            p.partNames << c.bName;
        }
        p.summary = ground ? QStringLiteral("%1 touches the ground").arg(c.aName)
                           : QStringLiteral("%1 and %2 touch").arg(c.aName, c.bName);
        p.text = ground ? QStringLiteral("In the simulation %1 reaches the ground.").arg(c.aName)
                        : QStringLiteral("In the simulation %1 and %2 touch each other.")
                              .arg(c.aName, c.bName);
        p.suggestion = ground ? QStringLiteral("Raise the hooks or shorten the hook strings so "
                                               "that it hangs clear of the floor.")
                              : QStringLiteral("Move them further apart, or string them so that "
                                               "the strings keep them apart.");
        out.problems.push_back(p);
    }
    const bool slackKnown = elasticValid || !statics.elastic.solved || verdict.simulated;
    if (slackKnown) {
        for (const StringingReport& s : verdict.stringings) {
            if (s.slackCount <= 0)
                continue;
            Problem p;
            p.cause = ProblemCause::SlackStrings;
            p.blocking = false;
            StringGroup g;
            g.stringing = s.id;
            g.name = s.name;
            g.count = s.slackCount;
            for (size_t k = 0; k < s.tensionsN.size() &&
                               g.indices.size() < static_cast<size_t>(kMaxListedStrings);
                 ++k)
                if (s.tensionsN[k] <= 1e-9)
                    g.indices.push_back(static_cast<int>(k));
            p.strings.push_back(g);
            p.weight = s.stringCount > 0 ? double(s.slackCount) / s.stringCount : 0.0;
            p.summary = QStringLiteral("%1 strings of %2 go slack").arg(s.slackCount).arg(s.name);
            p.text =
                QStringLiteral("%1 of the %2 strings of %3 carry nothing %4: they will hang loose.")
                    .arg(s.slackCount)
                    .arg(s.stringCount)
                    .arg(s.name, verdict.simulated ? "at rest in the simulation"
                                 : elasticValid    ? "under the load"
                                                   : "at the drawn pose");
            p.suggestion = QStringLiteral(
                "Give the stringing a pretension so that they stay taut, or leave them out.");
            out.problems.push_back(p);
        }
        QStringList slackHooks;
        Problem hp;
        for (const HookReport& h : verdict.hooks)
            if (h.slack) {
                hp.hooks.push_back(h.id);
                hp.hookNames << h.name;
            }
        if (!hp.hooks.empty()) {
            hp.cause = ProblemCause::SlackStrings;
            hp.blocking = false;
            hp.summary = QStringLiteral("%1 hooks carry nothing").arg(hp.hooks.size());
            hp.text = QStringLiteral("%1 %2 nothing: %3 string goes slack.")
                          .arg(listNames(hp.hookNames), hp.hooks.size() == 1 ? "carries" : "carry",
                               hp.hooks.size() == 1 ? "its" : "each");
            hp.suggestion = QStringLiteral("Remove %1, or move %1 above the part's centre of mass.")
                                .arg(hp.hooks.size() == 1 ? "it" : "them");
            out.problems.push_back(hp);
        }
    }

    // Anything the verdict calls unstable that no problem above explains.
    const bool anyBlocking = std::any_of(out.problems.begin(), out.problems.end(),
                                         [](const Problem& p) { return p.blocking; });
    if (!verdict.stable && !anyBlocking) {
        Problem p;
        p.cause = ProblemCause::Other;
        p.summary =
            verdict.reasons.isEmpty() ? QStringLiteral("unstable") : verdict.reasons.first();
        p.text = verdict.reasons.join(QStringLiteral("; "));
        p.suggestion = QStringLiteral("See the figures below.");
        out.problems.push_back(p);
    }

    std::stable_sort(out.problems.begin(), out.problems.end(),
                     [](const Problem& a, const Problem& b) {
                         if (a.blocking != b.blocking)
                             return a.blocking;
                         if (a.cause != b.cause)
                             return rank(a.cause) < rank(b.cause);
                         return a.weight > b.weight;
                     });

    // --- Parts by distance from holding
    // --------------------------------------------------------------
    for (const HoopReport& h : verdict.hoops) {
        PartDistance d;
        d.id = h.id;
        d.name = h.name;
        d.connected = h.connectedToWorld;
        d.holds = holds(h);
        d.residualN = h.residualN;
        d.residualFraction = h.residualFraction;
        d.residualTorqueNm = h.residualTorqueNm;
        if (figuresValid) {
            d.displacementMm = h.displacementMm;
            d.rotationDeg = h.rotationDeg;
        }
        const bool far = figuresValid && (h.displacementMm > tol.maxDisplacementMm ||
                                          h.rotationDeg > tol.maxRotationDeg);
        d.status = !h.connectedToWorld ? QStringLiteral("not held")
                   : !d.holds          ? QStringLiteral("cannot hang as drawn")
                   : far               ? QStringLiteral("moves too far")
                                       : QStringLiteral("holds");
        out.partsByDistance.push_back(d);
    }
    std::stable_sort(out.partsByDistance.begin(), out.partsByDistance.end(),
                     [](const PartDistance& a, const PartDistance& b) {
                         if (a.connected != b.connected)
                             return !a.connected;
                         if (a.holds != b.holds)
                             return !a.holds;
                         if (!a.holds) { // both fail: the larger residual first
                             if (a.residualFraction != b.residualFraction)
                                 return a.residualFraction > b.residualFraction;
                             if (a.residualTorqueNm != b.residualTorqueNm)
                                 return a.residualTorqueNm > b.residualTorqueNm;
                         }
                         return a.displacementMm.value_or(0.0) >
                                b.displacementMm.value_or(0.0); // both hold: the larger sag
                     });

    // --- Headline
    // --------------------------------------------------------------------------------------
    if (verdict.stable) {
        QString figures = QStringLiteral("%1 %2")
                              .arg(verdict.hoops.size())
                              .arg(verdict.hoops.size() == 1 ? "part" : "parts");
        if (figuresValid)
            figures += QStringLiteral(", largest sag %1 mm").arg(fmt(verdict.maxDisplacementMm, 2));
        figures += QStringLiteral(", peak string tension %1 N").arg(fmt(verdict.peakTensionN, 2));
        const bool stands = !verdict.standing.isEmpty();
        const QString how = !stands                 ? QStringLiteral("hangs")
                            : verdict.hooks.empty() ? QStringLiteral("stands")
                                                    : QStringLiteral("holds");
        out.headline = QStringLiteral("Stable: it %1 as drawn — %2").arg(how, figures);
    } else {
        const int blocking = static_cast<int>(std::count_if(
            out.problems.begin(), out.problems.end(), [](const Problem& p) { return p.blocking; }));
        out.headline = QStringLiteral("Unstable: ") + out.problems.front().summary;
        if (blocking > 1)
            out.headline += QStringLiteral(" (and %1 more %2)")
                                .arg(blocking - 1)
                                .arg(blocking == 2 ? "problem" : "problems");
    }
    return out;
}

} // namespace physics
