// The Rotation tool's rings and their screen-space picking (see Representation.h).
#include "Representation.h"

#include "model/Document.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace views::detail {

namespace {

constexpr int kRingSegments = 96;
const QColor kRingColours[3] = {QColor::fromRgbF(0.85f, 0.15f, 0.15f),
                                QColor::fromRgbF(0.15f, 0.7f, 0.2f),
                                QColor::fromRgbF(0.15f, 0.35f, 0.9f)};
/// A ring whose axis is within this cosine of the view plane is seen (nearly) edge-on.
constexpr double kEdgeOnCosine = 0.25;
/// Parts of a ring further behind its centre than this fraction of its radius are its back.
constexpr double kBackFraction = 0.25;

// The point of ring `axis` (0 = x, 1 = y, 2 = z) at parameter t on the unit circle, local axes.
Eigen::Vector3d ringPoint(int axis, double t) {
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    p[(axis + 1) % 3] = std::cos(t);
    p[(axis + 2) % 3] = std::sin(t);
    return p;
}

vtkSmartPointer<vtkPolyData> unitRing(int axis) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (int i = 0; i < kRingSegments; ++i)
        points->InsertNextPoint(ringPoint(axis, 2.0 * std::numbers::pi * i / kRingSegments).data());
    for (vtkIdType i = 0; i < kRingSegments; ++i)
        lines->InsertNextCell({i, (i + 1) % kRingSegments});
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    return poly;
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
    const Eigen::Vector2d ab = b - a;
    const double len2 = ab.squaredNorm();
    const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
    return (a + t * ab - p).norm();
}

} // namespace

GizmoRepresentation::~GizmoRepresentation() = default;

std::vector<vtkProp*> GizmoRepresentation::props() const {
    std::vector<vtkProp*> out;
    for (const auto& [id, rings] : hoops_)
        for (const auto& ring : rings.rings)
            out.push_back(ring);
    return out;
}

void GizmoRepresentation::documentChanged() {
    for (vtkProp* prop : props())
        ctx_.removeProp(prop);
    hoops_.clear();
    if (visible_)
        for (const model::Hoop& hoop : ctx_.document.hoops())
            ensure(hoop.id);
}

void GizmoRepresentation::hoopChanged(model::HoopId id, HoopChange change) {
    switch (change) {
    case HoopChange::Added:
    case HoopChange::Geometry: // the radius follows the hoop's size
        remove(id);
        if (visible_ && ctx_.document.hoop(id))
            ensure(id);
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

void GizmoRepresentation::posesChanged() {
    for (auto& [id, rings] : hoops_)
        updateTransform(id, rings);
}

void GizmoRepresentation::hoopVisibilityChanged(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        for (auto& ring : it->second.rings)
            ring->SetVisibility(visible_ && !ctx_.hoopHidden(id));
}

void GizmoRepresentation::setVisible(bool visible) {
    visible_ = visible;
    if (visible)
        for (const model::Hoop& hoop : ctx_.document.hoops())
            ensure(hoop.id);
    for (auto& [id, rings] : hoops_)
        for (auto& ring : rings.rings)
            ring->SetVisibility(visible && !ctx_.hoopHidden(id));
}

double GizmoRepresentation::radius(model::HoopId id) {
    if (!ctx_.document.hoop(id))
        return 0.0;
    return ensure(id).radius;
}

void GizmoRepresentation::setHover(model::HoopId id, int axis) {
    if (axis < 0 || axis > 2 || !id)
        id = model::HoopId(), axis = -1;
    if (id == hoverHoop_ && axis == hoverAxis_)
        return;
    const model::HoopId before = hoverHoop_;
    hoverHoop_ = id;
    hoverAxis_ = axis;
    for (model::HoopId hoop : {before, id}) {
        auto it = hoops_.find(hoop);
        if (it != hoops_.end())
            updateAppearance(hoop, it->second);
    }
}

GizmoRepresentation::Rings& GizmoRepresentation::ensure(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it != hoops_.end())
        return it->second;
    Rings rings;
    // Radius: a little beyond the hoop's extent from its origin.
    const sweep::TriangleMesh& mesh = ctx_.document.solid(id).mesh();
    double r2 = 0.0;
    for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
        const double d = double(mesh.positions[i]) * mesh.positions[i] +
                         double(mesh.positions[i + 1]) * mesh.positions[i + 1] +
                         double(mesh.positions[i + 2]) * mesh.positions[i + 2];
        r2 = std::max(r2, d);
    }
    rings.radius = std::max(20.0, 1.1 * std::sqrt(r2));
    for (int axis = 0; axis < 3; ++axis) {
        rings.rings[axis] = makeActor(unitRing(axis));
        rings.rings[axis]->GetProperty()->LightingOff();
        // Picked in screen space (pickScreen), not by the scene's cell picker.
        rings.rings[axis]->PickableOff();
        rings.rings[axis]->SetVisibility(visible_ && !ctx_.hoopHidden(id));
        ctx_.addProp(rings.rings[axis]);
    }
    updateTransform(id, rings);
    updateAppearance(id, rings);
    return hoops_.emplace(id, rings).first->second;
}

void GizmoRepresentation::remove(model::HoopId id) {
    auto it = hoops_.find(id);
    if (it == hoops_.end())
        return;
    for (auto& ring : it->second.rings)
        ctx_.removeProp(ring);
    hoops_.erase(it);
}

