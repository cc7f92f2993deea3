// One editor viewport (see SceneView.h).
#include "views/SceneView.h"

#include "views/DocumentScene.h"

#include "model/Document.h"
#include "views/Selection.h"

#include <vtkActor.h>
#include <vtkBillboardTextActor3D.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkUnsignedCharArray.h>

#include <QMouseEvent>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace views {

struct SceneView::Overlay {
    vtkNew<vtkPolyData> polyline;
    vtkNew<vtkActor> actor;
    vtkNew<vtkPolyData> cursors;
    vtkNew<vtkActor> cursorActor;
    vtkNew<vtkPolyData> dropLines; ///< cursor -> ground
    vtkNew<vtkActor> dropActor;
    vtkNew<vtkPolyData> shadows; ///< a disc on the ground under each cursor
    vtkNew<vtkActor> shadowActor;
    std::vector<vtkSmartPointer<vtkBillboardTextActor3D>> labels;
    vtkNew<vtkPolyData> plane;
    vtkNew<vtkActor> planeActor;
};

namespace {
/// The working plane is not drawn when the view direction is within this cosine of horizontal.
constexpr double kPlaneEdgeOnCosine = 0.17;
} // namespace

SceneView::SceneView(const model::Document& document, SelectionModel* selection,
                     const QString& title, CameraPreset preset, bool orthographic, QWidget* parent,
                     HoopMeshCache* meshes)
    : ViewportWidget(parent), document_(document), selection_(selection), title_(title) {
    setObjectName(title + QStringLiteral("View"));
    scene_ = new DocumentScene(document, renderer(), this, meshes);
    scene_->setSelection(selection);
    connect(scene_, &DocumentScene::changed, this, qOverload<>(&QWidget::update));
    setFitBoundsProvider([scene = scene_](double bounds[6]) { return scene->bounds(bounds); });

    vtkNew<vtkTextActor> label;
    label->SetInput(title.toUtf8().constData());
    label->GetTextProperty()->SetFontSize(15);
    label->GetTextProperty()->SetColor(0.2, 0.22, 0.28);
    label->GetTextProperty()->BoldOn();
    label->GetTextProperty()->ShadowOff();
    label->GetPositionCoordinate()->SetCoordinateSystemToNormalizedViewport();
    label->SetPosition(0.012, 0.95);
    label->PickableOff();
    renderer()->AddActor2D(label);
    label_ = label;

    renderer()->GetActiveCamera()->SetParallelProjection(orthographic);
    setCameraPreset(preset);

    overlay_ = std::make_unique<Overlay>();
    vtkNew<vtkPolyDataMapper> overlayMapper;
    overlayMapper->SetInputData(overlay_->polyline);
    overlay_->actor->SetMapper(overlayMapper);
    overlay_->actor->GetProperty()->SetColor(0.9, 0.3, 0.1);
    overlay_->actor->GetProperty()->SetLineWidth(3.0f);
    overlay_->actor->GetProperty()->LightingOff();
    overlay_->actor->PickableOff();
    overlay_->actor->SetVisibility(false);
    renderer()->AddActor(overlay_->actor);
    vtkNew<vtkPolyDataMapper> cursorMapper;
    cursorMapper->SetInputData(overlay_->cursors);
    overlay_->cursorActor->SetMapper(cursorMapper);
    overlay_->cursorActor->GetProperty()->SetColor(0.1, 0.75, 0.9);
    overlay_->cursorActor->GetProperty()->SetPointSize(14.0f);
    overlay_->cursorActor->GetProperty()->SetRenderPointsAsSpheres(true);
    overlay_->cursorActor->GetProperty()->LightingOff();
    overlay_->cursorActor->PickableOff();
    renderer()->AddActor(overlay_->cursorActor);
    vtkNew<vtkPolyDataMapper> dropMapper;
    dropMapper->SetInputData(overlay_->dropLines);
    overlay_->dropActor->SetMapper(dropMapper);
    overlay_->dropActor->GetProperty()->SetLineWidth(1.5f);
    overlay_->dropActor->GetProperty()->LightingOff();
    overlay_->dropActor->PickableOff();
    renderer()->AddActor(overlay_->dropActor);
    vtkNew<vtkPolyDataMapper> shadowMapper;
    shadowMapper->SetInputData(overlay_->shadows);
    shadowMapper->ScalarVisibilityOff();
    overlay_->shadowActor->SetMapper(shadowMapper);
    overlay_->shadowActor->GetProperty()->SetColor(0.18, 0.19, 0.22);
    overlay_->shadowActor->GetProperty()->LightingOff();
    overlay_->shadowActor->PickableOff();
    renderer()->AddActor(overlay_->shadowActor);
    vtkNew<vtkPolyDataMapper> planeMapper;
    planeMapper->SetInputData(overlay_->plane);
    overlay_->planeActor->SetMapper(planeMapper);
    overlay_->planeActor->GetProperty()->SetColor(0.2, 0.5, 0.85);
    overlay_->planeActor->GetProperty()->SetLineWidth(1.0f);
    overlay_->planeActor->GetProperty()->LightingOff();
    overlay_->planeActor->PickableOff();
    overlay_->planeActor->SetVisibility(false);
    renderer()->AddActor(overlay_->planeActor);

    // Orbit about the selection, else about the point under the cursor (else the focal point).
    setOrbitPivotProvider([this](const QPoint& pos) -> std::optional<Eigen::Vector3d> {
        if (std::optional<Eigen::Vector3d> centre = selectionCentre())
            return centre;
        const PickResult hit = pickAt(pos);
        if (hit.hit)
            return hit.world;
        return std::nullopt;
    });

    restTimer_ = new QTimer(this);
    restTimer_->setSingleShot(true);
    restTimer_->setInterval(400);
    connect(restTimer_, &QTimer::timeout, this, [this] { setInteracting(false); });
    scene_->setStringTubes(tubesAtRest_);
}

