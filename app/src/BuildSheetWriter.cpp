// BuildSheetWriter: the CSV files, the drilling templates and the summary page (see the header).
#include "BuildSheetWriter.h"

#include "DrillingTemplate.h"
#include "DxfTemplate.h"

#include <interchange/Export.h>
#include <model/Document.h>
#include <physics/DocumentPhysics.h>
#include <views/OffscreenRenderer.h>

#include <QDateTime>
#include <QDir>
#include <QFileInfo>
#include <QFont>
#include <QFontMetricsF>
#include <QImage>
#include <QPageLayout>
#include <QPageSize>
#include <QPainter>
#include <QPdfWriter>
#include <QRegularExpression>
#include <QSaveFile>
#include <QTemporaryDir>
#include <QTextStream>

#include <cmath>

namespace app {

namespace {

QString num(double v, int decimals = 3) {
    return QString::number(v, 'f', decimals);
}

/// A CSV file written atomically, one row per call.
class Csv {
public:
    explicit Csv(const QString& path) : file_(path) {}
    bool open() { return file_.open(QIODevice::WriteOnly | QIODevice::Text); }
    void row(const QStringList& fields) {
        QStringList quoted;
        for (const QString& f : fields)
            quoted << csvCell(f);
        file_.write((quoted.join(QLatin1Char(',')) + QLatin1Char('\n')).toUtf8());
    }
    bool commit() { return file_.commit(); }
    QString errorString() const { return file_.errorString(); }

private:
    QSaveFile file_;
};

QString hoopNameOf(const model::BuildSheet& sheet, model::HoopId id) {
    const model::BuildSheetHoop* h = sheet.hoop(id);
    return h ? h->name : QStringLiteral("hoop %1").arg(id.value);
}

struct HoleNames {
    QString hoop, sector;
};

HoleNames namesOf(const model::BuildSheet& sheet, const model::HoleRef& ref) {
    for (const model::BuildSheetHoop& h : sheet.hoops)
        for (const model::BuildSheetSector& s : h.sectors)
            if (s.id == ref.sector)
                return {h.name, s.name};
    return {QString(), QStringLiteral("sector %1").arg(ref.sector.value)};
}

QString colourName(const QColor& c) {
    return c.name(QColor::HexRgb);
}

QString kindName(model::HookKind kind) {
    return kind == model::HookKind::Pin ? "pin" : "rope";
}

// --- The summary page ----------------------------------------------------------------------------

struct SummaryInput {
    const model::BuildSheet* sheet = nullptr;
    QString source;
    QStringList images;    ///< rendered views (may be empty)
    QString renderProblem; ///< why there are no views
    QString physicsLine;   ///< what the tensions came from
    QStringList files;
};

void paintSummary(QPainter& p, double px, const SummaryInput& in) {
    const double left = 15.0, right = 195.0;
    double y = 18.0;
    auto text = [&](double x, double yMm, double sizeMm, const QString& s, bool bold = false,
                    const QColor& colour = Qt::black) {
        QFont f(QStringLiteral("DejaVu Sans"));
        f.setPixelSize(std::max(1, int(std::lround(sizeMm * 1.4 * px))));
        f.setBold(bold);
        p.setFont(f);
        p.setPen(colour);
        p.drawText(QPointF(x * px, yMm * px), s);
    };
    const model::BuildSheet& sheet = *in.sheet;
    text(left, y, 5.0, QStringLiteral("Build sheet — %1").arg(in.source), true);
    y += 6.0;
    text(left, y, 2.4,
         QStringLiteral("StringSculpt, %1. Lengths in mm unless marked m.")
             .arg(QDateTime::currentDateTimeUtc().toString(
                 QStringLiteral("yyyy-MM-dd hh:mm 'UTC'"))));
    y += 4.0;

    // Views: the iso view large, front and top below it.
    const QRectF big(left, y, right - left, 95.0);
    const QRectF small1(left, big.bottom() + 2.0, (right - left) / 2 - 1.0, 62.0);
    const QRectF small2(small1.right() + 2.0, small1.top(), small1.width(), small1.height());
    const QRectF boxes[] = {big, small1, small2};
    const char* titles[] = {"iso", "front", "top"};
    for (int i = 0; i < 3; ++i) {
        const QRectF box(boxes[i].x() * px, boxes[i].y() * px, boxes[i].width() * px,
                         boxes[i].height() * px);
        p.setPen(QPen(QColor(0x99, 0x99, 0x99), 0.2 * px));
        p.drawRect(box);
        const QImage image = i < in.images.size() ? QImage(in.images[i]) : QImage();
        if (!image.isNull()) {
            QSizeF s = image.size();
            s.scale(box.size(), Qt::KeepAspectRatio);
            p.drawImage(QRectF(box.center() - QPointF(s.width() / 2, s.height() / 2), s), image);
            text(boxes[i].x() + 1.5, boxes[i].y() + 4.0, 2.4, QString::fromLatin1(titles[i]), true);
        } else if (i == 0) {
            text(boxes[i].x() + 4.0, boxes[i].center().y(), 2.6,
                 QStringLiteral("Views not rendered: %1").arg(in.renderProblem.left(110)));
        }
    }
    y = small1.bottom() + 7.0;

    // Counts.
    int sectors = 0;
    for (const model::BuildSheetHoop& h : sheet.hoops)
        sectors += int(h.sectors.size());
    int ropes = 0;
    double ropeCut = 0.0;
    for (const model::BuildSheetHookString& h : sheet.hooks)
        if (h.kind == model::HookKind::Rope) {
            ++ropes;
            ropeCut += h.cutLengthMm;
        }
    text(left, y, 3.0, QStringLiteral("Counts"), true);
    y += 5.0;
    text(left, y, 2.6,
         QStringLiteral("%1 hoops · %2 sectors · %3 holes · %4 stringings · %5 strings · %6 hooks")
             .arg(QString::number(sheet.hoops.size()), QString::number(sectors),
                  QString::number(sheet.holeCount()), QString::number(sheet.stringings.size()),
                  QString::number(sheet.stringCount()), QString::number(sheet.hooks.size())));
    y += 4.5;
    text(left, y, 2.6,
         QStringLiteral("Knot allowance: %1 mm per string end (2 × %1 mm per string).")
             .arg(num(sheet.knotAllowanceMm, 1)));
    y += 4.5;
    text(left, y, 2.6, in.physicsLine);
    y += 8.0;

    // Thread per colour.
    text(left, y, 3.0, QStringLiteral("Thread per colour"), true);
    y += 5.0;
    const double cols[] = {left,       left + 28,  left + 52, left + 72,
                           left + 104, left + 124, left + 146};
    const char* heads[] = {"colour",  "stringings", "strings",       "cut singly (m)",
                           "threads", "laced (m)",  "of it runs (m)"};
    for (int c = 0; c < 7; ++c)
        text(cols[c] + (c == 0 ? 6 : 0), y, 2.4, QString::fromLatin1(heads[c]), true);
    y += 4.5;
    for (const model::ColourTotal& t : sheet.totals) {
        if (y > 270)
            break;
        p.setPen(QPen(Qt::black, 0.15 * px));
        p.setBrush(t.colour);
        p.drawRect(QRectF(left * px, (y - 3.0) * px, 4.0 * px, 3.5 * px));
        p.setBrush(Qt::NoBrush);
        text(cols[0] + 6, y, 2.4, colourName(t.colour));
        text(cols[1], y, 2.4, QString::number(t.stringings));
        text(cols[2], y, 2.4, QString::number(t.strings));
        text(cols[3], y, 2.4, num(t.cutLengthMm / 1000.0, 2));
        text(cols[4], y, 2.4, QString::number(t.threads));
        text(cols[5], y, 2.4, num(t.threadedLengthMm / 1000.0, 2));
        text(cols[6], y, 2.4, num(t.runLengthMm / 1000.0, 2));
        y += 4.5;
    }
    if (ropes > 0) {
        text(left, y, 2.4,
             QStringLiteral("Hook strings: %1 ropes, %2 m cut in all (rest length + 2 knots).")
                 .arg(QString::number(ropes), num(ropeCut / 1000.0, 2)));
        y += 4.5;
    }
    y += 2.0;
    text(left, y, 2.2,
         QStringLiteral(
             "cut singly: every string cut alone and knotted at both ends (strings.csv)."));
    y += 3.8;
    text(left, y, 2.2,
         QStringLiteral("laced: the continuous threads of threading.csv, runs along the hoops and "
                        "2 knots per thread included."));
    y += 6.0;
    text(left, y, 3.0, QStringLiteral("Files"), true);
    y += 4.5;
    QString line;
    for (const QString& f : in.files) {
        const QString name = QFileInfo(f).fileName();
        if (line.size() + name.size() > 95) {
            if (y > 285)
                break;
            text(left, y, 2.2, line);
            y += 3.6;
            line.clear();
        }
        line += (line.isEmpty() ? QString() : QStringLiteral("  ")) + name;
    }
    if (!line.isEmpty() && y <= 285)
        text(left, y, 2.2, line);
    text(left, 290.0, 2.2,
         QStringLiteral("Print the templates at 100 % (actual size) and check their 100 mm scale "
                        "bars before drilling."));
}

bool writeSummary(const SummaryInput& in, const QString& path, QString* error) {
    {
        QFile probe(path);
        if (!probe.open(QIODevice::WriteOnly)) {
            *error = QStringLiteral("cannot write '%1': %2").arg(path, probe.errorString());
            return false;
        }
    }
    QPdfWriter pdf(path);
    pdf.setResolution(300);
    pdf.setTitle(QStringLiteral("StringSculpt build sheet: %1").arg(in.source));
    pdf.setCreator(QStringLiteral("StringSculpt"));
    pdf.setPageLayout(QPageLayout(QPageSize(QPageSize::A4), QPageLayout::Portrait,
                                  QMarginsF(0, 0, 0, 0), QPageLayout::Millimeter));
    QPainter p;
    if (!p.begin(&pdf)) {
        *error = QStringLiteral("cannot write '%1': the PDF could not be started").arg(path);
        return false;
    }
    paintSummary(p, 300.0 / 25.4, in);
    if (!p.end()) {
        *error = QStringLiteral("cannot write '%1': the PDF could not be finished").arg(path);
        return false;
    }
    return true;
}

// --- The steps of writeBuildSheet ----------------------------------------------------------------

bool failWith(BuildSheetWriteResult& r, const QString& message, bool inputError = false) {
    r.error = message;
    r.inputError = inputError;
    return false;
}

/// The progress callback's steps: report() before each, skip() for one left out.
struct Steps {
    const BuildSheetProgress& progress;
    int total = 0;
    int step = 0;
    void report(const QString& what) {
        if (progress)
            progress(step, total, what);
        ++step;
    }
    void skip() { ++step; }
    void finish() {
        if (progress)
            progress(total, total, QStringLiteral("done"));
    }
};

bool checkOptions(const BuildSheetWriteOptions& options, BuildSheetWriteResult& r) {
    if (!std::isfinite(options.knotAllowanceMm) || options.knotAllowanceMm < 0.0)
        return failWith(r, QStringLiteral("the knot allowance must be a length >= 0 mm"), true);
    if (!std::isfinite(options.holeDiameterMm) || options.holeDiameterMm < 0.0 ||
        options.holeDiameterMm > 100.0)
        return failWith(r, QStringLiteral("the hole diameter must be a length of 0..100 mm"), true);
    return true;
}

/// Creates the folder when missing and proves that it can be written into.
bool prepareFolder(const QString& folder, BuildSheetWriteResult& r) {
    const QFileInfo info(folder);
    if (info.exists() && !info.isDir())
        return failWith(
            r, QStringLiteral("cannot write into '%1': it is a file, not a folder").arg(folder),
            true);
    if (!QDir().mkpath(folder))
        return failWith(r, QStringLiteral("cannot create the folder '%1'").arg(folder), true);
    QFile probe(QDir(folder).filePath(QStringLiteral(".stringsculpt-write-test")));
    if (!probe.open(QIODevice::WriteOnly))
        return failWith(
            r, QStringLiteral("cannot write into '%1': %2").arg(folder, probe.errorString()), true);
    probe.close();
    probe.remove();
    return true;
}

/// The tensions from the static analysis (when asked for) and the build sheet itself, into r.sheet;
/// *physicsLine says on the summary what the stretch correction came from.
bool computeSheet(const model::Document& document, const BuildSheetWriteOptions& options,
                  Steps& steps, BuildSheetWriteResult& r, QString* physicsLine) {
    model::BuildSheetOptions sheetOptions;
    sheetOptions.knotAllowanceMm = options.knotAllowanceMm;
    *physicsLine =
        QStringLiteral("Stretch correction: none (no tensions); cut = design length + 2 knots.");
    if (options.withPhysics) {
        steps.report(QStringLiteral("static analysis"));
        const physics::DocumentVerdict verdict = physics::analyseDocument(document);
        if (!verdict.valid)
            return failWith(
                r, QStringLiteral("physics: %1")
                       .arg(verdict.reasons.value(0, QStringLiteral("the analysis failed"))));
        for (const physics::StringingReport& s : verdict.stringings)
            sheetOptions.tensionsN.insert(s.id, s.tensionsN);
        for (const physics::HookReport& h : verdict.hooks)
            sheetOptions.hookTensionsN.insert(h.id, h.tensionN);
        *physicsLine = QStringLiteral("Stretch correction: static tensions (%1, peak %2 N), cut = "
                                      "L/(1 + T/EA) + 2 knots.")
                           .arg(verdict.stable ? QStringLiteral("stable")
                                               : QStringLiteral("not stable as drawn"),
                                num(verdict.peakTensionN, 2));
        if (!verdict.stable)
            r.warnings
                << QStringLiteral(
                       "physics: the sculpture is not stable as drawn (%1); tensions are the best "
                       "static estimate")
                       .arg(verdict.reasons.value(0));
    } else {
        steps.skip();
    }
    steps.report(QStringLiteral("build sheet"));
    r.sheet = model::makeBuildSheet(document, sheetOptions);
    for (const model::Hoop& h : document.hoops())
        if (!document.solidError(h.id).isEmpty())
            r.warnings << QStringLiteral("hoop '%1' cannot be swept (%2): its holes and template "
                                         "come from a stand-in")
                              .arg(h.name,
                                   document.solidError(h.id).section(QLatin1Char('\n'), 0, 0));
    r.holes = r.sheet.holeCount();
    r.strings = r.sheet.stringCount();
    for (const model::BuildSheetHoop& h : r.sheet.hoops)
        for (const model::BuildSheetSector& s : h.sectors)
            r.holeDiametersMm.insert(s.id, options.holeDiameterMm > 0.0
                                               ? options.holeDiameterMm
                                               : interchange::sectorHoleDiameterMm(document, s.id));
    return true;
}

// The rows of each CSV file (docs/BUILD_SHEETS.md names every column).

struct TableInput {
    const BuildSheetWriteOptions& options;
    const BuildSheetWriteResult& r;
};

void hoopsRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"hoop_id", "hoop", "closed", "centreline_length_mm", "sectors", "holes", "datum_x_mm",
             "datum_y_mm", "datum_z_mm", "template_svg", "template_pdf", "template_pages",
             "template_width_mm", "template_dxf"});
    for (const model::BuildSheetHoop& h : sheet.hoops) {
        if (h.meshPart) { // no centreline to unroll, no holes to drill
            csv.row({QString::number(h.id.value), h.name, QStringLiteral("mesh part"), num(0.0),
                     QStringLiteral("0"), QStringLiteral("0"), QString(), QString(), QString(),
                     QString(), QString(), QStringLiteral("0"), num(0.0), QString()});
            continue;
        }
        const QString base = QStringLiteral("template-") + templateBaseName(sheet, h.id);
        const double width = h.lengthMm + 2 * kTemplateMarginMm;
        csv.row({QString::number(h.id.value), h.name, h.closed ? "yes" : "no", num(h.lengthMm),
                 QString::number(h.sectors.size()), QString::number(h.holes.size()),
                 num(h.datumWorld.x()), num(h.datumWorld.y()), num(h.datumWorld.z()), base + ".svg",
                 base + ".pdf", QString::number(templatePageCount(width)), num(width),
                 in.options.dxf ? base + ".dxf" : QString()});
    }
}

void holesRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"hoop_id", "hoop", "sector_id", "sector", "index", "arc_length_mm", "arc_fraction",
             "side_deg", "world_x_mm", "world_y_mm", "world_z_mm", "local_x_mm", "local_y_mm",
             "local_z_mm", "hole_diameter_mm"});
    for (const model::BuildSheetHoop& h : sheet.hoops)
        for (const model::BuildSheetHole& hole : h.holes) {
            const auto names = namesOf(sheet, {hole.sector, hole.index});
            csv.row(
                {QString::number(h.id.value), h.name, QString::number(hole.sector.value),
                 names.sector, QString::number(hole.index), num(hole.arcLengthMm),
                 num(h.lengthMm > 0 ? hole.arcLengthMm / h.lengthMm : 0.0, 6), num(hole.sideDeg, 2),
                 num(hole.world.x()), num(hole.world.y()), num(hole.world.z()), num(hole.local.x()),
                 num(hole.local.y()), num(hole.local.z()),
                 num(in.r.holeDiametersMm.value(hole.sector, kDefaultTemplateHoleDiameterMm), 2)});
        }
}

void stringsRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"stringing_id", "stringing", "colour", "pattern", "string", "a_hoop", "a_sector",
             "a_index", "b_hoop", "b_sector", "b_index", "design_length_mm", "tension_n", "ea_n",
             "unstretched_length_mm", "knot_allowance_mm", "cut_length_mm"});
    for (const model::BuildSheetStringing& st : sheet.stringings)
        for (const model::BuildSheetString& s : st.strings) {
            const auto a = namesOf(sheet, s.a);
            const auto b = namesOf(sheet, s.b);
            csv.row({QString::number(st.id.value), st.name, colourName(st.colour), st.pattern,
                     QString::number(s.index), a.hoop, a.sector, QString::number(s.a.index), b.hoop,
                     b.sector, QString::number(s.b.index), num(s.designLengthMm),
                     s.hasTension ? num(s.tensionN, 4) : "", num(st.material.stiffnessEaN, 1),
                     num(s.unstretchedLengthMm), num(2 * sheet.knotAllowanceMm, 1),
                     num(s.cutLengthMm)});
        }
}

