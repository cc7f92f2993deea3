// X3dReader: the project's own X3D (XML encoding, .x3d) reader, used for every X3D read instead of
// Assimp 5.2's importer (on which fuzz_mesh found a double free). It reads the XML with
// QXmlStreamReader and takes the geometry of the <Scene>: IndexedFaceSet (polygons triangulated),
// IndexedTriangleSet, IndexedTriangleStripSet, IndexedTriangleFanSet, TriangleSet,
// TriangleStripSet, TriangleFanSet (and the CAD component's IndexedQuadSet and QuadSet) with
// Coordinate / CoordinateDouble (and Normal, TextureCoordinate), Box, Sphere, Cylinder and Cone
// (32 segments), under Transform, Group, StaticGroup, Collision, Anchor, Billboard, Switch (its
// chosen child), LOD (its first level) and the CAD grouping nodes (CADAssembly, CADLayer, CADPart,
// CADFace), with DEF/USE. Lines, points, text, extrusions, elevation grids, Inline (never fetched),
// prototype instances and nodes it does not know are skipped (counted as warnings); appearance,
// lights, viewpoints, sensors and metadata are ignored. Every index, count and reference is
// checked before it is used, USE cannot form a cycle or expand the scene without bound, and every
// failure is one line that names the line of the file.
#pragma once

#include "ObjReader.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// The triangles of an X3D scene, in the file's unit and axes (metres and y-up by the spec),
/// transforms applied.
struct X3dMesh : IndexedMesh {
    std::size_t shapes = 0;     // shape instances that gave triangles
    double metresPerUnit = 0.0; // the head's <unit category='length' conversionFactor='F'>: F;
                                // 0 when the file has none (metres, by the spec)
    QStringList warnings;       // what was skipped, one line each
};

/// Parses an X3D file's bytes (XML encoding). nullopt with a one-line *error ("line 12: …") when
/// they are not an X3D file this reads, or would give more than maxTriangles triangles.
std::optional<X3dMesh> parseX3d(const char* data, std::size_t size, std::uint64_t maxTriangles,
                                QString* error);

/// True when the first 1 KB hold an XML element named X3D (content sniffing for a file without an
/// extension).
bool looksLikeX3d(const char* data, std::size_t size);

} // namespace interchange::detail
