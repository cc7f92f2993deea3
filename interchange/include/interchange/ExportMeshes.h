// ExportMeshes: the document turned into plain parts ready for a mesh file — one part per hoop
// (its solid with the pose applied), one per stringing (its strings as thin tubes or as lines) and
// one for the hooks' strings — in world millimetres times a scale. Pure C++/Qt, no Assimp; the
// exporter (Export.h) writes these parts, and tests can count what a file must contain.
#pragma once

#include <model/Document.h>
#include <sweep/HoopSolid.h>

#include <Eigen/Geometry>
#include <QColor>
#include <QString>
#include <cstdint>
#include <vector>

namespace interchange {

enum class StringsAs { Tubes, Lines, None };

/// Sizes of the tubes strings are exported as: a prism of `sides` sides, capped at both ends.
struct TubeStyle {
    int sides = 6;
    double hookStringDiameterMm = 1.0; // hooks carry no material; their ropes get this diameter
};
/// Vertices and triangles of one exported string tube (sides * 4 vertices, sides * 2 + (sides-2) *
/// 2 triangles): 24 and 20 for six sides.
std::size_t tubeVertexCount(int sides);
std::size_t tubeTriangleCount(int sides);

struct ExportPart {
    enum class Kind { Hoop, Stringing, HookStrings };
    Kind kind = Kind::Hoop;
    QString name; // unique, file-safe: "hoop_3_Ring", "stringing_7", "hook_strings"
    QColor colour;
    sweep::TriangleMesh mesh;         // triangles (may be empty for line parts)
    std::vector<std::uint32_t> lines; // 2 indices per line segment into mesh.positions
    std::size_t lineCount() const { return lines.size() / 2; }
};

struct PartOptions {
    StringsAs strings = StringsAs::Tubes;
    TubeStyle tubes;
    double scale = 1.0; // mm -> output units
    Eigen::Matrix3d axes =
        Eigen::Matrix3d::Identity(); // applied after the scale (e.g. z-up -> y-up)
};

/// Hoops first (order of addition), then stringings, then the hook strings (rope hooks only).
/// Strings shorter than 1e-9 mm are skipped (no direction for a tube).
std::vector<ExportPart> buildExportParts(const model::Document& document,
                                         const PartOptions& options);

/// Appends a capped prism tube from a to b (world, already scaled) to mesh.
void appendTube(sweep::TriangleMesh& mesh, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                double radius, int sides);

} // namespace interchange
