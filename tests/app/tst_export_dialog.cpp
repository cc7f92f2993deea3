// File -> Export…: the dialog's format, strings, scale and up-axis choices, the export it runs, and
// the main window's action end to end (a written file; a failure shown in a message box, the
// document and its undo stack untouched). Issue #18: every format of exportFormats() is offered,
// STEP with its holes option (only there), the export on a worker behind a progress dialog.
#include "app/MainWindow.h"
#include "src/ExportDialog.h"
#include "views/SurfaceFormat.h"

#include <model/Document.h>

#include <QAction>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileInfo>
#include <QLineEdit>
#include <QMenuBar>
#include <QMessageBox>
#include <QPushButton>
#include <QSettings>
#include <QStandardItemModel>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>
#include <QtTest>

namespace {

QString example(const QString& name) {
    return qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR") +
           QStringLiteral("/resources/examples/") + name;
}

bool linesEnabled(app::ExportDialog& dialog) {
    auto* combo = dialog.findChild<QComboBox*>(QStringLiteral("ExportStrings"));
    auto* model = qobject_cast<QStandardItemModel*>(combo->model());
    return model->item(combo->findData(static_cast<int>(interchange::StringsAs::Lines)))
        ->isEnabled();
}

/// Runs `step` on the modal widgets as they appear, until it returns true or time runs out.
void whenModal(std::function<bool(QWidget*)> step) {
    auto* timer = new QTimer;
    timer->setInterval(50);
    auto deadline = std::make_shared<QElapsedTimer>();
    deadline->start();
    QObject::connect(timer, &QTimer::timeout, [timer, step, deadline] {
        QWidget* modal = QApplication::activeModalWidget();
        if ((modal && step(modal)) || deadline->elapsed() > 20000) {
            timer->stop();
            timer->deleteLater();
        }
    });
    timer->start();
}

} // namespace

class TestExportDialog : public QObject {
    Q_OBJECT
private slots:
    void initTestCase();
    void formatDrivesExtensionScaleAndLines();
    void exportsWithTheChosenOptions();
    void upAxisFollowsTheFormat();
    void offersEveryFormatAndStepHoles();
    void exportsStepWithProgress();
    void mainWindowExportsThroughTheFileMenu();
    void mainWindowShowsFailureAndKeepsTheDocument();

private:
    QTemporaryDir tmp_;
    QTemporaryDir settingsDir_;
};

void TestExportDialog::initTestCase() {
    QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, settingsDir_.path());
    QCoreApplication::setOrganizationName(QStringLiteral("StringSculptTest"));
    QCoreApplication::setApplicationName(QStringLiteral("StringSculptExportTest"));
}

void TestExportDialog::formatDrivesExtensionScaleAndLines() {
    app::ExportDialog dialog(nullptr, tmp_.filePath(QStringLiteral("piece.obj")));
    QCOMPARE(dialog.options().format, std::optional(interchange::ExportFormat::Obj));
    QCOMPARE(dialog.options().scale, 1.0);
    QVERIFY(linesEnabled(dialog));
    dialog.setStrings(interchange::StringsAs::Lines);
    dialog.setFormat(interchange::ExportFormat::Glb);
    QVERIFY(dialog.path().endsWith(QStringLiteral("piece.glb")));
    QCOMPARE(dialog.options().scale, 0.001); // glTF is in metres
    QCOMPARE(dialog.options().strings, interchange::StringsAs::Lines);
    dialog.setFormat(interchange::ExportFormat::Stl);
    QVERIFY(dialog.path().endsWith(QStringLiteral("piece.stl")));
    QVERIFY(!linesEnabled(dialog));
    QCOMPARE(dialog.options().strings, interchange::StringsAs::Tubes); // STL has no lines
    dialog.setPath(tmp_.filePath(QStringLiteral("other.3ds")));
    QCOMPARE(dialog.options().format, std::optional(interchange::ExportFormat::ThreeDs));
}

