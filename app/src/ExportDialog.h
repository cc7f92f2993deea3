// ExportDialog: File -> Export…: the output file, its format, how strings are written (tubes,
// lines, none), the scale and, for OBJ, STL and PLY, the up axis (defaulting to the format's); on
// accept it exports through interchange::exportDocument. The document is only read; errors go to
// a message box.
#pragma once

#include <interchange/Export.h>

#include <QDialog>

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

    /// Exports with the dialog's settings; false with a one-line *error.
    bool exportDocument(const model::Document& document, QString* error) const;

    /// Shows the dialog, exports on OK; a failure is shown in a message box and the dialog stays
    /// open so the user can change the settings. Returns true when a file was written.
    static bool run(QWidget* parent, const model::Document& document, const QString& suggestedPath);

private:
    void formatChanged();
    void browse();

    QLineEdit* path_ = nullptr;
    QComboBox* format_ = nullptr;
    QComboBox* strings_ = nullptr;
    QDoubleSpinBox* scale_ = nullptr;
    QComboBox* up_ = nullptr;
};

} // namespace app
