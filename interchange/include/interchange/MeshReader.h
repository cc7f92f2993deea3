// MeshReader: reads a mesh file (OBJ, 3DS, STL, PLY, OFF, glTF/GLB, COLLADA, X3D; on request
// whatever else Assimp reads; STEP and IGES through OpenCASCADE, tessellated to a chord
// tolerance) into one merged sweep::TriangleMesh in millimetres, with the
// closedness check a solid needs. Input is distrusted: size and triangle limits, non-finite
// vertices, malformed files all give a one-line error and no result. readMeshFromMemory() is the
// core, also the entry point for fuzzing (it never touches the file system).
#pragma once

#include "interchange/ExportFormats.h"
#include "interchange/MeshCheck.h"

#include <sweep/HoopSolid.h>

#include <QString>
#include <QStringList>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>

namespace interchange {

enum class LengthUnit { Millimetre, Centimetre, Metre, Inch };
/// "mm", "cm", "m", "in" (also "inch") -> unit; nullopt otherwise.
std::optional<LengthUnit> lengthUnitFromName(const QString& name);
double millimetresPer(LengthUnit unit);
/// The unit a file of this extension ("glb", "x3d", "obj"...) is in when nobody says: metres for
/// glTF, X3D and COLLADA (their specs; X3D and COLLADA files may state another, which the read
/// applies), millimetres for the rest (which carry no unit).
LengthUnit defaultUnitFor(const QString& extension);
/// STEP and IGES ("step", "stp", "iges", "igs", either case): CAD files read through OpenCASCADE,
/// which carry their own unit (ReadMeshOptions::units and scale do not apply) and are tessellated
/// to ReadMeshOptions::chordToleranceMm.
bool isCadFormat(const QString& extension);
/// The up axis a file of this extension has when nobody says: y for OBJ (Blender and most DCC
/// tools), glTF and X3D (their specs) and COLLADA (its default, when the file has no <up_axis>);
/// z for STL, PLY, OFF (3D printing and scanning, like StringSculpt), 3DS (3D Studio), STEP and
/// IGES (CAD).
UpAxis defaultUpFor(const QString& extension);
/// COLLADA ("dae") and X3D ("x3d"): files that may state their own length unit (<unit meter>,
/// <unit category='length'>), which the read applies when ReadMeshOptions::units and scale are not
/// given (see MeshReadResult::fileUnitMillimetres).
bool formatMayStateUnit(const QString& extension);
/// COLLADA ("dae"): files that state their up axis (<up_axis>), which the read applies when
/// ReadMeshOptions::up is not given.
bool formatMayStateUpAxis(const QString& extension);

struct ReadMeshOptions {
    std::optional<LengthUnit> units; // the file's unit; empty: defaultUnitFor(the extension)
    double scale = 0.0;              // explicit file-unit -> mm factor; 0: from `units`
    bool allowOpen = false;          // accept meshes that are not closed (reported in the result)
    /// The file's up axis; empty: defaultUpFor(the extension). A y-up file is turned z-up (ours).
    std::optional<UpAxis> up;
    double weldTolerance = 0.0; // mm for the closedness check; 0: 1e-6 of the bounds diagonal
    /// STEP/IGES (which carry their own unit: `units` and `scale` do not apply): the largest
    /// distance (mm) of the triangles from the exact surfaces; 0: 0.02 % of the shape's
    /// bounding-box diagonal, within 0.001..0.2 mm.
    double chordToleranceMm = 0.0;
    /// false: only OBJ, STL, PLY, OFF, 3DS, glTF/GLB, COLLADA and X3D are read (the rest of
    /// Assimp's importers are disabled for untrusted files); true: whatever Assimp reads.
    bool anyFormat = false;
    std::uint64_t maxFileBytes = 512ull * 1024 * 1024;
    std::uint64_t maxTriangles = 20'000'000;
    /// readMesh: read STEP and IGES (OpenCASCADE) and, with anyFormat, Assimp's formats in a child
    /// process, so that a malformed file that crashes or hangs a third-party reader (fuzz_step and
    /// fuzz_mesh found segfaults, double frees, heap overflows and inputs that never end) gives an
    /// error and leaves the program and its document as they were. The formats of the list are
    /// read by the project's own parsers, in this process, either way. false: all in this process.
    bool isolate = true;
    /// readMesh with isolate: the child is stopped after this many seconds (an error says so).
    double timeLimitSeconds = 120.0;
    /// readMesh with isolate: the memory the child may take beyond what it starts with (bytes;
    /// 0: 24 times the file's size, at least 2 GiB, at most three quarters of the machine's
    /// memory). An importer that allocates without end on a malformed file then fails at once
    /// with "ran out of memory", instead of swapping the machine or waking the kernel's OOM
    /// killer (which the child also volunteers for first: it, not the editor, is killed).
    std::uint64_t memoryLimitBytes = 0;
    /// readMesh with isolate: asked about ten times a second while the child reads (on the calling
    /// thread: a GUI keeps its progress dialog alive here); false stops the read, with the error
    /// "reading was cancelled". Empty: read to the end.
    std::function<bool()> keepReading;
};

struct MeshReadResult {
    sweep::TriangleMesh mesh; // all triangles of all meshes, node transforms applied, mm
    std::size_t triangleCount = 0;
    std::size_t sourceMeshCount = 0; // meshes in the file that held triangles
    QString format; // the format read ("Wavefront OBJ", "COLLADA"; Assimp's importer's name)
    QString source; // the path, or "memory"
    MeshTopology topology;
    bool closed = false;
    bool consistentlyOriented = false;
    bool flipped = false;   // closed but inside out: triangles were reversed
    double volumeMm3 = 0.0; // of the closed mesh (0 when open)
    QStringList warnings;   // e.g. "material library 'a.mtl' not found", sizeWarning()
    /// The mm per file unit taken from the file's own unit statement (COLLADA, X3D) when the read
    /// was given no unit and no scale; 0 when none was applied.
    double fileUnitMillimetres = 0.0;
};

/// Non-empty when the mesh, in mm, is smaller than 1 mm or larger than 100 m across (its largest
/// extent): most likely read in the wrong unit. The message names --units.
QString sizeWarning(const sweep::TriangleMesh& mesh);

/// Reads the file at path. nullopt with a one-line *error when it cannot.
std::optional<MeshReadResult> readMesh(const QString& path, const ReadMeshOptions& options,
                                       QString* error);

/// Empty when `result` can be imported as a solid (closed and consistently oriented); otherwise the
/// one-line reason readMesh gives when ReadMeshOptions::allowOpen is false.
QString solidProblem(const MeshReadResult& result);

/// Scales a result in place by `factor` (a result read in mm into another unit's mm, as a preview
/// read once and then imported in the unit the user picked): positions and volume. Topology,
/// closedness and orientation do not change with scale; the size warning is redone. Ignores a
/// factor that is not positive.
void scaleMeshRead(MeshReadResult& result, double factor);

/// The same from memory: formatHint is the file extension ("obj", "stl", "glb"...), may be null or
/// empty to recognise the format from the content; STEP and IGES are refused (they are
/// read from files only). Safe for any bytes (the fuzz entry
/// point): it never opens a file, so an OBJ's MTL or a glTF's external buffer are missing.
std::optional<MeshReadResult> readMeshFromMemory(const char* data, std::size_t size,
                                                 const char* formatHint,
                                                 const ReadMeshOptions& options, QString* error);

} // namespace interchange