void TestExportDialog::exportsWithTheChosenOptions() {
    model::Document document;
    QString error;
    QVERIFY2(document.load(example(QStringLiteral("gabo_s.sculpt")), &error), qPrintable(error));
    app::ExportDialog dialog(nullptr, tmp_.filePath(QStringLiteral("dialog.ply")));
    dialog.setStrings(interchange::StringsAs::None);
    QVERIFY2(dialog.exportDocument(document, &error), qPrintable(error));
    QVERIFY(QFileInfo(tmp_.filePath(QStringLiteral("dialog.ply"))).size() > 100);
    dialog.setPath(tmp_.filePath(QStringLiteral("missing/dialog.ply")));
    QVERIFY(!dialog.exportDocument(document, &error));
    QVERIFY(error.contains(QStringLiteral("does not exist")));
}

void TestExportDialog::upAxisFollowsTheFormat() {
    // Issue #18: OBJ y-up by default (Blender), STL and PLY z-up, glTF and X3D fixed y-up.
    app::ExportDialog dialog(nullptr, tmp_.filePath(QStringLiteral("up.obj")));
    auto* up = dialog.findChild<QComboBox*>(QStringLiteral("ExportUp"));
    QVERIFY(up);
    QVERIFY(up->isEnabled());
    QCOMPARE(dialog.options().up, std::optional(interchange::UpAxis::Y));
    dialog.setUp(interchange::UpAxis::Z);
    QCOMPARE(dialog.options().up, std::optional(interchange::UpAxis::Z));
    dialog.setFormat(interchange::ExportFormat::Stl);
    QVERIFY(up->isEnabled());
    QCOMPARE(dialog.options().up, std::optional(interchange::UpAxis::Z));
    dialog.setFormat(interchange::ExportFormat::PlyAscii);
    dialog.setUp(interchange::UpAxis::Y);
    QCOMPARE(dialog.options().up, std::optional(interchange::UpAxis::Y));
    dialog.setFormat(interchange::ExportFormat::Glb);
    QVERIFY(!up->isEnabled());
    QVERIFY(!dialog.options().up); // the format's own (y-up by spec)
    dialog.setFormat(interchange::ExportFormat::X3d);
    QVERIFY(!up->isEnabled());
    QCOMPARE(dialog.options().scale, 0.001); // X3D is in metres
    dialog.setFormat(interchange::ExportFormat::Obj);
    QCOMPARE(dialog.options().up, std::optional(interchange::UpAxis::Y));
}

void TestExportDialog::offersEveryFormatAndStepHoles() {
    app::ExportDialog dialog(nullptr, tmp_.filePath(QStringLiteral("cad.obj")));
    auto* format = dialog.findChild<QComboBox*>(QStringLiteral("ExportFormat"));
    QVERIFY(format);
    QCOMPARE(format->count(), int(interchange::exportFormats().size()));
    for (const interchange::ExportFormatInfo& info : interchange::exportFormats())
        QVERIFY2(format->findData(static_cast<int>(info.format)) >= 0, info.name);
    const int step = format->findData(static_cast<int>(interchange::ExportFormat::Step));
    QVERIFY(format->itemText(step).contains(QStringLiteral("STEP")));

    auto* holes = dialog.findChild<QCheckBox*>(QStringLiteral("ExportHoles"));
    auto* diameter = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("ExportHoleDiameter"));
    auto* scale = dialog.findChild<QDoubleSpinBox*>(QStringLiteral("ExportScale"));
    auto* up = dialog.findChild<QComboBox*>(QStringLiteral("ExportUp"));
    QVERIFY(holes && diameter && scale && up);
    QVERIFY(!holes->isEnabled()); // OBJ: no holes
    dialog.setFormat(interchange::ExportFormat::Step);
    QVERIFY(dialog.path().endsWith(QStringLiteral("cad.step")));
    QVERIFY(holes->isEnabled());
    QVERIFY(!diameter->isEnabled());
    QVERIFY(!scale->isEnabled()); // mm, said in the file
    QVERIFY(!up->isEnabled());    // z-up like CAD
    QVERIFY(linesEnabled(dialog));
    QCOMPARE(dialog.options().strings, interchange::StringsAs::Lines); // wires by default
    QVERIFY(!dialog.options().holes);
    holes->setChecked(true);
    QVERIFY(diameter->isEnabled());
    diameter->setValue(2.5);
    QVERIFY(dialog.options().holes);
    QCOMPARE(dialog.options().holeDiameterMm, 2.5);
    QCOMPARE(dialog.options().scale, 1.0);
    // Back to a mesh format: no holes asked for.
    dialog.setFormat(interchange::ExportFormat::Stl);
    QVERIFY(!holes->isEnabled());
    QVERIFY(!dialog.options().holes);
    QVERIFY(scale->isEnabled());
}

