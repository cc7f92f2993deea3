// ImportMeshPartCommand: adds an imported closed triangle mesh (already converted to mm by the
// file reader) to the document as a rigid mesh part — a hoop whose shape is that mesh. It is then
// moved, rotated, recoloured, hung, erased and undone like any hoop; it carries no holes.
#pragma once

#include "model/commands/HoopCommands.h"

#include <optional>

namespace model {

struct MeshPartOptions {
    QString name;               // outliner name (empty: "Mesh part")
    QString source;             // file name it came from (information, stored in the file)
    QString sourceUnits = "mm"; // that file's unit before conversion (information)
    /// Centre: shift the vertices so the part's centre of mass is its local origin (so rotations
    /// turn it about its centre), and place that centre at `position` — or where it was, when
    /// `position` is not given. Not centred: the vertices stay as given, the pose is `position`
    /// (or the identity).
    bool centre = true;
    std::optional<Vec3> position;
    QColor colour = QColor(0x8a, 0x9b, 0xb0);
    double densityGPerCm3 = 1.2;
};

class ImportMeshPartCommand : public AddHoopCommand {
public:
    /// Obsolete (problems() says why, nothing pushed) when the mesh is not a closed solid.
    ImportMeshPartCommand(Document& document, sweep::TriangleMesh mesh,
                          const MeshPartOptions& options = {});
    /// The hoop the command adds (mesh shifted when centred), for callers that want to inspect it.
    static Hoop meshPartHoop(sweep::TriangleMesh mesh, const MeshPartOptions& options);
};

} // namespace model
