// Export: writes the whole document to a mesh file through Assimp — OBJ (+MTL), binary STL, binary
// PLY (vertex colours), glTF 2.0 binary (.glb, metres, y-up), 3DS, X3D. Each hoop is one mesh and
// node with its own material colour and its pose applied (world coordinates); strings are tubes,
// lines or left out. The file is written beside the target in a temporary folder and renamed into
// place, so a failed export never leaves half a file (and never touches the document).
// See docs/INTERCHANGE.md.
#pragma once

#include "interchange/ExportFormats.h"
#include "interchange/ExportMeshes.h"

#include <model/Document.h>

#include <QString>
#include <optional>

namespace interchange {

struct ExportOptions {
    std::optional<ExportFormat> format; // empty: from the file extension
    StringsAs strings = StringsAs::Tubes;
    TubeStyle tubes;
    double scale = 0.0; // mm -> file units; 0: the format's default (1, glTF 0.001 = metres)
};

/// Resolves the format (option or extension) and checks the options against it: unknown
/// extension, strings as lines in a format without lines, a non-positive or non-finite scale, too
/// few tube sides. Returns nullopt with a one-line *error. Nothing is written.
std::optional<ExportFormat> resolveExport(const ExportOptions& options, const QString& path,
                                          QString* error);

/// Writes the document to path. Returns false with a one-line *error (bad options, nothing to
/// export, Assimp's message, folder not writable...). The document is only read.
bool exportDocument(const model::Document& document, const ExportOptions& options,
                    const QString& path, QString* error);

} // namespace interchange
