// StepReader: STEP (.step, .stp) and IGES (.iges, .igs) files read through OpenCASCADE and
// tessellated (BRepMesh_IncrementalMesh) into one triangle soup in millimetres, for the mesh reader
// (MeshReader.cpp) to check and import like any other mesh. Private to interchange; no OCCT type in
// this header.
#pragma once

#include <sweep/HoopSolid.h>

#include <QString>
#include <QStringList>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace interchange::detail {

/// OpenCASCADE's translators print their statistics to stdout through the default messenger
/// (the CLI's output, the editor's terminal): its stream printers are removed once, for good.
/// What they would say reaches the caller as return values and errors.
void quietOpenCascade();

/// "step", "stp", "iges", "igs" (lower case).
bool isCadExtension(const QString& extension);

struct CadMesh {
    sweep::TriangleMesh mesh; // mm (the file's own unit converted), z-up as in the file
    std::size_t solids = 0;   // solids in the file (0 for a file of bare faces or shells)
    std::size_t faces = 0;    // faces tessellated
    double chordToleranceMm = 0.0;
    QString format; // "STEP (OpenCASCADE)" or "IGES (OpenCASCADE)"
    QStringList warnings;
};

/// Reads and tessellates the file; chordToleranceMm <= 0: 0.02 % of the shape's bounding-box
/// diagonal, within 0.001..0.2 mm. nullopt with a one-line *error (unreadable, no shape, more than
/// maxTriangles triangles).
std::optional<CadMesh> readCadFile(const QString& path, const QString& extension,
                                   double chordToleranceMm, std::uint64_t maxTriangles,
                                   QString* error);

} // namespace interchange::detail