/// One row per string passed, one per run along a hoop between paths.
void threadingRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"stringing_id", "stringing", "colour", "thread", "step", "path", "kind", "string",
             "from_hoop", "from_sector", "from_index", "to_hoop", "to_sector", "to_index",
             "length_mm", "thread_length_mm"});
    auto hole = [&](const model::HoleRef& ref) {
        const auto n = namesOf(sheet, ref);
        return QStringList{n.hoop, n.sector, QString::number(ref.index)};
    };
    for (const model::BuildSheetStringing& st : sheet.stringings) {
        const model::StringingThreading& th = st.threading;
        for (int t = 0; t < int(th.threads.size()); ++t) {
            const model::Thread& thread = th.threads[t];
            int stepNo = 1;
            for (int k = 0; k < int(thread.paths.size()); ++k) {
                const model::ThreadPath& path = th.paths[thread.paths[k]];
                const QStringList lead{QString::number(st.id.value), st.name, colourName(st.colour),
                                       QString::number(t + 1)};
                if (k > 0) {
                    const model::HoleRef from = th.paths[thread.paths[k - 1]].steps.back().exit;
                    const model::HoleRef to = path.steps.front().enter;
                    csv.row(lead +
                            QStringList{QString::number(stepNo++),
                                        QString::number(thread.paths[k] + 1), "run", ""} +
                            hole(from) + hole(to) +
                            QStringList{num(thread.runsMm[k - 1]), num(thread.lengthMm)});
                }
                for (const model::ThreadStep& s : path.steps)
                    csv.row(lead +
                            QStringList{QString::number(stepNo++),
                                        QString::number(thread.paths[k] + 1), "string",
                                        QString::number(s.string)} +
                            hole(s.enter) + hole(s.exit) +
                            QStringList{num(st.strings[s.string].unstretchedLengthMm),
                                        num(thread.lengthMm)});
            }
        }
    }
}

void hooksRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"hook_id", "hook", "kind", "hoop", "hook_x_mm", "hook_y_mm", "hook_z_mm",
             "attach_x_mm", "attach_y_mm", "attach_z_mm", "attach_local_x_mm", "attach_local_y_mm",
             "attach_local_z_mm", "length_mm", "design_distance_mm", "tension_n", "cut_length_mm"});
    for (const model::BuildSheetHookString& h : sheet.hooks)
        csv.row({QString::number(h.id.value), h.name, kindName(h.kind), hoopNameOf(sheet, h.hoop),
                 num(h.hookWorld.x()), num(h.hookWorld.y()), num(h.hookWorld.z()),
                 num(h.attachmentWorld.x()), num(h.attachmentWorld.y()), num(h.attachmentWorld.z()),
                 num(h.attachmentLocal.x()), num(h.attachmentLocal.y()), num(h.attachmentLocal.z()),
                 num(h.documentLengthMm), num(h.designDistanceMm),
                 h.hasTension ? num(h.tensionN, 4) : "",
                 h.kind == model::HookKind::Rope ? num(h.cutLengthMm) : ""});
}

/// One row per string colour, and one for the rope hook strings when there are any.
void totalsRows(Csv& csv, const TableInput& in) {
    const model::BuildSheet& sheet = in.r.sheet;
    csv.row({"colour", "stringings", "strings", "design_length_m", "cut_length_m", "paths",
             "threads", "run_length_m", "threaded_length_m"});
    for (const model::ColourTotal& t : sheet.totals)
        csv.row({colourName(t.colour), QString::number(t.stringings), QString::number(t.strings),
                 num(t.designLengthMm / 1000.0, 4), num(t.cutLengthMm / 1000.0, 4),
                 QString::number(t.paths), QString::number(t.threads),
                 num(t.runLengthMm / 1000.0, 4), num(t.threadedLengthMm / 1000.0, 4)});
    int ropes = 0;
    double design = 0.0, cut = 0.0;
    for (const model::BuildSheetHookString& h : sheet.hooks)
        if (h.kind == model::HookKind::Rope) {
            ++ropes;
            design += h.documentLengthMm;
            cut += h.cutLengthMm;
        }
    if (ropes > 0)
        csv.row({"hooks", "0", QString::number(ropes), num(design / 1000.0, 4),
                 num(cut / 1000.0, 4), QString::number(ropes), QString::number(ropes), num(0.0, 4),
                 num(cut / 1000.0, 4)});
}

