// ImportMeshDialog: File → Import Mesh… — asks the file's unit (or a scale) and up axis (both
// defaulting to the format's: docs/INTERCHANGE.md; for COLLADA and X3D "as the file says" first,
// their own unit and up-axis statements), the part's name,
// density and whether to centre it, shows the resulting size in mm, then imports it as a mesh part
// in one undo step. A file that cannot be read or is not closed is reported; nothing changes.
// STEP and IGES carry their unit (the unit box is disabled) and ask a chord tolerance instead.
#pragma once

#include "MeshImport.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;

namespace model {
class Document;
}

namespace app {

/// interchange::readMesh on a thread of its own, with a progress dialog over `parent` once the
/// read has taken 0.4 s ("Reading NAME…", a busy bar, Cancel; object name "MeshReadProgress"): the
/// window stays alive however long the read takes, and Cancel returns at once ("reading was
/// cancelled"; a read in the child process, STEP or IGES, is stopped; one by the project's own
/// parsers finishes on its thread and is dropped).
std::optional<interchange::MeshReadResult>
readMeshShowingProgress(QWidget* parent, const QString& path, interchange::ReadMeshOptions options,
                        QString* error);

class ImportMeshDialog : public QDialog {
    Q_OBJECT
public:
    ImportMeshDialog(model::Document& document, const QString& path, QWidget* parent = nullptr);

    MeshImportRequest request() const;
    /// The file's size along x, y, z in mm with the current unit, or empty when unreadable.
    QString sizeText() const;
    const MeshImportOutcome& outcome() const { return outcome_; }

    QComboBox* unitBox() const { return units_; }
    QComboBox* upBox() const { return up_; }
    QDoubleSpinBox* densityBox() const { return density_; }
    QDoubleSpinBox* chordBox() const { return chord_; } ///< null unless STEP/IGES
    QLineEdit* nameEdit() const { return name_; }

    void accept() override;

private:
    void updateSize();
    void readPreview();        // again when the up axis changes (a turn, not a scale) or the chord
    bool unitFromFile() const; // the unit box says "as the file says" (COLLADA, X3D)
    double previewScale() const; // the factor from the preview's mm to the import's

    model::Document& document_;
    QString path_;
    std::optional<interchange::MeshReadResult>
        preview_; // read in mm once: the size label and the import
    QString previewError_;
    bool previewInFileUnit_ = false; // the preview was read in the file's own unit, not in mm
    QComboBox* units_ = nullptr;
    QComboBox* up_ = nullptr;
    QDoubleSpinBox* chord_ = nullptr; // STEP/IGES: the tessellation's chord tolerance
    bool cad_ = false;                // STEP/IGES: the file carries its unit
    QDoubleSpinBox* density_ = nullptr;
    QLineEdit* name_ = nullptr;
    QCheckBox* centre_ = nullptr;
    QLabel* size_ = nullptr;
    MeshImportOutcome outcome_;
};

} // namespace app
