// ThreeMfWriter: the document as a 3MF package (3D Manufacturing Format, core spec 1.x) through
// lib3mf 1.8, the 3MF Consortium's reference library — for 3D printing hoops. One mesh object per
// hoop, named after the hoop, with its colour (one base material per object, display colour with
// alpha), the hoop's pose applied to the vertices (world coordinates, z-up as 3MF is); strings as
// thin tubes (one object per stringing, one for the hook strings) or left out. Coincident vertices
// are joined (3MF has no normals, and its objects must be closed: a sweep mesh split at its seam
// or a tube's caps would otherwise leave open edges). The file's coordinates are millimetres times
// the scale; the unit is millimetres (scale 1, the default), or the unit that scale converts to
// (0.1 cm, 0.001 m, 1/25.4 inch, 1/304.8 foot, 1000 micron: the same size in another unit); any
// other scale stays in millimetres and so resizes the part.
// Private to interchange: lib3mf types stay in ThreeMfWriter.cpp. See docs/INTERCHANGE.md.
#pragma once

#include "interchange/Export.h"

#include <model/Document.h>

#include <QString>

namespace interchange {

/// Writes the document to path as 3MF (a temporary file beside it, renamed into place). The
/// options are expected to be resolved already (resolveExport); strings as lines are refused.
/// Returns false with a one-line *error; nothing is left at path then, and the document is only
/// read.
bool writeThreeMf(const model::Document& document, const ExportOptions& options,
                  const QString& path, QString* error);

/// The 3MF unit ("millimeter", "centimeter", "meter", "inch", "foot", "micron") a file written
/// at this scale (mm -> file units; 0: the default, 1) declares: the unit the scale converts
/// millimetres to (within 1e-9 relative), else "millimeter".
const char* threeMfUnitName(double scale);

} // namespace interchange