struct CsvTable {
    const char* name;
    void (*rows)(Csv&, const TableInput&);
};

/// The CSV files in the order they are written.
const std::vector<CsvTable>& csvTables() {
    static const std::vector<CsvTable> tables = {
        {"hoops.csv", hoopsRows},         {"holes.csv", holesRows}, {"strings.csv", stringsRows},
        {"threading.csv", threadingRows}, {"hooks.csv", hooksRows}, {"totals.csv", totalsRows}};
    return tables;
}

bool writeCsvTable(const CsvTable& table, const QDir& dir, Steps& steps,
                   const BuildSheetWriteOptions& options, BuildSheetWriteResult& r) {
    const QString name = QString::fromLatin1(table.name);
    steps.report(name);
    Csv csv(dir.filePath(name));
    if (!csv.open())
        return failWith(
            r, QStringLiteral("cannot write '%1': %2").arg(dir.filePath(name), csv.errorString()));
    table.rows(csv, TableInput{options, r});
    if (!csv.commit())
        return failWith(
            r, QStringLiteral("cannot write '%1': %2").arg(dir.filePath(name), csv.errorString()));
    r.files << dir.filePath(name);
    return true;
}

/// The drilling templates, SVG and PDF (and DXF when asked for), of every swept hoop.
bool writeTemplates(const QDir& dir, Steps& steps, const BuildSheetWriteOptions& options,
                    BuildSheetWriteResult& r) {
    for (const model::BuildSheetHoop& h : r.sheet.hoops) {
        if (h.meshPart)
            continue;
        const QString base = QStringLiteral("template-") + templateBaseName(r.sheet, h.id);
        steps.report(base);
        const TemplateLayout layout = layoutTemplate(h, r.holeDiametersMm);
        QString error;
        if (!writeTemplateSvg(layout, dir.filePath(base + ".svg"), &error))
            return failWith(r, error);
        r.files << dir.filePath(base + ".svg");
        if (!writeTemplatePdf(layout, dir.filePath(base + ".pdf"), &error))
            return failWith(r, error);
        r.files << dir.filePath(base + ".pdf");
        if (options.dxf) {
            if (!writeTemplateDxf(layout, dir.filePath(base + ".dxf"), &error))
                return failWith(r, error);
            r.files << dir.filePath(base + ".dxf");
        }
    }
    return true;
}

