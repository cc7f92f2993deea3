// The VTK actors for a document and their incremental updates (see DocumentScene.h).
#include "views/DocumentScene.h"

#include "model/Document.h"
#include "views/HoopMeshCache.h"

#include <vtkActor.h>
#include <vtkCellArray.h>
#include <vtkCellData.h>
#include <vtkCellPicker.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkMatrix4x4.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSmartPointer.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>

#include <QPointer>
#include <QSet>

#include <array>
#include <cmath>

#include <unordered_map>
#include <vector>

namespace views {

namespace {

constexpr double kShadowLift = 0.3; // mm above the ground, against z-fighting with the grid
const QColor kHighlight(255, 170, 0);

void setMatrix(vtkMatrix4x4* target, const Eigen::Matrix4d& m) {
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            target->SetElement(r, c, m(r, c));
}

// Straight-down projection onto the ground plane: a cheap shadow that shows where the ground is,
// as the paper's editor did.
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

// Shadows are opaque, in a grey a little darker than the ground: translucent actors would switch
// VTK to order-independent translucency, several extra full-window passes per frame.
vtkSmartPointer<vtkActor> makeShadowActor(vtkPolyData* data, double darkness) {
    auto actor = makeActor(data);
    const double g = 0.86 - 0.5 * darkness;
    actor->GetProperty()->SetColor(g, g + 0.01, g + 0.03);
    actor->GetProperty()->LightingOff();
    actor->PickableOff();
    return actor;
}

using Segments = std::vector<std::pair<model::Vec3, model::Vec3>>;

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

struct HoopActors {
    vtkSmartPointer<vtkActor> solid;
    vtkSmartPointer<vtkActor> shadow;
    // A coarse version shown while the user drags or orbits: software GL spends most of a frame
    // on the many small triangles of thin tubes.
    vtkSmartPointer<vtkActor> solidLod;
    vtkSmartPointer<vtkActor> shadowLod;
    vtkSmartPointer<vtkActor> rings[3];
    double ringRadius = 50.0;
};

// A unit circle in the plane perpendicular to `axis` (0 = x, 1 = y, 2 = z).
vtkSmartPointer<vtkPolyData> unitRing(int axis) {
    constexpr int n = 96;
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (int i = 0; i < n; ++i) {
        const double t = 2.0 * M_PI * i / n;
        double p[3] = {0, 0, 0};
        p[(axis + 1) % 3] = std::cos(t);
        p[(axis + 2) % 3] = std::sin(t);
        points->InsertNextPoint(p);
    }
    for (vtkIdType i = 0; i < n; ++i)
        lines->InsertNextCell({i, (i + 1) % n});
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    poly->SetPoints(points);
    poly->SetLines(lines);
    return poly;
}

// A set of line segments (strings, holes, a hook) with an optional shadow and, for strings, a tube
// version shown at rest.
struct LineActors {
    vtkSmartPointer<vtkPolyData> lines;
    vtkSmartPointer<vtkActor> actor;
    vtkSmartPointer<vtkActor> shadow;
    vtkSmartPointer<vtkTubeFilter> tubeFilter;
    vtkSmartPointer<vtkActor> tubes;
};

} // namespace

struct DocumentScene::Private {
    const model::Document& document;
    HoopMeshCache* meshes = nullptr; // shared by the views, or ownedMeshes
    std::unique_ptr<HoopMeshCache> ownedMeshes;
    std::vector<vtkRenderer*> renderers;
    std::unordered_map<model::HoopId, HoopActors> hoops;
    std::unordered_map<model::StringingId, LineActors> stringings;
    std::unordered_map<model::SectorId, LineActors> sectors; // holes as points
    std::unordered_map<model::HookId, LineActors> hooks;
    QPointer<const SelectionModel> selection;
    QSet<quint64> hiddenHoops;
    std::unordered_map<model::StringingId, std::vector<double>> tensions;
    // Simulated motion shown without touching the document: design -> current, world mm.
    std::unordered_map<model::HoopId, Eigen::Isometry3d> deltas;

