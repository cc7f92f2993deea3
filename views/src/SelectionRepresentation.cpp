// The outline of selected hoops (see Representation.h).
#include "Representation.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkDataArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkProperty.h>

#include <algorithm>
#include <cmath>

namespace views::detail {

namespace {

// `mesh` moved outwards along its vertex normals by `offset` mm (same triangles).
vtkSmartPointer<vtkPolyData> offsetShell(vtkPolyData* mesh, double offset) {
    vtkSmartPointer<vtkPolyData> source = mesh;
    if (!mesh->GetPointData()->GetNormals()) {
        vtkNew<vtkPolyDataNormals> normals;
        normals->SetInputData(mesh);
        normals->SplittingOff();
        normals->ComputePointNormalsOn();
        normals->ComputeCellNormalsOff();
        normals->Update();
        source = normals->GetOutput();
    }
    vtkDataArray* normals = source->GetPointData()->GetNormals();
    const vtkIdType n = source->GetNumberOfPoints();
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(n);
    for (vtkIdType i = 0; i < n; ++i) {
        double p[3], normal[3] = {0, 0, 0};
        source->GetPoint(i, p);
        if (normals)
            normals->GetTuple(i, normal);
        points->SetPoint(i, p[0] + offset * normal[0], p[1] + offset * normal[1],
                         p[2] + offset * normal[2]);
    }
    auto shell = vtkSmartPointer<vtkPolyData>::New();
    shell->SetPoints(points);
    shell->SetPolys(source->GetPolys());
    return shell;
}

// Seen from inside: only the part beyond the hoop's silhouette shows.
vtkSmartPointer<vtkActor> shellActor(vtkPolyData* mesh, double offset, const QColor& colour) {
    vtkSmartPointer<vtkActor> actor = makeActor(offsetShell(mesh, offset));
    vtkProperty* p = actor->GetProperty();
    setColour(p, colour);
    p->LightingOff();
    p->FrontfaceCullingOn();
    actor->PickableOff();
    return actor;
}

} // namespace

SelectionRepresentation::~SelectionRepresentation() = default;

std::vector<vtkProp*> SelectionRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, o] : hoops_)
        for (vtkActor* a : {o.band.Get(), o.edge.Get(), o.bandLod.Get(), o.edgeLod.Get()})
            out.push_back(a);
    return out;
}

void SelectionRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.removeProp(prop);
    hoops_.clear();
    selectionChanged();
}

void SelectionRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry:
        remove(id);
        if (ctx_.document.hoop(id) && ctx_.selected(SelectionItem::hoop(id)))
            build(id);
        break;
    case HoopChange::Removed:
        remove(id);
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

void SelectionRepresentation::selectionChanged() {
    std::vector<model::HoopId> gone;
    for (const auto& [id, outline] : hoops_)
        if (!ctx_.selected(SelectionItem::hoop(id)) || !ctx_.document.hoop(id))
            gone.push_back(id);
    for (model::HoopId id : gone)
        remove(id);
    for (const model::Hoop& hoop : ctx_.document.hoops())
        if (ctx_.selected(SelectionItem::hoop(hoop.id)) && !hoops_.count(hoop.id))
            build(hoop.id);
}

void SelectionRepresentation::posesChanged() {
    for (auto& [id, outline] : hoops_)
        updateTransform(id, outline);
}

void SelectionRepresentation::hoopVisibilityChanged(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        applyDetail(id, it->second);
}

void SelectionRepresentation::setLevelOfDetail(bool) {
    for (auto& [id, outline] : hoops_)
        applyDetail(id, outline);
}

void SelectionRepresentation::build(model::HoopId id) {
    vtkPolyData* full = ctx_.meshes->fullMesh(id);
    vtkPolyData* coarse = ctx_.meshes->coarseMesh(id);
    // Widths grow with the hoop's size (a few pixels when it fills part of a view), within bounds.
    double b[6];
    full->GetBounds(b);
    const double diagonal =
        std::sqrt((b[1] - b[0]) * (b[1] - b[0]) + (b[3] - b[2]) * (b[3] - b[2]) +
                  (b[5] - b[4]) * (b[5] - b[4]));
    const double band = std::clamp(0.008 * diagonal, 1.5, 8.0);
    const double edge = 1.7 * band;
    Outline outline;
    outline.band = shellActor(full, band, kHighlight);
    outline.edge = shellActor(full, edge, edgeColour());
    if (coarse == full) {
        outline.bandLod = outline.band;
        outline.edgeLod = outline.edge;
    } else {
        outline.bandLod = shellActor(coarse, band, kHighlight);
        outline.edgeLod = shellActor(coarse, edge, edgeColour());
    }
    updateTransform(id, outline);
    for (vtkActor* a :
         {outline.band.Get(), outline.edge.Get(), outline.bandLod.Get(), outline.edgeLod.Get()})
        ctx_.addProp(a);
    applyDetail(id, outline);
    hoops_[id] = outline;
}

void SelectionRepresentation::remove(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it == hoops_.end())
        return;
    const Outline& o = it->second;
    for (vtkActor* a : {o.band.Get(), o.edge.Get(), o.bandLod.Get(), o.edgeLod.Get()})
        ctx_.removeProp(a);
    hoops_.erase(it);
}

void SelectionRepresentation::updateTransform(model::HoopId id, Outline& outline) {
    vtkNew<vtkMatrix4x4> matrix;
    setMatrix(matrix, ctx_.hoopMatrix(id));
    for (vtkActor* a :
         {outline.band.Get(), outline.edge.Get(), outline.bandLod.Get(), outline.edgeLod.Get()})
        a->SetUserMatrix(matrix);
}

void SelectionRepresentation::applyDetail(model::HoopId id, Outline& outline) {
    const bool show = !ctx_.hoopHidden(id);
    if (outline.bandLod == outline.band) {
        outline.band->SetVisibility(show);
        outline.edge->SetVisibility(show);
        return;
    }
    outline.band->SetVisibility(show && !ctx_.interactive);
    outline.edge->SetVisibility(show && !ctx_.interactive);
    outline.bandLod->SetVisibility(show && ctx_.interactive);
    outline.edgeLod->SetVisibility(show && ctx_.interactive);
}

} // namespace views::detail
