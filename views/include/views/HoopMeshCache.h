// HoopMeshCache: the VTK meshes of a document's hoops — the full sweep and the coarse one drawn
// while the user interacts — made once and shared by every viewport's DocumentScene (a vtkPolyData
// is CPU data; each view's mapper uploads its own copy). An entry is dropped when its hoop is
// reshaped or removed; create the cache before the scenes so it hears of changes first.
#pragma once

#include "model/Ids.h"

#include <QObject>
#include <memory>

class vtkPolyData;

namespace model {
class Document;
}

namespace views {

class HoopMeshCache : public QObject {
    Q_OBJECT
public:
    explicit HoopMeshCache(const model::Document& document, QObject* parent = nullptr);
    ~HoopMeshCache() override;

    vtkPolyData* fullMesh(model::HoopId hoop);
    vtkPolyData* coarseMesh(model::HoopId hoop);
    /// How many meshes were converted or swept (for tests and benchmarks).
    quint64 builds() const;

private:
    struct Private;
    std::unique_ptr<Private> d_;
};

} // namespace views