void TestExportDialog::exportsStepWithProgress() {
    model::Document document;
    QString error;
    QVERIFY2(document.load(example(QStringLiteral("hyperboloid.sculpt")), &error),
             qPrintable(error));
    interchange::ExportOptions options;
    options.strings = interchange::StringsAs::Lines;
    options.holes = true;
    const QString out = tmp_.filePath(QStringLiteral("progress.step"));
    QVERIFY2(app::ExportDialog::exportWithProgress(nullptr, document, options, out, &error),
             qPrintable(error));
    QFile file(out);
    QVERIFY(file.open(QIODevice::ReadOnly));
    QVERIFY(file.readAll().startsWith("ISO-10303-21;"));
    // A bad path fails with the export's sentence; the worker never touches the document.
    QVERIFY(!app::ExportDialog::exportWithProgress(
        nullptr, document, options, tmp_.filePath(QStringLiteral("no/such/x.step")), &error));
    QVERIFY(error.contains(QStringLiteral("does not exist")));
    QVERIFY(document.undoStack().isClean());
}

void TestExportDialog::mainWindowExportsThroughTheFileMenu() {
    app::MainWindow window;
    QString error;
    QVERIFY2(window.openFile(example(QStringLiteral("hyperboloid.sculpt")), &error),
             qPrintable(error));
    QMenu* file = window.menuBar()->findChild<QMenu*>(QStringLiteral("FileMenu"));
    QVERIFY(file);
    QAction* action = window.findChild<QAction*>(QStringLiteral("ExportAction"));
    QVERIFY(action);
    QVERIFY(file->actions().contains(action));

    const QString out = tmp_.filePath(QStringLiteral("window.obj"));
    bool sawDialog = false;
    whenModal([&](QWidget* modal) {
        auto* dialog = qobject_cast<app::ExportDialog*>(modal);
        if (!dialog)
            return false;
        sawDialog = true;
        // The suggestion is the sculpture's name with .obj.
        const bool suggested = dialog->path().endsWith(QStringLiteral("hyperboloid.obj"));
        dialog->setPath(out);
        dialog->setStrings(suggested ? interchange::StringsAs::Lines
                                     : interchange::StringsAs::None);
        dialog->accept();
        return true;
    });
    action->trigger();
    QVERIFY(sawDialog);
    QVERIFY(QFileInfo::exists(out));
    QVERIFY(QFileInfo::exists(tmp_.filePath(QStringLiteral("window.mtl"))));
    QFile obj(out);
    QVERIFY(obj.open(QIODevice::ReadOnly));
    QVERIFY(obj.readAll().contains("\nl ")); // the suggested path was right: strings went as lines
}

void TestExportDialog::mainWindowShowsFailureAndKeepsTheDocument() {
    app::MainWindow window;
    QString error;
    QVERIFY2(window.openFile(example(QStringLiteral("gabo_s.sculpt")), &error), qPrintable(error));
    const int undoCount = window.undoStack()->count();
    const std::size_t hoops = window.document().hoops().size();
    int stage = 0;
    QString message;
    whenModal([&](QWidget* modal) {
        if (stage == 0) {
            auto* dialog = qobject_cast<app::ExportDialog*>(modal);
            if (!dialog)
                return false;
            dialog->setPath(tmp_.filePath(QStringLiteral("no/such/folder/x.stl")));
            stage = 1;
            dialog->accept();
            return false;
        }
        if (stage == 1) {
            auto* box = qobject_cast<QMessageBox*>(modal);
            if (!box)
                return false;
            message = box->text();
            stage = 2;
            box->accept();
            return false;
        }
        // The dialog stays open after a failure: cancel it.
        auto* dialog = qobject_cast<app::ExportDialog*>(modal);
        if (!dialog)
            return false;
        dialog->reject();
        return true;
    });
    window.findChild<QAction*>(QStringLiteral("ExportAction"))->trigger();
    QCOMPARE(stage, 2);
    QVERIFY2(message.contains(QStringLiteral("does not exist")), qPrintable(message));
    QCOMPARE(window.undoStack()->count(), undoCount);
    QVERIFY(window.undoStack()->isClean());
    QCOMPARE(window.document().hoops().size(), hoops);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestExportDialog test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_export_dialog.moc"
