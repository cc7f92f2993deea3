// Hooks: ropes and pins (see Representation.h).
#include "Representation.h"

#include "model/Document.h"

#include <vtkActor.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

namespace views::detail {

HookRepresentation::~HookRepresentation() = default;

std::vector<vtkProp*> HookRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, actors] : hooks_)
        out.push_back(actors.actor);
    return out;
}

void HookRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.removeProp(prop);
    hooks_.clear();
    for (const model::Hook& hook : ctx_.document.hooks())
        update(hook.id);
}

void HookRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    if (change == HoopChange::Added || change == HoopChange::Geometry || change == HoopChange::Pose)
        for (model::HookId hook : ctx_.document.hooksOf(id))
            update(hook);
}

void HookRepresentation::hookChanged(model::HookId id) {
    update(id);
}

void HookRepresentation::selectionChanged() {
    for (auto& [id, actors] : hooks_)
        updateAppearance(id, actors);
}

void HookRepresentation::posesChanged() {
    for (const model::Hook& hook : ctx_.document.hooks())
        update(hook.id);
}

bool HookRepresentation::pick(vtkProp* prop, vtkIdType, PickResult& result) const {
    for (const auto& [id, actors] : hooks_) {
        if (actors.actor == prop) {
            result.hit = true;
            result.item = SelectionItem::hook(id);
            return true;
        }
    }
    return false;
}

void HookRepresentation::update(model::HookId id) {
    const model::Hook* hook = ctx_.document.hook(id);
    if (!hook)
        return remove(id);
    auto it = hooks_.find(id);
    if (it == hooks_.end()) {
        Actors actors;
        actors.lines = vtkSmartPointer<vtkPolyData>::New();
        actors.actor = makeActor(actors.lines);
        actors.actor->GetProperty()->LightingOff();
        ctx_.addProp(actors.actor);
        it = hooks_.emplace(id, actors).first;
    }
    Segments segments;
    const model::Vec3 attachment = ctx_.delta(hook->hoop) * ctx_.document.hookAttachmentPoint(id);
    // A rope: its string and a cross at the fixed point. A pin: a larger cross where it holds.
    const bool pin = hook->kind == model::HookKind::Pin;
    const model::Vec3 mark = pin ? attachment : hook->position;
    if (!pin)
        segments.emplace_back(hook->position, attachment);
    const double s = pin ? 20.0 : 12.0; // mm
    for (int axis = 0; axis < 3; ++axis) {
        model::Vec3 d = model::Vec3::Zero();
        d[axis] = s;
        segments.emplace_back(mark - d, mark + d);
    }
    fillLines(it->second.lines, segments);
    updateAppearance(id, it->second);
}

void HookRepresentation::remove(model::HookId id) {
    auto it = hooks_.find(id);
    if (it == hooks_.end())
        return;
    ctx_.removeProp(it->second.actor);
    hooks_.erase(it);
}

void HookRepresentation::updateAppearance(model::HookId id, Actors& actors) {
    const bool isSelected = ctx_.selected(SelectionItem::hook(id));
    vtkProperty* p = actors.actor->GetProperty();
    if (isSelected)
        setColour(p, kHighlight);
    else
        p->SetColor(0.35, 0.2, 0.1);
    p->SetLineWidth(isSelected ? 4.0f : 2.5f);
}

} // namespace views::detail
