// The sculpture's quick projected shadow on the ground (see Representation.h): drafts and edits;
// presentation quality skips these actors and casts shadow-mapped ones (RenderPipeline.h).
#include "Representation.h"

#include "RenderPipeline.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>

namespace views::detail {

ShadowRepresentation::ShadowRepresentation(SceneContext& context,
                                           const StringingRepresentation& strings)
    : Representation(context), strings_(strings) {
    for (Merged& merged : hoops_) {
        merged.data = vtkSmartPointer<vtkPolyData>::New();
        merged.actor = makeShadowActor(merged.data, 0.35);
        markProjectedShadow(merged.actor);
        merged.actor->SetVisibility(false);
    }
}

ShadowRepresentation::~ShadowRepresentation() = default;

vtkPolyData* ShadowRepresentation::hoopShadows(int coarse) const {
    return hoops_[coarse != 0 ? 1 : 0].data;
}

std::vector<vtkProp*> ShadowRepresentation::props() const {
    std::vector<vtkProp*> out{hoops_[0].actor, hoops_[1].actor};
    for (const auto& [id, actor] : stringings_)
        out.push_back(actor);
    return out;
}

void ShadowRepresentation::documentChanged() {
    for (const auto& [id, actor] : stringings_)
        ctx_.removeProp(actor);
    stringings_.clear();
    for (const Merged& merged : hoops_)
        ctx_.addProp(merged.actor); // once: a renderer holds a prop at most once
    stale_ = true;
    for (const model::Stringing& stringing : ctx_.document.stringings())
        stringingChanged(stringing.id);
}

void ShadowRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry:
    case HoopChange::Removed:
        stale_ = true;
        break;
    case HoopChange::Pose: {
        auto it = ranges_.find(id);
        if (!stale_ && it != ranges_.end() && !writeHoop(id, it->second))
            stale_ = true;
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
    if (stale_)
        return; // the next layout writes the poses
    for (const auto& [id, range] : ranges_)
        if (!writeHoop(id, range)) {
            stale_ = true;
            return;
        }
}

void ShadowRepresentation::hoopVisibilityChanged(model::HoopId) {
    stale_ = true;
}

void ShadowRepresentation::prepare() {
    if (stale_)
        layoutHoops();
}

void ShadowRepresentation::setLevelOfDetail(bool interactive) {
    applyDetail();
    for (auto& [id, actor] : stringings_)
        actor->SetVisibility(ctx_.shadows && !interactive);
}

void ShadowRepresentation::applyDetail() {
    for (int k = 0; k < 2; ++k) {
        const bool coarse = k == 1;
        hoops_[k].actor->SetVisibility(ctx_.shadows && coarse == ctx_.interactive &&
                                       hoops_[k].data->GetNumberOfPoints() > 0);
    }
}

void ShadowRepresentation::layoutHoops() {
    ++layouts_;
    stale_ = false;
    ranges_.clear();
    vtkNew<vtkIdTypeArray> offsets[2], connectivity[2];
    vtkIdType total[2] = {0, 0};
    for (int k = 0; k < 2; ++k)
        offsets[k]->InsertNextValue(0);
    for (const model::Hoop& hoop : ctx_.document.hoops()) {
        if (ctx_.hoopHidden(hoop.id))
            continue;
        Range range;
        for (int k = 0; k < 2; ++k) {
            vtkPolyData* mesh =
                k == 0 ? ctx_.meshes->fullMesh(hoop.id) : ctx_.meshes->coarseMesh(hoop.id);
            range.first[k] = total[k];
            range.count[k] = mesh ? mesh->GetNumberOfPoints() : 0;
            total[k] += range.count[k];
            if (range.count[k] == 0)
                continue;
            appendPolys(mesh->GetPolys(), range.first[k], offsets[k], connectivity[k]);
        }
        ranges_[hoop.id] = range;
    }
    for (int k = 0; k < 2; ++k) {
        // Sized once: growing a VTK array by SetNumberOfPoints does not keep its values.
        vtkNew<vtkPoints> points;
        points->SetDataTypeToFloat();
        points->SetNumberOfPoints(total[k]);
        vtkNew<vtkCellArray> polys;
        polys->SetData(offsets[k], connectivity[k]);
        hoops_[k].data->SetPoints(points);
        hoops_[k].data->SetPolys(polys);
    }
    for (const auto& [id, range] : ranges_)
        writeHoop(id, range);
    for (const Merged& merged : hoops_)
        merged.data->Modified();
    applyDetail();
}

bool ShadowRepresentation::writeHoop(model::HoopId id, const Range& range) {
    const Eigen::Matrix4d m = groundProjection(ctx_.groundZ()) * ctx_.hoopMatrix(id);
    for (int k = 0; k < 2; ++k) {
        vtkPolyData* mesh = k == 0 ? ctx_.meshes->fullMesh(id) : ctx_.meshes->coarseMesh(id);
        const vtkIdType count = mesh ? mesh->GetNumberOfPoints() : 0;
        if (count != range.count[k])
            return false;
        if (count == 0)
            continue;
        writeTransformedPoints(mesh->GetPoints(), m, hoops_[k].data->GetPoints(), range.first[k]);
        hoops_[k].data->Modified();
    }
    return true;
}

} // namespace views::detail