/// The three views of the summary rendered into `tmp` (each may fail alone: then the page says
/// so, and a warning).
void renderViews(const model::Document& document, const QTemporaryDir& tmp, Steps& steps,
                 SummaryInput& summary, BuildSheetWriteResult& r) {
    const views::CameraPreset presets[] = {views::CameraPreset::Iso, views::CameraPreset::Front,
                                           views::CameraPreset::Top};
    const QSize sizes[] = {QSize(1600, 840), QSize(900, 620), QSize(900, 620)};
    for (int i = 0; i < 3; ++i) {
        steps.report(QStringLiteral("view %1").arg(views::cameraPresetName(presets[i])));
        views::OffscreenRenderRequest request;
        request.outputPng = tmp.filePath(QStringLiteral("view-%1.png").arg(i));
        request.size = sizes[i];
        request.view = presets[i];
        request.document = &document;
        QString error;
        if (!views::renderToPng(request, &error)) {
            summary.images.clear();
            summary.renderProblem = error;
            break;
        }
        summary.images << request.outputPng;
    }
    if (!summary.renderProblem.isEmpty())
        r.warnings << QStringLiteral("summary.pdf without views: %1").arg(summary.renderProblem);
}

/// summary.pdf: the views first, then the page.
bool writeSummaryFile(const model::Document& document, const BuildSheetWriteOptions& options,
                      const QString& physicsLine, const QDir& dir, Steps& steps,
                      BuildSheetWriteResult& r) {
    SummaryInput summary;
    summary.sheet = &r.sheet;
    summary.source = options.sourceName.isEmpty() ? QStringLiteral("untitled") : options.sourceName;
    summary.physicsLine = physicsLine;
    QTemporaryDir tmp;
    if (!options.renderViews)
        summary.renderProblem = QStringLiteral("left out (--no-views)");
    else if (!tmp.isValid())
        summary.renderProblem = QStringLiteral("no temporary folder");
    else
        renderViews(document, tmp, steps, summary, r);
    steps.report(QStringLiteral("summary.pdf"));
    const QString path = dir.filePath(QStringLiteral("summary.pdf"));
    summary.files = r.files;
    summary.files << path;
    QString error;
    if (!writeSummary(summary, path, &error))
        return failWith(r, error);
    r.files << path;
    return true;
}

} // namespace

