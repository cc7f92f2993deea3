// PreferencesDialog (Edit → Preferences…): the editor's settings that are not a view toggle.
// "Autosave every N s" (0 = off) is stored in QSettings under files/autosaveSeconds, the key
// DocumentFiles reads at start, and applied to the running DocumentFiles when accepted. "Orbit"
// (turntable, Z up — the default —, or trackball) is stored under view/orbitStyle and applied to
// every view.
#pragma once

#include <QDialog>

class QComboBox;
class QSpinBox;

namespace views {
class ViewLayout;
}

namespace app {

class DocumentFiles;

class PreferencesDialog : public QDialog {
    Q_OBJECT
public:
    static constexpr const char* autosaveKey = "files/autosaveSeconds";
    static constexpr int maxAutosaveSeconds = 24 * 3600;
    static constexpr const char* orbitKey = "view/orbitStyle";

    PreferencesDialog(DocumentFiles& files, views::ViewLayout* layout, QWidget* parent = nullptr);

    QSpinBox* autosaveSeconds() const { return autosave_; }
    QComboBox* orbitStyle() const { return orbit_; }
    /// Applies the saved orbit style to the views (at start).
    static void applySavedOrbitStyle(views::ViewLayout& layout);
    /// Stores the values in QSettings and applies them (what OK does).
    void apply();

private:
    DocumentFiles& files_;
    views::ViewLayout* layout_;
    QSpinBox* autosave_;
    QComboBox* orbit_;
};

} // namespace app
