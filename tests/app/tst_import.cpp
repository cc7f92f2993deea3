// Mesh files into a sculpture: `stringsculpt-cli import` and File → Import Mesh…, each with the
// file's unit, the part's mass from the closed mesh, one undo step, and clear refusals of meshes
// that are not solids (the document untouched).
#include "app/MainWindow.h"
#include "model/Document.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QComboBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QLabel>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSettings>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

#include "CliProcess.h"

namespace {

// A 4 x 3 x 2 cube (in the file's unit) with outward faces, its corner at (1, 1, 1).
QByteArray boxObj(bool open = false) {
    QByteArray obj = "# box\n";
    const double x = 4, y = 3, z = 2;
    for (int i = 0; i < 8; ++i)
        obj += QByteArray("v ") + QByteArray::number(1 + ((i & 1) ? x : 0)) + " " +
               QByteArray::number(1 + ((i & 2) ? y : 0)) + " " +
               QByteArray::number(1 + ((i & 4) ? z : 0)) + "\n";
    // Faces (1-based), counter-clockwise seen from outside.
    const char* faces[] = {"f 1 3 4 2", "f 5 6 8 7", "f 1 2 6 5",
                           "f 3 7 8 4", "f 1 5 7 3", "f 2 4 8 6"};
    for (int i = 0; i < (open ? 5 : 6); ++i)
        obj += QByteArray(faces[i]) + "\n";
    return obj;
}

// The same box as COLLADA in inches, z-up, as SketchUp writes its files.
QByteArray boxDaeInInches() {
    QByteArray points;
    for (int i = 0; i < 8; ++i)
        points += QByteArray::number(1 + ((i & 1) ? 4 : 0)) + " " +
                  QByteArray::number(1 + ((i & 2) ? 3 : 0)) + " " +
                  QByteArray::number(1 + ((i & 4) ? 2 : 0)) + " ";
    return "<?xml version=\"1.0\" encoding=\"utf-8\"?>\n"
           "<COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" version=\"1.4.1\">\n"
           "<asset><unit meter=\"0.0254\" name=\"inch\"/><up_axis>Z_UP</up_axis></asset>\n"
           "<library_geometries><geometry id=\"box\"><mesh>\n"
           "<source id=\"box-pos\"><float_array id=\"box-pos-array\" count=\"24\">" +
           points +
           "</float_array>\n"
           "<technique_common><accessor source=\"#box-pos-array\" count=\"8\" stride=\"3\">"
           "<param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
           "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source>\n"
           "<vertices id=\"box-vtx\"><input semantic=\"POSITION\" "
           "source=\"#box-pos\"/></vertices>\n"
           "<polylist count=\"6\"><input semantic=\"VERTEX\" source=\"#box-vtx\" offset=\"0\"/>"
           "<vcount>4 4 4 4 4 4</vcount>"
           "<p>0 2 3 1 4 5 7 6 0 1 5 4 2 6 7 3 0 4 6 2 1 3 7 5</p></polylist>\n"
           "</mesh></geometry></library_geometries>\n"
           "<library_visual_scenes><visual_scene id=\"scene\"><node id=\"n\">"
           "<instance_geometry url=\"#box\"/></node></visual_scene></library_visual_scenes>\n"
           "<scene><instance_visual_scene url=\"#scene\"/></scene>\n"
           "</COLLADA>\n";
}

bool writeFile(const QString& path, const QByteArray& bytes) {
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size();
}

/// Imports `mesh` into the window (the dialog reads its preview before importMeshFile returns),
/// cancelling the read's progress dialog as soon as it shows. True when it showed, naming the
/// file; *sinceCancel (if given) is started at the cancel.
bool importCancellingTheProgress(app::MainWindow& window, const QString& mesh,
                                 QElapsedTimer* sinceCancel = nullptr) {
    bool sawProgress = false;
    QTimer watcher;
    watcher.setInterval(50);
    QObject::connect(&watcher, &QTimer::timeout, &window, [&] {
        auto* progress = window.findChild<QProgressDialog*>(QStringLiteral("MeshReadProgress"));
        if (progress && progress->isVisible() && !progress->wasCanceled()) {
            sawProgress = progress->labelText().contains(QFileInfo(mesh).fileName());
            if (sinceCancel)
                sinceCancel->start();
            progress->cancel();
        }
    });
    watcher.start();
    window.importMeshFile(mesh);
    return sawProgress;
}

/// The import dialog is up and says that the read was cancelled; it is closed after.
void verifyDialogSaysCancelled(app::MainWindow& window) {
    auto* dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
    QVERIFY(dialog);
    QTRY_VERIFY(dialog->isVisible());
    const QString size = dialog->findChild<QLabel*>(QStringLiteral("MeshSize"))->text();
    QVERIFY2(size.contains(QStringLiteral("reading was cancelled")), qPrintable(size));
    dialog->reject();
}

using clitest::Result;

Result cli(const QStringList& args) {
    return clitest::runCli(args, 60000);
}

} // namespace

