// The sculpture's quick projected shadow on the ground (see Representation.h): drafts and edits;
// presentation quality skips these actors and casts shadow-mapped ones (RenderPipeline.h).
#include "Representation.h"

#include "RenderPipeline.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>

namespace views::detail {

ShadowRepresentation::~ShadowRepresentation() = default;

std::vector<vtkProp*> ShadowRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, shadow] : hoops_) {
        out.push_back(shadow.full);
        out.push_back(shadow.coarse);
    }
    for (const auto& [id, actor] : stringings_)
        out.push_back(actor);
    return out;
}

void ShadowRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.removeProp(prop);
    hoops_.clear();
    stringings_.clear();
    for (const model::Hoop& hoop : ctx_.document.hoops())
        buildHoop(hoop.id);
    for (const model::Stringing& stringing : ctx_.document.stringings())
        stringingChanged(stringing.id);
}

void ShadowRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry:
        buildHoop(id);
        break;
    case HoopChange::Removed:
        removeHoop(id);
        break;
    case HoopChange::Pose: {
        auto it = hoops_.find(id);
        if (it != hoops_.end())
            updateTransform(id, it->second);
        break;
    }
    case HoopChange::Appearance:
        break;
    }
}

void ShadowRepresentation::stringingChanged(model::StringingId id) {
    vtkPolyData* lines = strings_.lines(id);
    auto it = stringings_.find(id);
    if (!lines) {
        if (it != stringings_.end()) {
            ctx_.removeProp(it->second);
            stringings_.erase(it);
        }
        return;
    }
    if (it != stringings_.end())
        return; // the lines are updated in place
    vtkSmartPointer<vtkActor> shadow = makeShadowActor(lines, 0.2);
    markProjectedShadow(shadow); // presentation quality casts real shadows instead
    vtkNew<vtkMatrix4x4> matrix;
    setMatrix(matrix, groundProjection(ctx_.groundZ()));
    shadow->SetUserMatrix(matrix);
    // The strings' shadows (as many lines again) wait until the view is at rest.
    shadow->SetVisibility(ctx_.shadows && !ctx_.interactive);
    ctx_.addProp(shadow);
    stringings_.emplace(id, shadow);
}

void ShadowRepresentation::posesChanged() {
    for (auto& [id, shadow] : hoops_)
        updateTransform(id, shadow);
}

void ShadowRepresentation::hoopVisibilityChanged(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        applyDetail(id, it->second);
}

void ShadowRepresentation::setLevelOfDetail(bool interactive) {
    for (auto& [id, shadow] : hoops_)
        applyDetail(id, shadow);
    for (auto& [id, actor] : stringings_)
        actor->SetVisibility(ctx_.shadows && !interactive);
}

void ShadowRepresentation::buildHoop(model::HoopId id) {
    removeHoop(id);
    if (!ctx_.document.hoop(id))
        return;
    HoopShadow shadow;
    shadow.full = makeShadowActor(ctx_.meshes->fullMesh(id), 0.35);
    shadow.coarse = makeShadowActor(ctx_.meshes->coarseMesh(id), 0.35);
    markProjectedShadow(shadow.full);
    markProjectedShadow(shadow.coarse);
    updateTransform(id, shadow);
    ctx_.addProp(shadow.full);
    ctx_.addProp(shadow.coarse);
    applyDetail(id, shadow);
    hoops_[id] = shadow;
}

void ShadowRepresentation::removeHoop(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it == hoops_.end())
        return;
    ctx_.removeProp(it->second.full);
    ctx_.removeProp(it->second.coarse);
    hoops_.erase(it);
}

void ShadowRepresentation::updateTransform(model::HoopId id, HoopShadow& shadow) {
    vtkNew<vtkMatrix4x4> matrix;
    setMatrix(matrix, groundProjection(ctx_.groundZ()) * ctx_.hoopMatrix(id));
    shadow.full->SetUserMatrix(matrix);
    shadow.coarse->SetUserMatrix(matrix);
}

void ShadowRepresentation::applyDetail(model::HoopId id, HoopShadow& shadow) {
    const bool show = !ctx_.hoopHidden(id) && ctx_.shadows;
    shadow.full->SetVisibility(show && !ctx_.interactive);
    shadow.coarse->SetVisibility(show && ctx_.interactive);
}

} // namespace views::detail
