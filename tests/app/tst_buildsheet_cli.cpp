// stringsculpt-cli buildsheet as a user runs it: every file written for every example, CSV rows
// matching the document, the SVG template's width in true mm, the PDF tiles' page size in points,
// the knot allowance and the stretch correction in strings.csv, and bad input (one-line errors).
// Issue #18: `--dxf` drilling templates read back with dxflib's reader (layers, units, one circle
// of the drill diameter per hole, the outline of the template's size), `--hole-diameter`.
#include <model/Document.h>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "CliProcess.h"

#include <algorithm>
#include <cmath>

namespace {

using clitest::Result;
using clitest::runCli;

bool isOneLine(const QString& text) {
    return !text.trimmed().isEmpty() && text.trimmed().count('\n') == 0;
}

/// A CSV file as rows of fields (RFC 4180 quoting), header first.
QList<QStringList> readCsv(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return {};
    const QString text = QString::fromUtf8(file.readAll());
    QList<QStringList> rows;
    QStringList row;
    QString field;
    bool quoted = false;
    for (int i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (quoted) {
            if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            row << field;
            field.clear();
        } else if (c == '\n') {
            row << field;
            rows << row;
            row.clear();
            field.clear();
        } else {
            field += c;
        }
    }
    if (!field.isEmpty() || !row.isEmpty())
        rows << (row << field);
    return rows;
}

int column(const QList<QStringList>& csv, const QString& name) {
    return csv.isEmpty() ? -1 : csv[0].indexOf(name);
}

QString examplesDir() {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples";
}

/// Pages of a template strip of `widthMm` tiled over A4 landscape (docs/BUILD_SHEETS.md):
/// 277 mm usable per page, neighbours overlapping by 10 mm.
int expectedPages(double widthMm) {
    return widthMm <= 277.0 ? 1 : 1 + int(std::ceil((widthMm - 277.0) / 267.0 - 1e-9));
}

/// What dxflib's reader finds in a template DXF.
struct DxfContents : DL_CreationAdapter {
    struct Circle {
        double x, y, r;
    };
    struct Polyline {
        QString layer;
        bool closed = false;
        std::vector<QPointF> points;
    };
    QStringList layers;
    int insUnits = -1;
    std::vector<Circle> holes;        // CIRCLEs on HOLES
    int circlesElsewhere = 0;         // CIRCLEs on any other layer
    std::vector<Polyline> polylines;  // every (LW)POLYLINE
    QMap<QString, int> linesPerLayer; // LINEs
    QMap<QString, QStringList> texts; // TEXTs per layer
    QString layer() { return QString::fromStdString(getAttributes().getLayer()); }

    void addLayer(const DL_LayerData& d) override { layers << QString::fromStdString(d.name); }
    void setVariableInt(const std::string& key, int value, int) override {
        if (key == "$INSUNITS")
            insUnits = value;
    }
    void addCircle(const DL_CircleData& d) override {
        if (layer() == QLatin1String("HOLES"))
            holes.push_back({d.cx, d.cy, d.radius});
        else
            ++circlesElsewhere;
    }
    void addPolyline(const DL_PolylineData& d) override {
        polylines.push_back({layer(), (d.flags & 1) != 0, {}});
    }
    void addVertex(const DL_VertexData& d) override {
        if (!polylines.empty())
            polylines.back().points.emplace_back(d.x, d.y);
    }
    void addLine(const DL_LineData&) override { ++linesPerLayer[layer()]; }
    void addText(const DL_TextData& d) override {
        texts[layer()] << QString::fromStdString(d.text);
    }
};

bool readDxf(const QString& path, DxfContents* contents) {
    DL_Dxf dxf;
    return dxf.in(QFile::encodeName(path).toStdString(), contents);
}

double perimeter(const std::vector<QPointF>& points, bool closed) {
    double length = 0.0;
    for (std::size_t i = 0; i + 1 < points.size() + (closed ? 1 : 0); ++i) {
        const QPointF d = points[(i + 1) % points.size()] - points[i];
        length += std::hypot(d.x(), d.y());
    }
    return length;
}

/// (x, radius) of each hole, in µm, sorted: what the template must show for it.
std::vector<std::pair<long, long>> holeMarks(const std::vector<std::pair<double, double>>& xr) {
    std::vector<std::pair<long, long>> marks;
    for (const auto& [x, r] : xr)
        marks.emplace_back(std::lround(x * 1000.0), std::lround(r * 1000.0));
    std::sort(marks.begin(), marks.end());
    return marks;
}

} // namespace

