// ExportDialog (see ExportDialog.h).
#include "ExportDialog.h"

#include <model/Document.h>

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QEventLoop>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QStandardItemModel>
#include <QThread>
#include <QTimer>

#include <atomic>
#include <memory>

namespace app {

ExportDialog::ExportDialog(QWidget* parent, const QString& suggestedPath) : QDialog(parent) {
    setWindowTitle(tr("Export Mesh"));
    setObjectName(QStringLiteral("ExportDialog"));
    auto* form = new QFormLayout(this);

    path_ = new QLineEdit(this);
    path_->setObjectName(QStringLiteral("ExportPath"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(path_);
    pathRow->addWidget(browse);
    form->addRow(tr("File:"), pathRow);

    format_ = new QComboBox(this);
    format_->setObjectName(QStringLiteral("ExportFormat"));
    for (const interchange::ExportFormatInfo& info : interchange::exportFormats())
        format_->addItem(QStringLiteral("%1 (*.%2)")
                             .arg(QString::fromUtf8(info.title), QLatin1String(info.extension)),
                         static_cast<int>(info.format));
    form->addRow(tr("Format:"), format_);

    strings_ = new QComboBox(this);
    strings_->setObjectName(QStringLiteral("ExportStrings"));
    strings_->addItem(tr("Tubes (six-sided, string diameter)"),
                      static_cast<int>(interchange::StringsAs::Tubes));
    strings_->addItem(tr("Lines"), static_cast<int>(interchange::StringsAs::Lines));
    strings_->addItem(tr("Leave out"), static_cast<int>(interchange::StringsAs::None));
    form->addRow(tr("Strings:"), strings_);

    scale_ = new QDoubleSpinBox(this);
    scale_->setObjectName(QStringLiteral("ExportScale"));
    scale_->setDecimals(6);
    scale_->setRange(1e-6, 1e6);
    scale_->setToolTip(tr("File units per millimetre: 1 writes millimetres, 0.001 metres"));
    form->addRow(tr("Scale (file units per mm):"), scale_);

    up_ = new QComboBox(this);
    up_->setObjectName(QStringLiteral("ExportUp"));
    up_->addItem(tr("Y up (Blender and most 3D tools)"), static_cast<int>(interchange::UpAxis::Y));
    up_->addItem(tr("Z up (3D printing, CAD, StringSculpt)"),
                 static_cast<int>(interchange::UpAxis::Z));
    up_->setToolTip(tr("OBJ, STL and PLY carry no up axis: pick the one the reading program "
                       "expects (glTF and X3D are always y-up)"));
    form->addRow(tr("Up axis:"), up_);

    holes_ = new QCheckBox(tr("Drill the anchor holes (STEP)"), this);
    holes_->setObjectName(QStringLiteral("ExportHoles"));
    holes_->setToolTip(tr("Cut every anchor hole through the hoop's solid along the profile "
                          "normal, for a CAM program to drill or mill"));
    form->addRow(tr("Holes:"), holes_);
    holeDiameter_ = new QDoubleSpinBox(this);
    holeDiameter_->setObjectName(QStringLiteral("ExportHoleDiameter"));
    holeDiameter_->setRange(0.0, 100.0);
    holeDiameter_->setDecimals(2);
    holeDiameter_->setSingleStep(0.5);
    holeDiameter_->setSuffix(tr(" mm"));
    holeDiameter_->setSpecialValueText(tr("per sector (thickest string + 0.5 mm)"));
    holeDiameter_->setValue(0.0);
    form->addRow(tr("Hole diameter:"), holeDiameter_);
    connect(holes_, &QCheckBox::toggled, holeDiameter_, &QWidget::setEnabled);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    form->addRow(buttons);

    connect(format_, &QComboBox::currentIndexChanged, this, &ExportDialog::formatChanged);
    setPath(suggestedPath.isEmpty() ? QDir::home().filePath(QStringLiteral("sculpture.obj"))
                                    : suggestedPath);
    formatChanged();
}

QString ExportDialog::path() const {
    return path_->text().trimmed();
}

interchange::ExportOptions ExportDialog::options() const {
    interchange::ExportOptions options;
    options.format = static_cast<interchange::ExportFormat>(format_->currentData().toInt());
    options.strings = static_cast<interchange::StringsAs>(strings_->currentData().toInt());
    options.scale = scale_->value();
    if (interchange::formatInfo(*options.format).upChoosable)
        options.up = static_cast<interchange::UpAxis>(up_->currentData().toInt());
    if (*options.format == interchange::ExportFormat::Step && holes_->isChecked()) {
        options.holes = true;
        options.holeDiameterMm = holeDiameter_->value();
    }
    return options;
}

void ExportDialog::setPath(const QString& path) {
    path_->setText(path);
    if (const auto format = interchange::formatFromPath(path))
        setFormat(*format);
}

void ExportDialog::setFormat(interchange::ExportFormat format) {
    const int index = format_->findData(static_cast<int>(format));
    if (index >= 0)
        format_->setCurrentIndex(index);
}

void ExportDialog::setStrings(interchange::StringsAs strings) {
    const int index = strings_->findData(static_cast<int>(strings));
    if (index >= 0)
        strings_->setCurrentIndex(index);
}

void ExportDialog::setUp(interchange::UpAxis up) {
    const int index = up_->findData(static_cast<int>(up));
    if (index >= 0)
        up_->setCurrentIndex(index);
}

void ExportDialog::setHoles(bool holes) {
    holes_->setChecked(holes);
}

void ExportDialog::formatChanged() {
    const auto format = static_cast<interchange::ExportFormat>(format_->currentData().toInt());
    const interchange::ExportFormatInfo& info = interchange::formatInfo(format);
    const bool step = format == interchange::ExportFormat::Step;
    scale_->setValue(info.defaultScale);
    scale_->setEnabled(!step); // STEP says its unit (mm)
    holes_->setEnabled(step);
    holeDiameter_->setEnabled(step && holes_->isChecked());
    if (step) // CAD takes strings as wires
        setStrings(interchange::StringsAs::Lines);
    // The up axis: the format's default, to be changed only where the format has no fixed one.
    setUp(info.yUp ? interchange::UpAxis::Y : interchange::UpAxis::Z);
    up_->setEnabled(info.upChoosable);
    // Lines only where the format holds them.
    if (auto* model = qobject_cast<QStandardItemModel*>(strings_->model())) {
        const int lines = strings_->findData(static_cast<int>(interchange::StringsAs::Lines));
        if (QStandardItem* item = model->item(lines))
            item->setEnabled(info.holdsLines);
        if (!info.holdsLines && strings_->currentIndex() == lines)
            setStrings(interchange::StringsAs::Tubes);
    }
    // The file name follows the format.
    QString p = path();
    if (!p.isEmpty()) {
        const QFileInfo fi(p);
        const QString wanted = QLatin1String(info.extension);
        if (fi.suffix().toLower() != wanted) {
            p = fi.suffix().isEmpty() ? p + QLatin1Char('.') + wanted
                                      : p.left(p.size() - fi.suffix().size()) + wanted;
            path_->setText(p);
        }
    }
}

void ExportDialog::browse() {
    QStringList filters;
    for (const interchange::ExportFormatInfo& info : interchange::exportFormats())
        filters << QStringLiteral("%1 (*.%2)")
                       .arg(QString::fromUtf8(info.title), QLatin1String(info.extension));
    QString selected = filters.value(format_->currentIndex());
    const QString chosen = QFileDialog::getSaveFileName(
        this, tr("Export Mesh"), path(), filters.join(QStringLiteral(";;")), &selected);
    if (chosen.isEmpty())
        return;
    const int index = static_cast<int>(filters.indexOf(selected));
    path_->setText(chosen);
    // The chosen filter decides when it fits the name (.ply: binary or ASCII), else the suffix.
    const QString suffix = QFileInfo(chosen).suffix().toLower();
    if (index >= 0 && suffix == QLatin1String(interchange::exportFormats()[index].extension))
        format_->setCurrentIndex(index);
    else if (const auto format = interchange::formatFromPath(chosen))
        setFormat(*format);
    else if (index >= 0)
        format_->setCurrentIndex(index);
    formatChanged();
}

bool ExportDialog::exportDocument(const model::Document& document, QString* error) const {
    return interchange::exportDocument(document, options(), path(), error);
}

bool ExportDialog::run(QWidget* parent, const model::Document& document,
                       const QString& suggestedPath) {
    ExportDialog dialog(parent, suggestedPath);
    while (dialog.exec() == QDialog::Accepted) {
        QString error;
        QWidget* owner = dialog.parentWidget() ? dialog.parentWidget() : &dialog;
        if (exportWithProgress(owner, document, dialog.options(), dialog.path(), &error))
            return true;
        if (error == QLatin1String("cancelled"))
            continue; // back to the settings, nothing written
        QMessageBox::warning(&dialog, tr("Export Mesh"), tr("Export failed: %1").arg(error));
    }
    return false;
}

bool ExportDialog::exportWithProgress(QWidget* parent, const model::Document& document,
                                      interchange::ExportOptions options, const QString& path,
                                      QString* error) {
    struct Shared {
        model::DocumentData data;
        std::atomic<double> fraction{0.0};
        std::atomic<bool> cancel{false};
        bool ok = false;
        QString error;
        // Stored (release) by the worker after ok and error, loaded (acquire) before they are
        // read: the hand-over in plain C++, which ThreadSanitizer sees (QThread::wait's is inside
        // the uninstrumented Qt).
        std::atomic<bool> done{false};
    };
    auto shared = std::make_shared<Shared>();
    shared->data = document.data();
    options.progress = [shared](double fraction) {
        shared->fraction = fraction;
        return !shared->cancel.load();
    };
    QProgressDialog progress(tr("Exporting %1…").arg(QFileInfo(path).fileName()), tr("Cancel"), 0,
                             1000, parent);
    progress.setObjectName(QStringLiteral("ExportProgress"));
    progress.setWindowTitle(tr("Export"));
    progress.setWindowModality(Qt::ApplicationModal);
    progress.setMinimumDuration(400);
    progress.setAutoClose(false);
    progress.setAutoReset(false);
    progress.setValue(0);
    QObject::connect(&progress, &QProgressDialog::canceled, [&progress, shared] {
        shared->cancel = true;
        progress.setLabelText(tr("Cancelling…"));
    });
    std::unique_ptr<QThread> worker(QThread::create([shared, options, path] {
        model::Document copy; // this thread's own: its solids are swept here
        copy.reset(shared->data);
        shared->ok = interchange::exportDocument(copy, options, path, &shared->error);
        shared->done.store(true, std::memory_order_release);
    }));
    QEventLoop loop;
    QObject::connect(worker.get(), &QThread::finished, &loop, &QEventLoop::quit);
    QTimer tick;
    tick.setInterval(50);
    QObject::connect(&tick, &QTimer::timeout, [&progress, shared] {
        if (!shared->cancel)
            progress.setValue(int(1000.0 * std::clamp(shared->fraction.load(), 0.0, 1.0)));
    });
    worker->start();
    tick.start();
    loop.exec(); // finished is queued to this thread: a quick export still ends the loop
    worker->wait();
    if (!shared->done.load(std::memory_order_acquire))
        return false; // cannot happen: wait() returns after the worker's end
    if (!shared->ok && error)
        *error = shared->error;
    return shared->ok;
}

} // namespace app