QString csvCell(const QString& text) {
    // A number as written by QString::number or typed by hand: optional sign, digits, an optional
    // fraction and exponent. Anything else is text.
    static const QRegularExpression plainNumber(QRegularExpression::anchoredPattern(
        QStringLiteral("[+-]?([0-9]+\\.?[0-9]*|\\.[0-9]+)([eE][+-]?[0-9]+)?")));
    const bool formulaLike = !text.isEmpty() && QStringLiteral("=+-@\t\r").contains(text.front()) &&
                             !plainNumber.match(text).hasMatch();
    const QString cell = formulaLike ? QLatin1Char('\'') + text : text;
    if (!formulaLike && !cell.contains(QLatin1Char(',')) && !cell.contains(QLatin1Char('"')) &&
        !cell.contains(QLatin1Char('\n')) && !cell.contains(QLatin1Char('\r')))
        return cell;
    QString q = cell;
    q.replace(QLatin1String("\""), QLatin1String("\"\""));
    return QLatin1Char('"') + q + QLatin1Char('"');
}

QString templateBaseName(const model::BuildSheet& sheet, model::HoopId hoop) {
    auto reduce = [](const model::BuildSheetHoop& h) {
        QString s = h.name;
        s.replace(QRegularExpression(QStringLiteral("[^A-Za-z0-9_-]+")), QStringLiteral("_"));
        s.remove(QRegularExpression(QStringLiteral("^_+|_+$")));
        if (s.isEmpty())
            s = QStringLiteral("hoop-%1").arg(h.id.value);
        return s.left(60);
    };
    const model::BuildSheetHoop* self = sheet.hoop(hoop);
    if (!self)
        return QStringLiteral("hoop-%1").arg(hoop.value);
    const QString base = reduce(*self);
    int same = 0;
    for (const model::BuildSheetHoop& h : sheet.hoops)
        if (reduce(h).compare(base, Qt::CaseInsensitive) == 0)
            ++same;
    return same > 1 ? QStringLiteral("%1-%2").arg(base).arg(hoop.value) : base;
}

bool writeBuildSheet(const model::Document& document, const QString& folder,
                     const BuildSheetWriteOptions& options, BuildSheetWriteResult* result,
                     const BuildSheetProgress& progress) {
    BuildSheetWriteResult local;
    BuildSheetWriteResult& r = result ? *result : local;
    r = BuildSheetWriteResult{};
    if (!checkOptions(options, r) || !prepareFolder(folder, r))
        return false;
    const QDir dir(folder);
    Steps steps{progress, 9 + int(document.hoops().size()) + (options.renderViews ? 3 : 0)};
    QString physicsLine;
    if (!computeSheet(document, options, steps, r, &physicsLine))
        return false;
    for (const CsvTable& table : csvTables())
        if (!writeCsvTable(table, dir, steps, options, r))
            return false;
    if (!writeTemplates(dir, steps, options, r))
        return false;
    if (!writeSummaryFile(document, options, physicsLine, dir, steps, r))
        return false;
    steps.finish();
    return true;
}

} // namespace app
