// TemplateActions: see TemplateActions.h.
#include "TemplateActions.h"

#include "DocumentFiles.h"
#include "TensegrityDialog.h"
#include "views/ViewLayout.h"

#include <QAction>

namespace app {

TemplateActions::TemplateActions(DocumentFiles& files, views::ViewLayout& layout,
                                 QWidget* dialogParent, QObject* parent)
    : QObject(parent), files_(files), layout_(layout), dialogParent_(dialogParent) {
    prism_ = new QAction(tr("&Tensegrity Prism…"), this);
    prism_->setObjectName(QStringLiteral("NewTensegrityPrismAction"));
    prism_->setStatusTip(tr("A new sculpture: a self-stressed tensegrity prism of 3 to 12 struts, "
                            "standing or hanging"));
    connect(prism_, &QAction::triggered, this, &TemplateActions::newPrism);
}

void TemplateActions::newPrism() {
    TensegrityDialog dialog(dialogParent_);
    if (dialog.exec() != QDialog::Accepted || !dialog.result().ok)
        return;
    if (!files_.newFromData(dialog.result().data))
        return;
    layout_.zoomAllToFit();
    emit message(dialog.result().message);
}

} // namespace app
