// File → Import Mesh… (see ImportMeshDialog.h).
#include "ImportMeshDialog.h"

#include "model/Document.h"

#include <QCheckBox>
#include <QComboBox>
#include <QCoreApplication>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QElapsedTimer>
#include <QFileInfo>
#include <QFormLayout>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QTimer>

#include <Eigen/Geometry>

#include <atomic>
#include <cmath>
#include <memory>
#include <mutex>
#include <thread>
#include <vector>

namespace app {

namespace {
/// The unit box's entry for "the file's own unit statement" and the up box's for its up axis.
constexpr const char* kAsFile = "file";
constexpr int kUpAsFile = -1;
} // namespace

namespace {
/// A read whose progress dialog was cancelled while the project's own parser was still at work:
/// its thread runs to the end beside the editor (the result is dropped), and is joined when the
/// application ends, so that no read outlives the objects it uses.
std::mutex abandonedMutex;
std::vector<std::thread> abandonedReads;

void joinAbandonedReads() {
    std::vector<std::thread> reads;
    {
        const std::lock_guard<std::mutex> lock(abandonedMutex);
        reads.swap(abandonedReads);
    }
    for (std::thread& t : reads)
        t.join();
}

void abandon(std::thread reader) {
    const std::lock_guard<std::mutex> lock(abandonedMutex);
    if (abandonedReads.empty())
        qAddPostRoutine(joinAbandonedReads);
    abandonedReads.push_back(std::move(reader));
}
} // namespace

std::optional<interchange::MeshReadResult>
readMeshShowingProgress(QWidget* parent, const QString& path, interchange::ReadMeshOptions options,
                        QString* error) {
    // The read runs on a thread of its own; this one waits for it without taking the user's input
    // for 0.4 s, then shows the progress dialog and keeps the window alive. Cancel returns at once:
    // a read in the child process (STEP, IGES) is stopped, one by the project's own parsers runs to
    // its end on its thread and is dropped.
    struct Shared {
        std::atomic<bool> cancelled{false};
        std::atomic<bool> done{false};
        std::optional<interchange::MeshReadResult> result; // written before `done`
        QString error;
    };
    auto shared = std::make_shared<Shared>();
    options.keepReading = [shared] { return !shared->cancelled.load(); };
    QCoreApplication* app = QCoreApplication::instance();
    std::thread reader([shared, path, options, app] {
        QString readError;
        std::optional<interchange::MeshReadResult> read =
            interchange::readMesh(path, options, &readError);
        shared->result = std::move(read);
        shared->error = readError;
        shared->done.store(true, std::memory_order_release);
        if (app && !shared->cancelled.load()) // wake the waiting loop at once (none when cancelled)
            QMetaObject::invokeMethod(
                app, [] {}, Qt::QueuedConnection);
    });
    QElapsedTimer clock;
    clock.start();
    QTimer tick; // wakes the loop to show the dialog in time
    tick.start(20);
    std::unique_ptr<QProgressDialog> progress;
    while (!shared->done.load(std::memory_order_acquire)) {
        if (!progress && clock.elapsed() >= 400) {
            progress = std::make_unique<QProgressDialog>(
                QObject::tr("Reading %1…").arg(QFileInfo(path).fileName()), QObject::tr("Cancel"),
                0, 0, parent);
            progress->setObjectName(QStringLiteral("MeshReadProgress"));
            progress->setWindowTitle(QObject::tr("Import Mesh"));
            progress->setWindowModality(Qt::ApplicationModal);
            progress->setMinimumDuration(0);
            progress->show();
        }
        if (progress && progress->wasCanceled()) {
            shared->cancelled.store(true);
            abandon(std::move(reader));
            if (error)
                *error = QStringLiteral("%1: reading was cancelled").arg(path);
            return std::nullopt;
        }
        QCoreApplication::processEvents(
            (progress ? QEventLoop::AllEvents : QEventLoop::ExcludeUserInputEvents) |
            QEventLoop::WaitForMoreEvents);
    }
    reader.join();
    if (error)
        *error = shared->error;
    return std::move(shared->result);
}

ImportMeshDialog::ImportMeshDialog(model::Document& document, const QString& path, QWidget* parent)
    : QDialog(parent), document_(document), path_(path) {
    setWindowTitle(tr("Import Mesh"));
    auto* form = new QFormLayout(this);
    form->addRow(tr("File:"), new QLabel(QFileInfo(path).fileName(), this));
    units_ = new QComboBox(this);
    units_->setObjectName(QStringLiteral("MeshUnits"));
    units_->addItem(tr("millimetres (mm)"), QStringLiteral("mm"));
    units_->addItem(tr("centimetres (cm)"), QStringLiteral("cm"));
    units_->addItem(tr("metres (m)"), QStringLiteral("m"));
    units_->addItem(tr("inches (in)"), QStringLiteral("in"));
    units_->setToolTip(tr("The unit the file's coordinates are in (most mesh files do not say; "
                          "glTF and X3D are metres)"));
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (interchange::defaultUnitFor(suffix) == interchange::LengthUnit::Metre)
        units_->setCurrentIndex(2);
    if (interchange::formatMayStateUnit(suffix)) { // COLLADA, X3D: the file's own unit first
        units_->insertItem(0, tr("as the file says (metres when it does not)"),
                           QString::fromLatin1(kAsFile));
        units_->setCurrentIndex(0);
        units_->setToolTip(tr("The unit the file's coordinates are in: COLLADA and X3D files may "
                              "say it themselves (SketchUp writes inches, for one)"));
    }
    cad_ = interchange::isCadFormat(suffix);
    if (cad_) { // STEP and IGES say their unit: read in mm, whatever the file uses
        units_->setCurrentIndex(0);
        units_->setEnabled(false);
        units_->setToolTip(tr("STEP and IGES files carry their unit: the part comes in at its "
                              "true size"));
    }
    form->addRow(tr("File &units:"), units_);
    if (cad_) {
        chord_ = new QDoubleSpinBox(this);
        chord_->setObjectName(QStringLiteral("MeshChord"));
        chord_->setRange(0.0, 10.0);
        chord_->setDecimals(3);
        chord_->setSingleStep(0.01);
        chord_->setSuffix(tr(" mm"));
        chord_->setSpecialValueText(tr("automatic (0.02 % of the size)"));
        chord_->setValue(0.0);
        chord_->setToolTip(tr("How far the triangles may be from the exact CAD surfaces"));
        form->addRow(tr("&Chord tolerance:"), chord_);
    }
    up_ = new QComboBox(this);
    up_->setObjectName(QStringLiteral("MeshUp"));
    up_->addItem(tr("Y up (OBJ from Blender and most 3D tools, glTF, X3D)"),
                 static_cast<int>(interchange::UpAxis::Y));
    up_->addItem(tr("Z up (STL, PLY, CAD, StringSculpt)"),
                 static_cast<int>(interchange::UpAxis::Z));
    up_->setToolTip(tr("Which axis is up in the file; a y-up file is turned z-up"));
    up_->setCurrentIndex(interchange::defaultUpFor(suffix) == interchange::UpAxis::Y ? 0 : 1);
    if (interchange::formatMayStateUpAxis(suffix)) { // COLLADA: its <up_axis>
        up_->insertItem(0, tr("as the file says (Y up when it does not)"), kUpAsFile);
        up_->setCurrentIndex(0);
    }
    form->addRow(tr("File's &up axis:"), up_);
    size_ = new QLabel(this);
    size_->setObjectName(QStringLiteral("MeshSize"));
    form->addRow(tr("Size:"), size_);
    name_ = new QLineEdit(QFileInfo(path).completeBaseName(), this);
    form->addRow(tr("&Name:"), name_);
    density_ = new QDoubleSpinBox(this);
    density_->setRange(0.01, 100.0);
    density_->setDecimals(2);
    density_->setValue(1.2);
    density_->setSuffix(tr(" g/cm³"));
    density_->setToolTip(
        tr("Material density: with the closed mesh's volume it gives the part's mass"));
    form->addRow(tr("&Density:"), density_);
    centre_ = new QCheckBox(
        tr("&Centre on its centre of mass (rotations turn it about its centre)"), this);
    centre_->setChecked(true);
    form->addRow(QString(), centre_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Import"));
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, &ImportMeshDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ImportMeshDialog::reject);
    connect(units_, &QComboBox::currentIndexChanged, this, [this] {
        // The file's own unit is applied by the read; the others scale the preview read in mm.
        if (unitFromFile() != previewInFileUnit_)
            readPreview();
        else
            updateSize();
    });
    connect(up_, &QComboBox::currentIndexChanged, this, &ImportMeshDialog::readPreview);
    if (chord_)
        connect(chord_, &QDoubleSpinBox::editingFinished, this, &ImportMeshDialog::readPreview);
    readPreview();
}

void ImportMeshDialog::readPreview() {
    interchange::ReadMeshOptions options;
    options.allowOpen = true; // the preview describes; the import refuses
    previewInFileUnit_ = unitFromFile();
    if (!cad_ && !previewInFileUnit_)
        options.units = interchange::LengthUnit::Millimetre; // scaled to the chosen unit later
    options.up = request().read.up;
    options.chordToleranceMm = request().read.chordToleranceMm;
    previewError_.clear();
    preview_ = readMeshShowingProgress(parentWidget() ? parentWidget() : this, path_, options,
                                       &previewError_);
    updateSize();
}

MeshImportRequest ImportMeshDialog::request() const {
    MeshImportRequest r;
    r.path = path_;
    const QString unit = units_->currentData().toString();
    if (!cad_ && !unitFromFile())
        r.read.units =
            interchange::lengthUnitFromName(unit).value_or(interchange::LengthUnit::Millimetre);
    if (chord_)
        r.read.chordToleranceMm = chord_->value();
    if (up_->currentData().toInt() != kUpAsFile)
        r.read.up = static_cast<interchange::UpAxis>(up_->currentData().toInt());
    if (!unitFromFile())
        r.part.sourceUnits = unit; // else the import records the unit the file stated
    r.part.name = name_->text().trimmed();
    r.part.densityGPerCm3 = density_->value();
    r.part.centre = centre_->isChecked();
    return r;
}

QString ImportMeshDialog::sizeText() const {
    return size_->text();
}

void ImportMeshDialog::updateSize() {
    if (!preview_) {
        size_->setText(tr("cannot read: %1").arg(previewError_));
        return;
    }
    const double mm = previewScale();
    Eigen::AlignedBox3d box;
    const auto& p = preview_->mesh.positions;
    for (std::size_t i = 0; i + 2 < p.size(); i += 3)
        box.extend(Eigen::Vector3d(p[i], p[i + 1], p[i + 2]));
    const Eigen::Vector3d extent =
        box.isEmpty() ? Eigen::Vector3d::Zero() : Eigen::Vector3d(box.sizes() * mm);
    QString text = tr("%1 × %2 × %3 mm, %4 triangles")
                       .arg(extent.x(), 0, 'f', 1)
                       .arg(extent.y(), 0, 'f', 1)
                       .arg(extent.z(), 0, 'f', 1)
                       .arg(preview_->triangleCount);
    if (!preview_->closed)
        text += tr(" — not closed (%1 open edges): it cannot be imported as a solid")
                    .arg(preview_->topology.openEdges);
    const double across = extent.maxCoeff();
    if (across < 1.0 || across > 100'000.0)
        text += across < 1.0 ? tr(" — smaller than 1 mm: is the unit right?")
                             : tr(" — larger than 100 m: is the unit right?");
    size_->setText(text);
}

bool ImportMeshDialog::unitFromFile() const {
    return units_->currentData().toString() == QLatin1String(kAsFile);
}

double ImportMeshDialog::previewScale() const {
    if (previewInFileUnit_)
        return 1.0; // read in the file's own unit: already in mm
    return interchange::millimetresPer(
        request().read.units.value_or(interchange::LengthUnit::Millimetre));
}

void ImportMeshDialog::accept() {
    QString error;
    const MeshImportRequest r = request();
    bool imported = false;
    if (preview_) { // read once: the preview, in mm, scaled to the chosen unit
        interchange::MeshReadResult read = *preview_;
        interchange::scaleMeshRead(read, previewScale());
        imported = importMeshPart(document_, std::move(read), r, &outcome_, &error);
    } else {
        imported = importMeshPart(document_, r, &outcome_, &error); // reports why it cannot be read
    }
    if (!imported) {
        QMessageBox::warning(this, windowTitle(), tr("The mesh was not imported: %1").arg(error));
        return;
    }
    QDialog::accept();
}

} // namespace app
