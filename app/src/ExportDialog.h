// ExportDialog: File -> Export…: the output file, its format (every one of
// interchange::exportFormats(), STEP and 3MF included), how strings are written (tubes, lines —
// STEP: wires —, none; lines only where the format holds them), the scale (fixed for STEP, which
// is mm) and, for OBJ, STL and PLY, the up axis (defaulting to the format's), and for STEP the
// drilled holes and their diameter. On accept it exports through interchange::exportDocument on a
// worker thread, behind a modal progress dialog with Cancel (exportWithProgress). The document is
// only read; errors go to a message box.
#pragma once

#include <interchange/Export.h>

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLineEdit;
class QPushButton;

namespace model {
class Document;
}

namespace app {

class ExportDialog : public QDialog {
    Q_OBJECT
public:
    explicit ExportDialog(QWidget* parent = nullptr, const QString& suggestedPath = {});

    QString path() const;
    interchange::ExportOptions options() const;
    void setPath(const QString& path);
    void setFormat(interchange::ExportFormat format);
    void setStrings(interchange::StringsAs strings);
    /// Ignored by formats whose up axis is fixed (the box is disabled for them).
    void setUp(interchange::UpAxis up);
    /// STEP only (the box is disabled for the other formats).
    void setHoles(bool holes);

    /// Exports with the dialog's settings; false with a one-line *error.
    bool exportDocument(const model::Document& document, QString* error) const;

    /// Shows the dialog, exports on OK; a failure is shown in a message box and the dialog stays
    /// open so the user can change the settings. Returns true when a file was written.
    static bool run(QWidget* parent, const model::Document& document, const QString& suggestedPath);

    /// Exports on a worker thread — a copy of the document's data, swept there, so nothing is
    /// shared with the window — while an application-modal QProgressDialog ("ExportProgress",
    /// shown after 400 ms) blocks edits, follows options.progress and offers Cancel. A worker,
    /// not steps on the GUI thread, because one hoop's OpenCASCADE loft or drilling is one long
    /// call that cannot be cut into event-loop steps: the window keeps repainting and Cancel acts
    /// at the next hoop. A cancel gives false with *error "cancelled" and no file.
    static bool exportWithProgress(QWidget* parent, const model::Document& document,
                                   interchange::ExportOptions options, const QString& path,
                                   QString* error);

private:
    void formatChanged();
    void browse();

    QLineEdit* path_ = nullptr;
    QComboBox* format_ = nullptr;
    QComboBox* strings_ = nullptr;
    QDoubleSpinBox* scale_ = nullptr;
    QComboBox* up_ = nullptr;
    QCheckBox* holes_ = nullptr;
    QDoubleSpinBox* holeDiameter_ = nullptr;
};

} // namespace app