class TestBuildSheetCli : public QObject {
    Q_OBJECT
private slots:
    void writesEverythingForEveryExample_data();
    void writesEverythingForEveryExample();
    void summaryHasViewsUnderX();
    void knotAllowanceAndPhysics();
    void dxfTemplates_data();
    void dxfTemplates();
    void holeDiameterOption();
    void badInput_data();
    void badInput();

private:
    QTemporaryDir tmp_;
};

void TestBuildSheetCli::writesEverythingForEveryExample_data() {
    QTest::addColumn<QString>("file");
    for (const QString& f : QDir(examplesDir()).entryList({"*.sculpt"}, QDir::Files, QDir::Name))
        QTest::newRow(qPrintable(f)) << QDir(examplesDir()).filePath(f);
}

void TestBuildSheetCli::writesEverythingForEveryExample() {
    QFETCH(QString, file);
    const QString out = tmp_.filePath(QFileInfo(file).completeBaseName());
    const Result r = runCli({"buildsheet", file, "--out", out, "--no-views"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(r.out.startsWith("wrote "));

    model::Document doc;
    QVERIFY(doc.load(file));
    for (const char* name : {"hoops.csv", "holes.csv", "strings.csv", "threading.csv", "hooks.csv",
                             "totals.csv", "summary.pdf"})
        QVERIFY2(QFileInfo(QDir(out).filePath(name)).size() > 0, name);

    // hoops.csv: one row per hoop, naming its templates.
    const auto hoops = readCsv(QDir(out).filePath("hoops.csv"));
    QCOMPARE(hoops.size() - 1, int(doc.hoops().size()));
    const int idCol = column(hoops, "hoop_id"), lenCol = column(hoops, "centreline_length_mm");
    const int svgCol = column(hoops, "template_svg"), pdfCol = column(hoops, "template_pdf");
    QVERIFY(idCol >= 0 && lenCol >= 0 && svgCol >= 0 && pdfCol >= 0);
    for (int i = 1; i < hoops.size(); ++i) {
        const model::HoopId id(hoops[i][idCol].toULongLong());
        QVERIFY(doc.hoop(id));
        if (doc.hoop(id)->shape.isMesh()) { // a mesh part: listed, no holes, no template
            QCOMPARE(hoops[i][column(hoops, "closed")], QStringLiteral("mesh part"));
            QVERIFY(hoops[i][svgCol].isEmpty() && hoops[i][pdfCol].isEmpty());
            QVERIFY(doc.sectorsOf(id).empty());
            continue;
        }
        const double length = doc.solid(id).length();
        QVERIFY(std::abs(hoops[i][lenCol].toDouble() - length) < 1e-3);

        // The SVG: width and viewBox in true mm = centreline length + 2 x 15 mm margin.
        QFile svg(QDir(out).filePath(hoops[i][svgCol]));
        QVERIFY2(svg.open(QIODevice::ReadOnly), qPrintable(svg.fileName()));
        const QString head = QString::fromUtf8(svg.read(2000));
        const auto m =
            QRegularExpression(
                R"re(<svg [^>]*width="([0-9.]+)mm" height="([0-9.]+)mm" viewBox="0 0 ([0-9.]+) ([0-9.]+)")re")
                .match(head);
        QVERIFY2(m.hasMatch(), qPrintable(head.left(300)));
        const double width = m.captured(1).toDouble();
        QVERIFY2(std::abs(width - (length + 30.0)) < 1e-3,
                 qPrintable(QString("%1 vs %2").arg(width).arg(length)));
        QCOMPARE(m.captured(3).toDouble(), width);
        QCOMPARE(m.captured(4).toDouble(), m.captured(2).toDouble());
        const QString body = head + QString::fromUtf8(svg.readAll());
        QVERIFY(body.contains("DATUM"));
        QVERIFY(body.contains("100 mm scale bar"));
        // One hole mark (circle) per hole of the hoop.
        int holes = 0;
        for (model::SectorId s : doc.sectorsOf(id))
            holes += int(doc.localAnchorPoints(s).size());
        QCOMPARE(int(body.count("<circle ")), holes);

        // The PDF: A4 landscape tiles (297 x 210 mm = 841.89 x 595.28 pt), as many as the strip
        // needs.
        QFile pdf(QDir(out).filePath(hoops[i][pdfCol]));
        QVERIFY(pdf.open(QIODevice::ReadOnly));
        const QByteArray bytes = pdf.readAll();
        QVERIFY(bytes.startsWith("%PDF"));
        int pages = 0;
        for (const auto& box : QRegularExpression(R"(/MediaBox \[\s*0 0 ([0-9.]+) ([0-9.]+)\s*\])")
                                   .globalMatch(QString::fromLatin1(bytes))) {
            ++pages;
            QVERIFY(std::abs(box.captured(1).toDouble() - 297.0 / 25.4 * 72.0) < 1.0);
            QVERIFY(std::abs(box.captured(2).toDouble() - 210.0 / 25.4 * 72.0) < 1.0);
        }
        QCOMPARE(pages, expectedPages(width));
    }

    // holes.csv: one row per hole; strings.csv one per string; hooks.csv one per hook.
    int holes = 0;
    for (const model::Sector& s : doc.sectors())
        holes += s.anchorCount;
    QCOMPARE(readCsv(QDir(out).filePath("holes.csv")).size() - 1, holes);
    const auto strings = readCsv(QDir(out).filePath("strings.csv"));
    QCOMPARE(strings.size() - 1, doc.stringCount());
    QCOMPARE(readCsv(QDir(out).filePath("hooks.csv")).size() - 1, int(doc.hooks().size()));
    for (const auto& row : strings)
        QCOMPARE(row.size(), strings[0].size());

    // threading.csv: every string exactly once (plus runs between trails).
    const auto threading = readCsv(QDir(out).filePath("threading.csv"));
    const int kind = column(threading, "kind"), sid = column(threading, "stringing_id"),
              str = column(threading, "string");
    QSet<QString> seen;
    int stringRows = 0;
    for (int i = 1; i < threading.size(); ++i)
        if (threading[i][kind] == "string") {
            ++stringRows;
            seen.insert(threading[i][sid] + "/" + threading[i][str]);
        } else {
            QCOMPARE(threading[i][kind], QString("run"));
        }
    QCOMPARE(stringRows, doc.stringCount());
    QCOMPARE(int(seen.size()), doc.stringCount());

    // totals.csv: the strings of all colours add up to the document's strings and length.
    const auto totals = readCsv(QDir(out).filePath("totals.csv"));
    int n = 0;
    double designM = 0.0;
    for (int i = 1; i < totals.size(); ++i) {
        if (totals[i][0] == "hooks")
            continue;
        n += totals[i][column(totals, "strings")].toInt();
        designM += totals[i][column(totals, "design_length_m")].toDouble();
    }
    QCOMPARE(n, doc.stringCount());
    QVERIFY(std::abs(designM - doc.totalStringLength() / 1000.0) <
            1e-3 * std::max<int>(1, int(totals.size())));
}

void TestBuildSheetCli::summaryHasViewsUnderX() {
    const QString out = tmp_.filePath("with-views");
    const Result r = runCli({"buildsheet", examplesDir() + "/hyperboloid.sculpt", "--out", out});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QFile pdf(QDir(out).filePath("summary.pdf"));
    QVERIFY(pdf.open(QIODevice::ReadOnly));
    const QByteArray bytes = pdf.readAll();
    QVERIFY(bytes.startsWith("%PDF"));
    if (qEnvironmentVariableIsEmpty("DISPLAY")) {
        // Without X the views are left out with a one-line warning, and the rest is still written.
        QVERIFY(r.err.contains("without views"));
    } else {
        QVERIFY2(r.err.trimmed().isEmpty(), qPrintable(r.err));
        QVERIFY(bytes.contains("/Subtype /Image"));
    }
}

void TestBuildSheetCli::knotAllowanceAndPhysics() {
    const QString file = examplesDir() + "/hyperboloid.sculpt";
    const QString plain = tmp_.filePath("allowance");
    Result r = runCli({"buildsheet", file, "--out", plain, "--no-views", "--knot-allowance", "50"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    auto strings = readCsv(QDir(plain).filePath("strings.csv"));
    const int design = column(strings, "design_length_mm"), cut = column(strings, "cut_length_mm"),
              tension = column(strings, "tension_n"), ea = column(strings, "ea_n");
    QVERIFY(design >= 0 && cut >= 0 && tension >= 0 && ea >= 0);
    for (int i = 1; i < strings.size(); ++i) {
        QVERIFY(strings[i][tension].isEmpty());
        QVERIFY(std::abs(strings[i][cut].toDouble() - (strings[i][design].toDouble() + 100.0)) <
                2e-3);
    }

    const QString physics = tmp_.filePath("physics");
    r = runCli({"buildsheet", file, "--out", physics, "--no-views", "--with-physics"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(r.out.contains("stretch-corrected"));
    strings = readCsv(QDir(physics).filePath("strings.csv"));
    int tensioned = 0;
    for (int i = 1; i < strings.size(); ++i) {
        QVERIFY(!strings[i][tension].isEmpty());
        const double t = strings[i][tension].toDouble();
        const double expected =
            strings[i][design].toDouble() / (1.0 + std::max(0.0, t) / strings[i][ea].toDouble()) +
            60.0;
        QVERIFY(std::abs(strings[i][cut].toDouble() - expected) < 2e-3);
        if (t > 0)
            ++tensioned;
    }
    QVERIFY(tensioned > 0);
}

void TestBuildSheetCli::dxfTemplates_data() {
    QTest::addColumn<QString>("file");
    for (const char* f : {"hyperboloid.sculpt", "gabo_s.sculpt", "freehand.sculpt",
                          "mesh_part.sculpt", "tensegrity_prism4.sculpt"})
        QTest::newRow(f) << examplesDir() + "/" + f;
}

void TestBuildSheetCli::dxfTemplates() {
    QFETCH(QString, file);
    const QString out = tmp_.filePath("dxf-" + QFileInfo(file).completeBaseName());
    const Result r = runCli({"buildsheet", file, "--out", out, "--no-views", "--dxf"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    model::Document doc;
    QVERIFY(doc.load(file));

    const auto hoops = readCsv(QDir(out).filePath("hoops.csv"));
    const auto holes = readCsv(QDir(out).filePath("holes.csv"));
    const int dxfCol = column(hoops, "template_dxf"), svgCol = column(hoops, "template_svg"),
              idCol = column(hoops, "hoop_id"), lenCol = column(hoops, "centreline_length_mm");
    const int holeHoop = column(holes, "hoop_id"), arc = column(holes, "arc_length_mm"),
              diameter = column(holes, "hole_diameter_mm"), sectorCol = column(holes, "sector_id");
    QVERIFY(dxfCol >= 0 && svgCol >= 0 && holeHoop >= 0 && arc >= 0 && diameter >= 0);
    int templates = 0;
    for (int i = 1; i < hoops.size(); ++i) {
        const model::HoopId id(hoops[i][idCol].toULongLong());
        if (doc.hoop(id)->shape.isMesh()) { // no template, so no DXF either
            QVERIFY(hoops[i][dxfCol].isEmpty());
            continue;
        }
        ++templates;
        QCOMPARE(hoops[i][dxfCol], QFileInfo(hoops[i][svgCol]).completeBaseName() + ".dxf");
        DxfContents dxf;
        QVERIFY2(readDxf(QDir(out).filePath(hoops[i][dxfCol]), &dxf), qPrintable(hoops[i][dxfCol]));

        // True millimetres, the layers a laser cutter's software sorts by.
        QCOMPARE(dxf.insUnits, 4);
        for (const char* layer : {"OUTLINE", "HOLES", "CENTRELINE", "MARKINGS", "LABELS"})
            QVERIFY2(dxf.layers.contains(layer), layer);

        // The outline: one closed rectangle of the template's size, the SVG's width and height.
        QFile svg(QDir(out).filePath(hoops[i][svgCol]));
        QVERIFY(svg.open(QIODevice::ReadOnly));
        const auto m = QRegularExpression(R"re(width="([0-9.]+)mm" height="([0-9.]+)mm")re")
                           .match(QString::fromUtf8(svg.read(2000)));
        QVERIFY(m.hasMatch());
        const double width = m.captured(1).toDouble(), height = m.captured(2).toDouble();
        QVERIFY(std::abs(width - (hoops[i][lenCol].toDouble() + 30.0)) < 2e-3);
        std::vector<const DxfContents::Polyline*> outline;
        for (const auto& p : dxf.polylines)
            if (p.layer == "OUTLINE")
                outline.push_back(&p);
        QCOMPARE(int(outline.size()), 1);
        QVERIFY(outline[0]->closed);
        QCOMPARE(int(outline[0]->points.size()), 4);
        QVERIFY2(std::abs(perimeter(outline[0]->points, true) - 2 * (width + height)) < 2e-3,
                 qPrintable(QString("%1 vs %2")
                                .arg(perimeter(outline[0]->points, true))
                                .arg(2 * (width + height))));
        QRectF box;
        for (const QPointF& p : outline[0]->points)
            box = box.united(QRectF(p, QSizeF(1e-9, 1e-9)));
        QVERIFY(std::abs(box.left()) < 1e-6 && std::abs(box.top()) < 1e-6);
        QVERIFY(std::abs(box.right() - width) < 2e-3 && std::abs(box.bottom() - height) < 2e-3);

        // One circle per hole of this hoop, at its arc length from the datum (15 mm from the
        // left edge), radius = its drill diameter / 2 (holes.csv), inside the outline.
        std::vector<std::pair<double, double>> expected, found;
        int sectorHoles = 0;
        for (model::SectorId s : doc.sectorsOf(id))
            sectorHoles += int(doc.localAnchorPoints(s).size());
        for (int k = 1; k < holes.size(); ++k)
            if (holes[k][holeHoop] == hoops[i][idCol])
                expected.emplace_back(15.0 + holes[k][arc].toDouble(),
                                      0.5 * holes[k][diameter].toDouble());
        QCOMPARE(int(expected.size()), sectorHoles);
        QCOMPARE(int(dxf.holes.size()), sectorHoles);
        QCOMPARE(dxf.circlesElsewhere, 0);
        for (const auto& c : dxf.holes) {
            found.emplace_back(c.x, c.r);
            QVERIFY(c.x > 0 && c.x < width && c.y > 0 && c.y < height);
        }
        // holes.csv rounds to 1 µm (arc length) and 10 µm (diameter): compare at that.
        auto a = holeMarks(expected), b = holeMarks(found);
        for (std::size_t k = 0; k < a.size(); ++k) {
            QVERIFY2(std::abs(a[k].first - b[k].first) <= 2 &&
                         std::abs(a[k].second - b[k].second) <= 6,
                     qPrintable(QString("hole %1: %2/%3 vs %4/%5")
                                    .arg(k)
                                    .arg(a[k].first)
                                    .arg(a[k].second)
                                    .arg(b[k].first)
                                    .arg(b[k].second)));
        }
        // The default drill: the thickest string through the sector + 0.5 mm, 1 mm unused.
        for (int k = 1; k < holes.size(); ++k) {
            if (holes[k][holeHoop] != hoops[i][idCol])
                continue;
            const model::SectorId sid(holes[k][sectorCol].toULongLong());
            double thickest = 0.0;
            for (const model::Stringing& st : doc.stringings())
                if (st.from == sid || st.to == sid)
                    thickest = std::max(thickest, st.material.diameterMm);
            QCOMPARE(holes[k][diameter],
                     QString::number(thickest > 0 ? thickest + 0.5 : 1.0, 'f', 2));
        }
        // Centre marks: a cross-hair (2 lines) per hole plus the datum and end lines.
        QCOMPARE(dxf.linesPerLayer.value("CENTRELINE"), 2 * sectorHoles + 2);
        QVERIFY(dxf.linesPerLayer.value("MARKINGS") > 10); // ruler, scale bar
        const QString labels = dxf.texts.value("LABELS").join('\n');
        QVERIFY(labels.contains("DATUM"));
        QVERIFY(labels.contains("Drilling template: "));
        QVERIFY(labels.contains("100 mm scale bar") || labels.contains(" mm scale bar"));
        QVERIFY(dxf.texts.size() == 1); // every text on LABELS
        // ASCII only: the degree and diameter signs as AutoCAD's %%d and %%c, the rest \U+XXXX.
        if (!doc.sectorsOf(id).empty())
            QVERIFY(labels.contains("%%d") && labels.contains(" holes %%c"));
        QVERIFY(labels.contains("\\U+2014")); // the title's dash
        QFile raw(QDir(out).filePath(hoops[i][dxfCol]));
        QVERIFY(raw.open(QIODevice::ReadOnly));
        const QByteArray bytes = raw.readAll();
        QVERIFY(std::all_of(bytes.begin(), bytes.end(),
                            [](char c) { return static_cast<unsigned char>(c) < 0x80; }));
    }
    QCOMPARE(int(QDir(out).entryList({"*.dxf"}, QDir::Files).size()), templates);
    QVERIFY(QDir(out).entryList({".template-*"}, QDir::Files | QDir::Hidden).isEmpty());
}

void TestBuildSheetCli::holeDiameterOption() {
    const QString file = examplesDir() + "/hyperboloid.sculpt";
    const QString out = tmp_.filePath("hole-diameter");
    Result r =
        runCli({"buildsheet", file, "--out", out, "--no-views", "--dxf", "--hole-diameter", "3.5"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    const auto holes = readCsv(QDir(out).filePath("holes.csv"));
    const int diameter = column(holes, "hole_diameter_mm");
    QVERIFY(holes.size() > 10 && diameter >= 0);
    for (int k = 1; k < holes.size(); ++k)
        QCOMPARE(holes[k][diameter], QString("3.50"));
    const QStringList dxfs = QDir(out).entryList({"*.dxf"}, QDir::Files);
    QVERIFY(!dxfs.isEmpty());
    int circles = 0;
    for (const QString& name : dxfs) {
        DxfContents dxf;
        QVERIFY(readDxf(QDir(out).filePath(name), &dxf));
        for (const auto& c : dxf.holes)
            QVERIFY(std::abs(c.r - 1.75) < 1e-9);
        circles += int(dxf.holes.size());
    }
    QCOMPARE(circles, holes.size() - 1);
    // The SVG draws the same circles.
    const QStringList svgs = QDir(out).entryList({"*.svg"}, QDir::Files);
    QFile svg(QDir(out).filePath(svgs.value(0)));
    QVERIFY(svg.open(QIODevice::ReadOnly));
    const QString text = QString::fromUtf8(svg.readAll());
    int svgCircles = 0;
    for (const auto& c :
         QRegularExpression(R"re(<circle [^>]* r="([0-9.]+)")re").globalMatch(text)) {
        QCOMPARE(c.captured(1), QString("1.750"));
        ++svgCircles;
    }
    QVERIFY(svgCircles > 0);

    // Without --dxf no DXF is written and hoops.csv says so.
    const QString plain = tmp_.filePath("no-dxf");
    r = runCli({"buildsheet", file, "--out", plain, "--no-views"});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(QDir(plain).entryList({"*.dxf"}, QDir::Files).isEmpty());
    const auto hoops = readCsv(QDir(plain).filePath("hoops.csv"));
    for (int i = 1; i < hoops.size(); ++i)
        QVERIFY(hoops[i][column(hoops, "template_dxf")].isEmpty());
}

void TestBuildSheetCli::badInput_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<int>("exitCode");
    QTest::addColumn<QString>("message");
    const QString good = examplesDir() + "/hyperboloid.sculpt";
    const QString out = tmp_.filePath("bad-out");
    QFile malformed(tmp_.filePath("malformed.sculpt"));
    malformed.open(QIODevice::WriteOnly);
    malformed.write("{ \"format\": \"stringsculpt\", \"hoops\": [ { \"curve\": 3 ");
    malformed.close();
    QFile plainFile(tmp_.filePath("a-file"));
    plainFile.open(QIODevice::WriteOnly);
    plainFile.write("x");
    plainFile.close();
    QTest::newRow("no file") << QStringList{"buildsheet", "--out", out} << 2 << "FILE is required";
    QTest::newRow("no out") << QStringList{"buildsheet", good} << 2 << "--out DIR is required";
    QTest::newRow("missing file") << QStringList{"buildsheet", tmp_.filePath("nope.sculpt"),
                                                 "--out", out}
                                  << 2 << "no such file";
    QTest::newRow("malformed") << QStringList{"buildsheet", malformed.fileName(), "--out", out} << 2
                               << "cannot open";
    QTest::newRow("out is a file")
        << QStringList{"buildsheet", good, "--out", plainFile.fileName()} << 2 << "not a folder";
    QTest::newRow("out under a file")
        << QStringList{"buildsheet", good, "--out", plainFile.fileName() + "/sub"} << 2
        << "cannot create";
    QTest::newRow("bad allowance")
        << QStringList{"buildsheet", good, "--out", out, "--knot-allowance", "-3"} << 2
        << "--knot-allowance";
    QTest::newRow("allowance text")
        << QStringList{"buildsheet", good, "--out", out, "--knot-allowance", "lots"} << 2
        << "--knot-allowance";
    QTest::newRow("hole diameter zero")
        << QStringList{"buildsheet", good, "--out", out, "--hole-diameter", "0"} << 2
        << "--hole-diameter";
    QTest::newRow("hole diameter text")
        << QStringList{"buildsheet", good, "--out", out, "--dxf", "--hole-diameter", "wide"} << 2
        << "--hole-diameter";
    QTest::newRow("unknown option")
        << QStringList{"buildsheet", good, "--out", out, "--frobnicate"} << 2 << "unknown option";
}

void TestBuildSheetCli::badInput() {
    QFETCH(QStringList, args);
    QFETCH(int, exitCode);
    QFETCH(QString, message);
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, exitCode);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    // One of the CLI's three wordings: bad usage, a file that cannot be loaded, the rest.
    QVERIFY2(r.err.startsWith("usage: stringsculpt-cli buildsheet FILE --out DIR") ||
                 r.err.startsWith(args.value(1) + ": cannot open: ") ||
                 r.err.startsWith("stringsculpt-cli buildsheet: "),
             qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(tmp_.filePath("bad-out/holes.csv")));
}

QTEST_GUILESS_MAIN(TestBuildSheetCli)
#include "tst_buildsheet_cli.moc"
