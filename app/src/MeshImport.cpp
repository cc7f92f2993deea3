// Mesh files into the document (see MeshImport.h).
#include "MeshImport.h"

#include "model/Document.h"

#include <QFileInfo>

#include <QObject>
#include <cmath>

namespace app {

bool importMeshPart(model::Document& document, const MeshImportRequest& request,
                    MeshImportOutcome* outcome, QString* error) {
    QString readError;
    std::optional<interchange::MeshReadResult> result =
        interchange::readMesh(request.path, request.read, &readError);
    if (!result) {
        if (error)
            *error = readError;
        return false;
    }
    return importMeshPart(document, std::move(*result), request, outcome, error);
}

bool importMeshPart(model::Document& document, interchange::MeshReadResult read,
                    const MeshImportRequest& request, MeshImportOutcome* outcome, QString* error) {
    auto fail = [error](const QString& message) {
        if (error)
            *error = message;
        return false;
    };
    const QString fileName = QFileInfo(request.path).fileName();
    if (const QString problem = interchange::solidProblem(read); !problem.isEmpty())
        return fail(QObject::tr("cannot import '%1': %2").arg(fileName, problem));
    model::MeshPartOptions part = request.part;
    if (part.name.isEmpty())
        part.name = QFileInfo(request.path).completeBaseName();
    if (part.source.isEmpty())
        part.source = fileName;
    if (!request.read.units && request.read.scale <= 0.0 && read.fileUnitMillimetres > 0.0) {
        // Read in the unit the file states (COLLADA, X3D): record that one, by name where it is
        // one of ours.
        part.sourceUnits = QStringLiteral("%1 mm").arg(read.fileUnitMillimetres, 0, 'g', 6);
        for (const char* name : {"mm", "cm", "m", "in"})
            if (std::abs(interchange::millimetresPer(
                             *interchange::lengthUnitFromName(QLatin1String(name))) -
                         read.fileUnitMillimetres) < 1e-9 * read.fileUnitMillimetres)
                part.sourceUnits = QLatin1String(name);
    } else if (!request.read.units && request.read.scale <= 0.0) {
        // Read in the format's own unit (glTF and X3D: metres): record that one.
        switch (interchange::defaultUnitFor(QFileInfo(request.path).suffix())) {
        case interchange::LengthUnit::Metre:
            part.sourceUnits = QStringLiteral("m");
            break;
        case interchange::LengthUnit::Centimetre:
            part.sourceUnits = QStringLiteral("cm");
            break;
        case interchange::LengthUnit::Inch:
            part.sourceUnits = QStringLiteral("in");
            break;
        case interchange::LengthUnit::Millimetre:
            break;
        }
    }
    const std::size_t triangles = read.triangleCount;
    const double volume = read.volumeMm3;
    const QStringList warnings = read.warnings;
    auto* command = new model::ImportMeshPartCommand(document, std::move(read.mesh), part);
    if (command->isObsolete()) {
        const QString problem =
            command->problems().value(0, QObject::tr("the mesh is not a closed solid"));
        delete command;
        return fail(QObject::tr("cannot import '%1': %2").arg(fileName, problem));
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
    return QObject::tr(
        "Mesh files (*.obj *.stl *.ply *.off *.3ds *.gltf *.glb *.dae *.x3d *.step *.stp *.iges "
        "*.igs);;CAD files, tessellated (*.step *.stp *.iges *.igs);;All files (*)");
}

} // namespace app
