// Sector holes as points, merged into two poly-datas (see Representation.h).
#include "Representation.h"

#include "model/Document.h"

#include <vtkActor.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

namespace views::detail {

SectorRepresentation::SectorRepresentation(SceneContext& context) : Representation(context) {
    for (int g = 0; g < 2; ++g) {
        Group& group = groups_[g];
        group.points = vtkSmartPointer<vtkPolyData>::New();
        group.actor = makeActor(group.points);
        vtkProperty* p = group.actor->GetProperty();
        p->LightingOff();
        p->SetRepresentationToPoints();
        p->RenderPointsAsSpheresOff();
        p->SetPointSize(g == 1 ? 6.0f : 2.0f);
        if (g == 1)
            setColour(p, kHighlight);
        else
            p->SetColor(0.32, 0.27, 0.22);
        group.actor->SetVisibility(false);
    }
}

SectorRepresentation::~SectorRepresentation() = default;

std::vector<vtkProp*> SectorRepresentation::props() const {
    return {groups_[0].actor, groups_[1].actor};
}

void SectorRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.addProp(prop); // once: a renderer holds a prop at most once
    stale_ = true;
}

void SectorRepresentation::sectorChanged(model::SectorId id) {
    if (stale_)
        return; // the next layout reads it
    const model::Sector* sector = ctx_.document.sector(id);
    auto it = ranges_.find(id);
    const bool shown = sector && !ctx_.hoopHidden(sector->hoop);
    if (!shown && it == ranges_.end())
        return; // neither drawn before nor now
    if (!shown || it == ranges_.end()) {
        stale_ = true; // removed, hidden or new
        return;
    }
    const Segments holes = holesOf(*sector);
    const Range& range = it->second;
    const int group = ctx_.selected(SelectionItem::sector(id)) ? 1 : 0;
    if (vtkIdType(holes.size()) != range.count || group != range.group) {
        stale_ = true;
        return;
    }
    // The same number of holes in the same group: rewrite them in place.
    vtkPoints* points = groups_[group].points->GetPoints();
    for (vtkIdType i = 0; i < range.count; ++i) {
        const model::Vec3& p = holes[size_t(i)].first;
        points->SetPoint(2 * (range.first + i), p.x(), p.y(), p.z());
        points->SetPoint(2 * (range.first + i) + 1, p.x(), p.y(), p.z());
    }
    points->Modified();
    groups_[group].points->Modified();
}

void SectorRepresentation::selectionChanged() {
    stale_ = true;
}

void SectorRepresentation::posesChanged() {
    stale_ = true;
}

void SectorRepresentation::hoopVisibilityChanged(model::HoopId) {
    stale_ = true;
}

void SectorRepresentation::prepare() {
    if (stale_)
        layout();
}

bool SectorRepresentation::pick(vtkProp* prop, vtkIdType cell, PickResult& result) const {
    for (const Group& group : groups_) {
        if (group.actor != prop)
            continue;
        if (cell < 0 || cell >= vtkIdType(group.sectorOfCell.size()))
            return false;
        result.hit = true;
        result.item = SelectionItem::sector(group.sectorOfCell[size_t(cell)]);
        return true;
    }
    return false;
}

Segments SectorRepresentation::holesOf(const model::Sector& sector) const {
    Segments holes;
    const Eigen::Isometry3d d = ctx_.delta(sector.hoop);
    for (const model::Vec3& p : ctx_.document.anchorPoints(sector.id))
        holes.emplace_back(d * p, d * p);
    return holes;
}

void SectorRepresentation::layout() {
    ++layouts_;
    stale_ = false;
    ranges_.clear();
    Segments holes[2];
    for (Group& group : groups_)
        group.sectorOfCell.clear();
    for (const model::Sector& sector : ctx_.document.sectors()) {
        if (ctx_.hoopHidden(sector.hoop))
            continue;
        const int g = ctx_.selected(SelectionItem::sector(sector.id)) ? 1 : 0;
        const Segments own = holesOf(sector);
        ranges_[sector.id] = Range{g, vtkIdType(holes[g].size()), vtkIdType(own.size())};
        holes[g].insert(holes[g].end(), own.begin(), own.end());
        groups_[g].sectorOfCell.insert(groups_[g].sectorOfCell.end(), own.size(), sector.id);
    }
    for (int g = 0; g < 2; ++g) {
        fillLines(groups_[g].points, holes[g]);
        groups_[g].actor->SetVisibility(!holes[g].empty());
    }
}

} // namespace views::detail
