// File → Export Image… (see ExportImageDialog.h).
#include "ExportImageDialog.h"

#include "model/Document.h"
#include "views/OffscreenRenderer.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLineEdit>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>

#include <algorithm>
#include <cmath>

namespace app {

bool exportViewImage(const model::Document& document, const views::CameraState& camera,
                     const ExportImageSettings& settings, QString* error) {
    views::OffscreenRenderRequest request;
    request.outputPng = settings.path;
    request.size = settings.size;
    request.camera = camera;
    request.transparentBackground = settings.transparentBackground;
    request.gridAndAxes = settings.gridAndAxes;
    request.quality = settings.quality;
    request.document = &document;
    return views::renderToPng(request, error);
}

ExportImageDialog::ExportImageDialog(QSize viewSize, const QString& suggestedPath, QWidget* parent)
    : QDialog(parent),
      viewSize_(viewSize.isValid() && !viewSize.isEmpty() ? viewSize : QSize(1600, 1000)) {
    setWindowTitle(tr("Export Image"));
    auto* form = new QFormLayout(this);

    presets_ = new QComboBox(this);
    presets_->setObjectName(QStringLiteral("ImageSizePreset"));
    presets_->addItem(tr("Custom"), QSize());
    presets_->addItem(tr("View size (%1 × %2)").arg(viewSize_.width()).arg(viewSize_.height()),
                      viewSize_);
    presets_->addItem(tr("Full HD (1920 × 1080)"), QSize(1920, 1080));
    presets_->addItem(tr("4K UHD (3840 × 2160)"), QSize(3840, 2160));
    presets_->addItem(tr("8K UHD (7680 × 4320)"), QSize(7680, 4320));
    presets_->setToolTip(
        tr("Common image sizes; choosing one turns off \"keep the view's proportions\" "
           "when its proportions differ"));
    form->addRow(tr("&Preset:"), presets_);

    auto makeSide = [this](const QString& name, const QString& tip) {
        auto* box = new QSpinBox(this);
        box->setObjectName(name);
        box->setRange(16, views::kMaxOffscreenSide);
        box->setSuffix(tr(" px"));
        box->setAccelerated(true);
        box->setToolTip(tip);
        return box;
    };
    width_ = makeSide(QStringLiteral("ImageWidth"),
                      tr("Image width in pixels (16 to %1)").arg(views::kMaxOffscreenSide));
    height_ = makeSide(QStringLiteral("ImageHeight"),
                       tr("Image height in pixels (16 to %1)").arg(views::kMaxOffscreenSide));
    form->addRow(tr("&Width:"), width_);
    form->addRow(tr("&Height:"), height_);
    keep_ = new QCheckBox(tr("&Keep the view's proportions"), this);
    keep_->setChecked(true);
    keep_->setToolTip(tr("The image shows exactly what the view shows; off, the view is widened or "
                         "narrowed to the image's proportions"));
    form->addRow(QString(), keep_);
    transparent_ = new QCheckBox(tr("&Transparent background"), this);
    transparent_->setToolTip(
        tr("PNG with alpha: only the sculpture, its shadow and the grid are opaque"));
    form->addRow(QString(), transparent_);
    grid_ = new QCheckBox(tr("&Ground grid and axes"), this);
    grid_->setChecked(true);
    form->addRow(QString(), grid_);
    quality_ = new QComboBox(this);
    quality_->setObjectName(QStringLiteral("ImageQuality"));
    quality_->addItem(tr("Draft — fastest, no anti-aliasing"), int(views::RenderQuality::Draft));
    quality_->addItem(tr("Edit — as the views, supersampled"), int(views::RenderQuality::Edit));
    quality_->addItem(tr("Presentation — shadows, ambient occlusion, supersampled"),
                      int(views::RenderQuality::Presentation));
    quality_->setCurrentIndex(2);
    quality_->setToolTip(tr("Presentation adds a lit floor with the shadows the sculpture casts "
                            "and ambient occlusion; it takes a few times longer"));
    form->addRow(tr("&Quality:"), quality_);

    auto* pathRow = new QHBoxLayout;
    path_ = new QLineEdit(suggestedPath, this);
    path_->setObjectName(QStringLiteral("ImagePath"));
    auto* browse = new QPushButton(tr("&Browse…"), this);
    pathRow->addWidget(path_, 1);
    pathRow->addWidget(browse);
    form->addRow(tr("&File:"), pathRow);

    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Export"));
    form->addRow(buttons);

    // Default: twice the view's size, within the limit, in its proportions.
    const double scale = std::min(2.0, double(views::kMaxOffscreenSide) /
                                           std::max(viewSize_.width(), viewSize_.height()));
    setImageSize(QSize(int(std::lround(viewSize_.width() * scale)),
                       int(std::lround(viewSize_.height() * scale))));

    connect(width_, &QSpinBox::valueChanged, this, &ExportImageDialog::widthEdited);
    connect(height_, &QSpinBox::valueChanged, this, &ExportImageDialog::heightEdited);
    connect(presets_, &QComboBox::activated, this, &ExportImageDialog::presetChosen);
    connect(browse, &QPushButton::clicked, this, &ExportImageDialog::browse);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportImageDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportImageDialog::reject);
}

