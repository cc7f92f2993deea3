// DxfTemplate: a hoop's 1:1 drilling template (DrillingTemplate.h) as a DXF drawing for laser
// cutters, CNC routers and CAD, written through dxflib (its types stay in DxfTemplate.cpp).
// AutoCAD 2000 ASCII (AC1015), one drawing unit = 1 mm ($INSUNITS 4, $MEASUREMENT 1, no scaling),
// the template as one piece (x right from the template's left edge, y up from its bottom edge):
//   OUTLINE     the template's border, one closed LWPOLYLINE (width x height): cut it out
//   HOLES       one CIRCLE per hole, centred on it, radius = its drill diameter / 2
//   CENTRELINE  centre marks: each hole's cross-hair, the datum (s = 0) and end lines
//   MARKINGS    the strip, its sector lanes and bands, the mm ruler, the 100 mm scale bar
//   LABELS      every text of the template as TEXT (cap height as drawn; °, ⌀, ± as %%d, %%c,
//               %%p; other non-ASCII as \U+XXXX)
// See docs/BUILD_SHEETS.md.
#pragma once

#include "DrillingTemplate.h"

#include <QString>
#include <QStringList>

namespace app {

/// The layers of a template DXF, in the order of its layer table (after layer 0).
QStringList templateDxfLayers();

/// Writes the layout (a one-piece drawing: onePieceLayout() is applied) to path, through a
/// temporary file beside it renamed into place. Returns false with a one-line *error.
bool writeTemplateDxf(const TemplateLayout& layout, const QString& path, QString* error);

} // namespace app
