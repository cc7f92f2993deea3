// Hoops as shaded solids with a coarse level of detail (see Representation.h); a hoop with a
// finish is drawn with VTK's PBR under the finish lighting (Finish.h).
#include "Finish.h"
#include "Representation.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>

#include <limits>

namespace views::detail {

HoopRepresentation::~HoopRepresentation() = default;

std::vector<vtkProp*> HoopRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, actors] : hoops_) {
        out.push_back(actors.solid);
        out.push_back(actors.solidLod);
    }
    return out;
}

void HoopRepresentation::attach(vtkRenderer* renderer) {
    Representation::attach(renderer);
    setFinishLighting(renderer, documentUsesFinishes(ctx_));
}

void HoopRepresentation::documentChanged() {
    for (auto& [id, actors] : hoops_) {
        ctx_.removeProp(actors.solid);
        ctx_.removeProp(actors.solidLod);
    }
    hoops_.clear();
    for (const model::Hoop& hoop : ctx_.document.hoops())
        build(hoop.id);
    updateFinishLighting(ctx_);
}

void HoopRepresentation::stringingChanged(model::StringingId) {
    updateFinishLighting(ctx_);
}

void HoopRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry:
        build(id);
        if (change == HoopChange::Added)
            updateFinishLighting(ctx_);
        break;
    case HoopChange::Removed:
        remove(id);
        updateFinishLighting(ctx_);
        break;
    case HoopChange::Pose:
    case HoopChange::Appearance: {
        auto it = hoops_.find(id);
        if (it == hoops_.end())
            return;
        if (change == HoopChange::Pose) {
            updateTransform(id, it->second);
        } else {
            updateAppearance(id, it->second);
            updateFinishLighting(ctx_); // the finish may have come or gone
        }
        break;
    }
    }
}

void HoopRepresentation::posesChanged() {
    for (auto& [id, actors] : hoops_)
        updateTransform(id, actors);
}

void HoopRepresentation::hoopVisibilityChanged(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        applyDetail(id, it->second);
}

void HoopRepresentation::setLevelOfDetail(bool) {
    for (auto& [id, actors] : hoops_)
        applyDetail(id, actors);
}

void HoopRepresentation::forceFullDetail(bool full) {
    if (forceFull_ == full)
        return;
    forceFull_ = full;
    if (ctx_.interactive)
        setLevelOfDetail(ctx_.interactive);
}

void HoopRepresentation::build(model::HoopId id) {
    remove(id);
    if (!ctx_.document.hoop(id))
        return;
    Actors actors;
    ++meshBuilds_;
    actors.solid = makeActor(ctx_.meshes->fullMesh(id));
    actors.solid->GetProperty()->SetSpecular(0.3);
    actors.solid->GetProperty()->SetSpecularPower(30);
    // A coarse version shown while the user drags or orbits: software GL spends most of a frame
    // on the many small triangles of thin tubes.
    actors.solidLod = makeActor(ctx_.meshes->coarseMesh(id));
    actors.solidLod->GetProperty()->DeepCopy(actors.solid->GetProperty());
    actors.solidLod->PickableOff();
    updateTransform(id, actors);
    updateAppearance(id, actors);
    ctx_.addProp(actors.solid);
    ctx_.addProp(actors.solidLod);
    applyDetail(id, actors);
    hoops_[id] = actors;
}

void HoopRepresentation::remove(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it == hoops_.end())
        return;
    ctx_.removeProp(it->second.solid);
    ctx_.removeProp(it->second.solidLod);
    hoops_.erase(it);
}

void HoopRepresentation::updateTransform(model::HoopId id, Actors& actors) {
    vtkNew<vtkMatrix4x4> matrix;
    setMatrix(matrix, ctx_.hoopMatrix(id));
    actors.solid->SetUserMatrix(matrix);
    actors.solidLod->SetUserMatrix(matrix);
}

void HoopRepresentation::updateAppearance(model::HoopId id, Actors& actors) {
    const model::Hoop* hoop = ctx_.document.hoop(id);
    if (!hoop)
        return;
    // The hoop keeps its own colour when selected: SelectionRepresentation outlines it.
    for (vtkActor* actor : {actors.solid.Get(), actors.solidLod.Get()}) {
        applyAppearance(actor->GetProperty(), hoop->finish, hoop->colour);
        actor->GetProperty()->SetAmbient(0.1);
    }
}

void HoopRepresentation::applyDetail(model::HoopId id, Actors& actors) {
    const bool hidden = ctx_.hoopHidden(id);
    const bool coarse = ctx_.interactive && !forceFull_;
    actors.solid->SetVisibility(!hidden && !coarse);
    actors.solidLod->SetVisibility(!hidden && coarse);
}

bool HoopRepresentation::pick(vtkProp* prop, vtkIdType cell, PickResult& result) const {
    for (const auto& [id, actors] : hoops_) {
        if (actors.solid != prop)
            continue;
        result.hit = true;
        result.item = SelectionItem::hoop(id);
        // The surface (u, v) of the hit: the nearest corner of the hit triangle.
        const sweep::TriangleMesh& mesh = ctx_.document.solid(id).mesh();
        if (cell >= 0 && static_cast<size_t>(3 * cell + 2) < mesh.indices.size()) {
            const Eigen::Vector3d local =
                ctx_.document.hoopTransform(id).inverse() * ctx_.delta(id).inverse() * result.world;
            double best = std::numeric_limits<double>::max();
            for (int corner = 0; corner < 3; ++corner) {
                const std::uint32_t v = mesh.indices[static_cast<size_t>(3 * cell + corner)];
                const Eigen::Vector3d p(mesh.positions[3 * v], mesh.positions[3 * v + 1],
                                        mesh.positions[3 * v + 2]);
                const double dist = (p - local).squaredNorm();
                if (dist < best && 2 * v + 1 < mesh.uv.size()) {
                    best = dist;
                    result.arcLength = mesh.uv[2 * v];
                    result.profileAngle = mesh.uv[2 * v + 1];
                }
            }
        }
        return true;
    }
    return false;
}

} // namespace views::detail
