// BuildSheetDialog: File → Build Sheet… — asks for the output folder and the options (knot
// allowance, stretch correction from the static analysis, DXF drilling templates and the drill
// diameter), writes the build sheet with a progress
// dialog (BuildSheetWriter) and opens the folder when done.
#pragma once

#include <QDialog>

class QCheckBox;
class QDoubleSpinBox;
class QLineEdit;

namespace model {
class Document;
}

namespace app {

class BuildSheetDialog : public QDialog {
    Q_OBJECT
public:
    /// documentPath: the open file ("" when unsaved), for the default folder and the summary.
    BuildSheetDialog(const model::Document& document, const QString& documentPath,
                     QWidget* parent = nullptr);

    QString folder() const;
    double knotAllowanceMm() const;
    bool withPhysics() const;
    bool dxfTemplates() const;
    /// 0: per sector (the thickest string through it + 0.5 mm), else every hole this size.
    double holeDiameterMm() const;
    bool openWhenDone() const;

    /// Writes the build sheet with the dialog's settings (progress shown); false with a message box
    /// on failure. Called by accept().
    bool writeNow(QString* error = nullptr);

public slots:
    void accept() override;

private:
    const model::Document& document_;
    QString documentPath_;
    QLineEdit* folder_ = nullptr;
    QDoubleSpinBox* allowance_ = nullptr;
    QCheckBox* physics_ = nullptr;
    QCheckBox* dxf_ = nullptr;
    QDoubleSpinBox* holeDiameter_ = nullptr;
    QCheckBox* open_ = nullptr;
};

} // namespace app