    Eigen::Isometry3d delta(model::HoopId id) const {
        auto it = deltas.find(id);
        return it == deltas.end() ? Eigen::Isometry3d::Identity() : it->second;
    }
    model::HoopId hoopOfSector(model::SectorId id) const {
        const model::Sector* sector = document.sector(id);
        return sector ? sector->hoop : model::HoopId();
    }
    bool shadows = true;
    bool tubes = false;
    bool gizmos = false;
    bool interactive = false;
    quint64 meshBuilds = 0;
    quint64 stringBuilds = 0;

    explicit Private(const model::Document& doc) : document(doc) {}

    void addProp(vtkActor* actor) {
        for (vtkRenderer* r : renderers)
            r->AddActor(actor);
    }
    void removeProp(vtkActor* actor) {
        if (!actor)
            return;
        for (vtkRenderer* r : renderers)
            r->RemoveActor(actor);
    }
    void removeLineActors(LineActors& actors) {
        removeProp(actors.actor);
        removeProp(actors.shadow);
        removeProp(actors.tubes);
    }

    double groundZ() const { return document.scene().groundHeightMm; }
    bool selected(const SelectionItem& item) const {
        return selection && selection->contains(item);
    }

    // --- Hoops
    // ------------------------------------------------------------------------------------
    void updateHoopTransform(model::HoopId id, HoopActors& actors) {
        const Eigen::Matrix4d m = (delta(id) * document.hoopTransform(id)).matrix();
        vtkNew<vtkMatrix4x4> matrix;
        setMatrix(matrix, m);
        actors.solid->SetUserMatrix(matrix);
        vtkNew<vtkMatrix4x4> shadow;
        setMatrix(shadow, groundProjection(groundZ()) * m);
        actors.shadow->SetUserMatrix(shadow);
        if (actors.solidLod) {
            actors.solidLod->SetUserMatrix(matrix);
            actors.shadowLod->SetUserMatrix(shadow);
        }
        if (actors.rings[0]) {
            // Rings sit at the hoop's origin in its local axes, scaled to its size.
            Eigen::Matrix4d scaled = m;
            scaled.block<3, 3>(0, 0) *= actors.ringRadius;
            for (auto& ring : actors.rings) {
                vtkNew<vtkMatrix4x4> rm;
                setMatrix(rm, scaled);
                ring->SetUserMatrix(rm);
            }
        }
    }

    void ensureRings(model::HoopId id, HoopActors& actors) {
        if (actors.rings[0])
            return;
        // Radius: a little beyond the hoop's extent from its origin.
        const sweep::TriangleMesh& mesh = document.solid(id).mesh();
        double r2 = 0.0;
        for (size_t i = 0; i + 2 < mesh.positions.size(); i += 3) {
            const double d = double(mesh.positions[i]) * mesh.positions[i] +
                             double(mesh.positions[i + 1]) * mesh.positions[i + 1] +
                             double(mesh.positions[i + 2]) * mesh.positions[i + 2];
            r2 = std::max(r2, d);
        }
        actors.ringRadius = std::max(20.0, 1.1 * std::sqrt(r2));
        const double colours[3][3] = {{0.85, 0.15, 0.15}, {0.15, 0.7, 0.2}, {0.15, 0.35, 0.9}};
        for (int axis = 0; axis < 3; ++axis) {
            actors.rings[axis] = makeActor(unitRing(axis));
            vtkProperty* p = actors.rings[axis]->GetProperty();
            p->SetColor(colours[axis][0], colours[axis][1], colours[axis][2]);
            p->SetLineWidth(3.0f);
            p->LightingOff();
            addProp(actors.rings[axis]);
        }
        updateHoopTransform(id, actors);
    }

    void updateRings(model::HoopId id, HoopActors& actors) {
        if (gizmos)
            ensureRings(id, actors);
        for (auto& ring : actors.rings)
            if (ring)
                ring->SetVisibility(gizmos);
    }

    void updateHoopAppearance(model::HoopId id, HoopActors& actors) {
        const model::Hoop* hoop = document.hoop(id);
        if (!hoop)
            return;
        for (vtkActor* actor : {actors.solid.Get(), actors.solidLod.Get()}) {
            if (!actor)
                continue;
            vtkProperty* p = actor->GetProperty();
            if (selected(SelectionItem::hoop(id))) {
                setColour(p, kHighlight);
                p->SetAmbient(0.35);
            } else {
                setColour(p, hoop->colour);
                p->SetAmbient(0.1);
            }
        }
    }

