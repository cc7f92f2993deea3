// stringsculpt-cli export and meshinfo as a user runs them: exit codes 0 / 1 / 2, one-line errors,
// files written, and meshinfo's figures for an exported example.
#include "InterchangeTestSupport.h"

#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QtTest>

#include "CliProcess.h"

using namespace testsupport;

namespace {

using clitest::Result;
using clitest::runCli;

QString example(const QString& name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + name;
}

/// "key: value" from meshinfo's output.
QString field(const QString& out, const QString& key) {
    const QRegularExpression re(QStringLiteral("^%1: (.*)$").arg(QRegularExpression::escape(key)),
                                QRegularExpression::MultilineOption);
    const auto m = re.match(out);
    return m.hasMatch() ? m.captured(1).trimmed() : QString();
}

} // namespace

class TestInterchangeCli : public QObject {
    Q_OBJECT
private slots:
    void helpListsCommands();
    void exportEachFormat_data();
    void exportEachFormat();
    void exportErrors_data();
    void exportErrors();
    void exportUnwritableIsFailure();
    void meshinfoOfExportedStl();
    void meshinfoUnitsAndErrors();
    void importGlbIsMetresAndSizeIsWarned();
    void upOptionInHelpAndFiles();

private:
    QTemporaryDir tmp_;
};

