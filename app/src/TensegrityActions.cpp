// TensegrityActions: see TensegrityActions.h.
#include "TensegrityActions.h"

#include "DocumentFiles.h"
#include "TensegrityDialog.h"
#include "physics/FormFinding.h"
#include "views/ViewLayout.h"

#include <model/Document.h>

#include <QAction>
#include <QMessageBox>
#include <QVariantAnimation>

#include <memory>

namespace app {

TensegrityActions::TensegrityActions(model::Document& document, views::ViewLayout& layout, DocumentFiles& files,
                                     QWidget* dialogParent, QObject* parent)
    : QObject(parent), document_(document), layout_(layout), files_(files), dialogParent_(dialogParent) {
    newPrism_ = new QAction(tr("&Tensegrity Prism…"), this);
    newPrism_->setObjectName(QStringLiteral("NewTensegrityPrismAction"));
    newPrism_->setStatusTip(tr("A new sculpture: a self-stressed tensegrity prism of 3 to 12 struts, standing or hanging"));
    connect(newPrism_, &QAction::triggered, this, &TensegrityActions::newPrism);
    findForm_ = new QAction(tr("Find &Form"), this);
    findForm_->setObjectName(QStringLiteral("FindFormAction"));
    findForm_->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_F));
    findForm_->setStatusTip(tr("Move the parts to the nearest pose where the strings' pretensions balance with every "
                               "string taut (one undo step)"));
    connect(findForm_, &QAction::triggered, this, [this] { findForm(); });
}

void TensegrityActions::newPrism() {
    TensegrityDialog dialog(dialogParent_);
    if (dialog.exec() != QDialog::Accepted || !dialog.result().ok)
        return;
    if (!files_.newFromData(dialog.result().data))
        return;
    layout_.zoomAllToFit();
    message_ = dialog.result().message;
    emit message(message_);
}

bool TensegrityActions::findForm(int milliseconds) {
    if (animation_)
        return false;   // one at a time
    const physics::DocumentFormFind form = physics::findForm(document_);
    message_ = form.message;
    if (!form.ok) {
        emit message(message_);
        QMessageBox::information(dialogParent_, tr("Find Form"), form.message);
        return false;
    }
    // The parts glide from where they are to the found form, then the edit is made.
    struct Motion {
        model::HoopId id;
        model::Pose from, to;
    };
    auto motions = std::make_shared<std::vector<Motion>>();
    for (const physics::DocumentFormFind::Part& p : form.parts)
        if (const model::Hoop* hoop = document_.hoop(p.id))
            motions->push_back({p.id, hoop->pose, p.pose});
    auto apply = [this, form] {
        layout_.setPoseOverrides({});
        physics::applyForm(document_, form);
        emit message(message_);
    };
    if (milliseconds <= 0) {
        apply();
        return true;
    }
    animation_ = new QVariantAnimation(this);
    animation_->setDuration(milliseconds);
    animation_->setStartValue(0.0);
    animation_->setEndValue(1.0);
    animation_->setEasingCurve(QEasingCurve::InOutCubic);
    connect(animation_, &QVariantAnimation::valueChanged, this, [this, motions](const QVariant& value) {
        const double t = value.toDouble();
        std::vector<std::pair<model::HoopId, Eigen::Isometry3d>> deltas;
        for (const Motion& m : *motions) {
            model::Pose now;
            now.position = (1.0 - t) * m.from.position + t * m.to.position;
            now.rotation = m.from.rotation.normalized().slerp(t, m.to.rotation.normalized());
            deltas.emplace_back(m.id, now.isometry() * m.from.isometry().inverse());
        }
        layout_.setPoseOverrides(deltas);
    });
    connect(animation_, &QVariantAnimation::finished, this, [this, apply] {
        animation_->deleteLater();
        animation_ = nullptr;
        apply();
    });
    animation_->start();
    return true;
}

} // namespace app