    void applyDetail(model::HoopId id, HoopActors& actors) {
        const bool hidden = hiddenHoops.contains(id.value);
        actors.solid->SetVisibility(!hidden && !interactive);
        actors.shadow->SetVisibility(!hidden && !interactive && shadows);
        actors.solidLod->SetVisibility(!hidden && interactive);
        actors.shadowLod->SetVisibility(!hidden && interactive && shadows);
    }

    void buildHoop(model::HoopId id) {
        removeHoop(id);
        if (!document.hoop(id))
            return;
        HoopActors actors;
        vtkPolyData* poly = meshes->fullMesh(id);
        ++meshBuilds;
        actors.solid = makeActor(poly);
        actors.solid->GetProperty()->SetSpecular(0.3);
        actors.solid->GetProperty()->SetSpecularPower(30);
        actors.shadow = makeShadowActor(poly, 0.35);
        vtkPolyData* coarse = meshes->coarseMesh(id);
        actors.solidLod = makeActor(coarse);
        actors.solidLod->GetProperty()->DeepCopy(actors.solid->GetProperty());
        actors.solidLod->PickableOff();
        actors.shadowLod = makeShadowActor(coarse, 0.35);
        updateHoopTransform(id, actors);
        updateHoopAppearance(id, actors);
        for (vtkActor* actor : {actors.solid.Get(), actors.shadow.Get(), actors.solidLod.Get(),
                                actors.shadowLod.Get()})
            addProp(actor);
        updateRings(id, actors);
        applyDetail(id, actors);
        hoops[id] = actors;
    }

    void removeHoopActors(HoopActors& actors) {
        removeProp(actors.solid);
        removeProp(actors.shadow);
        removeProp(actors.solidLod);
        removeProp(actors.shadowLod);
        for (auto& ring : actors.rings)
            removeProp(ring);
    }

    void removeHoop(model::HoopId id) {
        auto it = hoops.find(id);
        if (it == hoops.end())
            return;
        removeHoopActors(it->second);
        hoops.erase(it);
    }

    // --- Strings
    // ----------------------------------------------------------------------------------
    LineActors makeLineActors(bool withShadow) {
        LineActors actors;
        actors.lines = vtkSmartPointer<vtkPolyData>::New();
        actors.actor = makeActor(actors.lines);
        actors.actor->GetProperty()->LightingOff();
        actors.actor->GetProperty()->SetLineWidth(1.0f);
        addProp(actors.actor);
        if (withShadow) {
            actors.shadow = makeShadowActor(actors.lines, 0.2);
            vtkNew<vtkMatrix4x4> shadow;
            setMatrix(shadow, groundProjection(groundZ()));
            actors.shadow->SetUserMatrix(shadow);
            actors.shadow->SetVisibility(shadows);
            addProp(actors.shadow);
        }
        return actors;
    }

    void updateStringingAppearance(model::StringingId id, LineActors& actors) {
        const model::Stringing* stringing = document.stringing(id);
        if (!stringing)
            return;
        const bool isSelected = selected(SelectionItem::stringing(id));
        const QColor colour = isSelected ? kHighlight : stringing->colour;
        setColour(actors.actor->GetProperty(), colour);
        actors.actor->GetProperty()->SetLineWidth(isSelected ? 3.0f : 1.0f);
        if (actors.tubes)
            setColour(actors.tubes->GetProperty(), colour);
    }

    void updateStringTubes(model::StringingId id, LineActors& actors) {
        const model::Stringing* stringing = document.stringing(id);
        if (!tubes || !stringing) {
            if (actors.tubes)
                actors.tubes->SetVisibility(false);
            actors.actor->SetVisibility(true);
            return;
        }
        if (!actors.tubes) {
            actors.tubeFilter = vtkSmartPointer<vtkTubeFilter>::New();
            actors.tubeFilter->SetInputData(actors.lines);
            actors.tubeFilter->SetNumberOfSides(6);
            actors.tubeFilter->CappingOff();
            vtkNew<vtkPolyDataMapper> mapper;
            mapper->SetInputConnection(actors.tubeFilter->GetOutputPort());
            actors.tubes = vtkSmartPointer<vtkActor>::New();
            actors.tubes->SetMapper(mapper);
            actors.tubes->PickableOff();
            addProp(actors.tubes);
        }
        actors.tubeFilter->SetRadius(std::max(0.05, 0.5 * stringing->material.diameterMm));
        actors.tubes->SetVisibility(true);
        // The lines stay too: far away a tube is thinner than a pixel and would break up.
        actors.actor->SetVisibility(true);
    }