void TestInterchangeCli::helpListsCommands() {
    const Result r = runCli({QStringLiteral("--help")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY(r.out.contains(QStringLiteral("export FILE --out PATH")));
    QVERIFY(r.out.contains(QStringLiteral("meshinfo FILE")));
    const Result usage = runCli({QStringLiteral("export")});
    QCOMPARE(usage.exitCode, 2);
    QVERIFY(isOneLine(usage.err));
}

void TestInterchangeCli::exportEachFormat_data() {
    QTest::addColumn<QString>("example");
    QTest::addColumn<QStringList>("extra");
    QTest::addColumn<QString>("file");
    QTest::newRow("obj") << "hyperboloid.sculpt" << QStringList{} << "h.obj";
    QTest::newRow("obj lines") << "gabo_s.sculpt" << QStringList{"--strings", "lines"} << "g.obj";
    QTest::newRow("stl --format") << "tensegrity_demo.sculpt" << QStringList{"--format", "stl"}
                                  << "t.mesh";
    QTest::newRow("ply none") << "freehand.sculpt" << QStringList{"--strings", "none"} << "f.ply";
    QTest::newRow("glb") << "reversible_pair.sculpt" << QStringList{} << "r.glb";
    QTest::newRow("3ds scaled") << "stable_hanging_pair.sculpt" << QStringList{"--scale", "0.1"}
                                << "s.3ds";
    QTest::newRow("x3d") << "cannot_hang_as_drawn.sculpt" << QStringList{"--strings", "tubes"}
                         << "c.x3d";
    QTest::newRow("step holes") << "gabo_s.sculpt" << QStringList{"--holes"} << "g.step";
    QTest::newRow("stp --format") << "freehand.sculpt" << QStringList{"--format", "stp"} << "f.cad";
}

void TestInterchangeCli::exportEachFormat() {
    QFETCH(QString, example);
    QFETCH(QStringList, extra);
    QFETCH(QString, file);
    const QString out = tmp_.filePath(file);
    const Result r = runCli(
        QStringList{QStringLiteral("export"), ::example(example), QStringLiteral("--out"), out} +
        extra);
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(QFileInfo(out).size() > 100);
    if (file.endsWith(QLatin1String(".obj")))
        QVERIFY(QFileInfo::exists(out.chopped(4) + QStringLiteral(".mtl")));
    if (extra.contains(QStringLiteral("lines")))
        QVERIFY(readFile(out).contains("\nl "));
    if (file.endsWith(QLatin1String(".step")) || file.endsWith(QLatin1String(".cad")))
        QVERIFY(readFile(out).startsWith("ISO-10303-21;"));
}

void TestInterchangeCli::exportErrors_data() {
    QTest::addColumn<QStringList>("args");
    QTest::addColumn<QString>("message");
    const QString sculpt = example(QStringLiteral("hyperboloid.sculpt"));
    const QString out = tmp_.filePath(QStringLiteral("e.obj"));
    QTest::newRow("no --out") << QStringList{"export", sculpt} << "usage";
    QTest::newRow("unknown format")
        << QStringList{"export", sculpt, "--out", out, "--format", "docx"}
        << "unknown format 'docx'";
    QTest::newRow("unknown extension")
        << QStringList{"export", sculpt, "--out", tmp_.filePath("e.docx")}
        << "cannot tell the format";
    QTest::newRow("lines in stl") << QStringList{"export",    sculpt,
                                                 "--out",     tmp_.filePath("e.stl"),
                                                 "--strings", "lines"}
                                  << "cannot hold lines";
    QTest::newRow("bad strings") << QStringList{"export", sculpt,      "--out",
                                                out,      "--strings", "ropes"}
                                 << "tubes, lines or none";
    QTest::newRow("bad scale") << QStringList{"export", sculpt, "--out", out, "--scale", "-2"}
                               << "positive number";
    QTest::newRow("bad up") << QStringList{"export", sculpt, "--out", out, "--up", "x"}
                            << "--up takes y or z, not 'x'";
    QTest::newRow("up z in glb") << QStringList{"export", sculpt, "--out", tmp_.filePath("e.glb"),
                                                "--up",   "z"}
                                 << "OBJ, STL and PLY only";
    QTest::newRow("holes in obj") << QStringList{"export", sculpt, "--out", out, "--holes"}
                                  << "STEP files only";
    QTest::newRow("hole diameter without holes")
        << QStringList{"export", sculpt, "--out", tmp_.filePath("e.step"), "--hole-diameter", "2"}
        << "--hole-diameter needs --holes";
    QTest::newRow("bad hole diameter")
        << QStringList{"export",          sculpt, "--out", tmp_.filePath("e.step"), "--holes",
                       "--hole-diameter", "0"}
        << "0.1..100";
    QTest::newRow("step scaled") << QStringList{"export",  sculpt, "--out", tmp_.filePath("e.step"),
                                                "--scale", "0.001"}
                                 << "millimetres";
    QTest::newRow("missing file") << QStringList{"export", tmp_.filePath("absent.sculpt"), "--out",
                                                 out}
                                  << "absent.sculpt";
    QTest::newRow("not a sculpture")
        << QStringList{"export", qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/README.md",
                       "--out", out}
        << "README.md";
}

void TestInterchangeCli::exportErrors() {
    QFETCH(QStringList, args);
    QFETCH(QString, message);
    const Result r = runCli(args);
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    QVERIFY2(r.err.contains(message), qPrintable(r.err));
    QVERIFY(!QFileInfo::exists(tmp_.filePath(QStringLiteral("e.obj"))));
}

void TestInterchangeCli::exportUnwritableIsFailure() {
    const QString out = tmp_.filePath(QStringLiteral("no/such/folder/x.stl"));
    const Result r =
        runCli({QStringLiteral("export"), example(QStringLiteral("hyperboloid.sculpt")),
                QStringLiteral("--out"), out});
    QCOMPARE(r.exitCode, 1);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    QVERIFY(r.err.contains(QStringLiteral("does not exist")));
}

void TestInterchangeCli::meshinfoOfExportedStl() {
    const QString stl = tmp_.filePath(QStringLiteral("info.stl"));
    Result r =
        runCli({QStringLiteral("export"), example(QStringLiteral("hyperboloid.sculpt")),
                QStringLiteral("--out"), stl, QStringLiteral("--strings"), QStringLiteral("none")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    r = runCli({QStringLiteral("meshinfo"), stl});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    // Two closed hoops: closed, oriented, a positive volume.
    QVERIFY(field(r.out, QStringLiteral("triangles")).toLongLong() > 1000);
    QCOMPARE(field(r.out, QStringLiteral("closed")), QStringLiteral("yes"));
    QCOMPARE(field(r.out, QStringLiteral("consistently oriented")), QStringLiteral("yes"));
    const double volume = field(r.out, QStringLiteral("volume (mm^3)")).toDouble();
    QVERIFY(volume > 1000.0);
    QCOMPARE(field(r.out, QStringLiteral("bounds min (mm)")).split(' ').size(), 3);

    // The same file read as centimetres: 1000 times the volume.
    const Result cm =
        runCli({QStringLiteral("meshinfo"), stl, QStringLiteral("--units"), QStringLiteral("cm")});
    QCOMPARE(cm.exitCode, 0);
    const double volumeCm = field(cm.out, QStringLiteral("volume (mm^3)")).toDouble();
    QVERIFY2(std::abs(volumeCm / volume - 1000.0) < 0.01, qPrintable(cm.out));

    // An open mesh: reported, not refused.
    const QString open = tmp_.filePath(QStringLiteral("open.obj"));
    QVERIFY(writeFile(open, "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"));
    const Result o = runCli({QStringLiteral("meshinfo"), open});
    QCOMPARE(o.exitCode, 0);
    QVERIFY2(field(o.out, QStringLiteral("closed")).startsWith(QStringLiteral("no (3 open edges")),
             qPrintable(o.out));
}

void TestInterchangeCli::meshinfoUnitsAndErrors() {
    Result r = runCli({QStringLiteral("meshinfo"), tmp_.filePath(QStringLiteral("absent.stl"))});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(isOneLine(r.err));
    QVERIFY(r.err.contains(QStringLiteral("no such file")));
    r = runCli({QStringLiteral("meshinfo"), example(QStringLiteral("hyperboloid.sculpt"))});
    QCOMPARE(r.exitCode, 2);
    QVERIFY2(isOneLine(r.err), qPrintable(r.err));
    r = runCli({QStringLiteral("meshinfo"), tmp_.filePath(QStringLiteral("x.stl")),
                QStringLiteral("--units"), QStringLiteral("parsec")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains(QStringLiteral("mm, cm, m or in")));
    r = runCli({QStringLiteral("meshinfo")});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains(QStringLiteral("usage")));
}

void TestInterchangeCli::importGlbIsMetresAndSizeIsWarned() {
    // Issue #18: `import b.glb --out r.sculpt` made the part 1000x too small, exit 0, no word.
    const QString sculpt = example(QStringLiteral("hyperboloid.sculpt"));
    const QString glb = tmp_.filePath(QStringLiteral("b.glb"));
    const QString stl = tmp_.filePath(QStringLiteral("b.stl"));
    for (const QString& out : {glb, stl}) {
        const Result r = runCli({QStringLiteral("export"), sculpt, QStringLiteral("--out"), out,
                                 QStringLiteral("--strings"), QStringLiteral("none")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    }
    const Result fromStl = runCli({QStringLiteral("meshinfo"), stl});
    const Result fromGlb = runCli({QStringLiteral("meshinfo"), glb});
    QCOMPARE(fromGlb.exitCode, 0);
    const double volume = field(fromStl.out, QStringLiteral("volume (mm^3)")).toDouble();
    QVERIFY(volume > 1000.0);
    QVERIFY2(std::abs(field(fromGlb.out, QStringLiteral("volume (mm^3)")).toDouble() / volume -
                      1.0) < 0.01,
             qPrintable(fromGlb.out));
    // The same bounds in mm (glb: y-up and metres in the file, z-up and mm here).
    QCOMPARE(field(fromGlb.out, QStringLiteral("bounds max (mm)")).split(' ').size(), 3);
    for (int k = 0; k < 3; ++k)
        QVERIFY2(
            std::abs(
                field(fromGlb.out, QStringLiteral("bounds max (mm)")).split(' ')[k].toDouble() -
                field(fromStl.out, QStringLiteral("bounds max (mm)")).split(' ')[k].toDouble()) <
                0.5,
            qPrintable(fromGlb.out));

    const QString result = tmp_.filePath(QStringLiteral("r.sculpt"));
    Result r = runCli({QStringLiteral("import"), glb, QStringLiteral("--out"), result});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY2(!r.err.contains(QStringLiteral("--units")), qPrintable(r.err));
    const QRegularExpression cm3(QStringLiteral("([0-9.]+) cm³"));
    const auto m = cm3.match(r.out);
    QVERIFY2(m.hasMatch(), qPrintable(r.out));
    QVERIFY2(std::abs(m.captured(1).toDouble() * 1000.0 / volume - 1.0) < 0.01, qPrintable(r.out));
    // Told millimetres: imported (the user said so), with a warning that names --units.
    r = runCli({QStringLiteral("import"), glb, QStringLiteral("--units"), QStringLiteral("mm"),
                QStringLiteral("--out"), result});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.err.contains(QStringLiteral("--units")) &&
                 r.err.contains(QStringLiteral("smaller than 1 mm")),
             qPrintable(r.err));
    r = runCli({QStringLiteral("meshinfo"), glb, QStringLiteral("--units"), QStringLiteral("mm")});
    QCOMPARE(r.exitCode, 0);
    QVERIFY2(r.out.contains(QStringLiteral("--units")), qPrintable(r.out));
}

void TestInterchangeCli::upOptionInHelpAndFiles() {
    for (const char* command : {"export", "import", "meshinfo"}) {
        const Result help = runCli({QLatin1String(command), QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        QVERIFY2(help.out.contains(QStringLiteral("--up y|z")), qPrintable(help.out));
    }
    const Result help = runCli({QStringLiteral("export"), QStringLiteral("--help")});
    QVERIFY2(help.out.simplified().contains(QStringLiteral("obj y")) &&
                 help.out.simplified().contains(QStringLiteral("stl and ply z")),
             qPrintable(help.out));
    // A z-up OBJ read as z-up, a default (y-up) OBJ read as y-up: the same bounds.
    const QString sculpt = example(QStringLiteral("hyperboloid.sculpt"));
    const QString y = tmp_.filePath(QStringLiteral("y.obj"));
    const QString z = tmp_.filePath(QStringLiteral("z.obj"));
    Result r = runCli({QStringLiteral("export"), sculpt, QStringLiteral("--out"), y});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    r = runCli({QStringLiteral("export"), sculpt, QStringLiteral("--out"), z,
                QStringLiteral("--up"), QStringLiteral("z")});
    QVERIFY2(r.exitCode == 0, qPrintable(r.err));
    QVERIFY(readFile(y) != readFile(z));
    const Result ry = runCli({QStringLiteral("meshinfo"), y});
    const Result rz =
        runCli({QStringLiteral("meshinfo"), z, QStringLiteral("--up"), QStringLiteral("z")});
    const Result wrong = runCli({QStringLiteral("meshinfo"), z});
    QCOMPARE(ry.exitCode, 0);
    QCOMPARE(rz.exitCode, 0);
    QCOMPARE(field(ry.out, QStringLiteral("bounds max (mm)")),
             field(rz.out, QStringLiteral("bounds max (mm)")));
    QVERIFY(field(wrong.out, QStringLiteral("bounds max (mm)")) !=
            field(rz.out, QStringLiteral("bounds max (mm)")));
    r = runCli({QStringLiteral("import"), z, QStringLiteral("--up"), QStringLiteral("w"),
                QStringLiteral("--out"), tmp_.filePath(QStringLiteral("w.sculpt"))});
    QCOMPARE(r.exitCode, 2);
    QVERIFY(r.err.contains(QStringLiteral("--up takes y or z")));
}

QTEST_GUILESS_MAIN(TestInterchangeCli)
#include "tst_interchange_cli.moc"
