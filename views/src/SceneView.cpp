// One editor viewport (see SceneView.h).
#include "views/SceneView.h"

#include "views/DocumentScene.h"

#include "RenderPipeline.h"
#include "model/Document.h"
#include "views/Selection.h"

#include <vtkActor.h>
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
#include <QPainter>
#include <QPainterPath>
#include <QPicture>
#include <QResizeEvent>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <functional>
#include <numbers>

namespace views {

struct SceneView::Overlay {
    vtkNew<vtkPolyData> polyline;
    vtkNew<vtkActor> actor;
    vtkNew<vtkPolyData> plane;
    vtkNew<vtkActor> planeActor;
};

namespace {
/// The working plane is not drawn when the view direction is within this cosine of horizontal.
constexpr double kPlaneEdgeOnCosine = 0.17;

/// A transparent widget over the view, in which the 3D cursors are painted with the view's
/// projection. Mouse events go through to the view.
class CursorOverlay : public QWidget {
public:
    CursorOverlay(QWidget* view, std::function<void(QPainter&)> paint)
        : QWidget(view), paint_(std::move(paint)) {
        setAttribute(Qt::WA_TransparentForMouseEvents);
        setAttribute(Qt::WA_NoSystemBackground);
        setFocusPolicy(Qt::NoFocus);
        setObjectName(QStringLiteral("CursorOverlay"));
    }

protected:
    void paintEvent(QPaintEvent*) override {
        QPainter painter(this);
        painter.setRenderHint(QPainter::Antialiasing);
        paint_(painter);
    }

private:
    std::function<void(QPainter&)> paint_;
};
} // namespace

SceneView::SceneView(const model::Document& document, SelectionModel* selection,
                     const QString& title, CameraPreset preset, bool orthographic, QWidget* parent,
                     HoopMeshCache* meshes)
    : ViewportWidget(parent), document_(document), selection_(selection), title_(title) {
    setObjectName(title + QStringLiteral("View"));
    scene_ = new DocumentScene(document, renderer(), this, meshes);
    scene_->setSelection(selection);
    connect(scene_, &DocumentScene::changed, this, &ViewportWidget::requestRender);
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
    // 3D cursors are painted over the rendered view (CursorOverlay): a moving hand repaints a
    // transparent widget, it never re-renders the scene.
    cursorOverlay_ = new CursorOverlay(this, [this](QPainter& p) {
        if (cursorPicture_)
            p.drawPicture(0, 0, *cursorPicture_);
    });
    cursorOverlay_->setGeometry(rect());
    cursorOverlay_->show();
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

    pipeline_ = std::make_unique<detail::RenderPipeline>(renderer());
    connect(scene_, &DocumentScene::changed, this, [this] { pipelineDirty_ = true; });
    connect(this, &ViewportWidget::frameRendered, this, [this] {
        if (!frameTimer_.isValid())
            return;
        lastFrameMs_ = frameTimer_.nsecsElapsed() / 1e6;
        constexpr size_t kRecent = 9;
        if (recentFrames_.size() < kRecent)
            recentFrames_.push_back(lastFrameMs_);
        else
            recentFrames_[recentNext_] = lastFrameMs_;
        recentNext_ = (recentNext_ + 1) % kRecent;
    });
    // STRINGSCULPT_RENDER_QUALITY=draft|edit|presentation: every view's quality from the start
    // (e.g. the README screenshot at presentation quality, docs/RENDERING.md).
    if (const auto named =
            renderQualityFromName(qEnvironmentVariable("STRINGSCULPT_RENDER_QUALITY")))
        quality_ = *named;
    applyRenderQuality();
}

SceneView::~SceneView() = default;

void SceneView::setRenderQuality(RenderQuality quality) {
    if (quality == quality_)
        return;
    quality_ = quality;
    recentFrames_.clear();
    recentNext_ = 0;
    applyRenderQuality();
    requestRender();
}

void SceneView::applyRenderQuality() {
    detail::PipelineOptions options;
    options.groundZ = document_.scene().groundHeightMm;
    options.haveBounds = scene_->bounds(options.bounds);
    if (!options.haveBounds) {
        const double g = options.groundZ;
        const double fallback[6] = {-300, 300, -300, 300, g, g + 400};
        std::copy(fallback, fallback + 6, options.bounds);
    }
    pipeline_->setQuality(quality_, options);
    pipelineDirty_ = false;
}

double SceneView::recentFrameMs() const {
    if (recentFrames_.empty())
        return 0.0;
    std::vector<double> sorted = recentFrames_;
    std::sort(sorted.begin(), sorted.end());
    return sorted[sorted.size() / 2];
}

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
    requestRender();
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
    requestRender();
}

void SceneView::prepareFrame() {
    frameTimer_.start();
    scene_->prepareFrame(); // before the clipping range is reset to the props' bounds
    if (pipelineDirty_ && quality_ == RenderQuality::Presentation && !interacting_)
        applyRenderQuality(); // the floor and the key light follow the sculpture
    overlay_->planeActor->SetVisibility(workingPlaneDrawn());
    // The markers follow the camera: repaint them when it changed since they were painted.
    const vtkMTimeType cameraTime = renderer()->GetActiveCamera()->GetMTime();
    if (!markers_.empty() && cameraTime != cursorCameraTime_)
        refreshCursorMarkers();
}

