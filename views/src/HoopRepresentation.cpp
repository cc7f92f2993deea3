// Hoops as shaded solids with a coarse level of detail (see Representation.h); a hoop with a
// finish is drawn with VTK's PBR under the finish lighting (Finish.h).
#include "Finish.h"
#include "Representation.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMapper.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkUnsignedCharArray.h>

#include <limits>

namespace views::detail {

namespace {
// The lighting of a plain hoop (build, updateAppearance), for its actors and the merged one.
void plainHoopLighting(vtkProperty* p) {
    p->SetSpecular(0.3);
    p->SetSpecularPower(30);
    p->SetAmbient(0.1);
}
} // namespace

HoopRepresentation::HoopRepresentation(SceneContext& context) : Representation(context) {
    merged_ = vtkSmartPointer<vtkPolyData>::New();
    mergedActor_ = makeActor(merged_);
    mergedActor_->GetMapper()->SetColorModeToDirectScalars();
    mergedActor_->GetMapper()->ScalarVisibilityOn();
    vtkProperty* p = mergedActor_->GetProperty();
    p->SetInterpolationToGouraud();
    plainHoopLighting(p);
    p->SetSpecularColor(0.9, 0.9, 0.9);
    mergedActor_->PickableOff(); // picking uses the full meshes (forceFullDetail)
    mergedActor_->SetVisibility(false);
}

HoopRepresentation::~HoopRepresentation() = default;

std::vector<vtkProp*> HoopRepresentation::props() const {
    std::vector<vtkProp*> out{mergedActor_};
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
    ctx_.addProp(mergedActor_); // once: a renderer holds a prop at most once
    mergedStale_ = true;
    for (const model::Hoop& hoop : ctx_.document.hoops())
        build(hoop.id);
    applyMergedDetail();
    updateFinishLighting(ctx_);
}

void HoopRepresentation::stringingChanged(model::StringingId) {
    updateFinishLighting(ctx_);
}

void HoopRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry:
        mergedStale_ = true;
        build(id);
        if (change == HoopChange::Added)
            updateFinishLighting(ctx_);
        break;
    case HoopChange::Removed:
        mergedStale_ = true;
        remove(id);
        updateFinishLighting(ctx_);
        break;
    case HoopChange::Pose:
    case HoopChange::Appearance: {
        auto it = hoops_.find(id);
        if (it == hoops_.end())
            return;
        auto range = mergedRanges_.find(id);
        if (change == HoopChange::Pose) {
            updateTransform(id, it->second);
            if (range != mergedRanges_.end() && !writeMergedPoints(id, range->second))
                mergedStale_ = true;
        } else {
            updateAppearance(id, it->second);
            updateFinishLighting(ctx_); // the finish may have come or gone
            if ((range != mergedRanges_.end()) != merges(id))
                mergedStale_ = true; // a finish came or went: in or out of the merged mesh
            else if (range != mergedRanges_.end())
                writeMergedColours(id, range->second);
            applyDetail(id, it->second);
        }
        break;
    }
    }
    applyMergedDetail();
}

void HoopRepresentation::posesChanged() {
    for (auto& [id, actors] : hoops_)
        updateTransform(id, actors);
    for (const auto& [id, range] : mergedRanges_)
        if (!writeMergedPoints(id, range))
            mergedStale_ = true;
    applyMergedDetail();
}

void HoopRepresentation::hoopVisibilityChanged(model::HoopId id) {
    mergedStale_ = true;
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        applyDetail(id, it->second);
    applyMergedDetail();
}

void HoopRepresentation::setLevelOfDetail(bool) {
    for (auto& [id, actors] : hoops_)
        applyDetail(id, actors);
    applyMergedDetail();
}

void HoopRepresentation::prepare() {
    if (ctx_.interactive && !forceFull_ && mergedStale_)
        layoutMerged();
    applyMergedDetail();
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
    plainHoopLighting(actors.solid->GetProperty());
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
    // A plain hoop's coarse mesh is drawn by the merged actor.
    actors.solidLod->SetVisibility(!hidden && coarse && !merges(id));
}