ExportImageSettings ExportImageDialog::settings() const {
    ExportImageSettings s;
    s.path = path_->text().trimmed();
    if (!s.path.isEmpty() && QFileInfo(s.path).suffix().isEmpty())
        s.path += QStringLiteral(".png");
    s.size = QSize(width_->value(), height_->value());
    s.transparentBackground = transparent_->isChecked();
    s.gridAndAxes = grid_->isChecked();
    s.quality = views::RenderQuality(quality_->currentData().toInt());
    return s;
}

void ExportImageDialog::setImageSize(QSize size) {
    updating_ = true;
    width_->setValue(size.width());
    height_->setValue(size.height());
    updating_ = false;
}

void ExportImageDialog::widthEdited(int width) {
    sideEdited(width, height_, viewSize_.height(), viewSize_.width());
}

void ExportImageDialog::heightEdited(int height) {
    sideEdited(height, width_, viewSize_.width(), viewSize_.height());
}

// One side was typed: the preset becomes "Custom", and with the proportions kept the other side
// follows (other = value * otherView / thisView).
void ExportImageDialog::sideEdited(int value, QSpinBox* other, int otherView, int thisView) {
    if (updating_)
        return;
    presets_->setCurrentIndex(0);
    if (!keep_->isChecked())
        return;
    updating_ = true;
    other->setValue(std::clamp(int(std::lround(double(value) * otherView / thisView)), 16,
                               views::kMaxOffscreenSide));
    updating_ = false;
}

void ExportImageDialog::presetChosen(int index) {
    const QSize size = presets_->itemData(index).toSize();
    if (!size.isValid())
        return;
    // A preset in other proportions than the view's: widen or narrow the view to it.
    if (std::abs(double(size.width()) / size.height() -
                 double(viewSize_.width()) / viewSize_.height()) > 0.01)
        keep_->setChecked(false);
    setImageSize(size);
    presets_->setCurrentIndex(index);
}

void ExportImageDialog::browse() {
    const QString path = QFileDialog::getSaveFileName(this, tr("Export Image"), path_->text(),
                                                      tr("PNG images (*.png)"));
    if (!path.isEmpty())
        path_->setText(path);
}

void ExportImageDialog::accept() {
    const ExportImageSettings s = settings();
    if (s.path.isEmpty()) {
        QMessageBox::warning(this, windowTitle(), tr("Choose a file to export the image to."));
        return;
    }
    if (!s.path.endsWith(QLatin1String(".png"), Qt::CaseInsensitive)) {
        QMessageBox::warning(this, windowTitle(),
                             tr("Images are exported as PNG: give the file a .png name."));
        return;
    }
    QDialog::accept();
}

} // namespace app
