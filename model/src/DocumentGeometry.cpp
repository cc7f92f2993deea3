// DocumentGeometry: the Document's derived geometry — swept solids (hoop-local, rebuilt only after
// a shape edit), sector holes (local positions rebuilt after a shape or sector edit, world
// positions after a move), stringing hole pairs and world strings, bounds and totals. Everything is
// computed lazily from the staleness flags that the raw edits in Document.cpp set.
#include "DerivedCache.h"
#include "model/Document.h"

#include <cmath>
#include <numbers>

namespace model {

namespace {

const sweep::HoopSolid& fallbackSolid() {
    static const sweep::HoopSolid solid = [] {
        sweep::CurveSpec curve;
        curve.width = curve.height = 20.0;
        sweep::ProfileSpec profile;
        profile.width = profile.height = 2.0;
        return sweep::HoopSolid::build(curve, profile);
    }();
    return solid;
}

const std::vector<Vec3> kNoPoints;
const std::vector<AnchorPair> kNoPairs;
const std::vector<StringSegment> kNoStrings;

} // namespace

const sweep::HoopSolid& Document::solid(HoopId id) const {
    const Hoop* h = hoop(id);
    if (!h)
        return fallbackSolid();
    HoopEntry& entry = cache_->hoops[id.value];
    if (entry.solidStale || !entry.solid) {
        entry.solidStale = false;
        entry.error.clear();
        ++cache_->solidBuilds;
        try {
            entry.solid = h->shape.mesh ? sweep::HoopSolid::fromMesh(*h->shape.mesh)
                                        : sweep::HoopSolid::build(h->shape.curve, h->shape.profile,
                                                                  h->shape.sweep);
        } catch (const std::exception& e) {
            entry.solid.reset();
            entry.error = QString::fromStdString(e.what());
        }
    }
    return entry.solid ? *entry.solid : fallbackSolid();
}

QString Document::solidError(HoopId id) const {
    if (!hoop(id))
        return QStringLiteral("no such hoop");
    solid(id);
    return cache_->hoops[id.value].error;
}

quint64 Document::solidBuildCount() const {
    return cache_->solidBuilds;
}

Eigen::Isometry3d Document::hoopTransform(HoopId id) const {
    const Hoop* h = hoop(id);
    return h ? h->pose.isometry() : Eigen::Isometry3d::Identity();
}

const std::vector<Vec3>& Document::localAnchorPoints(SectorId id) const {
    const Sector* s = sector(id);
    if (!s || !hoop(s->hoop))
        return kNoPoints;
    SectorEntry& entry = cache_->sectors[id.value];
    if (entry.localStale) {
        const sweep::HoopSolid& hoopSolid = solid(s->hoop);
        const double length = hoopSolid.length();
        // A mesh part has no centreline and so no holes (validation refuses such sectors; this
        // keeps a stray one harmless).
        const bool noHoles = hoopSolid.isMesh() || hoopSolid.centreline().empty();
        double span = s->end - s->start;
        if (span <= 0.0)
            span += 1.0; // wraps past the seam; start == end is the whole loop
        const int n = noHoles ? 0 : std::max(0, s->anchorCount);
        const double side = s->sideDeg * std::numbers::pi / 180.0;
        entry.local.resize(n);
        for (int i = 0; i < n; ++i) {
            const int cell = s->direction == SectorDirection::Forward ? i : n - 1 - i;
            double t = s->start + (cell + 0.5) / n * span;
            if (hoopSolid.closed())
                t -= std::floor(t);
            entry.local[i] = hoopSolid.evaluate(t * length, side).position;
        }
        entry.localStale = false;
        entry.worldStale = true;
    }
    return entry.local;
}

const std::vector<Vec3>& Document::anchorPoints(SectorId id) const {
    const Sector* s = sector(id);
    if (!s || !hoop(s->hoop))
        return kNoPoints;
    const std::vector<Vec3>& local = localAnchorPoints(id);
    SectorEntry& entry = cache_->sectors[id.value];
    if (entry.worldStale) {
        const Eigen::Isometry3d transform = hoopTransform(s->hoop);
        entry.world.resize(local.size());
        for (size_t i = 0; i < local.size(); ++i)
            entry.world[i] = transform * local[i];
        entry.worldStale = false;
    }
    return entry.world;
}

const std::vector<AnchorPair>& Document::anchorPairs(StringingId id) const {
    const Stringing* s = stringing(id);
    if (!s)
        return kNoPairs;
    StringingEntry& entry = cache_->stringings[id.value];
    if (entry.pairsStale) {
        const Sector* from = sector(s->from);
        const Sector* to = sector(s->to);
        entry.pairs = (from && to)
                          ? model::anchorPairs(s->pattern, from->anchorCount, to->anchorCount)
                          : std::vector<AnchorPair>{};
        entry.pairsStale = false;
        entry.stringsStale = true;
    }
    return entry.pairs;
}

const std::vector<StringSegment>& Document::strings(StringingId id) const {
    const Stringing* s = stringing(id);
    if (!s)
        return kNoStrings;
    const std::vector<AnchorPair>& pairs = anchorPairs(id);
    StringingEntry& entry = cache_->stringings[id.value];
    if (entry.stringsStale) {
        anchorPoints(s->from); // both first: computing one may grow the table the other lives in
        anchorPoints(s->to);
        const std::vector<Vec3>& a = anchorPoints(s->from);
        const std::vector<Vec3>& b = anchorPoints(s->to);
        entry.strings.clear();
        entry.strings.reserve(pairs.size());
        for (const AnchorPair& pair : pairs) {
            if (pair.from >= int(a.size()) || pair.to >= int(b.size()))
                continue;
            StringSegment segment{pair, a[pair.from], b[pair.to], 0.0};
            segment.length = (segment.b - segment.a).norm();
            entry.strings.push_back(segment);
        }
        entry.stringsStale = false;
    }
    return entry.strings;
}

Vec3 Document::hookAttachmentPoint(HookId id) const {
    const Hook* h = hook(id);
    return h ? Vec3(hoopTransform(h->hoop) * h->localPoint) : Vec3::Zero();
}

Eigen::AlignedBox3d Document::bounds() const {
    Eigen::AlignedBox3d box;
    for (const Hoop& h : data_.hoops) {
        const Eigen::Isometry3d transform = h.pose.isometry();
        const std::vector<float>& positions = solid(h.id).mesh().positions;
        for (size_t i = 0; i + 2 < positions.size(); i += 3)
            box.extend(transform * Vec3(positions[i], positions[i + 1], positions[i + 2]));
    }
    for (const Stringing& s : data_.stringings)
        for (const StringSegment& segment : strings(s.id)) {
            box.extend(segment.a);
            box.extend(segment.b);
        }
    for (const Hook& h : data_.hooks) {
        box.extend(h.position);
        box.extend(hookAttachmentPoint(h.id));
    }
    return box;
}

int Document::stringCount() const {
    int count = 0;
    for (const Stringing& s : data_.stringings)
        count += int(strings(s.id).size());
    return count;
}

double Document::totalStringLength() const {
    double total = 0.0;
    for (const Stringing& s : data_.stringings)
        for (const StringSegment& segment : strings(s.id))
            total += segment.length;
    return total;
}

void Document::updateDerived() const {
    for (const Stringing& s : data_.stringings)
        strings(s.id);
    for (const Sector& s : data_.sectors)
        anchorPoints(s.id);
    for (const Hoop& h : data_.hoops)
        solid(h.id);
}

} // namespace model