bool HoopRepresentation::merges(model::HoopId id) const {
    const model::Hoop* hoop = ctx_.document.hoop(id);
    return hoop && !ctx_.hoopHidden(id) && !model::findFinish(hoop->finish);
}

vtkPolyData* HoopRepresentation::mergedCoarse() {
    if (mergedStale_)
        layoutMerged();
    return merged_;
}

void HoopRepresentation::applyMergedDetail() {
    const bool coarse = ctx_.interactive && !forceFull_;
    // A stale merged mesh is laid out by prepare(), before it is drawn.
    mergedActor_->SetVisibility(coarse && (mergedStale_ || merged_->GetNumberOfPoints() > 0));
}

void HoopRepresentation::layoutMerged() {
    ++coarseLayouts_;
    mergedStale_ = false;
    mergedRanges_.clear();
    vtkNew<vtkIdTypeArray> offsets, connectivity;
    offsets->InsertNextValue(0);
    vtkIdType total = 0;
    bool normals = true;
    for (const model::Hoop& hoop : ctx_.document.hoops()) {
        if (!merges(hoop.id))
            continue;
        vtkPolyData* mesh = ctx_.meshes->coarseMesh(hoop.id);
        if (!mesh || mesh->GetNumberOfPoints() == 0)
            continue;
        const Range range{total, mesh->GetNumberOfPoints()};
        total += range.count;
        normals = normals && mesh->GetPointData()->GetNormals();
        appendPolys(mesh->GetPolys(), range.first, offsets, connectivity);
        mergedRanges_[hoop.id] = range;
    }
    // Every array sized once: growing a VTK array by SetNumberOfTuples does not keep its values.
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(total);
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    colours->SetNumberOfTuples(total);
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    merged_->Initialize();
    merged_->SetPoints(points);
    merged_->SetPolys(polys);
    merged_->GetPointData()->SetScalars(colours);
    if (normals && total > 0) {
        vtkNew<vtkFloatArray> n;
        n->SetName("Normals");
        n->SetNumberOfComponents(3);
        n->SetNumberOfTuples(total);
        merged_->GetPointData()->SetNormals(n);
    }
    for (const auto& [id, range] : mergedRanges_) {
        writeMergedPoints(id, range);
        writeMergedColours(id, range);
    }
    merged_->Modified();
}

bool HoopRepresentation::writeMergedPoints(model::HoopId id, const Range& range) {
    vtkPolyData* mesh = ctx_.meshes->coarseMesh(id);
    if (!mesh || mesh->GetNumberOfPoints() != range.count)
        return false;
    const Eigen::Matrix4d m = ctx_.hoopMatrix(id);
    const Eigen::Matrix3d rotation = m.topLeftCorner<3, 3>();
    writeTransformedPoints(mesh->GetPoints(), m, merged_->GetPoints(), range.first);
    vtkDataArray* targetNormals = merged_->GetPointData()->GetNormals();
    vtkDataArray* sourceNormals = mesh->GetPointData()->GetNormals();
    if (targetNormals && sourceNormals) {
        for (vtkIdType i = 0; i < range.count; ++i) {
            double n[3];
            sourceNormals->GetTuple(i, n);
            const Eigen::Vector3d r = rotation * Eigen::Vector3d(n[0], n[1], n[2]);
            targetNormals->SetTuple3(range.first + i, r.x(), r.y(), r.z());
        }
        targetNormals->Modified();
    }
    merged_->Modified();
    return true;
}

void HoopRepresentation::writeMergedColours(model::HoopId id, const Range& range) {
    const model::Hoop* hoop = ctx_.document.hoop(id);
    auto* colours = vtkUnsignedCharArray::SafeDownCast(merged_->GetPointData()->GetScalars());
    if (!hoop || !colours)
        return;
    const QColor c = hoop->colour;
    for (vtkIdType i = 0; i < range.count; ++i) {
        colours->SetTypedComponent(range.first + i, 0, static_cast<unsigned char>(c.red()));
        colours->SetTypedComponent(range.first + i, 1, static_cast<unsigned char>(c.green()));
        colours->SetTypedComponent(range.first + i, 2, static_cast<unsigned char>(c.blue()));
    }
    colours->Modified();
    merged_->Modified();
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
