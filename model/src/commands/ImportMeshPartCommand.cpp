// ImportMeshPartCommand: see model/commands/ImportMeshPartCommand.h.
#include "model/commands/ImportMeshPartCommand.h"

#include <sweep/MassProperties.h>
#include <sweep/MeshSolid.h>

namespace model {

Hoop ImportMeshPartCommand::meshPartHoop(sweep::TriangleMesh mesh, const MeshPartOptions& options) {
    Hoop hoop;
    hoop.name = options.name.isEmpty() ? QObject::tr("Mesh part") : options.name;
    hoop.colour = options.colour;
    hoop.densityGPerCm3 = options.densityGPerCm3;
    hoop.pose.position = options.position.value_or(Vec3::Zero());
    if (options.centre && sweep::meshProblem(mesh).empty()) {
        const Vec3 centre = sweep::computeMassProperties(mesh, 1.0).centerOfMass;
        for (std::size_t i = 0; i < mesh.positions.size(); ++i)
            mesh.positions[i] = float(double(mesh.positions[i]) - centre[int(i % 3)]);
        hoop.pose.position = options.position.value_or(centre);
    }
    hoop.shape.mesh = std::make_shared<const sweep::TriangleMesh>(std::move(mesh));
    hoop.shape.meshSource = options.source;
    hoop.shape.meshUnits = options.sourceUnits;
    return hoop;
}

ImportMeshPartCommand::ImportMeshPartCommand(Document& document, sweep::TriangleMesh mesh,
                                             const MeshPartOptions& options)
    : AddHoopCommand(document, meshPartHoop(std::move(mesh), options)) {
    setText(QObject::tr("Import mesh part"));
}

} // namespace model
