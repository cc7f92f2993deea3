// MeshImport: a mesh file (OBJ, 3DS, STL, PLY, glTF, COLLADA, X3D; STEP and IGES tessellated
// through OpenCASCADE) into the document as a rigid mesh part — interchange::readMesh converts it
// to mm and checks it is a closed solid, then one model::ImportMeshPartCommand adds it (one undo
// step). Used by File → Import Mesh… and by `stringsculpt-cli import`.
#pragma once

#include "interchange/MeshReader.h"
#include "model/Ids.h"
#include "model/commands/ImportMeshPartCommand.h"

#include <QString>
#include <QStringList>

namespace model {
class Document;
}

namespace app {

struct MeshImportRequest {
    QString path;
    interchange::ReadMeshOptions read;
    model::MeshPartOptions part; // name empty: the file's base name
};

struct MeshImportOutcome {
    model::HoopId hoop;
    std::size_t triangles = 0;
    double volumeMm3 = 0.0;
    double massG = 0.0;
    QStringList warnings; // e.g. a missing MTL file, an inside-out mesh turned the right way out
};

/// Reads and adds the part. On failure returns false with a one-line reason in *error; the
/// document is then untouched.
bool importMeshPart(model::Document& document, const MeshImportRequest& request,
                    MeshImportOutcome* outcome, QString* error);

/// The same for a file already read (File → Import Mesh… reads it once for its size preview):
/// `read` is in mm, as readMesh returned it with request.read (or scaled to match with
/// interchange::scaleMeshRead); request.path names the part and its source. It is refused, with
/// the reason readMesh would give, unless closed and consistently oriented.
bool importMeshPart(model::Document& document, interchange::MeshReadResult read,
                    const MeshImportRequest& request, MeshImportOutcome* outcome, QString* error);

/// The file-dialog filter for the mesh formats the reader accepts.
QString meshFileFilter();

} // namespace app