    void updateStringing(model::StringingId id) {
        if (!document.stringing(id))
            return removeStringing(id);
        auto it = stringings.find(id);
        if (it == stringings.end())
            it = stringings.emplace(id, makeLineActors(true)).first;
        Segments segments;
        const model::Stringing* stringing = document.stringing(id);
        const Eigen::Isometry3d da = delta(hoopOfSector(stringing->from));
        const Eigen::Isometry3d db = delta(hoopOfSector(stringing->to));
        for (const model::StringSegment& s : document.strings(id))
            segments.emplace_back(da * s.a, db * s.b);
        fillLines(it->second.lines, segments);
        applyTensions(id, it->second);
        updateStringTubes(id, it->second);
        updateStringingAppearance(id, it->second);
        ++stringBuilds;
    }

    void applyTensions(model::StringingId id, LineActors& actors) {
        auto t = tensions.find(id);
        const model::Stringing* stringing = document.stringing(id);
        const vtkIdType cells = actors.lines->GetNumberOfCells();
        if (t == tensions.end() || !stringing || vtkIdType(t->second.size()) != cells) {
            actors.lines->GetCellData()->SetScalars(nullptr);
            actors.actor->GetMapper()->ScalarVisibilityOff();
            if (actors.tubes)
                actors.tubes->GetMapper()->ScalarVisibilityOff();
            return;
        }
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetName("Tension");
        colours->SetNumberOfComponents(3);
        colours->SetNumberOfTuples(cells);
        const double breaking = std::max(1e-9, stringing->material.breakingLoadN);
        for (vtkIdType i = 0; i < cells; ++i) {
            const double tension = t->second[size_t(i)];
            const QColor c = DocumentScene::tensionColour(tension / breaking, tension <= 1e-6);
            colours->SetTypedTuple(i, std::array<unsigned char, 3>{(unsigned char)c.red(),
                                                                   (unsigned char)c.green(),
                                                                   (unsigned char)c.blue()}
                                          .data());
        }
        actors.lines->GetCellData()->SetScalars(colours);
        actors.lines->Modified();
        for (vtkActor* a : {actors.actor.Get(), actors.tubes.Get()}) {
            if (!a)
                continue;
            a->GetMapper()->ScalarVisibilityOn();
            a->GetMapper()->SetScalarModeToUseCellData();
            a->GetMapper()->SetColorModeToDirectScalars();
        }
    }

    void removeStringing(model::StringingId id) {
        auto it = stringings.find(id);
        if (it == stringings.end())
            return;
        removeLineActors(it->second);
        stringings.erase(it);
    }

    // --- Sectors (their holes) ----------------------------------------------------------------
    void updateSectorAppearance(model::SectorId id, LineActors& actors) {
        const bool isSelected = selected(SelectionItem::sector(id));
        vtkProperty* p = actors.actor->GetProperty();
        p->SetPointSize(isSelected ? 6.0f : 2.0f);
        if (isSelected)
            setColour(p, kHighlight);
        else
            p->SetColor(0.32, 0.27, 0.22);
    }

    void updateSector(model::SectorId id) {
        if (!document.sector(id))
            return removeSector(id);
        auto it = sectors.find(id);
        if (it == sectors.end()) {
            it = sectors.emplace(id, makeLineActors(false)).first;
            it->second.actor->GetProperty()->SetRepresentationToPoints();
            it->second.actor->GetProperty()->RenderPointsAsSpheresOff();
        }
        Segments holes;
        const Eigen::Isometry3d d = delta(hoopOfSector(id));
        for (const model::Vec3& p : document.anchorPoints(id))
            holes.emplace_back(d * p, d * p);
        fillLines(it->second.lines, holes);
        updateSectorAppearance(id, it->second);
        it->second.actor->SetVisibility(!hiddenHoops.contains(document.sector(id)->hoop.value));
    }

