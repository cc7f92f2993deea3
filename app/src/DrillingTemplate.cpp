// DrillingTemplate: layout, SVG and tiled PDF of a hoop's 1:1 drilling template (see the header).
#include "DrillingTemplate.h"

#include <QFile>
#include <QFileInfo>
#include <QFont>
#include <QFontMetricsF>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QSaveFile>
#include <QTextStream>

#include <algorithm>
#include <cmath>

namespace app {

namespace {

constexpr double kTitleBandMm = 10.0;
constexpr double kLabelBandMm = 5.0;
constexpr double kRulerBandMm = 14.0;
constexpr double kScaleBandMm = 14.0;
constexpr double kPdfResolution = 600.0; // dpi

QString mm(double v, int decimals = 1) {
    return QString::number(v, 'f', decimals);
}

const QColor kDatum(0xc0, 0x10, 0x10);
const QColor kSectorFill(0xe4, 0xed, 0xf7);
const QColor kSectorStroke(0x55, 0x77, 0x99);
const QColor kGrey(0x99, 0x99, 0x99);

double tileStepMm() {
    return kPageWidthMm - 2 * kPageMarginMm - kTileOverlapMm;
}
double tileWidthMm() {
    return kPageWidthMm - 2 * kPageMarginMm;
}

double scaleBarLength(double lengthMm) {
    if (lengthMm >= 100.0)
        return 100.0;
    return std::max(10.0, 10.0 * std::floor(lengthMm / 10.0));
}

} // namespace

int templatePageCount(double widthMm) {
    if (widthMm <= tileWidthMm())
        return 1;
    return 1 + int(std::ceil((widthMm - tileWidthMm()) / tileStepMm() - 1e-9));
}

TemplateLayout layoutTemplate(const model::BuildSheetHoop& hoop,
                              const QHash<model::SectorId, double>& holeDiametersMm) {
    TemplateLayout t;
    const double L = hoop.lengthMm;
    const double x0 = kTemplateMarginMm;
    t.widthMm = L + 2 * kTemplateMarginMm;
    t.scaleBarMm = scaleBarLength(L);
    t.title =
        QStringLiteral("Drilling template: %1 — centreline %2 mm, %3, %4 holes — 1:1")
            .arg(hoop.name, mm(L), hoop.closed ? QStringLiteral("closed") : QStringLiteral("open"),
                 QString::number(hoop.holes.size()));

    const int lanes = std::max<int>(1, int(hoop.sectors.size()));
    const double available = kPageHeightMm - 2 * kPageMarginMm - kPageHeaderMm - kTitleBandMm -
                             kLabelBandMm - kRulerBandMm - kScaleBandMm;
    const double laneH = std::clamp(available / lanes, 9.0, 16.0);
    const double laneTop = kTitleBandMm + kLabelBandMm;
    const double rulerTop = laneTop + lanes * laneH;
    t.scaleBarY = rulerTop + kRulerBandMm + 7.0;
    t.heightMm = rulerTop + kRulerBandMm + kScaleBandMm;

    t.texts.push_back({QPointF(x0 + 2.0, 7.0), 3.0, t.title, -1, Qt::black, true});

    // The strip: the unrolled centreline from the datum (s = 0) to its end (s = L).
    t.rects.push_back({QRectF(x0, laneTop, L, lanes * laneH), QColor(), Qt::black, 0.3});
    for (int i = 1; i < lanes; ++i)
        t.lines.push_back({QPointF(x0, laneTop + i * laneH), QPointF(x0 + L, laneTop + i * laneH),
                           0.15, kGrey, false});
    t.centreLines.push_back(
        {QPointF(x0, laneTop - 1.0), QPointF(x0, rulerTop + 6.0), 0.6, kDatum, false});
    t.texts.push_back(
        {QPointF(x0, laneTop - 1.2), 2.4, QStringLiteral("DATUM  s = 0"), 0, kDatum, true});
    t.centreLines.push_back(
        {QPointF(x0 + L, laneTop - 1.0), QPointF(x0 + L, rulerTop + 6.0), 0.6, kDatum, false});
    t.texts.push_back({QPointF(x0 + L, laneTop - 1.2), 2.4,
                       hoop.closed ? QStringLiteral("s = %1 mm (= datum, closed hoop)").arg(mm(L))
                                   : QStringLiteral("END  s = %1 mm").arg(mm(L)),
                       1, kDatum, true});

    for (int i = 0; i < int(hoop.sectors.size()); ++i) {
        const model::BuildSheetSector& sector = hoop.sectors[i];
        const double y0 = laneTop + i * laneH;
        const double diameter = holeDiametersMm.value(sector.id, kDefaultTemplateHoleDiameterMm);
        auto band = [&](double a, double b) {
            t.rects.push_back({QRectF(x0 + a, y0 + 1.0, std::max(0.0, b - a), laneH - 2.0),
                               kSectorFill, kSectorStroke, 0.2});
        };
        if (sector.endMm > sector.startMm) {
            band(sector.startMm, std::min(L, sector.endMm));
            if (sector.endMm > L)
                band(0.0, sector.endMm - L); // whole loop starting past the datum
        } else {
            band(sector.startMm, L);
            band(0.0, sector.endMm);
        }
        t.laneLabels.push_back(
            {y0 + 3.6, QStringLiteral("%1 · side %2°").arg(sector.name, mm(sector.sideDeg))});
        const double shownEnd = sector.endMm > L ? sector.endMm - L : sector.endMm;
        t.texts.push_back(
            {QPointF(x0 + sector.startMm + 1.0, y0 + 3.6), 2.0,
             QStringLiteral("%1 · side %2° · %3 holes ⌀%7 mm%4 · %5 → %6 mm")
                 .arg(sector.name, mm(sector.sideDeg), QString::number(sector.holeCount),
                      sector.reverse ? QStringLiteral(" (numbered backwards)") : QString(),
                      mm(sector.startMm), mm(shownEnd), mm(diameter, 2)),
             -1, kSectorStroke, false});

        std::vector<const model::BuildSheetHole*> holes;
        for (const model::BuildSheetHole& h : hoop.holes)
            if (h.sector == sector.id)
                holes.push_back(&h);
        double spacing = 1e9;
        for (size_t k = 1; k < holes.size(); ++k)
            spacing =
                std::min(spacing, std::abs(holes[k]->arcLengthMm - holes[k - 1]->arcLengthMm));
        const int every = spacing < 4.0 ? int(std::ceil(4.0 / std::max(spacing, 0.05))) : 1;
        const double yc = y0 + laneH * 0.62;
        for (size_t k = 0; k < holes.size(); ++k) {
            const double x = x0 + holes[k]->arcLengthMm;
            const double r = 0.5 * diameter;
            const double arm = std::max(2.2, r + 1.2); // the cross-hair reaches past the circle
            t.circles.push_back({QPointF(x, yc), r, 0.15, Qt::black});
            t.centreLines.push_back(
                {QPointF(x - arm, yc), QPointF(x + arm, yc), 0.12, Qt::black, false});
            t.centreLines.push_back(
                {QPointF(x, yc - arm), QPointF(x, yc + arm), 0.12, Qt::black, false});
            if (yc + arm < y0 + laneH - 1.0) // the lead down to the lane's edge
                t.lines.push_back(
                    {QPointF(x, yc + arm), QPointF(x, y0 + laneH - 1.0), 0.12, Qt::black, false});
            if (k % every == 0 || k + 1 == holes.size())
                t.texts.push_back({QPointF(x, yc - arm - 0.4), 1.7,
                                   QString::number(holes[k]->index), 0, Qt::black, false});
        }
    }

    // Ruler: mm from the datum, ticks every 10 mm, numbers every 100 mm.
    t.lines.push_back(
        {QPointF(x0, rulerTop + 0.5), QPointF(x0 + L, rulerTop + 0.5), 0.25, Qt::black, false});
    for (int mmTick = 0; mmTick <= int(std::floor(L)); mmTick += 10) {
        const double len = mmTick % 100 == 0 ? 5.0 : (mmTick % 50 == 0 ? 3.5 : 2.0);
        t.lines.push_back({QPointF(x0 + mmTick, rulerTop + 0.5),
                           QPointF(x0 + mmTick, rulerTop + 0.5 + len), 0.15, Qt::black, false});
        if (mmTick % 100 == 0 && mmTick > 0)
            t.texts.push_back({QPointF(x0 + mmTick, rulerTop + 9.0), 2.0, QString::number(mmTick),
                               0, Qt::black, false});
    }
    t.texts.push_back(
        {QPointF(x0 - 1.0, rulerTop + 9.0), 2.0, QStringLiteral("mm"), 1, Qt::black, false});
    return t;
}

namespace {

/// The scale bar, drawn into a list of lines and texts at (x, y).
void scaleBar(const TemplateLayout& t, double x, double y, std::vector<TemplateLayout::Line>* lines,
              std::vector<TemplateLayout::Text>* texts) {
    const double len = t.scaleBarMm;
    lines->push_back({QPointF(x, y), QPointF(x + len, y), 0.5, Qt::black, false});
    for (int k = 0; k <= int(len); k += 10) {
        const double h = (k == 0 || k == int(len)) ? 2.5 : 1.2;
        lines->push_back({QPointF(x + k, y - h), QPointF(x + k, y + h), 0.2, Qt::black, false});
    }
    texts->push_back(
        {QPointF(x + len + 3.0, y + 1.0), 2.4,
         QStringLiteral("%1 mm scale bar: measure it — the print must be at 100 % (actual size, no "
                        "fit-to-page)")
             .arg(int(len)),
         -1, Qt::black, false});
}

} // namespace

TemplateLayout onePieceLayout(const TemplateLayout& layout) {
    TemplateLayout t = layout;
    scaleBar(t, kTemplateMarginMm, t.scaleBarY, &t.lines, &t.texts);
    return t;
}

namespace {

QString xml(const QString& s) {
    return s.toHtmlEscaped();
}

/// Paints page k (of `pages`) of the tiled template; px = device pixels per mm.
void paintTemplatePage(QPainter& p, double px, const TemplateLayout& t, int k, int pages,
                       double pageH) {
    auto P = [px](double xMm, double yMm) { return QPointF(xMm * px, yMm * px); };
    QFont base(QStringLiteral("DejaVu Sans"));
    auto drawText = [&](const TemplateLayout::Text& x, double dx, double dy) {
        QFont f = base;
        f.setPixelSize(std::max(1, int(std::lround(x.sizeMm * 1.4 * px))));
        f.setBold(x.bold);
        p.setFont(f);
        p.setPen(x.colour);
        const double w = QFontMetricsF(f, p.device()).horizontalAdvance(x.text);
        const double shift = x.align < 0 ? 0.0 : (x.align > 0 ? w : w / 2);
        p.drawText(QPointF((x.at.x() + dx) * px - shift, (x.at.y() + dy) * px), x.text);
    };
    auto drawLine = [&](const TemplateLayout::Line& l, double dx, double dy) {
        QPen pen(l.colour, l.widthMm * px);
        if (l.dashed)
            pen.setDashPattern({2.0 / l.widthMm, 1.0 / l.widthMm});
        p.setPen(pen);
        p.drawLine(P(l.a.x() + dx, l.a.y() + dy), P(l.b.x() + dx, l.b.y() + dy));
    };

    const double step = tileStepMm();
    const double top = kPageMarginMm + kPageHeaderMm;
    const double dx = kPageMarginMm - k * step; // strip x -> page x
    p.save();
    p.setClipRect(QRectF(P(kPageMarginMm, 0), P(kPageWidthMm - kPageMarginMm, pageH)));
    for (const auto& r : t.rects) {
        p.setPen(r.stroke.isValid() ? QPen(r.stroke, r.widthMm * px) : QPen(Qt::NoPen));
        p.setBrush(r.fill.isValid() ? QBrush(r.fill) : QBrush(Qt::NoBrush));
        p.drawRect(QRectF(P(r.rect.x() + dx, r.rect.y() + top),
                          P(r.rect.right() + dx, r.rect.bottom() + top)));
    }
    p.setBrush(Qt::NoBrush);
    for (const auto* list : {&t.lines, &t.centreLines})
        for (const auto& l : *list)
            if (std::max(l.a.x(), l.b.x()) + dx >= 0 &&
                std::min(l.a.x(), l.b.x()) + dx <= kPageWidthMm)
                drawLine(l, dx, top);
    for (const auto& c : t.circles) {
        if (c.centre.x() + dx < 0 || c.centre.x() + dx > kPageWidthMm)
            continue;
        p.setPen(QPen(c.colour, c.widthMm * px));
        p.drawEllipse(P(c.centre.x() + dx, c.centre.y() + top), c.radiusMm * px, c.radiusMm * px);
    }
    for (const auto& x : t.texts)
        if (x.at.x() + dx > -300 && x.at.x() + dx < kPageWidthMm + 300)
            drawText(x, dx, top);
    p.restore();

    // Per page: header, overlap marks, page number and a scale bar of its own.
    drawText({QPointF(kPageMarginMm, kPageMarginMm + 4.0), 2.6,
              QStringLiteral("%1 — page %2 of %3 — print at 100 % (actual size)")
                  .arg(t.title, QString::number(k + 1), QString::number(pages)),
              -1, Qt::black, false},
             0, 0);
    const double stripBottom = top + t.heightMm - kScaleBandMm;
    if (k > 0) {
        for (const auto& [y, label] : t.laneLabels)
            drawText({QPointF(kPageMarginMm + 1.5, top + y), 2.0, label, -1, kSectorStroke, false},
                     0, 0);
        drawLine(
            {QPointF(kPageMarginMm, top), QPointF(kPageMarginMm, stripBottom), 0.3, kDatum, true},
            0, 0);
        drawText({QPointF(kPageMarginMm + 1.0, top - 1.0), 2.0,
                  QStringLiteral("◀ overlap: lay this edge on page %1's dashed line").arg(k), -1,
                  kDatum, false},
                 0, 0);
    }
    if (k + 1 < pages) {
        const double x = kPageMarginMm + step;
        drawLine({QPointF(x, top), QPointF(x, stripBottom), 0.3, kDatum, true}, 0, 0);
        drawText({QPointF(x - 1.0, top - 1.0), 2.0,
                  QStringLiteral("page %1 overlaps from here ▶").arg(k + 2), 1, kDatum, false},
                 0, 0);
    }
    std::vector<TemplateLayout::Line> lines;
    std::vector<TemplateLayout::Text> texts;
    scaleBar(t, kPageMarginMm + 5.0, top + t.scaleBarY, &lines, &texts);
    for (const auto& l : lines)
        drawLine(l, 0, 0);
    for (const auto& x : texts)
        drawText(x, 0, 0);
    drawText({QPointF(kPageWidthMm - kPageMarginMm, pageH - kPageMarginMm + 4.0), 2.6,
              QStringLiteral("%1 / %2").arg(k + 1).arg(pages), 1, Qt::black, true},
             0, 0);
}

} // namespace

bool writeTemplateSvg(const TemplateLayout& layout, const QString& path, QString* error) {
    const TemplateLayout t = onePieceLayout(layout);
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Text)) {
        if (error)
            *error = QStringLiteral("cannot write '%1': %2").arg(path, file.errorString());
        return false;
    }
    QTextStream s(&file);
    auto n = [](double v) { return QString::number(v, 'f', 3); };
    s << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" << n(t.widthMm)
      << "mm\" height=\"" << n(t.heightMm) << "mm\" viewBox=\"0 0 " << n(t.widthMm) << " "
      << n(t.heightMm) << "\">\n"
      << "<title>" << xml(t.title) << "</title>\n"
      << "<desc>1 user unit = 1 mm. Print at 100 % (actual size). Datum = arc length 0 of the "
         "hoop's "
         "centreline.</desc>\n"
      << "<rect x=\"0\" y=\"0\" width=\"" << n(t.widthMm) << "\" height=\"" << n(t.heightMm)
      << "\" fill=\"white\"/>\n";
    for (const auto& r : t.rects)
        s << "<rect x=\"" << n(r.rect.x()) << "\" y=\"" << n(r.rect.y()) << "\" width=\""
          << n(r.rect.width()) << "\" height=\"" << n(r.rect.height()) << "\" fill=\""
          << (r.fill.isValid() ? r.fill.name() : "none") << "\" stroke=\""
          << (r.stroke.isValid() ? r.stroke.name() : "none") << "\" stroke-width=\"" << n(r.widthMm)
          << "\"/>\n";
    std::vector<TemplateLayout::Line> lines = t.lines;
    lines.insert(lines.end(), t.centreLines.begin(), t.centreLines.end());
    const std::vector<TemplateLayout::Text>& texts = t.texts;
    for (const auto& l : lines)
        s << "<line x1=\"" << n(l.a.x()) << "\" y1=\"" << n(l.a.y()) << "\" x2=\"" << n(l.b.x())
          << "\" y2=\"" << n(l.b.y()) << "\" stroke=\"" << l.colour.name() << "\" stroke-width=\""
          << n(l.widthMm) << "\"" << (l.dashed ? " stroke-dasharray=\"2 1\"" : "") << "/>\n";
    for (const auto& c : t.circles)
        s << "<circle cx=\"" << n(c.centre.x()) << "\" cy=\"" << n(c.centre.y()) << "\" r=\""
          << n(c.radiusMm) << "\" fill=\"none\" stroke=\"" << c.colour.name()
          << "\" stroke-width=\"" << n(c.widthMm) << "\"/>\n";
    for (const auto& x : texts)
        s << "<text x=\"" << n(x.at.x()) << "\" y=\"" << n(x.at.y())
          << "\" font-family=\"DejaVu Sans, sans-serif\""
          << " font-size=\"" << n(x.sizeMm * 1.4) << "\" fill=\"" << x.colour.name()
          << "\" text-anchor=\"" << (x.align < 0 ? "start" : (x.align > 0 ? "end" : "middle"))
          << "\"" << (x.bold ? " font-weight=\"bold\"" : "") << ">" << xml(x.text) << "</text>\n";
    s << "</svg>\n";
    s.flush();
    if (!file.commit()) {
        if (error)
            *error = QStringLiteral("cannot write '%1': %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool writeTemplatePdf(const TemplateLayout& t, const QString& path, QString* error) {
    {
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly)) {
            if (error)
                *error = QStringLiteral("cannot write '%1': %2").arg(path, probe.errorString());
            return false;
        }
    }
    const double pageH = std::max(kPageHeightMm, 2 * kPageMarginMm + kPageHeaderMm + t.heightMm);
    QPdfWriter pdf(path);
    pdf.setResolution(int(kPdfResolution));
    pdf.setTitle(t.title);
    pdf.setCreator(QStringLiteral("StringSculpt"));
    const QPageSize size = pageH == kPageHeightMm
                               ? QPageSize(QPageSize::A4)
                               : QPageSize(QSizeF(kPageHeightMm, pageH), QPageSize::Millimeter,
                                           QString(), QPageSize::ExactMatch);
    pdf.setPageLayout(
        QPageLayout(size, QPageLayout::Landscape, QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    if (pageH != kPageHeightMm) // a very tall strip: a custom page 297 mm wide, as tall as needed
        pdf.setPageLayout(QPageLayout(QPageSize(QSizeF(kPageWidthMm, pageH), QPageSize::Millimeter,
                                                QString(), QPageSize::ExactMatch),
                                      QPageLayout::Portrait, QMarginsF(0, 0, 0, 0),
                                      QPageLayout::Millimeter));
    QPainter p;
    if (!p.begin(&pdf)) {
        if (error)
            *error = QStringLiteral("cannot write '%1': the PDF could not be started").arg(path);
        return false;
    }
    const int pages = templatePageCount(t.widthMm);
    for (int k = 0; k < pages; ++k) {
        if (k > 0)
            pdf.newPage();
        paintTemplatePage(p, kPdfResolution / 25.4, t, k, pages, pageH);
    }
    if (!p.end()) {
        if (error)
            *error = QStringLiteral("cannot write '%1': the PDF could not be finished").arg(path);
        return false;
    }
    return true;
}

} // namespace app