SceneView::~SceneView() = default;

PickResult SceneView::pickAt(const QPoint& widgetPos) const {
    const qreal dpr = devicePixelRatio();
    const double x = widgetPos.x() * dpr;
    const double y = (height() - 1 - widgetPos.y()) * dpr;
    return scene_->pick(renderer(), x, y);
}

PickResult SceneView::pickGizmoAt(const QPoint& widgetPos, double tolerancePx) const {
    const qreal dpr = devicePixelRatio();
    const double x = widgetPos.x() * dpr;
    const double y = (height() - 1 - widgetPos.y()) * dpr;
    return scene_->pickGizmo(renderer(), x, y, tolerancePx * dpr);
}

std::optional<Eigen::Vector3d> SceneView::selectionCentre() const {
    if (!selection_ || selection_->isEmpty())
        return std::nullopt;
    Eigen::AlignedBox3d box;
    for (const SelectionItem& item : selection_->items()) {
        switch (item.kind) {
        case SelectionItem::Kind::Hoop: {
            const model::HoopId id(item.id);
            if (!document_.hoop(id))
                break;
            const sweep::TriangleMesh& mesh = document_.solid(id).mesh();
            Eigen::AlignedBox3d local;
            for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3)
                local.extend(Eigen::Vector3d(mesh.positions[i], mesh.positions[i + 1],
                                             mesh.positions[i + 2]));
            if (local.isEmpty())
                break;
            const Eigen::Isometry3d pose = document_.hoopTransform(id);
            for (int c = 0; c < 8; ++c)
                box.extend(pose * local.corner(Eigen::AlignedBox3d::CornerType(c)));
            break;
        }
        case SelectionItem::Kind::Sector:
            if (document_.sector(model::SectorId(item.id)))
                for (const model::Vec3& p : document_.anchorPoints(model::SectorId(item.id)))
                    box.extend(p);
            break;
        case SelectionItem::Kind::Stringing:
            if (document_.stringing(model::StringingId(item.id)))
                for (const model::StringSegment& s :
                     document_.strings(model::StringingId(item.id))) {
                    box.extend(s.a);
                    box.extend(s.b);
                }
            break;
        case SelectionItem::Kind::Hook:
            if (const model::Hook* hook = document_.hook(model::HookId(item.id)))
                box.extend(hook->position);
            break;
        }
    }
    if (box.isEmpty())
        return std::nullopt;
    return box.center();
}

void SceneView::showWorkingPlane(double heightMm) {
    if (!std::isfinite(heightMm))
        return;
    workingPlane_ = heightMm;
    rebuildWorkingPlane();
}

void SceneView::hideWorkingPlane() {
    workingPlane_.reset();
    overlay_->planeActor->SetVisibility(false);
    update();
}

bool SceneView::workingPlaneDrawn() const {
    return workingPlane_ && std::abs(viewDirection().z()) >= kPlaneEdgeOnCosine;
}

