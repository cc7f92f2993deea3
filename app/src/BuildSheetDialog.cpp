// BuildSheetDialog: see BuildSheetDialog.h.
#include "BuildSheetDialog.h"

#include "BuildSheetWriter.h"

#include <model/Document.h>

#include <QApplication>
#include <QCheckBox>
#include <QDesktopServices>
#include <QDialogButtonBox>
#include <QDir>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QUrl>

namespace app {

BuildSheetDialog::BuildSheetDialog(const model::Document& document, const QString& documentPath,
                                   QWidget* parent)
    : QDialog(parent), document_(document), documentPath_(documentPath) {
    setWindowTitle(tr("Build Sheet"));
    setObjectName(QStringLiteral("BuildSheetDialog"));
    const QFileInfo info(documentPath);
    const QString defaultFolder =
        documentPath.isEmpty()
            ? QDir::home().filePath(QStringLiteral("sculpture-buildsheet"))
            : info.dir().filePath(info.completeBaseName() + QStringLiteral("-buildsheet"));
    folder_ = new QLineEdit(QDir::toNativeSeparators(defaultFolder), this);
    folder_->setObjectName(QStringLiteral("BuildSheetFolder"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    connect(browse, &QPushButton::clicked, this, [this] {
        const QString dir =
            QFileDialog::getExistingDirectory(this, tr("Build Sheet Folder"), folder_->text());
        if (!dir.isEmpty())
            folder_->setText(QDir::toNativeSeparators(dir));
    });
    auto* folderRow = new QHBoxLayout;
    folderRow->addWidget(folder_, 1);
    folderRow->addWidget(browse);

    allowance_ = new QDoubleSpinBox(this);
    allowance_->setObjectName(QStringLiteral("KnotAllowance"));
    allowance_->setRange(0.0, 1000.0);
    allowance_->setDecimals(1);
    allowance_->setSuffix(tr(" mm"));
    allowance_->setValue(model::kDefaultKnotAllowanceMm);
    allowance_->setToolTip(
        tr("Extra thread per string end for the knot; every string is cut 2× this longer"));
    physics_ =
        new QCheckBox(tr("Shorten strings for their stretch under the static tensions"), this);
    physics_->setObjectName(QStringLiteral("WithPhysics"));
    physics_->setToolTip(tr("cut = L / (1 + T / EA) + 2 × allowance, T from the static analysis"));
    dxf_ = new QCheckBox(tr("DXF drilling templates (for laser cutters and CNC)"), this);
    dxf_->setObjectName(QStringLiteral("DxfTemplates"));
    dxf_->setToolTip(tr("Also write each template as template-<hoop>.dxf: 1:1 in mm, layers "
                        "OUTLINE, HOLES, CENTRELINE, MARKINGS and LABELS"));
    holeDiameter_ = new QDoubleSpinBox(this);
    holeDiameter_->setObjectName(QStringLiteral("HoleDiameter"));
    holeDiameter_->setRange(0.0, 100.0);
    holeDiameter_->setDecimals(2);
    holeDiameter_->setSingleStep(0.5);
    holeDiameter_->setSuffix(tr(" mm"));
    holeDiameter_->setSpecialValueText(tr("per sector (thickest string + 0.5 mm)"));
    holeDiameter_->setValue(0.0);
    holeDiameter_->setToolTip(tr("The drill diameter the templates draw every hole with"));
    open_ = new QCheckBox(tr("Open the folder when done"), this);
    open_->setChecked(true);

    auto* form = new QFormLayout;
    form->addRow(tr("Folder:"), folderRow);
    form->addRow(tr("Knot allowance per end:"), allowance_);
    form->addRow(QString(), physics_);
    form->addRow(tr("Hole diameter:"), holeDiameter_);
    form->addRow(QString(), dxf_);
    form->addRow(QString(), open_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Write"));
    connect(buttons, &QDialogButtonBox::accepted, this, &BuildSheetDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &BuildSheetDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(buttons);
}

QString BuildSheetDialog::folder() const {
    return QDir::fromNativeSeparators(folder_->text().trimmed());
}
double BuildSheetDialog::knotAllowanceMm() const {
    return allowance_->value();
}
bool BuildSheetDialog::withPhysics() const {
    return physics_->isChecked();
}
bool BuildSheetDialog::dxfTemplates() const {
    return dxf_->isChecked();
}
double BuildSheetDialog::holeDiameterMm() const {
    return holeDiameter_->value();
}
bool BuildSheetDialog::openWhenDone() const {
    return open_->isChecked();
}

bool BuildSheetDialog::writeNow(QString* error) {
    BuildSheetWriteOptions options;
    options.knotAllowanceMm = knotAllowanceMm();
    options.withPhysics = withPhysics();
    options.dxf = dxfTemplates();
    options.holeDiameterMm = holeDiameterMm();
    options.sourceName =
        documentPath_.isEmpty() ? tr("untitled") : QFileInfo(documentPath_).fileName();
    QProgressDialog progress(tr("Writing the build sheet…"), QString(), 0, 1, this);
    progress.setWindowModality(Qt::WindowModal);
    progress.setMinimumDuration(0);
    BuildSheetWriteResult result;
    const bool ok =
        writeBuildSheet(document_, folder(), options, &result,
                        [&progress](int step, int total, const QString& what) {
                            progress.setMaximum(total);
                            progress.setValue(step);
                            progress.setLabelText(tr("Writing %1…").arg(what));
                            QApplication::processEvents(QEventLoop::ExcludeUserInputEvents);
                        });
    progress.close();
    if (!ok) {
        if (error)
            *error = result.error;
        return false;
    }
    return true;
}

void BuildSheetDialog::accept() {
    if (folder().isEmpty()) {
        QMessageBox::warning(this, tr("Build Sheet"),
                             tr("Choose a folder to write the build sheet into."));
        return;
    }
    QString error;
    if (!writeNow(&error)) {
        QMessageBox::warning(this, tr("Build Sheet"),
                             tr("The build sheet could not be written: %1").arg(error));
        return;
    }
    if (openWhenDone())
        QDesktopServices::openUrl(QUrl::fromLocalFile(folder()));
    QDialog::accept();
}

} // namespace app
