// GlbWriter: the export parts (ExportMeshes.h) as one glTF 2.0 binary file, written through
// tinygltf (Debian libtinygltf-dev) with all vertex data in one buffer: per part one mesh with one
// primitive (POSITION with its min/max, NORMAL for triangles, uint32 indices; mode TRIANGLES or
// LINES), one material (baseColorFactor in linear light with the colour's alpha, BLEND below 1,
// metallicFactor 0) and one node under the root node "StringSculpt". No extensions. Replaces
// Assimp 5.2's glTF writer, which copies the whole buffer once per mesh (quadratic: 5 minutes for
// the 100,000-string stress sculpture; docs/INTERCHANGE.md). tinygltf's types never leave
// GlbWriter.cpp. Private to interchange/.
#pragma once

#include "interchange/ExportMeshes.h"

#include <QString>
#include <vector>

namespace interchange::detail {

/// Writes `parts` (already in file units and axes) to `path`. Returns "" or the one-line reason
/// (too big for glb's 32-bit lengths, the file cannot be written). Parts without vertices or
/// primitives are left out (glTF accessors need at least one element).
QString writeGlb(const std::vector<ExportPart>& parts, const QString& path);

} // namespace interchange::detail
