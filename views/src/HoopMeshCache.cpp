// Shared hoop meshes (see HoopMeshCache.h).
#include "views/HoopMeshCache.h"

#include "model/Document.h"

#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkIdTypeArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataNormals.h>
#include <vtkSmartPointer.h>

#include <unordered_map>

namespace views {

namespace {

/// Mesh parts arrive without normals (a .sculpt file stores positions and triangles only): shaded
/// flat, a curved part looks faceted. Normals averaged over the triangles around a vertex, split
/// where faces meet at more than kCreaseAngleDeg, keep a block's edges sharp and a torus smooth.
/// Points are duplicated at creases; the triangles keep their order, so a picked cell is still
/// the model mesh's triangle. Above kMaxSmoothedTriangles a part stays flat (its facets are tiny).
constexpr double kCreaseAngleDeg = 35.0;
constexpr vtkIdType kMaxSmoothedTriangles = 2'000'000;

vtkSmartPointer<vtkPolyData> withCreaseNormals(vtkPolyData* flat) {
    vtkNew<vtkPolyDataNormals> normals;
    normals->SetInputData(flat);
    normals->SetFeatureAngle(kCreaseAngleDeg);
    normals->SplittingOn();
    normals->ConsistencyOff(); // the model's triangles are consistently oriented, outwards
    normals->AutoOrientNormalsOff();
    normals->ComputePointNormalsOn();
    normals->ComputeCellNormalsOff();
    normals->Update();
    vtkSmartPointer<vtkPolyData> out = normals->GetOutput();
    return out->GetNumberOfCells() == flat->GetNumberOfCells() ? out
                                                               : vtkSmartPointer<vtkPolyData>(flat);
}

vtkSmartPointer<vtkPolyData> meshToPolyData(const sweep::TriangleMesh& mesh) {
    auto poly = vtkSmartPointer<vtkPolyData>::New();
    const vtkIdType n = static_cast<vtkIdType>(mesh.vertexCount());
    vtkNew<vtkFloatArray> positions;
    positions->SetNumberOfComponents(3);
    positions->SetNumberOfTuples(n);
    std::copy(mesh.positions.begin(), mesh.positions.end(), positions->GetPointer(0));
    vtkNew<vtkPoints> points;
    points->SetData(positions);
    poly->SetPoints(points);
    if (mesh.normals.size() == mesh.positions.size()) {
        vtkNew<vtkFloatArray> normals;
        normals->SetName("Normals");
        normals->SetNumberOfComponents(3);
        normals->SetNumberOfTuples(n);
        std::copy(mesh.normals.begin(), mesh.normals.end(), normals->GetPointer(0));
        poly->GetPointData()->SetNormals(normals);
    }
    const vtkIdType triangles = static_cast<vtkIdType>(mesh.triangleCount());
    vtkNew<vtkIdTypeArray> offsets;
    offsets->SetNumberOfTuples(triangles + 1);
    for (vtkIdType t = 0; t <= triangles; ++t)
        offsets->SetValue(t, 3 * t);
    vtkNew<vtkIdTypeArray> connectivity;
    connectivity->SetNumberOfTuples(3 * triangles);
    for (vtkIdType i = 0; i < 3 * triangles; ++i)
        connectivity->SetValue(i, mesh.indices[static_cast<size_t>(i)]);
    vtkNew<vtkCellArray> polys;
    polys->SetData(offsets, connectivity);
    poly->SetPolys(polys);
    if (mesh.normals.size() != mesh.positions.size() && triangles <= kMaxSmoothedTriangles)
        return withCreaseNormals(poly);
    return poly;
}

} // namespace

struct HoopMeshCache::Private {
    const model::Document& document;
    struct Entry {
        vtkSmartPointer<vtkPolyData> full;
        vtkSmartPointer<vtkPolyData> coarse;
    };
    std::unordered_map<model::HoopId, Entry> entries;
    quint64 builds = 0;
    explicit Private(const model::Document& d) : document(d) {}
};

HoopMeshCache::HoopMeshCache(const model::Document& document, QObject* parent)
    : QObject(parent), d_(new Private(document)) {
    auto drop = [this](model::HoopId id) { d_->entries.erase(id); };
    connect(&document, &model::Document::hoopGeometryChanged, this, drop);
    connect(&document, &model::Document::hoopRemoved, this, drop);
    connect(&document, &model::Document::documentReset, this, [this] { d_->entries.clear(); });
}

HoopMeshCache::~HoopMeshCache() = default;

vtkPolyData* HoopMeshCache::fullMesh(model::HoopId hoop) {
    Private::Entry& entry = d_->entries[hoop];
    if (!entry.full) {
        entry.full = meshToPolyData(d_->document.solid(hoop).mesh());
        ++d_->builds;
    }
    return entry.full;
}

// The coarse mesh: fewer profile sides, a looser chord tolerance; the full one when that fails.
vtkPolyData* HoopMeshCache::coarseMesh(model::HoopId hoop) {
    Private::Entry& entry = d_->entries[hoop];
    if (!entry.coarse) {
        const model::Hoop* h = d_->document.hoop(hoop);
        // An imported mesh part is drawn from its own mesh while interacting too (no decimation).
        if (h && !h->shape.isMesh()) {
            sweep::ProfileSpec profile = h->shape.profile;
            profile.segments = std::min(profile.segments, 6);
            sweep::SweepOptions options = h->shape.sweep;
            options.chordTolerance = std::max(options.chordTolerance * 16.0, 1.5);
            options.minSamples = std::min(options.minSamples, 16);
            try {
                entry.coarse = meshToPolyData(
                    sweep::HoopSolid::build(h->shape.curve, profile, options).mesh());
                ++d_->builds;
            } catch (const std::exception&) {
            }
        }
        if (!entry.coarse)
            entry.coarse = fullMesh(hoop);
    }
    return entry.coarse;
}

quint64 HoopMeshCache::builds() const {
    return d_->builds;
}

} // namespace views
