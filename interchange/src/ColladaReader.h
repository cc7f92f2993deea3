// ColladaReader: the project's own COLLADA 1.4/1.5 (.dae) reader, used for every COLLADA read
// instead of Assimp 5.2's importer (on which fuzz_mesh found inputs that run for minutes). It reads
// the XML with QXmlStreamReader (no DTD fetches; a file that declares entities is refused) and
// takes the triangles of the visual scene the file instantiates (<scene><instance_visual_scene>),
// or of every geometry when it has none: <mesh> sources (float_array + accessor), <vertices>,
// and <triangles>, <polylist>, <polygons>, <tristrips>, <trifans> with their input offsets;
// node transforms (<matrix>, <translate>, <rotate>, <scale>) applied down <node> trees,
// <instance_geometry> and <instance_node>; <instance_controller> as its skin's (or morph's)
// source geometry in the bind shape (<bind_shape_matrix>; joints and morph targets are not
// applied). Lines, <ph> holes, <lookat>/<skew> and materials are skipped (counted as warnings).
// Vertices are shared by POSITION index; normals and uv are kept where every position has exactly
// one (else the integrator computes normals from the faces). Every index, count and reference is
// checked before it is used; every failure is one line that names the line of the file.
#pragma once

#include "ObjReader.h"

#include <QString>
#include <QStringList>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// The triangles of a COLLADA file, in the file's unit and axes, node transforms applied.
struct ColladaMesh : IndexedMesh {
    std::size_t meshes = 0;     // geometry instances that gave triangles
    double metresPerUnit = 1.0; // <asset><unit meter="…">; 1 (the spec's default) when absent
    char upAxis = 'Y';          // <asset><up_axis>: 'X', 'Y' or 'Z'; 'Y' (the default) when absent
    QStringList warnings;       // what was skipped, one line each
};

/// Parses a COLLADA file's bytes. nullopt with a one-line *error ("line 12: …") when they are not
/// a COLLADA file this reads, or would give more than maxTriangles triangles.
std::optional<ColladaMesh> parseCollada(const char* data, std::size_t size,
                                        std::uint64_t maxTriangles, QString* error);

/// True when the first 1 KB hold an XML element named COLLADA (content sniffing for a file
/// without an extension).
bool looksLikeCollada(const char* data, std::size_t size);

} // namespace interchange::detail
