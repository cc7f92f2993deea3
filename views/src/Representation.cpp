// What the representations share (see Representation.h).
#include "Representation.h"

#include "model/Document.h"
#include "views/Selection.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

namespace views::detail {

void setMatrix(vtkMatrix4x4* target, const Eigen::Matrix4d& m) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            target->SetElement(r, c, m(r, c));
}

Eigen::Matrix4d groundProjection(double groundZ) {
    Eigen::Matrix4d p = Eigen::Matrix4d::Identity();
    p(2, 0) = 0;
    p(2, 1) = 0;
    p(2, 2) = 0;
    p(2, 3) = groundZ + kShadowLift;
    return p;
}

void setColour(vtkProperty* property, const QColor& colour) {
    property->SetColor(colour.redF(), colour.greenF(), colour.blueF());
}

vtkSmartPointer<vtkActor> makeActor(vtkPolyData* data) {
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputData(data);
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    return actor;
}

vtkSmartPointer<vtkActor> makeShadowActor(vtkPolyData* data, double darkness) {
    auto actor = makeActor(data);
    const double g = 0.86 - 0.5 * darkness;
    actor->GetProperty()->SetColor(g, g + 0.01, g + 0.03);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    return actor;
}

void fillLines(vtkPolyData* target, const Segments& segments) {
    vtkNew<vtkPoints> points;
    points->SetDataTypeToFloat();
    points->SetNumberOfPoints(static_cast<vtkIdType>(2 * segments.size()));
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(static_cast<vtkIdType>(segments.size() + 1));
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(static_cast<vtkIdType>(2 * segments.size()));
    vtkIdType i = 0;
    for (const auto& [a, b] : segments) {
        points->SetPoint(2 * i, a.x(), a.y(), a.z());
        points->SetPoint(2 * i + 1, b.x(), b.y(), b.z());
        offsets->SetValue(i, 2 * i);
        connectivity->SetValue(2 * i, 2 * i);
        connectivity->SetValue(2 * i + 1, 2 * i + 1);
        ++i;
    }
    offsets->SetValue(i, 2 * i);
    vtkNew<vtkCellArray> cells;
    cells->SetData(offsets, connectivity);
    target->SetPoints(points);
    target->SetLines(cells);
    target->Modified();
}

void appendPolys(vtkCellArray* polys, vtkIdType firstPoint, vtkIdTypeArray* offsets,
                 vtkIdTypeArray* connectivity) {
    vtkIdType n = 0;
    const vtkIdType* ids = nullptr;
    for (polys->InitTraversal(); polys->GetNextCell(n, ids);) {
        for (vtkIdType i = 0; i < n; ++i)
            connectivity->InsertNextValue(firstPoint + ids[i]);
        offsets->InsertNextValue(connectivity->GetNumberOfTuples());
    }
}

void writeTransformedPoints(vtkPoints* source, const Eigen::Matrix4d& m, vtkPoints* target,
                            vtkIdType first) {
    for (vtkIdType i = 0; i < source->GetNumberOfPoints(); ++i) {
        double p[3];
        source->GetPoint(i, p);
        const Eigen::Vector4d q = m * Eigen::Vector4d(p[0], p[1], p[2], 1.0);
        target->SetPoint(first + i, q.x(), q.y(), q.z());
    }
    target->Modified();
}

Eigen::Isometry3d SceneContext::delta(model::HoopId id) const {
    auto it = deltas.find(id);
    return it == deltas.end() ? Eigen::Isometry3d::Identity() : it->second;
}

Eigen::Matrix4d SceneContext::hoopMatrix(model::HoopId id) const {
    return (delta(id) * document.hoopTransform(id)).matrix();
}

model::HoopId SceneContext::hoopOfSector(model::SectorId id) const {
    const model::Sector* sector = document.sector(id);
    return sector ? sector->hoop : model::HoopId();
}

double SceneContext::groundZ() const {
    return document.scene().groundHeightMm;
}

bool SceneContext::selected(const SelectionItem& item) const {
    return selection && selection->contains(item);
}

void SceneContext::addProp(vtkProp* prop) const {
    for (vtkRenderer* r : renderers)
        r->AddViewProp(prop);
}

void SceneContext::removeProp(vtkProp* prop) const {
    if (!prop)
        return;
    for (vtkRenderer* r : renderers)
        r->RemoveViewProp(prop);
}

void Representation::attach(vtkRenderer* renderer) {
    for (vtkProp* prop : props())
        renderer->AddViewProp(prop);
}

} // namespace views::detail
