// StepWriter: the document as a STEP AP214 file through OpenCASCADE (private to interchange; no
// OCCT type in this header). Each swept hoop becomes one exact solid: its exact profile outline
// (circle, ellipse or polygon) placed at every frame of sweep/'s rotation-minimizing frame (twist,
// scale and sharp-corner miters as in the mesh) and lofted section to section
// (BRepOffsetAPI_ThruSections, ruled), closed loops closed on themselves, open ones capped as the
// mesh is (domes or flat). Imported mesh parts become faceted solids. With ExportOptions::holes
// each anchor is drilled through the profile along its surface normal. Strings are wires (lines)
// or solid cylinders (tubes). Hoop names are product names, colours are written (XCAF). Units mm,
// world pose applied, z-up. See docs/INTERCHANGE.md.
#pragma once

#include "interchange/Export.h"

#include <model/Document.h>

#include <QString>

namespace interchange {

/// Writes the document to path (already resolved to STEP by exportDocument). Progress is
/// reported per hoop; a cancel or a failure leaves no file. Returns false with a one-line *error.
bool writeStep(const model::Document& document, const ExportOptions& options, const QString& path,
               QString* error);

} // namespace interchange