void SceneView::refreshCursorMarkers() {
    auto picture = std::make_unique<QPicture>();
    QRect bounds;
    if (!markers_.empty()) {
        QPainter painter(picture.get());
        painter.setRenderHint(QPainter::Antialiasing);
        paintCursorMarkers(painter);
        painter.end();
        // Antialiased edges and the labels' 3 px halo reach past the recorded shapes.
        if (!picture->boundingRect().isEmpty())
            bounds = picture->boundingRect().adjusted(-4, -4, 4, 4) & rect();
    }
    const QRegion damaged = QRegion(cursorBounds_) | QRegion(bounds);
    cursorPicture_ = std::move(picture);
    cursorBounds_ = bounds;
    if (!damaged.isEmpty())
        cursorOverlay_->update(damaged);
}

void SceneView::resizeEvent(QResizeEvent* event) {
    ViewportWidget::resizeEvent(event);
    cursorOverlay_->setGeometry(rect());
    cursorCameraTime_ = 0; // the markers are recorded again at the next frame
}

bool SceneView::projectVisible(const Eigen::Vector3d& world, QPointF* widget) const {
    vtkRenderer* r = renderer();
    r->SetWorldPoint(world.x(), world.y(), world.z(), 1.0);
    r->WorldToDisplay();
    double display[3];
    r->GetDisplayPoint(display);
    if (!std::isfinite(display[0]) || !std::isfinite(display[1]) || display[2] < 0.0 ||
        display[2] > 1.0)
        return false; // behind the camera or beyond its clipping range
    const qreal dpr = devicePixelRatio();
    *widget = QPointF(display[0] / dpr, height() - 1 - display[1] / dpr);
    return true;
}

void SceneView::paintCursorMarkers(QPainter& painter) {
    cursorCameraTime_ = renderer()->GetActiveCamera()->GetMTime();
    constexpr int kShadowSides = 20;
    constexpr double kShadowRadiusMm = 12.0;
    constexpr double kBallRadiusPx = 7.0;
    const double shadowZ = cursorGroundZ_ + 0.5; // just above the ground grid
    QFont font = painter.font();
    font.setPixelSize(14);
    font.setBold(true);
    painter.setFont(font);
    for (const CursorMarker& m : markers_) {
        QPointF at, foot;
        if (!projectVisible(m.point, &at))
            continue;
        const Eigen::Vector3d ground(m.point.x(), m.point.y(), shadowZ);
        const bool footShown = projectVisible(ground, &foot);
        if (footShown) {
            // The shadow: the ground disc under the cursor, as the camera sees it.
            QPolygonF disc;
            for (int k = 0; k < kShadowSides; ++k) {
                const double a = 2.0 * std::numbers::pi * k / kShadowSides;
                QPointF q;
                if (projectVisible(ground + kShadowRadiusMm *
                                                Eigen::Vector3d(std::cos(a), std::sin(a), 0.0),
                                   &q))
                    disc << q;
            }
            painter.setPen(Qt::NoPen);
            painter.setBrush(QColor(46, 48, 56, 120));
            painter.drawPolygon(disc);
            painter.setPen(QPen(m.colour, 1.5));
            painter.drawLine(at, foot);
        }
        painter.setPen(QPen(m.colour.darker(170), 1.5));
        painter.setBrush(m.colour);
        painter.drawEllipse(at, kBallRadiusPx, kBallRadiusPx);
        if (m.label.isEmpty())
            continue;
        const QPointF text = at + QPointF(kBallRadiusPx + 4.0, -kBallRadiusPx - 2.0);
        QPainterPath path;
        path.addText(text, font, m.label);
        painter.setPen(QPen(QColor(255, 255, 255, 200), 3.0)); // a halo for any background
        painter.setBrush(Qt::NoBrush);
        painter.drawPath(path);
        painter.setPen(Qt::NoPen);
        painter.setBrush(m.colour.darker(165));
        painter.drawPath(path);
    }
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
    markers_.clear();
    QStringList labels;
    for (const CursorMarker& m : markers) {
        if (!m.point.allFinite())
            continue;
        markers_.push_back(m);
        labels << m.label;
    }
    cursorMarkers_ = int(markers_.size());
    cursorLabels_ = labels;
    cursorGroundZ_ = document_.scene().groundHeightMm;
    // A repaint of where the markers were and are only: the scene is not rendered again.
    refreshCursorMarkers();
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
    requestRender();
}

void SceneView::setLabelSize(int points) {
    label_->GetTextProperty()->SetFontSize(points);
    label_->SetPosition(0.012, points > 20 ? 0.9 : 0.95);
    requestRender();
}

void SceneView::setInteracting(bool interacting) {
    if (interacting)
        restTimer_->stop();
    scene_->setStringTubes(tubesAtRest_); // the same strings while interacting: as cheap
    scene_->setInteractive(interacting);
    pipeline_->setInteracting(interacting);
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
    scene_->setStringTubes(enabled);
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