    void removeSector(model::SectorId id) {
        auto it = sectors.find(id);
        if (it == sectors.end())
            return;
        removeLineActors(it->second);
        sectors.erase(it);
    }

    // --- Hooks: the string to the fixed point and a cross marking it
    // ------------------------------
    void updateHookAppearance(model::HookId id, LineActors& actors) {
        const bool isSelected = selected(SelectionItem::hook(id));
        vtkProperty* p = actors.actor->GetProperty();
        if (isSelected)
            setColour(p, kHighlight);
        else
            p->SetColor(0.35, 0.2, 0.1);
        p->SetLineWidth(isSelected ? 4.0f : 2.5f);
    }

    void updateHook(model::HookId id) {
        const model::Hook* hook = document.hook(id);
        if (!hook)
            return removeHook(id);
        auto it = hooks.find(id);
        if (it == hooks.end())
            it = hooks.emplace(id, makeLineActors(false)).first;
        Segments segments;
        const model::Vec3 attachment = delta(hook->hoop) * document.hookAttachmentPoint(id);
        // A rope: its string and a cross at the fixed point. A pin: a larger cross where it holds.
        const bool pin = hook->kind == model::HookKind::Pin;
        const model::Vec3 mark = pin ? attachment : hook->position;
        if (!pin)
            segments.emplace_back(hook->position, attachment);
        const double s = pin ? 20.0 : 12.0; // mm
        for (int axis = 0; axis < 3; ++axis) {
            model::Vec3 d = model::Vec3::Zero();
            d[axis] = s;
            segments.emplace_back(mark - d, mark + d);
        }
        fillLines(it->second.lines, segments);
        updateHookAppearance(id, it->second);
    }

    void removeHook(model::HookId id) {
        auto it = hooks.find(id);
        if (it == hooks.end())
            return;
        removeLineActors(it->second);
        hooks.erase(it);
    }

    void refreshHooksOf(model::HoopId hoop) {
        for (model::HookId id : document.hooksOf(hoop))
            updateHook(id);
    }

    void applySelection() {
        for (auto& [id, actors] : hoops)
            updateHoopAppearance(id, actors);
        for (auto& [id, actors] : stringings)
            updateStringingAppearance(id, actors);
        for (auto& [id, actors] : sectors)
            updateSectorAppearance(id, actors);
        for (auto& [id, actors] : hooks)
            updateHookAppearance(id, actors);
    }

