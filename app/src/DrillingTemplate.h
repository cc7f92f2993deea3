// DrillingTemplate: the printable 1:1 drilling template of one hoop — its centreline unrolled into
// a straight strip, the datum (arc length 0) at the left, one lane per sector with its extent and
// its holes at their arc lengths (numbered), a millimetre ruler and a 100 mm scale bar. The layout
// is computed once in millimetres (a small display list) and written as an SVG (one piece, width =
// centreline length + 2 x kTemplateMarginMm, in mm) or as a PDF tiled over A4 landscape pages with
// overlap marks and page numbers, or as a DXF drawing for laser cutters and CNC (DxfTemplate.h).
// Each hole is drawn as a circle of its drill diameter. See docs/BUILD_SHEETS.md.
#pragma once

#include <model/BuildSheet.h>

#include <QColor>
#include <QHash>
#include <QPointF>
#include <QRectF>
#include <QString>
#include <vector>

namespace app {

/// Blank strip left of the datum and right of the end (mm).
inline constexpr double kTemplateMarginMm = 15.0;
/// PDF pages: A4 landscape, this margin all round, neighbouring pages overlap by kTileOverlapMm.
inline constexpr double kPageWidthMm = 297.0;
inline constexpr double kPageHeightMm = 210.0;
inline constexpr double kPageMarginMm = 10.0;
inline constexpr double kTileOverlapMm = 10.0;
/// Space at the top of each PDF page for its header line (mm).
inline constexpr double kPageHeaderMm = 12.0;
/// The hole circle of a sector that has no drill diameter given (mm).
inline constexpr double kDefaultTemplateHoleDiameterMm = 2.0;

struct TemplateLayout {
    struct Line {
        QPointF a, b;
        double widthMm = 0.2;
        QColor colour = Qt::black;
        bool dashed = false;
    };
    struct Rect {
        QRectF rect;
        QColor fill;   ///< invalid: no fill
        QColor stroke; ///< invalid: no outline
        double widthMm = 0.2;
    };
    struct Circle {
        QPointF centre;
        double radiusMm = 1.0;
        double widthMm = 0.2;
        QColor colour = Qt::black;
    };
    struct Text {
        QPointF at;          ///< baseline point
        double sizeMm = 2.5; ///< cap height, roughly
        QString text;
        int align = 0; ///< -1 left, 0 centre, +1 right of `at`
        QColor colour = Qt::black;
        bool bold = false;
    };
    double widthMm = 0.0;      ///< centreline length + 2 * margin
    double heightMm = 0.0;     ///< the strip, scale bar band included
    double scaleBarMm = 100.0; ///< length of the scale bar (shorter only for very short hoops)
    double scaleBarY = 0.0;    ///< baseline of the scale bar band (strip coordinates)
    QString title;
    /// Per sector lane: the baseline of its short label, repeated at the left of every PDF page.
    std::vector<std::pair<double, QString>> laneLabels;
    std::vector<Rect> rects;
    std::vector<Line> lines;
    /// Centre marks: each hole's cross-hair, the datum and end lines (DXF layer CENTRELINE).
    std::vector<Line> centreLines;
    std::vector<Circle> circles; ///< one per hole, radius = drill diameter / 2, hole order
    std::vector<Text> texts;
};

/// The layout of one hoop's template (strip coordinates: mm, x right from the left edge, y down).
/// holeDiametersMm: the drill diameter per sector (kDefaultTemplateHoleDiameterMm where missing).
TemplateLayout layoutTemplate(const model::BuildSheetHoop& hoop,
                              const QHash<model::SectorId, double>& holeDiametersMm = {});

/// The layout as one drawing (SVG, DXF): its 100 mm scale bar added under the strip at the datum
/// (the PDF draws one on every page instead).
TemplateLayout onePieceLayout(const TemplateLayout& layout);

/// Number of A4 landscape pages the PDF tiles a template of this width over.
int templatePageCount(double widthMm);

/// Writes the SVG (one piece, true mm). Returns false with a one-line reason.
bool writeTemplateSvg(const TemplateLayout& layout, const QString& path, QString* error);
/// Writes the PDF (A4 landscape tiles at 1:1). Returns false with a one-line reason.
bool writeTemplatePdf(const TemplateLayout& layout, const QString& path, QString* error);

} // namespace app