void SceneView::rebuildWorkingPlane() {
    // A square around the sculpture (at least 600 mm across), gridded every tenth of its side.
    const Eigen::AlignedBox3d box = document_.bounds();
    Eigen::Vector2d centre = Eigen::Vector2d::Zero();
    double half = 300.0;
    if (!box.isEmpty()) {
        centre = box.center().head<2>();
        half = std::max(half, 0.75 * (box.max() - box.min()).head<2>().maxCoeff());
    }
    half = 50.0 * std::ceil(half / 50.0);
    planeHalfSize_ = half;
    const double z = *workingPlane_;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    constexpr int n = 10;
    for (int i = 0; i <= n; ++i) {
        const double t = -half + 2.0 * half * i / n;
        const vtkIdType a = points->InsertNextPoint(centre.x() + t, centre.y() - half, z);
        const vtkIdType b = points->InsertNextPoint(centre.x() + t, centre.y() + half, z);
        const vtkIdType c = points->InsertNextPoint(centre.x() - half, centre.y() + t, z);
        const vtkIdType d = points->InsertNextPoint(centre.x() + half, centre.y() + t, z);
        lines->InsertNextCell({a, b});
        lines->InsertNextCell({c, d});
    }
    overlay_->plane->SetPoints(points);
    overlay_->plane->SetLines(lines);
    overlay_->plane->Modified();
    update();
}

void SceneView::prepareFrame() {
    overlay_->planeActor->SetVisibility(workingPlaneDrawn());
}

bool SceneView::pointOnPlane(const QPoint& widgetPos, const Eigen::Vector3d& origin,
                             const Eigen::Vector3d& normal, Eigen::Vector3d* world) const {
    vtkRenderer* r = renderer();
    const qreal dpr = devicePixelRatio();
    const double x = widgetPos.x() * dpr;
    const double y = (height() - 1 - widgetPos.y()) * dpr;
    double nearPoint[4], farPoint[4];
    r->SetDisplayPoint(x, y, 0.0);
    r->DisplayToWorld();
    r->GetWorldPoint(nearPoint);
    r->SetDisplayPoint(x, y, 1.0);
    r->DisplayToWorld();
    r->GetWorldPoint(farPoint);
    if (nearPoint[3] == 0.0 || farPoint[3] == 0.0)
        return false;
    const Eigen::Vector3d a(nearPoint[0] / nearPoint[3], nearPoint[1] / nearPoint[3],
                            nearPoint[2] / nearPoint[3]);
    const Eigen::Vector3d b(farPoint[0] / farPoint[3], farPoint[1] / farPoint[3],
                            farPoint[2] / farPoint[3]);
    const Eigen::Vector3d dir = b - a;
    const double denom = dir.dot(normal);
    if (std::abs(denom) < 1e-12)
        return false;
    const double t = (origin - a).dot(normal) / denom;
    *world = a + t * dir;
    return true;
}

Eigen::Vector3d SceneView::viewDirection() const {
    double d[3];
    renderer()->GetActiveCamera()->GetDirectionOfProjection(d);
    return Eigen::Vector3d(d[0], d[1], d[2]).normalized();
}

QPointF SceneView::project(const Eigen::Vector3d& world) const {
    vtkRenderer* r = renderer();
    r->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
    r->WorldToDisplay();
    double display[3];
    r->GetDisplayPoint(display);
    const qreal dpr = devicePixelRatio();
    return QPointF(display[0] / dpr, height() - 1 - display[1] / dpr);
}

void SceneView::setCursorMarkers(const std::vector<Eigen::Vector3d>& points) {
    std::vector<CursorMarker> markers;
    markers.reserve(points.size());
    for (const Eigen::Vector3d& p : points)
        markers.push_back({p, QString(), QColor(25, 190, 230)});
    setCursorMarkers(markers);
}

