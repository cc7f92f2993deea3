// SuggestHooks.cpp — the greedy hook placement of physics/SuggestHooks.h: candidate vertical hooks
// on the parts that do not hold, tensions from the static analysis' NNLS, slack and then weak
// candidates dropped, slack existing hooks moved rather than new ones added, the full static
// verdict checked at the end. Works on a private copy of the document (raw edits, no undo).
#include "physics/SuggestHooks.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

namespace physics {

namespace {

QString fmt(double value, int decimals = 1) {
    return QString::number(value, 'f', decimals);
}

QString point(const Eigen::Vector3d& p) {
    // Rounded first, then + 0.0: no "-0.0" for a coordinate that is 0 to the shown precision.
    const auto r = [](double v) { return std::round(v * 10.0) / 10.0 + 0.0; };
    const Eigen::Vector3d q(r(p.x()), r(p.y()), r(p.z()));
    return QStringLiteral("(%1, %2, %3) mm").arg(fmt(q.x()), fmt(q.y()), fmt(q.z()));
}

struct Analysis {
    AdapterMap map;
    Scene scene;
    DocumentVerdict verdict;
};

Analysis analyseFull(const model::Document& document, const StaticOptions& options = {}) {
    Analysis a;
    a.scene = sceneFromDocument(document, {}, &a.map);
    a.verdict = reportStatic(document, a.map, a.scene, analyse(a.scene, options));
    return a;
}

/// Only what the search needs: NNLS tensions and residuals (no elastic solve, no prestress search).
StaticOptions searchOptions() {
    StaticOptions o;
    o.solveElastic = false;
    o.prestressCheckLimit = 0;
    return o;
}

bool everyPartHolds(const DocumentVerdict& v) {
    return std::all_of(v.hoops.begin(), v.hoops.end(), [](const HoopReport& h) {
        return h.connectedToWorld && (h.hangsAsDesigned || h.heldByPrestress);
    });
}

double hookTension(const Analysis& a, model::HookId id) {
    double t = 0.0;
    for (size_t j = 0; j < a.map.cables.size() && j < a.verdict.statics.cables.size(); ++j)
        if (a.map.cables[j].kind == CableSource::Kind::Hook && a.map.cables[j].hook == id)
            t = std::hypot(t, a.verdict.statics.cables[j].designTension);
    return t;
}

model::Hook verticalHook(const model::Document& document, model::HoopId hoop,
                         const Eigen::Vector3d& tieWorld, const Eigen::Vector3d& up,
                         double hookHeightMm) {
    model::Hook h;
    h.hoop = hoop;
    h.localPoint = document.hoopTransform(hoop).inverse() * tieWorld;
    // Tie point as the document will compute it, so that the string is exactly vertical.
    const Eigen::Vector3d tie = document.hoopTransform(hoop) * h.localPoint;
    h.position = tie + (hookHeightMm - tie.dot(up)) * up;
    h.lengthMm = (h.position - tie).norm();
    h.kind = model::HookKind::Rope;
    return h;
}

QString describe(const model::Document& document, const model::Hook& h) {
    const Eigen::Vector3d tie = document.hoopTransform(h.hoop) * h.localPoint;
    const model::Hoop* hoop = document.hoop(h.hoop);
    const QString part =
        hoop && !hoop->name.isEmpty() ? hoop->name : QStringLiteral("hoop %1").arg(h.hoop.value);
    return QStringLiteral("%1 on %2: hook at %3, tied at %4, %5 mm string")
        .arg(h.name, part, point(h.position), point(tie), fmt(h.lengthMm));
}

} // namespace

SuggestHooksResult suggestHooks(const model::Document& document,
                                const SuggestHooksOptions& options) {
    SuggestHooksResult result;
    const Analysis original = analyseFull(document);
    result.before = diagnose(document, original.map, original.scene, original.verdict);
    if (result.before.empty) {
        result.cause = ProblemCause::EmptyScene;
        result.message = QStringLiteral("Nothing to hang: the scene is empty");
        result.causeText = result.before.problems.front().text;
        result.suggestion = result.before.problems.front().suggestion;
        return result;
    }
    if (!original.verdict.valid) {
        result.cause = ProblemCause::Other;
        result.message = QStringLiteral("Cannot analyse the design: %1")
                             .arg(original.verdict.reasons.join("; "));
        return result;
    }
    if (original.verdict.staticStable) {
        result.ok = true;
        result.data = document.data();
        result.after = result.before;
        result.message =
            original.verdict.standing.isEmpty()
                ? QStringLiteral("It already hangs as drawn and is stable: no hook changed")
                : QStringLiteral("It already holds as drawn and is stable: no hook changed");
        return result;
    }
    auto refuse = [&](const Problem& p, const QString& why) {
        result.cause = p.cause;
        result.causeText = p.text;
        result.suggestion = p.suggestion;
        result.message = why;
    };
    for (const Problem& p : result.before.problems) {
        if (p.cause == ProblemCause::Twist) {
            refuse(p, QStringLiteral(
                          "Hooks cannot make it hang: %1 (cause: twist). Only a stringing change "
                          "can cancel it.")
                          .arg(p.summary));
            result.after = result.before;
            return result;
        }
    }

    // A private copy to edit.
    model::Document work;
    work.reset(document.data());
    const Eigen::Vector3d up = upDirection(original.scene);
    const Eigen::AlignedBox3d bounds = document.bounds();
    double hookHeight =
        (bounds.isEmpty() ? 0.0 : std::max(bounds.min().dot(up), bounds.max().dot(up))) +
        options.hookClearanceMm;
    for (const model::Hook& h : document.hooks())
        if (h.kind == model::HookKind::Rope)
            hookHeight = std::max(hookHeight, h.position.dot(up));

    // 1. Rope hooks at their design distance.
    for (const model::Hook& h : document.hooks()) {
        if (h.kind != model::HookKind::Rope || h.pretensionN > 0.0)
            continue;
        const double distance = (h.position - document.hookAttachmentPoint(h.id)).norm();
        if (std::abs(distance - h.lengthMm) <= 1e-9)
            continue;
        model::Hook after = h;
        after.lengthMm = distance;
        work.replaceHook(after);
    }

    // 2. Candidates on the parts that do not hold and on their direct neighbours.
    std::set<quint64> failing;
    for (const HoopReport& h : original.verdict.hoops)
        if (!h.connectedToWorld || !(h.hangsAsDesigned || h.heldByPrestress))
            failing.insert(h.id.value);
    std::set<quint64> targets = failing;
    for (const model::Stringing& s : document.stringings()) {
        const model::Sector* a = document.sector(s.from);
        const model::Sector* b = document.sector(s.to);
        if (!a || !b)
            continue;
        if (failing.count(a->hoop.value))
            targets.insert(b->hoop.value);
        if (failing.count(b->hoop.value))
            targets.insert(a->hoop.value);
    }
    std::vector<model::HookId> candidates;
    int serial = 0;
    auto addCandidate = [&](model::HoopId hoop, const Eigen::Vector3d& tie) {
        model::Hook h = verticalHook(work, hoop, tie, up, hookHeight);
        for (const model::Hook& other : work.hooks()) // the same tie point twice adds nothing
            if (other.hoop == hoop && (other.localPoint - h.localPoint).norm() < 1e-6)
                return;
        h.id = model::HookId(work.allocateId());
        h.name = QStringLiteral("Suggested hook %1").arg(++serial);
        work.insertHook(static_cast<int>(work.hooks().size()), h);
        candidates.push_back(h.id);
    };
    auto comOf = [&](model::HoopId hoop) {
        return Eigen::Vector3d(
            original.scene.bodies[static_cast<size_t>(original.map.bodyOf(hoop))].com /
            kMetresPerMm);
    };
    const StaticOptions search = searchOptions();
    // First the plainest answer: one vertical hook straight above each failing part's centre of
    // mass, tied where its surface comes nearest that vertical.
    for (const model::Hoop& hoop : document.hoops())
        if (failing.count(hoop.id.value) && original.map.bodyOf(hoop.id) >= 0)
            addCandidate(hoop.id, surfacePointNearestVertical(work, hoop.id, comOf(hoop.id), up));
    const bool plainWorks = everyPartHolds(analyseFull(work, search).verdict);
    for (const model::Hoop& hoop : document.hoops()) {
        if (plainWorks || !targets.count(hoop.id.value))
            continue;
        const int body = original.map.bodyOf(hoop.id);
        if (body < 0)
            continue;
        const Eigen::Vector3d com = comOf(hoop.id);
        addCandidate(hoop.id, surfacePointNearestVertical(work, hoop.id, com, up));
        const sweep::TriangleMesh& mesh = work.solid(hoop.id).mesh();
        const Eigen::Isometry3d t = work.hoopTransform(hoop.id);
        const Eigen::Vector3d e1 = up.unitOrthogonal(), e2 = up.cross(e1);
        for (int k = 0; k < options.candidateDirections; ++k) {
            const double phi = 2.0 * std::numbers::pi * k / options.candidateDirections;
            const Eigen::Vector3d d = std::cos(phi) * e1 + std::sin(phi) * e2;
            double best = -std::numeric_limits<double>::infinity();
            Eigen::Vector3d tie = com;
            for (size_t v = 0; v < mesh.vertexCount(); ++v) {
                const Eigen::Vector3d p =
                    t * Eigen::Vector3d(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                        mesh.positions[3 * v + 2]);
                const double score = d.dot(p - com) + 0.05 * up.dot(p - com);
                if (score > best) {
                    best = score;
                    tie = p;
                }
            }
            addCandidate(hoop.id, tie);
        }
    }

    // 3. NNLS picks; drop slack candidates, then the weakest while it still hangs.
    Analysis a = analyseFull(work, search);
    if (!everyPartHolds(a.verdict)) {
        const Diagnosis d = diagnose(work, a.map, a.scene, a.verdict);
        result.after = d;
        const Problem& p = d.problems.empty() ? result.before.problems.front() : d.problems.front();
        refuse(
            p,
            QStringLiteral(
                "Hooks cannot make it hang as drawn: even with %1 vertical hooks on %2 parts, %3")
                .arg(candidates.size())
                .arg(targets.size())
                .arg(p.summary));
        return result;
    }
    auto erase = [&](model::HookId id) {
        work.eraseHook(id);
        candidates.erase(std::remove(candidates.begin(), candidates.end(), id), candidates.end());
    };
    for (const model::HookId id : std::vector<model::HookId>(candidates))
        if (hookTension(a, id) <= 1e-9)
            erase(id);
    for (bool removed = true; removed;) {
        removed = false;
        a = analyseFull(work, search);
        std::vector<std::pair<double, model::HookId>> byTension;
        for (const model::HookId id : candidates)
            byTension.emplace_back(hookTension(a, id), id);
        std::sort(byTension.begin(), byTension.end(),
                  [](const auto& x, const auto& y) { return x.first < y.first; });
        for (const auto& [tension, id] : byTension) {
            const model::Hook kept = *work.hook(id);
            const int index = work.indexOf(id);
            work.eraseHook(id);
            if (everyPartHolds(analyseFull(work, search).verdict)) {
                candidates.erase(std::remove(candidates.begin(), candidates.end(), id),
                                 candidates.end());
                removed = true;
                break;
            }
            work.insertHook(index, kept);
        }
    }

    // 4. Existing hooks left slack on the same part take a suggested place instead of a new hook.
    a = analyseFull(work, search);
    for (const model::Hook& existing : document.hooks()) {
        if (existing.kind != model::HookKind::Rope || hookTension(a, existing.id) > 1e-9)
            continue;
        const auto it = std::find_if(candidates.begin(), candidates.end(), [&](model::HookId id) {
            return work.hook(id)->hoop == existing.hoop;
        });
        if (it == candidates.end())
            continue;
        model::Hook moved = *work.hook(*it);
        moved.id = existing.id;
        moved.name = existing.name;
        moved.pretensionN = 0.0;
        work.eraseHook(*it);
        candidates.erase(it);
        work.replaceHook(moved);
    }
    // Number the new hooks 1, 2, … in order.
    serial = 0;
    for (const model::HookId id : candidates) {
        model::Hook h = *work.hook(id);
        h.name = QStringLiteral("Suggested hook %1").arg(++serial);
        work.replaceHook(h);
    }

    const Analysis fixed = analyseFull(work);
    result.after = diagnose(work, fixed.map, fixed.scene, fixed.verdict);
    if (static_cast<int>(candidates.size()) > options.maxNewHooks) {
        Problem p = result.before.problems.front();
        refuse(p,
               QStringLiteral(
                   "Hooks could make it hang, but it needs %1 new hooks, more than the %2 allowed "
                   "(--max-new-hooks)")
                   .arg(candidates.size())
                   .arg(options.maxNewHooks));
        result.suggestion = QStringLiteral("Allow more new hooks (--max-new-hooks %1), or: %2")
                                .arg(candidates.size())
                                .arg(p.suggestion);
        return result;
    }
    if (!fixed.verdict.staticStable || !everyPartHolds(fixed.verdict)) {
        const Problem p = result.after.problems.empty() ? result.before.problems.front()
                                                        : result.after.problems.front();
        refuse(p, QStringLiteral(
                      "With suggested hooks every part hangs as drawn, but the design is still not "
                      "stable: %1")
                      .arg(p.summary));
        return result;
    }

    // The changes, in words.
    for (const model::Hook& after : work.hooks()) {
        const model::Hook* before = document.hook(after.id);
        HookChange c;
        c.after = after;
        if (!before) {
            c.kind = HookChange::Kind::Added;
            c.text = QStringLiteral("added %1").arg(describe(work, after));
            ++result.newHooks;
        } else if (before->position != after.position || before->localPoint != after.localPoint ||
                   before->hoop != after.hoop) {
            c.kind = HookChange::Kind::Moved;
            c.before = *before;
            c.text = QStringLiteral("moved %1").arg(describe(work, after));
        } else if (before->lengthMm != after.lengthMm) {
            c.kind = HookChange::Kind::Lengthened;
            c.before = *before;
            c.text = QStringLiteral("%1: length %2 mm → %3 mm (its design distance)")
                         .arg(after.name, fmt(before->lengthMm, 3), fmt(after.lengthMm, 3));
        } else {
            continue;
        }
        result.changes.push_back(c);
    }
    result.ok = true;
    result.changed = !result.changes.empty();
    result.data = work.data();
    const int changedHooks = static_cast<int>(result.changes.size()) - result.newHooks;
    result.message = QStringLiteral("It hangs as drawn and is stable with %1 new %2%3")
                         .arg(result.newHooks)
                         .arg(result.newHooks == 1 ? "hook" : "hooks")
                         .arg(changedHooks > 0 ? QStringLiteral(" and %1 hook%2 changed")
                                                     .arg(changedHooks)
                                                     .arg(changedHooks == 1 ? "" : "s")
                                               : QString());
    return result;
}

} // namespace physics
