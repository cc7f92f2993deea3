// BuildSheetWriter: writes a document's build sheet (model/BuildSheet.h) into a folder — hoops.csv,
// holes.csv, strings.csv, threading.csv, hooks.csv, totals.csv, template-<hoop>.svg/.pdf per hoop
// (and template-<hoop>.dxf with `dxf`) and summary.pdf (views rendered offscreen, counts, thread
// per colour). Used by `stringsculpt-cli buildsheet` and File → Build Sheet…. Needs a
// QGuiApplication (fonts for the PDFs); the views need an X display and are left out of the summary
// with a warning when rendering fails. See docs/BUILD_SHEETS.md for every file and column.
#pragma once

#include <model/BuildSheet.h>

#include <QHash>
#include <QString>
#include <QStringList>
#include <functional>

namespace model {
class Document;
}

namespace app {

struct BuildSheetWriteOptions {
    double knotAllowanceMm = model::kDefaultKnotAllowanceMm;
    bool withPhysics = false; ///< tensions from physics::analyseDocument for the stretch correction
    bool renderViews = true;  ///< summary.pdf with rendered views (needs an X display)
    QString sourceName;       ///< shown on the summary (e.g. the file name)
    bool dxf = false;         ///< also each template as DXF (template-<hoop>.dxf, DxfTemplate.h)
    /// The drill diameter of every hole (mm, > 0); 0: per sector, as the STEP export drills them
    /// (interchange::sectorHoleDiameterMm: the thickest string through it + 0.5 mm clearance).
    double holeDiameterMm = 0.0;
};

struct BuildSheetWriteResult {
    QStringList files;       ///< every file written, in order
    QStringList warnings;    ///< one line each (e.g. views not rendered)
    QString error;           ///< one line, when writing failed
    bool inputError = false; ///< the failure is bad input (the folder), not the work
    int holes = 0;
    int strings = 0;
    model::BuildSheet sheet;
    QHash<model::SectorId, double> holeDiametersMm; ///< per sector of the sheet
};

/// Called before each step: (step, total steps, what is being written).
using BuildSheetProgress = std::function<void(int, int, const QString&)>;

/// Creates `folder` when missing and writes everything into it. False with result->error set.
bool writeBuildSheet(const model::Document& document, const QString& folder,
                     const BuildSheetWriteOptions& options, BuildSheetWriteResult* result,
                     const BuildSheetProgress& progress = {});

/// One CSV cell as every CSV file of the program is written (RFC 4180: a cell holding a comma, a
/// quote or a line break is quoted, quotes doubled). A text cell a spreadsheet would take for a
/// formula — one that begins with `=`, `+`, `-`, `@`, a tab or a carriage return — gets a leading
/// single quote and is quoted (OWASP's rule against CSV injection), so that it shows as text.
/// A plain number (`-12.5`, `+3`, `1e-3`) is left as it is: it stays a number.
QString csvCell(const QString& text);

/// The file-name part for a hoop's template: its name reduced to [A-Za-z0-9_-], "hoop-<id>" when
/// that leaves nothing; "-<id>" appended when two hoops would share it.
QString templateBaseName(const model::BuildSheet& sheet, model::HoopId hoop);

} // namespace app
