// MassProperties: volume, centre of mass and inertia tensor of a closed, consistently oriented
// triangle mesh by the divergence theorem (Eberly's polyhedral mass properties), accumulated in
// double precision about a reference point near the mesh to avoid cancellation.
#pragma once

#include "sweep/HoopSolid.h"

namespace sweep {

/// Mass properties of the solid a closed mesh bounds (counter-clockwise seen from outside:
/// positive volume). densityGPerMm3 scales mass and inertia.
MassProperties computeMassProperties(const TriangleMesh& mesh, double densityGPerMm3);

} // namespace sweep