void SceneView::setCursorMarkers(const std::vector<CursorMarker>& markers) {
    constexpr int kShadowSides = 20;
    constexpr double kShadowRadiusMm = 12.0;
    const double ground = document_.scene().groundHeightMm;
    const double shadowZ = ground + 0.5; // just above the ground grid
    vtkNew<vtkPoints> pts;
    vtkNew<vtkCellArray> verts;
    vtkNew<vtkUnsignedCharArray> colours;
    colours->SetNumberOfComponents(3);
    vtkNew<vtkPoints> dropPts;
    vtkNew<vtkCellArray> dropCells;
    vtkNew<vtkUnsignedCharArray> dropColours;
    dropColours->SetNumberOfComponents(3);
    vtkNew<vtkPoints> shadowPts;
    vtkNew<vtkCellArray> shadowCells;
    QStringList labels;
    size_t shown = 0;
    for (const CursorMarker& m : markers) {
        if (!m.point.allFinite())
            continue;
        const Eigen::Vector3d& p = m.point;
        const unsigned char rgb[3] = {static_cast<unsigned char>(m.colour.red()),
                                      static_cast<unsigned char>(m.colour.green()),
                                      static_cast<unsigned char>(m.colour.blue())};
        const vtkIdType id = pts->InsertNextPoint(p.x(), p.y(), p.z());
        verts->InsertNextCell(1, &id);
        colours->InsertNextTypedTuple(rgb);
        const vtkIdType top = dropPts->InsertNextPoint(p.x(), p.y(), p.z());
        const vtkIdType bottom = dropPts->InsertNextPoint(p.x(), p.y(), shadowZ);
        const vtkIdType line[2] = {top, bottom};
        dropCells->InsertNextCell(2, line);
        dropColours->InsertNextTypedTuple(rgb);
        dropColours->InsertNextTypedTuple(rgb);
        vtkIdType disc[kShadowSides];
        for (int k = 0; k < kShadowSides; ++k) {
            const double a = 2.0 * std::numbers::pi * k / kShadowSides;
            disc[k] = shadowPts->InsertNextPoint(p.x() + kShadowRadiusMm * std::cos(a),
                                                 p.y() + kShadowRadiusMm * std::sin(a), shadowZ);
        }
        shadowCells->InsertNextCell(kShadowSides, disc);
        if (overlay_->labels.size() <= shown) {
            vtkNew<vtkBillboardTextActor3D> text;
            text->GetTextProperty()->SetFontSize(14);
            text->GetTextProperty()->BoldOn();
            text->GetTextProperty()->SetJustificationToLeft();
            text->SetDisplayOffset(10, 8);
            text->PickableOff();
            renderer()->AddActor(text);
            overlay_->labels.emplace_back(text);
        }
        vtkBillboardTextActor3D* text = overlay_->labels[shown];
        text->SetInput(m.label.toUtf8().constData());
        text->SetPosition(p.x(), p.y(), p.z());
        text->GetTextProperty()->SetColor(m.colour.redF() * 0.6, m.colour.greenF() * 0.6,
                                          m.colour.blueF() * 0.6);
        text->SetVisibility(!m.label.isEmpty());
        labels << m.label;
        ++shown;
    }
    for (size_t k = shown; k < overlay_->labels.size(); ++k)
        overlay_->labels[k]->SetVisibility(false);
    overlay_->cursors->SetPoints(pts);
    overlay_->cursors->SetVerts(verts);
    overlay_->cursors->GetPointData()->SetScalars(colours);
    overlay_->cursors->Modified();
    overlay_->dropLines->SetPoints(dropPts);
    overlay_->dropLines->SetLines(dropCells);
    overlay_->dropLines->GetPointData()->SetScalars(dropColours);
    overlay_->dropLines->Modified();
    overlay_->shadows->SetPoints(shadowPts);
    overlay_->shadows->SetPolys(shadowCells);
    overlay_->shadows->Modified();
    cursorMarkers_ = int(shown);
    cursorLabels_ = labels;
    cursorGroundZ_ = ground;
    update();
}

void SceneView::setOverlayPolyline(const std::vector<Eigen::Vector3d>& points) {
    vtkNew<vtkPoints> vtkPoints_;
    vtkNew<vtkCellArray> lines;
    for (const Eigen::Vector3d& p : points)
        vtkPoints_->InsertNextPoint(p.x(), p.y(), p.z());
    if (points.size() >= 2) {
        lines->InsertNextCell(static_cast<vtkIdType>(points.size()));
        for (vtkIdType i = 0; i < static_cast<vtkIdType>(points.size()); ++i)
            lines->InsertCellPoint(i);
    }
    overlay_->polyline->SetPoints(vtkPoints_);
    overlay_->polyline->SetLines(lines);
    overlay_->polyline->Modified();
    overlay_->actor->SetVisibility(points.size() >= 2);
    update();
}

void SceneView::setLabelSize(int points) {
    label_->GetTextProperty()->SetFontSize(points);
    label_->SetPosition(0.012, points > 20 ? 0.9 : 0.95);
    update();
}

void SceneView::setInteracting(bool interacting) {
    if (interacting)
        restTimer_->stop();
    scene_->setStringTubes(!interacting && tubesAtRest_);
    scene_->setInteractive(interacting);
    if (interacting_ != interacting) {
        interacting_ = interacting;
        emit interactingChanged(interacting);
    }
}

void SceneView::endInteraction() {
    restTimer_->start();
}

void SceneView::setTubesAtRest(bool enabled) {
    tubesAtRest_ = enabled;
    scene_->setStringTubes(enabled && !interacting_);
}

void SceneView::mousePressEvent(QMouseEvent* event) {
    setInteracting(true);
    ViewportWidget::mousePressEvent(event);
}

void SceneView::mouseReleaseEvent(QMouseEvent* event) {
    ViewportWidget::mouseReleaseEvent(event);
    restTimer_->start();
}

void SceneView::wheelEvent(QWheelEvent* event) {
    setInteracting(true);
    ViewportWidget::wheelEvent(event);
    restTimer_->start();
}

} // namespace views
