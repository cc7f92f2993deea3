// Edit → Preferences… (see PreferencesDialog.h).
#include "PreferencesDialog.h"

#include "DocumentFiles.h"

#include <QDialogButtonBox>
#include <QFormLayout>
#include <QLabel>
#include <QSettings>
#include <QSpinBox>

namespace app {

PreferencesDialog::PreferencesDialog(DocumentFiles& files, QWidget* parent)
    : QDialog(parent), files_(files) {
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
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    form->addRow(buttons);
    connect(buttons, &QDialogButtonBox::accepted, this, [this] {
        apply();
        accept();
    });
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
}

void PreferencesDialog::apply() {
    QSettings().setValue(QLatin1String(autosaveKey), autosave_->value());
    files_.setAutosaveInterval(autosave_->value());
}

} // namespace app
