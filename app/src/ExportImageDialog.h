// ExportImageDialog: File → Export Image… — the active view, with its camera, rendered offscreen at
// any resolution up to 8192 px a side, at draft, edit or presentation quality (presentation by
// default: supersampled, shadows cast on a lit floor, ambient occlusion; views/RenderQuality.h),
// optionally with a transparent background.
#pragma once

#include "views/CameraPreset.h"
#include "views/RenderQuality.h"

#include <QDialog>
#include <QSize>
#include <QString>

class QCheckBox;
class QComboBox;
class QLineEdit;
class QSpinBox;

namespace model {
class Document;
}

namespace app {

struct ExportImageSettings {
    QString path;
    QSize size{1920, 1080};
    bool transparentBackground = false;
    bool gridAndAxes = true;
    views::RenderQuality quality = views::RenderQuality::Presentation;
};

/// Renders the document as seen by `camera` into settings.path (PNG). One-line reason on failure.
bool exportViewImage(const model::Document& document, const views::CameraState& camera,
                     const ExportImageSettings& settings, QString* error);

class ExportImageDialog : public QDialog {
    Q_OBJECT
public:
    /// viewSize: the view's size in pixels, which sets the proportions kept when "keep the view's
    /// proportions" is on; suggestedPath: where the file goes unless the user picks another.
    ExportImageDialog(QSize viewSize, const QString& suggestedPath, QWidget* parent = nullptr);

    ExportImageSettings settings() const;
    void setImageSize(QSize size);
    QSpinBox* widthBox() const { return width_; }
    QSpinBox* heightBox() const { return height_; }
    QCheckBox* keepProportionsBox() const { return keep_; }
    QCheckBox* transparentBox() const { return transparent_; }
    QCheckBox* gridBox() const { return grid_; }
    QComboBox* qualityBox() const { return quality_; }
    QLineEdit* pathEdit() const { return path_; }

    void accept() override;

private:
    void widthEdited(int width);
    void heightEdited(int height);
    void sideEdited(int value, QSpinBox* other, int otherView, int thisView);
    void presetChosen(int index);
    void browse();

    QSize viewSize_;
    QSpinBox* width_ = nullptr;
    QSpinBox* height_ = nullptr;
    QCheckBox* keep_ = nullptr;
    QComboBox* presets_ = nullptr;
    QCheckBox* transparent_ = nullptr;
    QCheckBox* grid_ = nullptr;
    QComboBox* quality_ = nullptr;
    QLineEdit* path_ = nullptr;
    bool updating_ = false;
};

} // namespace app