    void rebuildAll() {
        for (auto& [id, actors] : hoops)
            removeHoopActors(actors);
        hoops.clear();
        for (auto* map : {&stringings})
            for (auto& [id, actors] : *map)
                removeLineActors(actors);
        stringings.clear();
        for (auto& [id, actors] : sectors)
            removeLineActors(actors);
        sectors.clear();
        for (auto& [id, actors] : hooks)
            removeLineActors(actors);
        hooks.clear();
        for (const model::Hoop& hoop : document.hoops())
            buildHoop(hoop.id);
        for (const model::Sector& sector : document.sectors())
            updateSector(sector.id);
        for (const model::Stringing& stringing : document.stringings())
            updateStringing(stringing.id);
        for (const model::Hook& hook : document.hooks())
            updateHook(hook.id);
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
    d_->meshes = meshes;
    d_->renderers.push_back(renderer);
    d_->rebuildAll();

    using model::Document;
    connect(&document, &Document::documentReset, this, [this] {
        d_->rebuildAll();
        emit changed();
    });
    connect(&document, &Document::sceneChanged, this, [this] {
        d_->rebuildAll();
        emit changed();
    });
    auto rebuildHoop = [this](model::HoopId id) {
        d_->buildHoop(id);
        d_->refreshHooksOf(id);
        emit changed();
    };
    connect(&document, &Document::hoopAdded, this, rebuildHoop);
    connect(&document, &Document::hoopGeometryChanged, this, rebuildHoop);
    connect(&document, &Document::hoopRemoved, this, [this](model::HoopId id) {
        d_->removeHoop(id);
        emit changed();
    });
    connect(&document, &Document::hoopPoseChanged, this, [this](model::HoopId id) {
        auto it = d_->hoops.find(id);
        if (it != d_->hoops.end())
            d_->updateHoopTransform(id, it->second);
        d_->refreshHooksOf(id);
        emit changed();
    });
    connect(&document, &Document::hoopAppearanceChanged, this, [this](model::HoopId id) {
        auto it = d_->hoops.find(id);
        if (it != d_->hoops.end())
            d_->updateHoopAppearance(id, it->second);
        emit changed();
    });
    auto sector = [this](model::SectorId id) {
        d_->updateSector(id);
        emit changed();
    };
    connect(&document, &Document::sectorAdded, this, sector);
    connect(&document, &Document::sectorChanged, this, sector);
    connect(&document, &Document::sectorRemoved, this, sector);
    auto stringing = [this](model::StringingId id) {
        d_->updateStringing(id);
        emit changed();
    };
    connect(&document, &Document::stringingAdded, this, stringing);
    connect(&document, &Document::stringingChanged, this, stringing);
    connect(&document, &Document::stringingRemoved, this, stringing);
    auto hook = [this](model::HookId id) {
        d_->updateHook(id);
        emit changed();
    };
    connect(&document, &Document::hookAdded, this, hook);
    connect(&document, &Document::hookChanged, this, hook);
    connect(&document, &Document::hookRemoved, this, hook);
}

DocumentScene::~DocumentScene() = default;

void DocumentScene::addRenderer(vtkRenderer* renderer) {
    d_->renderers.push_back(renderer);
    d_->rebuildAll();
}

bool DocumentScene::bounds(double out[6]) const {
    const Eigen::AlignedBox3d box = d_->document.bounds();
    if (box.isEmpty())
        return false;
    for (int i = 0; i < 3; ++i) {
        out[2 * i] = box.min()[i];
        out[2 * i + 1] = box.max()[i];
    }
    return true;
}

void DocumentScene::setShadowsVisible(bool visible) {
    d_->shadows = visible;
    for (auto& [id, actors] : d_->hoops)
        d_->applyDetail(id, actors);
    for (auto& [id, actors] : d_->stringings)
        actors.shadow->SetVisibility(visible && !d_->interactive);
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
    if (tensionsN.empty())
        d_->tensions.erase(stringing);
    else
        d_->tensions[stringing] = tensionsN;
    auto it = d_->stringings.find(stringing);
    if (it != d_->stringings.end())
        d_->applyTensions(stringing, it->second);
    emit changed();
}

void DocumentScene::setPoseOverrides(
    const std::vector<std::pair<model::HoopId, Eigen::Isometry3d>>& deltas) {
    d_->deltas.clear();
    for (const auto& [id, delta] : deltas)
        d_->deltas[id] = delta;
    for (auto& [id, actors] : d_->hoops)
        d_->updateHoopTransform(id, actors);
    for (const model::Sector& sector : d_->document.sectors())
        d_->updateSector(sector.id);
    for (const model::Stringing& stringing : d_->document.stringings())
        d_->updateStringing(stringing.id);
    for (const model::Hook& hook : d_->document.hooks())
        d_->updateHook(hook.id);
    emit changed();
}

bool DocumentScene::hasPoseOverrides() const {
    return !d_->deltas.empty();
}

void DocumentScene::clearStringTensions() {
    d_->tensions.clear();
    for (auto& [id, actors] : d_->stringings)
        d_->applyTensions(id, actors);
    emit changed();
}

void DocumentScene::setHoopVisible(model::HoopId hoop, bool visible) {
    if (visible)
        d_->hiddenHoops.remove(hoop.value);
    else
        d_->hiddenHoops.insert(hoop.value);
    auto it = d_->hoops.find(hoop);
    if (it != d_->hoops.end())
        d_->applyDetail(hoop, it->second);
    for (model::SectorId sector : d_->document.sectorsOf(hoop))
        d_->updateSector(sector);
    emit changed();
}

void DocumentScene::setSelection(const SelectionModel* selection) {
    if (d_->selection)
        disconnect(d_->selection, nullptr, this, nullptr);
    d_->selection = selection;
    if (selection) {
        connect(selection, &SelectionModel::changed, this, [this] {
            d_->applySelection();
            emit changed();
        });
    }
    d_->applySelection();
    emit changed();
}

void DocumentScene::setStringTubes(bool tubes) {
    if (d_->tubes == tubes)
        return;
    d_->tubes = tubes;
    for (auto& [id, actors] : d_->stringings)
        d_->updateStringTubes(id, actors);
    emit changed();
}

bool DocumentScene::stringTubes() const {
    return d_->tubes;
}

void DocumentScene::setInteractive(bool interactive) {
    if (d_->interactive == interactive)
        return;
    d_->interactive = interactive;
    for (auto& [id, actors] : d_->hoops)
        d_->applyDetail(id, actors);
    // The strings' shadows (as many lines again) wait until the view is at rest.
    for (auto& [id, actors] : d_->stringings)
        if (actors.shadow)
            actors.shadow->SetVisibility(d_->shadows && !interactive);
    emit changed();
}

bool DocumentScene::isInteractive() const {
    return d_->interactive;
}

void DocumentScene::setRotationGizmosVisible(bool visible) {
    if (d_->gizmos == visible)
        return;
    d_->gizmos = visible;
    for (auto& [id, actors] : d_->hoops)
        d_->updateRings(id, actors);
    emit changed();
}

bool DocumentScene::rotationGizmosVisible() const {
    return d_->gizmos;
}

double DocumentScene::gizmoRadius(model::HoopId hoop) const {
    auto it = d_->hoops.find(hoop);
    if (it == d_->hoops.end())
        return 0.0;
    d_->ensureRings(hoop, it->second);
    it->second.rings[0]->SetVisibility(d_->gizmos);
    it->second.rings[1]->SetVisibility(d_->gizmos);
    it->second.rings[2]->SetVisibility(d_->gizmos);
    return it->second.ringRadius;
}

PickResult DocumentScene::pick(vtkRenderer* renderer, double x, double y) const {
    PickResult result;
    vtkNew<vtkCellPicker> picker;
    picker->SetTolerance(0.004);
    // Picking works on the full meshes, also while the coarse ones are shown.
    const bool wasInteractive = d_->interactive;
    if (wasInteractive) {
        d_->interactive = false;
        for (auto& [id, actors] : d_->hoops)
            d_->applyDetail(id, actors);
    }
    const bool picked = picker->Pick(x, y, 0.0, renderer);
    if (wasInteractive) {
        d_->interactive = true;
        for (auto& [id, actors] : d_->hoops)
            d_->applyDetail(id, actors);
    }
    if (!picked)
        return result;
    vtkActor* actor = picker->GetActor();
    const vtkIdType cell = picker->GetCellId();
    double world[3];
    picker->GetPickPosition(world);
    result.world = Eigen::Vector3d(world[0], world[1], world[2]);
    for (const auto& [id, actors] : d_->hoops) {
        for (int axis = 0; axis < 3; ++axis) {
            if (actors.rings[axis] && actors.rings[axis] == actor) {
                result.hit = true;
                result.item = SelectionItem::hoop(id);
                result.gizmoAxis = axis;
                return result;
            }
        }
    }
    for (const auto& [id, actors] : d_->hoops) {
        if (actors.solid != actor)
            continue;
        result.hit = true;
        result.item = SelectionItem::hoop(id);
        // The surface (u, v) of the hit: the nearest corner of the hit triangle.
        const sweep::TriangleMesh& mesh = d_->document.solid(id).mesh();
        if (cell >= 0 && static_cast<size_t>(3 * cell + 2) < mesh.indices.size()) {
            const Eigen::Vector3d local = d_->document.hoopTransform(id).inverse() * result.world;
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
        return result;
    }
    for (const auto& [id, actors] : d_->stringings) {
        if (actors.actor == actor) {
            result.hit = true;
            result.item = SelectionItem::stringing(id);
            result.stringIndex = static_cast<int>(cell);
            return result;
        }
    }
    for (const auto& [id, actors] : d_->sectors) {
        if (actors.actor == actor) {
            result.hit = true;
            result.item = SelectionItem::sector(id);
            return result;
        }
    }
    for (const auto& [id, actors] : d_->hooks) {
        if (actors.actor == actor) {
            result.hit = true;
            result.item = SelectionItem::hook(id);
            return result;
        }
    }
    return result;
}

quint64 DocumentScene::hoopMeshBuilds() const {
    return d_->meshBuilds;
}
quint64 DocumentScene::stringingBuilds() const {
    return d_->stringBuilds;
}

} // namespace views
