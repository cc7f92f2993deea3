// Mesh files into the document (see MeshImport.h).
#include "MeshImport.h"

#include "model/Document.h"

#include <QFileInfo>
#include <QObject>

namespace app {

bool importMeshPart(model::Document& document, const MeshImportRequest& request, MeshImportOutcome* outcome,
                    QString* error) {
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    QString readError;
    std::optional<interchange::MeshReadResult> result = interchange::readMesh(request.path, request.read, &readError);
    if (!result)
        return fail(readError);
    model::MeshPartOptions part = request.part;
    if (part.name.isEmpty())
        part.name = QFileInfo(request.path).completeBaseName();
    if (part.source.isEmpty())
        part.source = QFileInfo(request.path).fileName();
    const std::size_t triangles = result->triangleCount;
    const double volume = result->volumeMm3;
    const QStringList warnings = result->warnings;
    auto* command = new model::ImportMeshPartCommand(document, std::move(result->mesh), part);
    if (command->isObsolete()) {
        const QString problem = command->problems().value(0, QObject::tr("the mesh is not a closed solid"));
        delete command;
        return fail(QObject::tr("cannot import '%1': %2").arg(QFileInfo(request.path).fileName(), problem));
    }
    const model::HoopId id = command->hoopId();
    document.undoStack().push(command);
    if (outcome) {
        outcome->hoop = id;
        outcome->triangles = triangles;
        outcome->volumeMm3 = volume;
        outcome->massG = volume / 1000.0 * part.densityGPerCm3;
        outcome->warnings = warnings;
    }
    return true;
}

QString meshFileFilter() {
    return QObject::tr("Mesh files (*.obj *.stl *.ply *.off *.3ds *.gltf *.glb *.dae *.x3d);;All files (*)");
}

} // namespace app
