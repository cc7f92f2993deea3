// BuildSheet: holes, strings, threading order, hook strings and totals of a document (see
// BuildSheet.h and docs/BUILD_SHEETS.md).
#include "model/BuildSheet.h"

#include "model/Patterns.h"

#include "model/Document.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

namespace model {

double unstretchedLength(double designLengthMm, double tensionN, double eaN) {
    if (!std::isfinite(tensionN) || !std::isfinite(eaN) || tensionN <= 0.0 || eaN <= 0.0)
        return designLengthMm;
    return designLengthMm / (1.0 + tensionN / eaN);
}

double hoopRunLength(double s1Mm, double s2Mm, double lengthMm, bool closed) {
    const double d = std::abs(s1Mm - s2Mm);
    if (!closed || !(lengthMm > 0.0))
        return d;
    const double wrapped = std::fmod(d, lengthMm);
    return std::min(wrapped, lengthMm - wrapped);
}

std::vector<std::vector<TrailStep>> eulerTrails(int vertexCount,
                                                const std::vector<std::pair<int, int>>& edges) {
    std::vector<std::vector<TrailStep>> trails;
    const int realCount = int(edges.size());
    if (vertexCount <= 0 || realCount == 0)
        return trails;
    for (const auto& [u, w] : edges)
        if (u < 0 || w < 0 || u >= vertexCount || w >= vertexCount)
            return trails;

    // Connected components over the real edges (union-find).
    std::vector<int> parent(vertexCount);
    std::iota(parent.begin(), parent.end(), 0);
    auto find = [&parent](int v) {
        while (parent[v] != v)
            v = parent[v] = parent[parent[v]];
        return v;
    };
    for (const auto& [u, w] : edges)
        parent[find(u)] = find(w);

    std::vector<int> degree(vertexCount, 0);
    for (const auto& [u, w] : edges) {
        ++degree[u];
        ++degree[w];
    }

    // Components in order of their first edge; their odd vertices in order of first appearance.
    std::vector<int> componentOrder;
    std::map<int, std::vector<int>> oddOf;
    std::map<int, int> firstEdgeOf;
    std::vector<char> seenOdd(vertexCount, 0);
    for (int e = 0; e < realCount; ++e) {
        const int root = find(edges[e].first);
        if (!firstEdgeOf.count(root)) {
            firstEdgeOf[root] = e;
            componentOrder.push_back(root);
        }
        for (int v : {edges[e].first, edges[e].second})
            if (degree[v] % 2 == 1 && !seenOdd[v]) {
                seenOdd[v] = 1;
                oddOf[root].push_back(v);
            }
    }

    // All edges: the real ones, then one virtual edge per pair of odd vertices of a component.
    std::vector<std::pair<int, int>> all = edges;
    for (int root : componentOrder) {
        const std::vector<int>& odd = oddOf[root];
        for (size_t k = 0; k + 1 < odd.size(); k += 2)
            all.push_back({odd[k], odd[k + 1]});
    }
    std::vector<std::vector<int>> adjacency(vertexCount);
    for (int e = 0; e < int(all.size()); ++e) {
        adjacency[all[e].first].push_back(e);
        if (all[e].second != all[e].first)
            adjacency[all[e].second].push_back(e);
    }

    std::vector<char> used(all.size(), 0);
    std::vector<size_t> next(vertexCount, 0);
    struct Walk {
        int vertex;
        int edge; // edge used to arrive, -1 at the start
        int from; // vertex it was walked from
    };
    for (int root : componentOrder) {
        const int start = edges[firstEdgeOf[root]].first;
        // Iterative Hierholzer: the circuit comes out in reverse.
        std::vector<Walk> stack{{start, -1, -1}};
        std::vector<Walk> circuit;
        while (!stack.empty()) {
            const int v = stack.back().vertex;
            while (next[v] < adjacency[v].size() && used[adjacency[v][next[v]]])
                ++next[v];
            if (next[v] == adjacency[v].size()) {
                circuit.push_back(stack.back());
                stack.pop_back();
                continue;
            }
            const int e = adjacency[v][next[v]];
            used[e] = 1;
            const int w = all[e].first == v ? all[e].second : all[e].first;
            stack.push_back({w, e, v});
        }
        std::reverse(circuit.begin(), circuit.end());
        std::vector<Walk> steps(circuit.begin() + 1, circuit.end()); // drop the start marker
        // Rotate so that the circuit begins just after a virtual edge, then split at virtual edges.
        auto isVirtual = [realCount](const Walk& w) { return w.edge >= realCount; };
        auto firstVirtual = std::find_if(steps.begin(), steps.end(), isVirtual);
        if (firstVirtual != steps.end())
            std::rotate(steps.begin(), firstVirtual + 1, steps.end());
        std::vector<TrailStep> trail;
        for (const Walk& w : steps) {
            if (isVirtual(w)) {
                if (!trail.empty())
                    trails.push_back(std::move(trail));
                trail.clear();
                continue;
            }
            trail.push_back({w.edge, edges[w.edge].first != w.from});
        }
        if (!trail.empty())
            trails.push_back(std::move(trail));
    }
    return trails;
}

namespace {

QString orDefault(const QString& name, const char* kind, quint64 id) {
    return name.isEmpty() ? QStringLiteral("%1 %2").arg(QLatin1String(kind)).arg(id) : name;
}

/// Holes and hoops by hole reference, built once the hoops are done.
struct HoleIndex {
    std::map<std::pair<quint64, int>, const BuildSheetHole*> holes;
    std::map<quint64, const BuildSheetHoop*> hoopOfSector;
    explicit HoleIndex(const BuildSheet& sheet) {
        for (const BuildSheetHoop& h : sheet.hoops) {
            for (const BuildSheetSector& s : h.sectors)
                hoopOfSector[s.id.value] = &h;
            for (const BuildSheetHole& hole : h.holes)
                holes[{hole.sector.value, hole.index}] = &hole;
        }
    }
    const BuildSheetHole* hole(const HoleRef& ref) const {
        auto it = holes.find({ref.sector.value, ref.index});
        return it == holes.end() ? nullptr : it->second;
    }
    const BuildSheetHoop* hoop(const HoleRef& ref) const {
        auto it = hoopOfSector.find(ref.sector.value);
        return it == hoopOfSector.end() ? nullptr : it->second;
    }
};

void reverseTrail(ThreadPath& path) {
    std::reverse(path.steps.begin(), path.steps.end());
    for (ThreadStep& s : path.steps)
        std::swap(s.enter, s.exit);
}

StringingThreading thread(const HoleIndex& index, const BuildSheetStringing& st, double allowance) {
    StringingThreading result;
    result.stringing = st.id;
    // Vertices: the holes the strings use, numbered in order of first use.
    std::vector<HoleRef> holes;
    auto vertexOf = [&holes](const HoleRef& ref) {
        for (size_t i = 0; i < holes.size(); ++i)
            if (holes[i] == ref)
                return int(i);
        holes.push_back(ref);
        return int(holes.size() - 1);
    };
    std::vector<std::pair<int, int>> edges;
    for (const BuildSheetString& s : st.strings)
        edges.push_back({vertexOf(s.a), vertexOf(s.b)});

    for (const std::vector<TrailStep>& trail : eulerTrails(int(holes.size()), edges)) {
        ThreadPath path;
        for (const TrailStep& step : trail) {
            const BuildSheetString& s = st.strings[step.edge];
            path.steps.push_back({step.edge, step.reversed ? s.b : s.a, step.reversed ? s.a : s.b});
        }
        // Walk each trail so that it starts with its lower-numbered end string.
        if (path.steps.size() > 1 && path.steps.front().string > path.steps.back().string)
            reverseTrail(path);
        result.paths.push_back(std::move(path));
    }
    std::sort(result.paths.begin(), result.paths.end(),
              [](const ThreadPath& x, const ThreadPath& y) {
                  auto lowest = [](const ThreadPath& p) {
                      int m = p.steps.front().string;
                      for (const ThreadStep& s : p.steps)
                          m = std::min(m, s.string);
                      return m;
                  };
                  return lowest(x) < lowest(y);
              });

    auto hoopOf = [&index](const HoleRef& ref) { return index.hoop(ref); };
    auto stringsLength = [&st](const ThreadPath& p) {
        double sum = 0.0;
        for (const ThreadStep& s : p.steps)
            sum += st.strings[s.string].unstretchedLengthMm;
        return sum;
    };

    // Join the trails greedily into threads: after each trail take the remaining trail with an end
    // on the same hoop nearest (along the hoop) to where the thread is, turned to start there.
    std::vector<ThreadPath> ordered;
    std::vector<char> taken(result.paths.size(), 0);
    for (size_t first = 0; first < result.paths.size(); ++first) {
        if (taken[first])
            continue;
        taken[first] = 1;
        Thread t;
        ordered.push_back(result.paths[first]);
        t.paths.push_back(int(ordered.size() - 1));
        t.stringsMm += stringsLength(ordered.back());
        for (;;) {
            const HoleRef at = ordered.back().steps.back().exit;
            const BuildSheetHoop* hoop = hoopOf(at);
            const BuildSheetHole* here = index.hole(at);
            if (!hoop || !here)
                break;
            int best = -1;
            bool bestReversed = false;
            double bestRun = 0.0;
            for (size_t k = 0; k < result.paths.size(); ++k) {
                if (taken[k])
                    continue;
                const ThreadPath& p = result.paths[k];
                for (bool reversed : {false, true}) {
                    const HoleRef end = reversed ? p.steps.back().exit : p.steps.front().enter;
                    const BuildSheetHole* there = index.hole(end);
                    if (!there || hoopOf(end) != hoop)
                        continue;
                    const double run = hoopRunLength(here->arcLengthMm, there->arcLengthMm,
                                                     hoop->lengthMm, hoop->closed);
                    if (best < 0 || run < bestRun - 1e-9) {
                        best = int(k);
                        bestReversed = reversed;
                        bestRun = run;
                    }
                }
            }
            if (best < 0)
                break;
            taken[best] = 1;
            ordered.push_back(result.paths[best]);
            if (bestReversed)
                reverseTrail(ordered.back());
            t.paths.push_back(int(ordered.size() - 1));
            t.runsMm.push_back(bestRun);
            t.runMm += bestRun;
            t.stringsMm += stringsLength(ordered.back());
        }
        t.lengthMm = t.stringsMm + t.runMm + 2.0 * allowance;
        result.threads.push_back(std::move(t));
    }
    result.paths = std::move(ordered);
    return result;
}

} // namespace

int BuildSheet::holeCount() const {
    int n = 0;
    for (const BuildSheetHoop& h : hoops)
        n += int(h.holes.size());
    return n;
}

int BuildSheet::stringCount() const {
    int n = 0;
    for (const BuildSheetStringing& s : stringings)
        n += int(s.strings.size());
    return n;
}

const BuildSheetHoop* BuildSheet::hoop(HoopId id) const {
    for (const BuildSheetHoop& h : hoops)
        if (h.id == id)
            return &h;
    return nullptr;
}

const BuildSheetHole* BuildSheet::hole(const HoleRef& ref) const {
    for (const BuildSheetHoop& h : hoops)
        for (const BuildSheetHole& hole : h.holes)
            if (hole.sector == ref.sector && hole.index == ref.index)
                return &hole;
    return nullptr;
}

BuildSheet makeBuildSheet(const Document& document, const BuildSheetOptions& options) {
    BuildSheet sheet;
    const double allowance =
        std::isfinite(options.knotAllowanceMm) ? std::max(0.0, options.knotAllowanceMm) : 0.0;
    sheet.knotAllowanceMm = allowance;
    sheet.withTensions = !options.tensionsN.isEmpty();

    for (const Hoop& h : document.hoops()) {
        const sweep::HoopSolid& solid = document.solid(h.id);
        BuildSheetHoop hoop;
        hoop.id = h.id;
        hoop.name = orDefault(h.name, "hoop", h.id.value);
        hoop.lengthMm = solid.length();
        hoop.closed = solid.closed();
        hoop.meshPart = h.shape.isMesh();
        if (!solid.centreline().empty())
            hoop.datumWorld = document.hoopTransform(h.id) * solid.centreline().front();
        for (SectorId sid : document.sectorsOf(h.id)) {
            const Sector* s = document.sector(sid);
            if (!s)
                continue;
            BuildSheetSector sector;
            sector.id = sid;
            sector.name = orDefault(s->name, "sector", sid.value);
            sector.sideDeg = s->sideDeg;
            sector.reverse = s->direction == SectorDirection::Reverse;
            double span = s->end - s->start;
            if (span <= 0.0)
                span += 1.0; // the same rule as Document::localAnchorPoints
            sector.startMm = s->start * hoop.lengthMm;
            double end = s->start + span;
            if (hoop.closed)
                end -= std::floor(end);
            else
                end = std::min(end, 1.0);
            sector.endMm =
                (span >= 1.0 && hoop.closed) ? sector.startMm + hoop.lengthMm : end * hoop.lengthMm;
            const std::vector<Vec3>& local = document.localAnchorPoints(sid);
            const std::vector<Vec3>& world = document.anchorPoints(sid);
            const int n = int(std::min(local.size(), world.size()));
            sector.holeCount = n;
            for (int i = 0; i < n; ++i) {
                const int cell = sector.reverse ? n - 1 - i : i;
                double t = s->start + (cell + 0.5) / n * span;
                if (hoop.closed)
                    t -= std::floor(t);
                else
                    t = std::clamp(t, 0.0, 1.0);
                BuildSheetHole hole;
                hole.hoop = h.id;
                hole.sector = sid;
                hole.index = i;
                hole.arcLengthMm = t * hoop.lengthMm;
                hole.sideDeg = s->sideDeg;
                hole.world = world[i];
                hole.local = local[i];
                hoop.holes.push_back(hole);
            }
            hoop.sectors.push_back(sector);
        }
        sheet.hoops.push_back(std::move(hoop));
    }

    const HoleIndex index(sheet);
    for (const Stringing& s : document.stringings()) {
        BuildSheetStringing st;
        st.id = s.id;
        st.name = orDefault(s.name, "stringing", s.id.value);
        st.colour = s.colour;
        st.from = s.from;
        st.to = s.to;
        st.pattern = patternLabel(s.pattern); // "shifted", "formula: …", "drawn: …"
        st.material = s.material;
        const std::vector<StringSegment>& segments = document.strings(s.id);
        const auto tensions = options.tensionsN.value(s.id);
        for (int k = 0; k < int(segments.size()); ++k) {
            BuildSheetString string;
            string.stringing = s.id;
            string.index = k;
            string.a = {s.from, segments[k].holes.from};
            string.b = {s.to, segments[k].holes.to};
            const BuildSheetHole* a = index.hole(string.a);
            const BuildSheetHole* b = index.hole(string.b);
            string.designLengthMm = (a && b) ? (a->world - b->world).norm() : segments[k].length;
            if (k < int(tensions.size()) && std::isfinite(tensions[k])) {
                string.hasTension = true;
                string.tensionN = tensions[k];
            } else if (s.material.pretensionN > 0.0) {
                // Prestress: the string carries its pretension at the design, so it is cut shorter.
                string.hasTension = true;
                string.tensionN = s.material.pretensionN;
            }
            string.unstretchedLengthMm =
                unstretchedLength(string.designLengthMm, string.hasTension ? string.tensionN : 0.0,
                                  s.material.stiffnessEaN);
            string.cutLengthMm = string.unstretchedLengthMm + 2.0 * allowance;
            st.strings.push_back(string);
        }
        st.threading = thread(index, st, allowance);
        sheet.stringings.push_back(std::move(st));
    }

    for (const Hook& h : document.hooks()) {
        BuildSheetHookString hook;
        hook.id = h.id;
        hook.name = orDefault(h.name, "hook", h.id.value);
        hook.hoop = h.hoop;
        hook.kind = h.kind;
        hook.hookWorld = h.position;
        hook.attachmentWorld = document.hookAttachmentPoint(h.id);
        hook.attachmentLocal = h.localPoint;
        hook.documentLengthMm = h.lengthMm;
        hook.designDistanceMm = (hook.hookWorld - hook.attachmentWorld).norm();
        if (options.hookTensionsN.contains(h.id) &&
            std::isfinite(options.hookTensionsN.value(h.id))) {
            hook.hasTension = true;
            hook.tensionN = options.hookTensionsN.value(h.id);
        }
        if (!hook.hasTension && h.pretensionN > 0.0) {
            hook.hasTension = true;
            hook.tensionN = h.pretensionN;
        }
        // A prestressed rope is cut shorter by its pretension stretch (rest length as in physics/).
        hook.cutLengthMm =
            h.kind == HookKind::Rope
                ? unstretchedLength(h.lengthMm, h.pretensionN, kHookStringEaN) + 2.0 * allowance
                : 0.0;
        sheet.hooks.push_back(hook);
    }

    for (const BuildSheetStringing& st : sheet.stringings) {
        auto it =
            std::find_if(sheet.totals.begin(), sheet.totals.end(), [&st](const ColourTotal& t) {
                return t.colour.rgba() == st.colour.rgba();
            });
        if (it == sheet.totals.end()) {
            sheet.totals.push_back(ColourTotal{});
            it = sheet.totals.end() - 1;
            it->colour = st.colour;
        }
        ++it->stringings;
        it->strings += int(st.strings.size());
        for (const BuildSheetString& s : st.strings) {
            it->designLengthMm += s.designLengthMm;
            it->cutLengthMm += s.cutLengthMm;
        }
        it->paths += int(st.threading.paths.size());
        it->threads += int(st.threading.threads.size());
        for (const Thread& t : st.threading.threads) {
            it->runLengthMm += t.runMm;
            it->threadedLengthMm += t.lengthMm;
        }
    }
    return sheet;
}

} // namespace model
