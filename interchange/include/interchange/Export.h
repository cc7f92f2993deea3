// Export: writes the whole document to a mesh file through Assimp — OBJ (+MTL, y-up by default,
// one `o` object per part), binary STL, binary PLY (vertex colours), 3DS, X3D (metres, y-up) —,
// glTF 2.0 binary (.glb, metres, y-up, linear colours, one buffer) through tinygltf
// (GlbWriter.cpp), STEP AP214 through OpenCASCADE (each hoop an exact solid in mm, optional
// drilled holes, strings as wires; StepWriter.cpp), and 3MF through lib3mf (one closed, coloured
// mesh object per hoop, mm; ThreeMfWriter.cpp). Each hoop is one mesh and node with its own
// material colour and its pose applied (world coordinates); strings are tubes, lines or left out.
// What Assimp writes is then put right where the specs ask (fixObj, fixX3d in Export.cpp). The
// file is written beside the target in a temporary folder and renamed into place, so a failed
// export never leaves half a file (and never touches the document). See docs/INTERCHANGE.md.
#pragma once

#include "interchange/ExportFormats.h"
#include "interchange/ExportMeshes.h"

#include <model/Document.h>

#include <QString>
#include <functional>
#include <optional>

namespace interchange {

struct ExportOptions {
    std::optional<ExportFormat> format; // empty: from the file extension
    StringsAs strings = StringsAs::Tubes;
    TubeStyle tubes;
    double scale = 0.0; // mm -> file units; 0: the format's default (1, glTF and X3D 0.001 = m)
    /// The file's up axis; empty: the format's (OBJ y, STL and PLY z). Only OBJ, STL and PLY may
    /// choose (ExportFormatInfo::upChoosable); glTF and X3D are y-up by spec, 3DS z-up.
    std::optional<UpAxis> up;
    /// STEP only: drill each anchor hole as a real hole (a cylinder of the hole diameter cut
    /// along the profile normal through the hoop).
    bool holes = false;
    /// STEP holes: the drill diameter (mm); 0: per sector, sectorHoleDiameterMm().
    double holeDiameterMm = 0.0;
    /// Called with the fraction done (0..1) as the export goes (per hoop for STEP and 3MF, before
    /// and after the write for the Assimp formats and glb); returning false cancels: exportDocument
    /// then returns false with the error "cancelled" and leaves no file. May be empty.
    std::function<bool(double fraction)> progress;
};

/// The hole a sector's anchors are drilled with when ExportOptions::holeDiameterMm is 0: the
/// thickest string of the stringings that use the sector plus 0.5 mm clearance (a knot or a
/// crimp stops it), 1 mm for a sector no stringing uses.
double sectorHoleDiameterMm(const model::Document& document, model::SectorId sector);

/// Resolves the format (option or extension) and checks the options against it: unknown
/// extension, strings as lines in a format without lines, a non-positive or non-finite scale, too
/// few tube sides, an up axis for a format whose axis is fixed, holes for a format other than
/// STEP, a scale other than 1 for STEP (millimetres, it says so in the file). Returns nullopt with
/// a one-line *error. Nothing is written.
std::optional<ExportFormat> resolveExport(const ExportOptions& options, const QString& path,
                                          QString* error);

/// Writes the document to path. Returns false with a one-line *error (bad options, nothing to
/// export, Assimp's message, folder not writable...). The document is only read.
bool exportDocument(const model::Document& document, const ExportOptions& options,
                    const QString& path, QString* error);

/// Whether a file of this format, written with these options, is y-up.
bool exportsYUp(ExportFormat format, const ExportOptions& options);

/// glTF's baseColorFactor is linear: an sRGB channel (0..1, as QColor gives it) to linear light
/// (IEC 61966-2-1): #b5893c -> 0.4621, 0.2502, 0.0452.
double srgbToLinear(double channel);

} // namespace interchange
