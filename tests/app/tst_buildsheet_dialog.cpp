// File → Build Sheet…: the main window's action opens the dialog, whose defaults (folder next to
// the file, 30 mm knot allowance) and writeNow() write the whole build sheet (views included under
// X); its "DXF drilling templates" checkbox and hole diameter (issue #18), the DXF read back with
// dxflib.
#include "Builders.h"
#include "app/MainWindow.h"
#include "model/Document.h"
#include "src/BuildSheetDialog.h"
#include "src/BuildSheetWriter.h"
#include "views/SurfaceFormat.h"

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QMenuBar>
#include <QRegularExpression>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

#include <dl_creationadapter.h>
#include <dl_dxf.h>

namespace {

/// The circles (layer, radius) and the $INSUNITS of a DXF, as dxflib's reader sees them.
struct DxfCircles : DL_CreationAdapter {
    QList<QPair<QString, double>> circles;
    int insUnits = -1;
    void addCircle(const DL_CircleData& d) override {
        circles.append({QString::fromStdString(getAttributes().getLayer()), d.radius});
    }
    void setVariableInt(const std::string& key, int value, int) override {
        if (key == "$INSUNITS")
            insUnits = value;
    }
};

/// Reads a CSV file back the way a spreadsheet does (RFC 4180: quoted cells, doubled quotes,
/// line breaks inside quotes): one list of cells per row.
QList<QStringList> readCsv(const QString& path) {
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return {};
    const QString text = QString::fromUtf8(file.readAll());
    QList<QStringList> rows;
    QStringList row;
    QString cell;
    bool quoted = false;
    for (qsizetype i = 0; i < text.size(); ++i) {
        const QChar c = text[i];
        if (quoted) {
            if (c == QLatin1Char('"') && i + 1 < text.size() && text[i + 1] == QLatin1Char('"')) {
                cell += c;
                ++i;
            } else if (c == QLatin1Char('"')) {
                quoted = false;
            } else {
                cell += c;
            }
        } else if (c == QLatin1Char('"')) {
            quoted = true;
        } else if (c == QLatin1Char(',')) {
            row << cell;
            cell.clear();
        } else if (c == QLatin1Char('\n')) {
            rows << (row << cell);
            row.clear();
            cell.clear();
        } else {
            cell += c;
        }
    }
    if (!cell.isEmpty() || !row.isEmpty())
        rows << (row << cell);
    return rows;
}

/// The cell of column `name` in row `row` (the first row names the columns).
QString cellOf(const QList<QStringList>& rows, int row, const QString& name) {
    const qsizetype column = rows.value(0).indexOf(name);
    return column < 0 ? QStringLiteral("<no column %1>").arg(name) : rows.value(row).value(column);
}

} // namespace

class TestBuildSheetDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settings_.path());
    }

    void fileMenuHasTheAction() {
        app::MainWindow window;
        auto* action = window.findChild<QAction*>(QStringLiteral("BuildSheetAction"));
        QVERIFY(action);
        QVERIFY(action->text().contains(QStringLiteral("Build Sheet")));
        // Triggering it shows the dialog (closed again here as soon as it is up).
        bool seen = false;
        QTimer::singleShot(0, this, [&seen] {
            for (QWidget* w : QApplication::topLevelWidgets())
                if (auto* d = qobject_cast<app::BuildSheetDialog*>(w)) {
                    seen = true;
                    d->reject();
                }
        });
        action->trigger();
        QVERIFY(seen);
    }

    void writesTheBuildSheet() {
        const QString file =
            qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/gabo_s.sculpt";
        model::Document doc;
        QVERIFY(doc.load(file));
        app::BuildSheetDialog dialog(doc, file);
        auto* folder = dialog.findChild<QLineEdit*>(QStringLiteral("BuildSheetFolder"));
        auto* allowance = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("KnotAllowance"));
        auto* physics = dialog.findChild<QCheckBox*>(QStringLiteral("WithPhysics"));
        QVERIFY(folder && allowance && physics);
        QVERIFY(dialog.folder().endsWith(QStringLiteral("gabo_s-buildsheet")));
        QCOMPARE(dialog.knotAllowanceMm(), 30.0);
        folder->setText(dir_.filePath(QStringLiteral("out")));
        allowance->setValue(40.0);
        physics->setChecked(true);
        QString error;
        QVERIFY2(dialog.writeNow(&error), qPrintable(error));
        for (const char* name : {"holes.csv", "strings.csv", "threading.csv", "totals.csv",
                                 "summary.pdf", "template-Left_ring.svg", "template-Left_ring.pdf"})
            QVERIFY2(QFileInfo::exists(QDir(dir_.filePath(QStringLiteral("out"))).filePath(name)),
                     name);
        QFile strings(
            QDir(dir_.filePath(QStringLiteral("out"))).filePath(QStringLiteral("strings.csv")));
        QVERIFY(strings.open(QIODevice::ReadOnly));
        strings.readLine();
        QVERIFY(
            strings.readLine().trimmed().split(',').contains("80.0")); // 2 x 40 mm knot allowance

        // A folder that cannot be made: a clear error, nothing thrown.
        QFile plain(dir_.filePath(QStringLiteral("plain")));
        QVERIFY(plain.open(QIODevice::WriteOnly));
        plain.close();
        folder->setText(plain.fileName() + QStringLiteral("/sub"));
        QVERIFY(!dialog.writeNow(&error));
        QVERIFY(error.contains(QStringLiteral("cannot create")));
    }

    void dxfTemplatesCheckbox() {
        const QString file =
            qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") + "/resources/examples/gabo_s.sculpt";
        model::Document doc;
        QVERIFY(doc.load(file));
        app::BuildSheetDialog dialog(doc, file);
        auto* folder = dialog.findChild<QLineEdit*>(QStringLiteral("BuildSheetFolder"));
        auto* dxf = dialog.findChild<QCheckBox*>(QStringLiteral("DxfTemplates"));
        auto* diameter = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("HoleDiameter"));
        QVERIFY(folder && dxf && diameter);
        QVERIFY(dxf->text().contains(QStringLiteral("DXF drilling templates")));
        // Off by default, holes sized per sector.
        QVERIFY(!dxf->isChecked());
        QVERIFY(!dialog.dxfTemplates());
        QCOMPARE(dialog.holeDiameterMm(), 0.0);
        QVERIFY(diameter->text().contains(QStringLiteral("per sector")));
        const QDir plain(dir_.filePath(QStringLiteral("no-dxf")));
        folder->setText(plain.path());
        QString error;
        QVERIFY2(dialog.writeNow(&error), qPrintable(error));
        QVERIFY(plain.entryList({QStringLiteral("*.dxf")}, QDir::Files).isEmpty());

        // Ticked, 2.5 mm holes: one DXF per template, every hole a 1.25 mm circle on HOLES.
        dxf->setChecked(true);
        diameter->setValue(2.5);
        const QDir out(dir_.filePath(QStringLiteral("dxf")));
        folder->setText(out.path());
        QVERIFY2(dialog.writeNow(&error), qPrintable(error));
        const QStringList svgs = out.entryList({QStringLiteral("template-*.svg")}, QDir::Files);
        QVERIFY(!svgs.isEmpty());
        QCOMPARE(out.entryList({QStringLiteral("*.dxf")}, QDir::Files).size(), svgs.size());
        int circles = 0;
        for (const QString& svg : svgs) {
            DxfCircles read;
            DL_Dxf reader;
            const QString path = out.filePath(QFileInfo(svg).completeBaseName() + ".dxf");
            QVERIFY2(reader.in(QFile::encodeName(path).toStdString(), &read), qPrintable(path));
            QCOMPARE(read.insUnits, 4);
            for (const auto& [layer, radius] : read.circles) {
                QCOMPARE(layer, QStringLiteral("HOLES"));
                QCOMPARE(radius, 1.25);
            }
            circles += int(read.circles.size());
        }
        int holes = 0;
        for (const model::Sector& s : doc.sectors())
            holes += s.anchorCount;
        QCOMPARE(circles, holes);
        const QList<QStringList> rows = readCsv(out.filePath(QStringLiteral("holes.csv")));
        QCOMPARE(rows.size() - 1, holes);
        for (int i = 1; i < rows.size(); ++i)
            QCOMPARE(cellOf(rows, i, QStringLiteral("hole_diameter_mm")), QStringLiteral("2.50"));
    }

    // Issue #20: a name a spreadsheet would run as a formula is written as text; numbers stay
    // numbers.
    void csvCellsAreTextNeverFormulas() {
        QCOMPARE(app::csvCell(QStringLiteral("-12.5")), QStringLiteral("-12.5"));
        QCOMPARE(app::csvCell(QStringLiteral("+3")), QStringLiteral("+3"));
        QCOMPARE(app::csvCell(QStringLiteral("-1.5e-3")), QStringLiteral("-1.5e-3"));
        QCOMPARE(app::csvCell(QStringLiteral("plain")), QStringLiteral("plain"));
        QCOMPARE(app::csvCell(QString()), QString());
        QCOMPARE(app::csvCell(QStringLiteral("a,b")), QStringLiteral("\"a,b\""));
        QCOMPARE(app::csvCell(QStringLiteral("=1+1")), QStringLiteral("\"'=1+1\""));
        QCOMPARE(app::csvCell(QStringLiteral("-1+1")), QStringLiteral("\"'-1+1\""));
        QCOMPARE(app::csvCell(QStringLiteral("-1\n")), QStringLiteral("\"'-1\n\""));
        QCOMPARE(app::csvCell(QStringLiteral("@SUM(A1)")), QStringLiteral("\"'@SUM(A1)\""));
        QCOMPARE(app::csvCell(QStringLiteral("\tx")), QStringLiteral("\"'\tx\""));
        QCOMPARE(app::csvCell(QStringLiteral("\rx")), QStringLiteral("\"'\rx\""));
        QCOMPARE(app::csvCell(QStringLiteral("=HYPERLINK(\"u\")")),
                 QStringLiteral("\"'=HYPERLINK(\"\"u\"\")\""));

        const QString formula = QStringLiteral("=HYPERLINK(\"http://x\",\"y\")");
        model::Document doc;
        model::Hoop top = testbuild::circle(300, {-400, 0, 600});
        top.name = formula;
        model::Hoop bottom = testbuild::circle(300, {-400, 0, 400});
        bottom.name = QStringLiteral("@SUM(A1:A9)");
        const model::HoopId a = testbuild::addHoop(doc, top);
        const model::HoopId b = testbuild::addHoop(doc, bottom);
        const model::SectorId sa =
            testbuild::addSector(doc, testbuild::sector(a, 8, 0, 0, QStringLiteral("+cmd")));
        const model::SectorId sb = testbuild::addSector(
            doc, testbuild::sector(b, 8, 0, 0, QStringLiteral("-2+3+cmd|' /C calc'!A0")));
        testbuild::addStringing(doc, testbuild::stringing(sa, sb, {}, QStringLiteral("\tTabbed")));
        testbuild::addHook(
            doc, testbuild::hook(a, {-400, 150, 900}, {0, 150, 0}, 300, QStringLiteral("-1+1")));

        app::BuildSheetWriteOptions options;
        options.renderViews = false;
        app::BuildSheetWriteResult result;
        const QString out = dir_.filePath(QStringLiteral("formulas"));
        QVERIFY2(app::writeBuildSheet(doc, out, options, &result), qPrintable(result.error));

        const QRegularExpression number(
            QRegularExpression::anchoredPattern(QStringLiteral("[+-]?[0-9.]+([eE][+-]?[0-9]+)?")));
        int negativeNumbers = 0;
        for (const char* name : {"hoops.csv", "holes.csv", "strings.csv", "threading.csv",
                                 "hooks.csv", "totals.csv"}) {
            const QList<QStringList> rows = readCsv(QDir(out).filePath(QLatin1String(name)));
            QVERIFY2(rows.size() > 1, name);
            for (const QStringList& row : rows)
                for (const QString& cell : row) {
                    if (number.match(cell).hasMatch()) {
                        negativeNumbers += cell.startsWith(QLatin1Char('-'));
                        continue;
                    }
                    // Text: nothing a spreadsheet would evaluate.
                    QVERIFY2(cell.isEmpty() || !QStringLiteral("=+-@\t\r").contains(cell.front()),
                             qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(name), cell)));
                }
        }
        QVERIFY(negativeNumbers > 0); // -400 mm datums and holes: numbers, not escaped

        const QList<QStringList> hoops = readCsv(QDir(out).filePath(QStringLiteral("hoops.csv")));
        QCOMPARE(cellOf(hoops, 1, QStringLiteral("hoop")), QLatin1Char('\'') + formula);
        QCOMPARE(cellOf(hoops, 2, QStringLiteral("hoop")), QStringLiteral("'@SUM(A1:A9)"));
        QVERIFY(cellOf(hoops, 1, QStringLiteral("datum_x_mm")).startsWith(QLatin1Char('-')));
        const QList<QStringList> holes = readCsv(QDir(out).filePath(QStringLiteral("holes.csv")));
        QCOMPARE(cellOf(holes, 1, QStringLiteral("sector")), QStringLiteral("'+cmd"));
        QCOMPARE(cellOf(holes, 9, QStringLiteral("sector")),
                 QStringLiteral("'-2+3+cmd|' /C calc'!A0"));
        const QList<QStringList> strings =
            readCsv(QDir(out).filePath(QStringLiteral("strings.csv")));
        QCOMPARE(cellOf(strings, 1, QStringLiteral("stringing")), QStringLiteral("'\tTabbed"));
        QCOMPARE(cellOf(strings, 1, QStringLiteral("a_hoop")), QLatin1Char('\'') + formula);
        const QList<QStringList> hooks = readCsv(QDir(out).filePath(QStringLiteral("hooks.csv")));
        QCOMPARE(cellOf(hooks, 1, QStringLiteral("hook")), QStringLiteral("'-1+1"));
        QCOMPARE(cellOf(hooks, 1, QStringLiteral("hook_x_mm")), QStringLiteral("-400.000"));

        // The raw bytes: the formula cell quoted, with the quote inside, as OWASP asks.
        QFile raw(QDir(out).filePath(QStringLiteral("hoops.csv")));
        QVERIFY(raw.open(QIODevice::ReadOnly));
        QVERIFY(raw.readAll().contains(",\"'=HYPERLINK(\"\"http://x\"\",\"\"y\"\")\","));
    }

private:
    QTemporaryDir settings_;
    QTemporaryDir dir_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestBuildSheetDialog test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_buildsheet_dialog.moc"
