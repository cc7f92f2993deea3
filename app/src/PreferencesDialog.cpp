// Edit → Preferences… (see PreferencesDialog.h).
#include "PreferencesDialog.h"

#include "DocumentFiles.h"

#include "views/ViewLayout.h"
#include "views/ViewportWidget.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace app {

PreferencesDialog::PreferencesDialog(DocumentFiles& files, views::ViewLayout* layout,
                                     QWidget* parent)
    : QDialog(parent), files_(files), layout_(layout) {
    setObjectName(QStringLiteral("PreferencesDialog"));
    setWindowTitle(tr("Preferences"));
    auto* form = new QFormLayout(this);
    autosave_ = new QSpinBox(this);
    autosave_->setObjectName(QStringLiteral("AutosaveSeconds"));
    autosave_->setRange(0, maxAutosaveSeconds);
    autosave_->setSingleStep(10);
    autosave_->setSuffix(tr(" s"));
    autosave_->setSpecialValueText(tr("off"));
    autosave_->setValue(files.autosaveInterval());
    autosave_->setToolTip(
        tr("How long after the first unsaved change the work is written to a recovery "
           "file (restored after a crash). 0 turns autosave off."));
    form->addRow(tr("Autosave every:"), autosave_);
    auto* note =
        new QLabel(tr("0 = off. The recovery file is removed after every clean save."), this);
    note->setWordWrap(true);
    form->addRow(note);
    orbit_ = new QComboBox(this);
    orbit_->setObjectName(QStringLiteral("OrbitStyle"));
    orbit_->addItem(tr("Turntable (Z stays up)"), QStringLiteral("turntable"));
    orbit_->addItem(tr("Trackball (free, can roll)"), QStringLiteral("trackball"));
    orbit_->setCurrentIndex(
        QSettings().value(QLatin1String(orbitKey)).toString() == QLatin1String("trackball") ? 1
                                                                                            : 0);
    orbit_->setToolTip(tr("How a drag turns the perspective views: as a turntable about the "
                          "vertical, like Blender and Rhino, or as a free trackball"));
    form->addRow(tr("Orbit:"), orbit_);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        apply();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

void PreferencesDialog::apply() {
    QSettings settings;
    settings.setValue(QLatin1String(autosaveKey), autosave_->value());
    files_.setAutosaveInterval(autosave_->value());
    settings.setValue(QLatin1String(orbitKey), orbit_->currentData());
    if (layout_)
        applySavedOrbitStyle(*layout_);
}

void PreferencesDialog::applySavedOrbitStyle(views::ViewLayout& layout) {
    const bool trackball =
        QSettings().value(QLatin1String(orbitKey)).toString() == QLatin1String("trackball");
    layout.setOrbitStyle(trackball ? views::OrbitStyle::Trackball : views::OrbitStyle::Turntable);
}

} // namespace app
