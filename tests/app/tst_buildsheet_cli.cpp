// stringsculpt-cli buildsheet as a user runs it: every file written for every example, CSV rows
// matching the document, the SVG template's width in true mm, the PDF tiles' page size in points,
// the knot allowance and the stretch correction in strings.csv, and bad input (one-line errors).
#include <model/Document.h>

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "CliProcess.h"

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

} // namespace

class TestBuildSheetCli : public QObject {
    Q_OBJECT
private slots:
    void writesEverythingForEveryExample_data();
    void writesEverythingForEveryExample();
    void summaryHasViewsUnderX();
    void knotAllowanceAndPhysics();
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
