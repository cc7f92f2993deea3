// Sector holes as points (see Representation.h).
#include "Representation.h"

#include "model/Document.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

namespace views::detail {

SectorRepresentation::~SectorRepresentation() = default;

std::vector<vtkProp*> SectorRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, actors] : sectors_)
        out.push_back(actors.actor);
    return out;
}

void SectorRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.removeProp(prop);
    sectors_.clear();
    for (const model::Sector& sector : ctx_.document.sectors())
        update(sector.id);
}

void SectorRepresentation::sectorChanged(model::SectorId id) {
    update(id);
}

void SectorRepresentation::selectionChanged() {
    for (auto& [id, actors] : sectors_)
        updateAppearance(id, actors);
}

void SectorRepresentation::posesChanged() {
    for (const model::Sector& sector : ctx_.document.sectors())
        update(sector.id);
}

void SectorRepresentation::hoopVisibilityChanged(model::HoopId id) {
    for (model::SectorId sector : ctx_.document.sectorsOf(id))
        update(sector);
}

bool SectorRepresentation::pick(vtkProp* prop, vtkIdType, PickResult& result) const {
    for (const auto& [id, actors] : sectors_) {
        if (actors.actor == prop) {
            result.hit = true;
            result.item = SelectionItem::sector(id);
            return true;
        }
    }
    return false;
}

void SectorRepresentation::update(model::SectorId id) {
    const model::Sector* sector = ctx_.document.sector(id);
    if (!sector)
        return remove(id);
    auto it = sectors_.find(id);
    if (it == sectors_.end()) {
        Actors actors;
        actors.points = vtkSmartPointer<vtkPolyData>::New();
        actors.actor = makeActor(actors.points);
        actors.actor->GetProperty()->LightingOff();
        actors.actor->GetProperty()->SetRepresentationToPoints();
        actors.actor->GetProperty()->RenderPointsAsSpheresOff();
        ctx_.addProp(actors.actor);
        it = sectors_.emplace(id, actors).first;
    }
    Segments holes;
    const Eigen::Isometry3d d = ctx_.delta(sector->hoop);
    for (const model::Vec3& p : ctx_.document.anchorPoints(id))
        holes.emplace_back(d * p, d * p);
    fillLines(it->second.points, holes);
    updateAppearance(id, it->second);
    it->second.actor->SetVisibility(!ctx_.hoopHidden(sector->hoop));
}

void SectorRepresentation::remove(model::SectorId id) {
    auto it = sectors_.find(id);
    if (it == sectors_.end())
        return;
    ctx_.removeProp(it->second.actor);
    sectors_.erase(it);
}

void SectorRepresentation::updateAppearance(model::SectorId id, Actors& actors) {
    const bool isSelected = ctx_.selected(SelectionItem::sector(id));
    vtkProperty* p = actors.actor->GetProperty();
    p->SetPointSize(isSelected ? 6.0f : 2.0f);
    if (isSelected)
        setColour(p, kHighlight);
    else
        p->SetColor(0.32, 0.27, 0.22);
}

} // namespace views::detail