class TestImport : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() {
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
        QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
        QVERIFY(dir_.isValid());
        QVERIFY(writeFile(dir_.filePath(QStringLiteral("box.obj")), boxObj()));
        QVERIFY(writeFile(dir_.filePath(QStringLiteral("open.obj")), boxObj(true)));
        QVERIFY(writeFile(dir_.filePath(QStringLiteral("broken.obj")),
                          QByteArray("v 0 0 0\nv 1 nan 0\nf 1 2 3\n")));
    }

    void cliImportsWithUnitsIntoAnExistingSculpture() {
        const QString example = qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                QStringLiteral("/resources/examples/hyperboloid.sculpt");
        const QString out = dir_.filePath(QStringLiteral("with-box.sculpt"));
        const Result r =
            cli({QStringLiteral("import"), dir_.filePath(QStringLiteral("box.obj")),
                 QStringLiteral("--into"), example, QStringLiteral("--out"), out,
                 QStringLiteral("--units"), QStringLiteral("cm"), QStringLiteral("--name"),
                 QStringLiteral("Weight"), QStringLiteral("--density"), QStringLiteral("7.8"),
                 QStringLiteral("--at"), QStringLiteral("0,0,100")});
        QVERIFY2(r.exitCode == 0, qPrintable(r.err));
        // 40 x 30 x 20 mm = 24 cm³; steel 7.8 g/cm³ = 187.2 g.
        QVERIFY2(r.out.contains(QStringLiteral("24.00 cm³")) &&
                     r.out.contains(QStringLiteral("187.2 g")),
                 qPrintable(r.out));
        model::Document d;
        QString error;
        QVERIFY2(d.load(out, &error), qPrintable(error));
        QCOMPARE(int(d.hoops().size()), 3);
        const model::Hoop& part = d.hoops().back();
        QCOMPARE(part.name, QStringLiteral("Weight"));
        QVERIFY(part.shape.isMesh());
        QCOMPARE(part.densityGPerCm3, 7.8);
        // Centred on its centre of mass, placed at --at.
        QVERIFY((part.pose.position - model::Vec3(0, 0, 100)).norm() < 1e-9);
        const auto mass = d.solid(part.id).massProperties(part.densityGPerCm3 / 1000.0);
        QVERIFY2(std::abs(mass.volume - 24000.0) < 1e-6 * 24000.0,
                 qPrintable(QString::number(mass.volume)));
        QCOMPARE(int(d.stringings().size()), 1); // the sculpture itself is kept
    }

    void cliRefusesWhatIsNotASolid_data() {
        QTest::addColumn<QStringList>("args");
        QTest::addColumn<QString>("message");
        const QString out = dir_.filePath(QStringLiteral("x.sculpt"));
        QTest::newRow("open") << QStringList{QStringLiteral("import"),
                                             dir_.filePath(QStringLiteral("open.obj")),
                                             QStringLiteral("--out"), out}
                              << QStringLiteral("not closed");
        QTest::newRow("nan") << QStringList{QStringLiteral("import"),
                                            dir_.filePath(QStringLiteral("broken.obj")),
                                            QStringLiteral("--out"), out}
                             << QStringLiteral("broken.obj");
        QTest::newRow("missing") << QStringList{QStringLiteral("import"),
                                                dir_.filePath(QStringLiteral("none.obj")),
                                                QStringLiteral("--out"), out}
                                 << QStringLiteral("no such file");
        QTest::newRow("unit") << QStringList{QStringLiteral("import"),
                                             dir_.filePath(QStringLiteral("box.obj")),
                                             QStringLiteral("--out"),
                                             out,
                                             QStringLiteral("--units"),
                                             QStringLiteral("ft")}
                              << QStringLiteral("--units takes");
        QTest::newRow("no out") << QStringList{QStringLiteral("import"),
                                               dir_.filePath(QStringLiteral("box.obj"))}
                                << QStringLiteral("--out FILE.sculpt is required");
        QTest::newRow("bad into") << QStringList{QStringLiteral("import"),
                                                 dir_.filePath(QStringLiteral("box.obj")),
                                                 QStringLiteral("--into"),
                                                 dir_.filePath(QStringLiteral("box.obj")),
                                                 QStringLiteral("--out"),
                                                 out}
                                  << QStringLiteral("cannot open");
    }

    void cliRefusesWhatIsNotASolid() {
        QFETCH(QStringList, args);
        QFETCH(QString, message);
        const Result r = cli(args);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains(message), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count(QLatin1Char('\n')), 0);
        QVERIFY(!QFile::exists(dir_.filePath(QStringLiteral("x.sculpt"))));
    }

    void slowReadShowsProgressAndCancels() {
        // A reader that never ends (its child process made to hang): after 0.4 s a progress
        // dialog is up, Cancel stops the child, and the import dialog says why it has no mesh.
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        // STEP: read by OpenCASCADE in the reader's child process (every mesh format is read by
        // the project's own parsers, in this process, with no child to hang). The fuzz seed's
        // first byte picks the fuzzer's extension; the rest is a 10 x 20 x 30 mm box.
        const QString mesh = dir_.filePath(QStringLiteral("box.step"));
        {
            QFile seed(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                       QStringLiteral("/tests/fuzz/corpus/fuzz_step/box_step.seed"));
            QVERIFY(seed.open(QIODevice::ReadOnly));
            QFile f(mesh);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write(seed.readAll().mid(1));
        }
        qputenv("STRINGSCULPT_TEST_READER_FAULT", "hang");
        QElapsedTimer clock;
        clock.start();
        const bool sawProgress = importCancellingTheProgress(window, mesh);
        qunsetenv("STRINGSCULPT_TEST_READER_FAULT");
        QVERIFY(sawProgress);
        QVERIFY2(clock.elapsed() < 20'000, qPrintable(QString::number(clock.elapsed())));
        verifyDialogSaysCancelled(window);
        if (QTest::currentTestFailed())
            return;
        // The same file without the fault reads at once, with no progress dialog left over.
        QTRY_VERIFY(!window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog")));
        window.importMeshFile(mesh);
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
        QTRY_VERIFY(dialog && dialog->isVisible());
        QVERIFY2(dialog->findChild<QLabel*>(QStringLiteral("MeshSize"))
                     ->text()
                     .startsWith(QStringLiteral("10.0 × 20.0 × 30.0 mm")),
                 qPrintable(dialog->findChild<QLabel*>(QStringLiteral("MeshSize"))->text()));
        QVERIFY(!window.findChild<QProgressDialog*>(QStringLiteral("MeshReadProgress")));
        dialog->reject();
    }

    void editorImportsAskingTheUnitAndUndoes() {
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QString error;
        QVERIFY2(window.openFile(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
                                     QStringLiteral("/resources/examples/hyperboloid.sculpt"),
                                 &error),
                 qPrintable(error));
        model::Document& d = window.document();
        const int hoops = int(d.hoops().size());
        window.importMeshFile(dir_.filePath(QStringLiteral("box.obj")));
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
        QVERIFY(dialog);
        QTRY_VERIFY(dialog->isVisible());
        auto* units = dialog->findChild<QComboBox*>(QStringLiteral("MeshUnits"));
        auto* size = dialog->findChild<QLabel*>(QStringLiteral("MeshSize"));
        QVERIFY(units && size);
        // OBJ is y-up by default (Blender): the file's 3 (y) is our height, its 2 (z) our depth.
        QVERIFY2(size->text().startsWith(QStringLiteral("4.0 × 2.0 × 3.0 mm")),
                 qPrintable(size->text()));
        auto* up = dialog->findChild<QComboBox*>(QStringLiteral("MeshUp"));
        QVERIFY(up);
        QVERIFY(up->itemText(1).startsWith(QStringLiteral("Z up")));
        up->setCurrentIndex(1);
        QVERIFY2(size->text().startsWith(QStringLiteral("4.0 × 3.0 × 2.0 mm")),
                 qPrintable(size->text()));
        units->setCurrentIndex(units->findData(QStringLiteral("cm")));
        QVERIFY2(size->text().startsWith(QStringLiteral("40.0 × 30.0 × 20.0 mm")),
                 qPrintable(size->text()));
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        QTRY_COMPARE(int(d.hoops().size()), hoops + 1);
        const model::Hoop& part = d.hoops().back();
        QVERIFY(part.shape.isMesh());
        QCOMPARE(part.name, QStringLiteral("box"));
        QCOMPARE(part.shape.meshUnits, QStringLiteral("cm"));
        QCOMPARE(window.selection().currentHoop(), part.id);
        const auto mass = d.solid(part.id).massProperties(part.densityGPerCm3 / 1000.0);
        QVERIFY(std::abs(mass.volume - 24000.0) < 1e-3);
        QVERIFY(window.isWindowModified());
        window.undoStack()->undo(); // one step
        QCOMPARE(int(d.hoops().size()), hoops);
        window.undoStack()->redo();
        QCOMPARE(int(d.hoops().size()), hoops + 1);

        // An open mesh: the dialog says so, the import is refused with a message, nothing changes.
        QTRY_VERIFY(!window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog")));
        const int steps = window.undoStack()->count();
        window.importMeshFile(dir_.filePath(QStringLiteral("open.obj")));
        dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
        QTRY_VERIFY(dialog && dialog->isVisible());
        QVERIFY2(dialog->findChild<QLabel*>(QStringLiteral("MeshSize"))
                     ->text()
                     .contains(QStringLiteral("not closed")),
                 qPrintable(dialog->findChild<QLabel*>(QStringLiteral("MeshSize"))->text()));
        QString message;
        QTimer::singleShot(0, [&message] {
            QTRY_VERIFY(qobject_cast<QMessageBox*>(QApplication::activeModalWidget()));
            auto* box = qobject_cast<QMessageBox*>(QApplication::activeModalWidget());
            message = box->text();
            box->accept();
        });
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        QTRY_VERIFY(!message.isEmpty());
        QVERIFY2(message.contains(QStringLiteral("not closed")), qPrintable(message));
        QCOMPARE(window.undoStack()->count(), steps);
        QCOMPARE(int(d.hoops().size()), hoops + 1);
        dialog->reject();
    }

    void slowInProcessReadShowsProgressAndCancelsAtOnce() {
        // A large OBJ (read by the project's parser, in this process, on a thread of its own): the
        // progress dialog comes up after 0.4 s, the window keeps painting, and Cancel returns at
        // once although the parser is still at work; the import dialog says why it has no mesh.
        const QString mesh = dir_.filePath(QStringLiteral("grid.obj"));
        {
            QFile f(mesh);
            QVERIFY(f.open(QIODevice::WriteOnly));
            constexpr int n = 800; // 640,000 vertices, 1.28 M triangles, ≈ 30 MB
            QByteArray chunk;
            for (int y = 0; y < n; ++y) {
                for (int x = 0; x < n; ++x)
                    chunk += "v " + QByteArray::number(x) + ' ' + QByteArray::number(y) + " 0\n";
                f.write(chunk);
                chunk.clear();
            }
            for (int y = 0; y + 1 < n; ++y) {
                for (int x = 0; x + 1 < n; ++x) {
                    const int a = y * n + x + 1; // OBJ counts from 1
                    chunk += "f " + QByteArray::number(a) + ' ' + QByteArray::number(a + 1) + ' ' +
                             QByteArray::number(a + n + 1) + ' ' + QByteArray::number(a + n) + '\n';
                }
                f.write(chunk);
                chunk.clear();
            }
        }
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QElapsedTimer sinceCancel;
        QVERIFY(importCancellingTheProgress(window, mesh, &sinceCancel));
        QVERIFY2(sinceCancel.elapsed() < 1'000, qPrintable(QString::number(sinceCancel.elapsed())));
        verifyDialogSaysCancelled(window);
    }

    void colladaDialogTakesTheFilesUnitAndAxis() {
        // A COLLADA file states its unit and up axis: the dialog offers "as the file says" first
        // for both, and the size follows the choice (the file's inches and z-up; mm; y-up).
        const QString path = dir_.filePath(QStringLiteral("sketchup.dae"));
        QVERIFY(writeFile(path, boxDaeInInches()));
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        model::Document& d = window.document();
        const int hoops = int(d.hoops().size());
        window.importMeshFile(path);
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
        QTRY_VERIFY(dialog && dialog->isVisible());
        auto* units = dialog->findChild<QComboBox*>(QStringLiteral("MeshUnits"));
        auto* up = dialog->findChild<QComboBox*>(QStringLiteral("MeshUp"));
        auto* size = dialog->findChild<QLabel*>(QStringLiteral("MeshSize"));
        QVERIFY(units && up && size);
        QVERIFY(units->currentText().startsWith(QStringLiteral("as the file says")));
        QVERIFY(up->currentText().startsWith(QStringLiteral("as the file says")));
        QVERIFY2(size->text().startsWith(QStringLiteral("101.6 × 76.2 × 50.8 mm")),
                 qPrintable(size->text()));
        units->setCurrentIndex(units->findData(QStringLiteral("mm")));
        QVERIFY2(size->text().startsWith(QStringLiteral("4.0 × 3.0 × 2.0 mm")),
                 qPrintable(size->text()));
        units->setCurrentIndex(0);
        QVERIFY2(size->text().startsWith(QStringLiteral("101.6 × 76.2 × 50.8 mm")),
                 qPrintable(size->text()));
        up->setCurrentIndex(up->findText(QStringLiteral("Y up"), Qt::MatchStartsWith));
        QVERIFY2(size->text().startsWith(QStringLiteral("101.6 × 50.8 × 76.2 mm")),
                 qPrintable(size->text()));
        up->setCurrentIndex(0);
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        QTRY_COMPARE(int(d.hoops().size()), hoops + 1);
        const model::Hoop& part = d.hoops().back();
        QCOMPARE(part.shape.meshUnits, QStringLiteral("in"));
        const double volume = d.solid(part.id).massProperties(part.densityGPerCm3 / 1000.0).volume;
        const double expected = 24.0 * 25.4 * 25.4 * 25.4;
        QVERIFY2(std::abs(volume - expected) < 1e-4 * expected,
                 qPrintable(QString::number(volume)));
    }

    void editorImportReadsTheFileOnce() {
        // The dialog reads the file for its size preview; Import adds what the preview showed
        // (a 40 MB file is not read twice), even if the file is gone by then.
        const QString path = dir_.filePath(QStringLiteral("once.obj"));
        QVERIFY(QFile::copy(dir_.filePath(QStringLiteral("box.obj")), path));
        app::MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        model::Document& d = window.document();
        const int hoops = int(d.hoops().size());
        window.importMeshFile(path);
        auto* dialog = window.findChild<QDialog*>(QStringLiteral("ImportMeshDialog"));
        QTRY_VERIFY(dialog && dialog->isVisible());
        QVERIFY(QFile::remove(path));
        auto* units = dialog->findChild<QComboBox*>(QStringLiteral("MeshUnits"));
        units->setCurrentIndex(units->findData(QStringLiteral("in")));
        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
        QTRY_COMPARE(int(d.hoops().size()), hoops + 1);
        const model::Hoop& part = d.hoops().back();
        QCOMPARE(part.name, QStringLiteral("once"));
        QCOMPARE(part.shape.meshUnits, QStringLiteral("in"));
        const double volume = d.solid(part.id).massProperties(part.densityGPerCm3 / 1000.0).volume;
        const double expected = 24.0 * 25.4 * 25.4 * 25.4; // the 4 x 3 x 2 box in inches
        QVERIFY2(std::abs(volume - expected) < 1e-4 * expected,
                 qPrintable(QString::number(volume)));
    }

private:
    QTemporaryDir settingsDir_;
    QTemporaryDir dir_;
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestImport test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_import.moc"
