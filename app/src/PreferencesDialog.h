// PreferencesDialog (Edit → Preferences…): the editor's settings that are not a view toggle.
// "Autosave every N s" (0 = off) is stored in QSettings under files/autosaveSeconds, the key
// DocumentFiles reads at start, and applied to the running DocumentFiles when accepted.
#pragma once

#include <QDialog>

class QSpinBox;

namespace app {

class DocumentFiles;

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    static constexpr const char* autosaveKey = "files/autosaveSeconds";
    static constexpr int maxAutosaveSeconds = 24 * 3600;

    PreferencesDialog(DocumentFiles& files, QWidget* parent = nullptr);

    QSpinBox* autosaveSeconds() const { return autosave_; }
    /// Stores the values in QSettings and applies them (what OK does).
    void apply();

private:
    DocumentFiles& files_;
    QSpinBox* autosave_;
};

} // namespace app