void GizmoRepresentation::updateTransform(model::HoopId id, Rings& rings) {
    // Rings sit at the hoop's origin in its local axes, scaled to its size.
    Eigen::Matrix4d scaled = ctx_.hoopMatrix(id);
    scaled.block<3, 3>(0, 0) *= rings.radius;
    for (auto& ring : rings.rings) {
        vtkNew<vtkMatrix4x4> rm;
        setMatrix(rm, scaled);
        ring->SetUserMatrix(rm);
    }
}

void GizmoRepresentation::updateAppearance(model::HoopId id, Rings& rings) {
    for (int axis = 0; axis < 3; ++axis) {
        vtkProperty* p = rings.rings[axis]->GetProperty();
        const bool hovered = id == hoverHoop_ && axis == hoverAxis_;
        const QColor c = kRingColours[axis];
        // The ring under the cursor: wider and lighter, so the user sees which one a drag takes.
        p->SetColor(hovered ? 0.45 + 0.55 * c.redF() : c.redF(),
                    hovered ? 0.45 + 0.55 * c.greenF() : c.greenF(),
                    hovered ? 0.45 + 0.55 * c.blueF() : c.blueF());
        p->SetLineWidth(hovered ? 6.0f : 3.0f);
    }
}

PickResult GizmoRepresentation::pickScreen(vtkRenderer* renderer, double x, double y,
                                           double tolerancePx) {
    PickResult result;
    if (!visible_ || !renderer)
        return result;
    vtkCamera* camera = renderer->GetActiveCamera();
    double cameraPosition[3], projection[3];
    camera->GetPosition(cameraPosition);
    camera->GetDirectionOfProjection(projection);
    const Eigen::Vector3d eye(cameraPosition[0], cameraPosition[1], cameraPosition[2]);
    const Eigen::Vector3d forward = Eigen::Vector3d(projection[0], projection[1], projection[2]);
    const Eigen::Vector2d cursor(x, y);
    // World -> display as vtkRenderer::WorldToDisplay does, with the matrix taken once (a large
    // sculpture has thousands of ring points, and this runs on every mouse move while hovering).
    vtkMatrix4x4* composite =
        camera->GetCompositeProjectionTransformMatrix(renderer->GetTiledAspectRatio(), 0, 1);
    Eigen::Matrix4d toView;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            toView(r, c) = composite->GetElement(r, c);
    const int* viewportSize = renderer->GetSize();
    const int* viewportOrigin = renderer->GetOrigin();
    auto toDisplay = [&](const Eigen::Vector3d& world, Eigen::Vector2d* display) {
        const Eigen::Vector4d v = toView * world.homogeneous();
        if (std::abs(v.w()) < 1e-12)
            return false;
        *display =
            Eigen::Vector2d(viewportOrigin[0] + (v.x() / v.w() + 1.0) * 0.5 * viewportSize[0],
                            viewportOrigin[1] + (v.y() / v.w() + 1.0) * 0.5 * viewportSize[1]);
        return true;
    };

    struct Candidate {
        model::HoopId hoop;
        int axis = -1;
        double distance = 0.0;
        bool edgeOn = false;
        Eigen::Vector3d world;
    };
    std::vector<Candidate> candidates;
    for (const auto& [id, rings] : hoops_) {
        if (ctx_.hoopHidden(id))
            continue;
        const Eigen::Matrix4d m = ctx_.hoopMatrix(id);
        const Eigen::Vector3d centre = m.block<3, 1>(0, 3);
        const Eigen::Matrix3d rotation = m.block<3, 3>(0, 0);
        const Eigen::Vector3d toEye = camera->GetParallelProjection()
                                          ? Eigen::Vector3d(-forward)
                                          : Eigen::Vector3d(eye - centre);
        if (toEye.norm() < 1e-9)
            continue;
        const Eigen::Vector3d towards = toEye.normalized();
        for (int axis = 0; axis < 3; ++axis) {
            const Eigen::Vector3d normal = rotation * Eigen::Vector3d::Unit(axis);
            const bool edgeOn = std::abs(normal.dot(towards)) < kEdgeOnCosine;
            double best = std::numeric_limits<double>::max();
            Eigen::Vector3d bestWorld = centre;
            Eigen::Vector2d previous = Eigen::Vector2d::Zero();
            bool previousVisible = false;
            for (int i = 0; i <= kRingSegments; ++i) {
                const double t = 2.0 * std::numbers::pi * i / kRingSegments;
                const Eigen::Vector3d offset = rings.radius * (rotation * ringPoint(axis, t));
                const Eigen::Vector3d world = centre + offset;
                Eigen::Vector2d point = Eigen::Vector2d::Zero();
                const bool visible = offset.dot(towards) >= -kBackFraction * rings.radius &&
                                     toDisplay(world, &point);
                if (i > 0 && visible && previousVisible) {
                    const double d = segmentDistance(cursor, previous, point);
                    if (d < best) {
                        best = d;
                        bestWorld = world;
                    }
                }
                previous = point;
                previousVisible = visible;
            }
            if (best <= tolerancePx)
                candidates.push_back({id, axis, best, edgeOn, bestWorld});
        }
    }
    // A ring seen edge-on is a line through the centre that crosses the others: where another
    // ring is also near the cursor, the user means that one.
    const bool anyFacing = std::any_of(candidates.begin(), candidates.end(),
                                       [](const Candidate& c) { return !c.edgeOn; });
    const Candidate* chosen = nullptr;
    for (const Candidate& c : candidates) {
        if (anyFacing && c.edgeOn)
            continue;
        if (!chosen || c.distance < chosen->distance)
            chosen = &c;
    }
    if (!chosen)
        return result;
    result.hit = true;
    result.item = SelectionItem::hoop(chosen->hoop);
    result.gizmoAxis = chosen->axis;
    result.world = chosen->world;
    return result;
}

} // namespace views::detail
