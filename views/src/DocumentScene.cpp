// DocumentScene: dispatches the document's signals, the selection and the view settings to its
// representations, and picks (see DocumentScene.h and Representation.h).
#include "views/DocumentScene.h"

#include "Representation.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkCellPicker.h>
#include <vtkNew.h>
#include <vtkRenderer.h>

#include <algorithm>

namespace views {

using detail::HoopChange;

namespace {
/// How near (pixels) the cursor must be to a rotation ring to take it.
constexpr double kGizmoTolerancePx = 8.0;
} // namespace

struct DocumentScene::Private {
    detail::SceneContext context;
    std::unique_ptr<HoopMeshCache> ownedMeshes;
    detail::HoopRepresentation hoops{context};
    detail::StringingRepresentation stringings{context};
    detail::ShadowRepresentation shadows{context, stringings};
    detail::SectorRepresentation sectors{context};
    detail::HookRepresentation hooks{context};
    detail::GizmoRepresentation gizmos{context};
    detail::SelectionRepresentation selection{context};
    // In dispatch order: a later representation may read an earlier one (shadows the strings).
    std::vector<detail::Representation*> all{&hoops, &stringings, &shadows,  &sectors,
                                             &hooks, &gizmos,     &selection};

    explicit Private(const model::Document& document) : context(document) {}

    template <typename F> void each(F&& f) {
        for (detail::Representation* r : all)
            f(*r);
        // Props added meanwhile go before the strings: their coverage blends over them.
        stringings.keepLast();
    }
    void rebuildAll() {
        each([](detail::Representation& r) { r.documentChanged(); });
    }
    void hoopChanged(model::HoopId id, HoopChange change) {
        each([&](detail::Representation& r) { r.hoopChanged(id, change); });
    }
};

DocumentScene::DocumentScene(const model::Document& document, vtkRenderer* renderer,
                             QObject* parent, HoopMeshCache* meshes)
    : QObject(parent), d_(new Private(document)) {
    // The cache connects to the document before this scene does, so it forgets a reshaped hoop's
    // meshes before the scene asks for the new ones.
    if (!meshes) {
        d_->ownedMeshes = std::make_unique<HoopMeshCache>(document);
        meshes = d_->ownedMeshes.get();
    }
    d_->context.meshes = meshes;
    d_->context.renderers.push_back(renderer);
    d_->rebuildAll();

    using model::Document;
    auto reset = [this] {
        d_->rebuildAll();
        emit changed();
    };
    connect(&document, &Document::documentReset, this, reset);
    connect(&document, &Document::sceneChanged, this, reset);
    auto hoop = [this](HoopChange change) {
        return [this, change](model::HoopId id) {
            d_->hoopChanged(id, change);
            emit changed();
        };
    };
    connect(&document, &Document::hoopAdded, this, hoop(HoopChange::Added));
    connect(&document, &Document::hoopGeometryChanged, this, hoop(HoopChange::Geometry));
    connect(&document, &Document::hoopRemoved, this, hoop(HoopChange::Removed));
    connect(&document, &Document::hoopPoseChanged, this, hoop(HoopChange::Pose));
    connect(&document, &Document::hoopAppearanceChanged, this, hoop(HoopChange::Appearance));
    auto sector = [this](model::SectorId id) {
        d_->each([id](detail::Representation& r) { r.sectorChanged(id); });
        emit changed();
    };
    connect(&document, &Document::sectorAdded, this, sector);
    connect(&document, &Document::sectorChanged, this, sector);
    connect(&document, &Document::sectorRemoved, this, sector);
    auto stringing = [this](model::StringingId id) {
        d_->each([id](detail::Representation& r) { r.stringingChanged(id); });
        emit changed();
    };
    connect(&document, &Document::stringingAdded, this, stringing);
    connect(&document, &Document::stringingChanged, this, stringing);
    connect(&document, &Document::stringingRemoved, this, stringing);
    auto hook = [this](model::HookId id) {
        d_->each([id](detail::Representation& r) { r.hookChanged(id); });
        emit changed();
    };
    connect(&document, &Document::hookAdded, this, hook);
    connect(&document, &Document::hookChanged, this, hook);
    connect(&document, &Document::hookRemoved, this, hook);
}

DocumentScene::~DocumentScene() = default;

void DocumentScene::addRenderer(vtkRenderer* renderer) {
    d_->context.renderers.push_back(renderer);
    d_->each([renderer](detail::Representation& r) { r.attach(renderer); });
}

bool DocumentScene::bounds(double out[6]) const {
    const Eigen::AlignedBox3d box = d_->context.document.bounds();
    if (box.isEmpty())
        return false;
    for (int i = 0; i < 3; ++i) {
        out[2 * i] = box.min()[i];
        out[2 * i + 1] = box.max()[i];
    }
    return true;
}

void DocumentScene::setShadowsVisible(bool visible) {
    d_->context.shadows = visible;
    d_->shadows.setLevelOfDetail(d_->context.interactive);
    emit changed();
}

QColor DocumentScene::tensionColour(double utilisation, bool slack) {
    if (slack)
        return QColor(150, 150, 150);
    const double u = std::clamp(utilisation, 0.0, 1.0);
    // blue -> yellow -> red
    if (u < 0.5) {
        const double f = u / 0.5;
        return QColor::fromRgbF(float(0.15 + 0.85 * f), float(0.35 + 0.55 * f),
                                float(0.9 - 0.8 * f));
    }
    const double f = (u - 0.5) / 0.5;
    return QColor::fromRgbF(1.0f, float(0.9 - 0.8 * f), 0.1f);
}

void DocumentScene::setStringTensions(model::StringingId stringing,
                                      const std::vector<double>& tensionsN) {
    d_->stringings.setTensions(stringing, tensionsN);
    emit changed();
}

void DocumentScene::clearStringTensions() {
    d_->stringings.clearTensions();
    emit changed();
}

void DocumentScene::setPoseOverrides(
    const std::vector<std::pair<model::HoopId, Eigen::Isometry3d>>& deltas) {
    d_->context.deltas.clear();
    for (const auto& [id, delta] : deltas)
        d_->context.deltas[id] = delta;
    d_->each([](detail::Representation& r) { r.posesChanged(); });
    emit changed();
}

bool DocumentScene::hasPoseOverrides() const {
    return !d_->context.deltas.empty();
}

void DocumentScene::setHoopVisible(model::HoopId hoop, bool visible) {
    if (visible)
        d_->context.hiddenHoops.remove(hoop.value);
    else
        d_->context.hiddenHoops.insert(hoop.value);
    d_->each([hoop](detail::Representation& r) { r.hoopVisibilityChanged(hoop); });
    emit changed();
}

void DocumentScene::setSelection(const SelectionModel* selection) {
    if (d_->context.selection)
        disconnect(d_->context.selection, nullptr, this, nullptr);
    d_->context.selection = selection;
    auto apply = [this] {
        d_->each([](detail::Representation& r) { r.selectionChanged(); });
        emit changed();
    };
    if (selection)
        connect(selection, &SelectionModel::changed, this, apply);
    apply();
}

bool DocumentScene::isOutlined(model::HoopId hoop) const {
    return d_->selection.outlined(hoop);
}

QColor DocumentScene::outlineColour() {
    return detail::kHighlight;
}

QColor DocumentScene::outlineEdgeColour() {
    return detail::SelectionRepresentation::edgeColour();
}

void DocumentScene::setStringTubes(bool tubes) {
    if (d_->stringings.tubes() == tubes)
        return;
    d_->stringings.setTubes(tubes);
    emit changed();
}

void DocumentScene::setStringLineWidth(float pixels) {
    d_->context.stringLineWidth = std::max(1.0f, pixels);
    d_->stringings.widthChanged(); // every string's least width again
    emit changed();
}

float DocumentScene::stringLineWidth() const {
    return d_->context.stringLineWidth;
}

bool DocumentScene::stringTubes() const {
    return d_->stringings.tubes();
}

void DocumentScene::setInteractive(bool interactive) {
    if (d_->context.interactive == interactive)
        return;
    d_->context.interactive = interactive;
    d_->each([interactive](detail::Representation& r) { r.setLevelOfDetail(interactive); });
    emit changed();
}

bool DocumentScene::isInteractive() const {
    return d_->context.interactive;
}

void DocumentScene::setRotationGizmosVisible(bool visible) {
    if (d_->gizmos.visible() == visible)
        return;
    d_->gizmos.setVisible(visible);
    if (!visible)
        d_->gizmos.setHover({}, -1);
    emit changed();
}

bool DocumentScene::rotationGizmosVisible() const {
    return d_->gizmos.visible();
}

double DocumentScene::gizmoRadius(model::HoopId hoop) const {
    return d_->gizmos.radius(hoop);
}

void DocumentScene::setGizmoHover(model::HoopId hoop, int axis) {
    const model::HoopId before = d_->gizmos.hoverHoop();
    const int beforeAxis = d_->gizmos.hoverAxis();
    d_->gizmos.setHover(hoop, axis);
    if (before != d_->gizmos.hoverHoop() || beforeAxis != d_->gizmos.hoverAxis())
        emit changed();
}

model::HoopId DocumentScene::gizmoHoverHoop() const {
    return d_->gizmos.hoverHoop();
}

int DocumentScene::gizmoHoverAxis() const {
    return d_->gizmos.hoverAxis();
}

PickResult DocumentScene::pickGizmo(vtkRenderer* renderer, double x, double y,
                                    double tolerancePx) const {
    return d_->gizmos.pickScreen(renderer, x, y, tolerancePx);
}

void DocumentScene::prepareFrame() const {
    for (detail::Representation* r : d_->all)
        r->prepare();
}

PickResult DocumentScene::pick(vtkRenderer* renderer, double x, double y) const {
    prepareFrame(); // what is picked is what the next frame shows
    if (d_->gizmos.visible()) {
        PickResult ring = d_->gizmos.pickScreen(renderer, x, y, kGizmoTolerancePx);
        if (ring.hit)
            return ring;
    }
    PickResult result;
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.004);
    // Picking works on the full meshes, also while the coarse ones are shown.
    d_->hoops.forceFullDetail(true);
    const bool picked = picker->Pick(x, y, 0.0, renderer);
    d_->hoops.forceFullDetail(false);
    if (!picked)
        return result;
    double world[3];
    picker->GetPickPosition(world);
    result.world = Eigen::Vector3d(world[0], world[1], world[2]);
    vtkProp* prop = picker->GetActor();
    const vtkIdType cell = picker->GetCellId();
    for (const detail::Representation* r : d_->all)
        if (r->pick(prop, cell, result))
            return result;
    result.hit = false;
    return result;
}

quint64 DocumentScene::hoopMeshBuilds() const {
    return d_->hoops.meshBuilds();
}
quint64 DocumentScene::holeLayouts() const {
    return d_->sectors.layouts();
}
quint64 DocumentScene::hoopShadowLayouts() const {
    return d_->shadows.layouts();
}
quint64 DocumentScene::coarseHoopLayouts() const {
    return d_->hoops.coarseLayouts();
}
quint64 DocumentScene::stringingBuilds() const {
    return d_->stringings.builds();
}

} // namespace views
