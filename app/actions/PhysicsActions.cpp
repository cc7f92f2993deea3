// PhysicsActions: see PhysicsActions.h.
#include "PhysicsActions.h"

#include "app/EditorSession.h"
#include "physics/FormFinding.h"
#include "physics/SuggestHooks.h"
#include "views/ViewLayout.h"

#include <model/Document.h>
#include <model/UndoMacro.h>
#include <model/commands/HookCommands.h>

#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QPushButton>
#include <QVariantAnimation>

#include <memory>

namespace app {

PhysicsActions::PhysicsActions(EditorSession& session, views::ViewLayout& layout,
                               QWidget* dialogParent, QObject* parent)
    : QObject(parent), session_(session), layout_(layout), dialogParent_(dialogParent) {
    findForm_ = new QAction(tr("Find &Form"), this);
    findForm_->setObjectName(QStringLiteral("FindFormAction"));
    findForm_->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_F));
    findForm_->setStatusTip(
        tr("Move the parts to the nearest pose where the strings' pretensions balance with every "
           "string taut (one undo step)"));
    connect(findForm_, &QAction::triggered, this, [this] { findForm(); });
    makeItHang_ = new QAction(tr("Make It &Hang…"), this);
    makeItHang_->setObjectName(QStringLiteral("MakeItHangAction"));
    makeItHang_->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_H));
    makeItHang_->setStatusTip(
        tr("Move, lengthen or add hooks (never a part or a string) so that the design hangs "
           "exactly as drawn; shows the changes before making them"));
    connect(makeItHang_, &QAction::triggered, this, [this] { makeItHang(); });
    simulate_ = new QAction(tr("&Simulate"), this);
    simulate_->setObjectName(QStringLiteral("SimulateAction"));
    simulate_->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_R));
    simulate_->setStatusTip(tr("Hang the sculpture in a Bullet simulation and watch it settle"));
    connect(simulate_, &QAction::triggered, this, [this] { session_.startSimulation(); });
    checkNow_ = new QAction(tr("&Check Now"), this);
    checkNow_->setObjectName(QStringLiteral("CheckNowAction"));
    checkNow_->setStatusTip(
        tr("Run the static check now (also when \"Check while editing\" is off)"));
    connect(checkNow_, &QAction::triggered, this, [this] { session_.checkNow(); });
}

bool PhysicsActions::findForm(int milliseconds) {
    if (animation_)
        return false; // one at a time
    model::Document& document = session_.document();
    const physics::DocumentFormFind form = physics::findForm(document);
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
        if (const model::Hoop* hoop = document.hoop(p.id))
            motions->push_back({p.id, hoop->pose, p.pose});
    auto apply = [this, form] {
        layout_.setPoseOverrides({});
        physics::applyForm(session_.document(), form);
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
    connect(
        animation_, &QVariantAnimation::valueChanged, this, [this, motions](const QVariant& value) {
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

bool PhysicsActions::makeItHang(bool confirm) {
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const physics::SuggestHooksResult result = physics::suggestHooks(session_.document());
    QApplication::restoreOverrideCursor();
    message_ = result.message;
    emit message(message_);
    if (!result.ok) {
        QString text = result.message;
        if (!result.causeText.isEmpty())
            text += QStringLiteral("\n\n") + result.causeText;
        if (!result.suggestion.isEmpty())
            text += QStringLiteral("\n\n") + tr("What would: %1").arg(result.suggestion);
        QMessageBox::information(dialogParent_, tr("Make It Hang"), text);
        return false;
    }
    if (!result.changed) {
        QMessageBox::information(dialogParent_, tr("Make It Hang"), result.message);
        return false;
    }
    if (confirm) {
        // The preview: every change in words and the verdict after it; nothing is changed yet.
        QStringList lines;
        for (const physics::HookChange& c : result.changes)
            lines << QStringLiteral("• ") + c.text;
        QMessageBox box(QMessageBox::Question, tr("Make It Hang"),
                        tr("%1\n\nThe hooks would change like this:").arg(result.message),
                        QMessageBox::NoButton, dialogParent_);
        box.setObjectName(QStringLiteral("MakeItHangPreview"));
        box.setInformativeText(lines.join(QLatin1Char('\n')) + QStringLiteral("\n\n") +
                               tr("Afterwards: %1").arg(result.after.headline));
        QPushButton* apply = box.addButton(tr("Apply"), QMessageBox::AcceptRole);
        box.addButton(QMessageBox::Cancel);
        box.setDefaultButton(apply);
        box.exec();
        if (box.clickedButton() != static_cast<QAbstractButton*>(apply))
            return false;
    }
    applyHooks(result);
    return true;
}

void PhysicsActions::applyHooks(const physics::SuggestHooksResult& result) {
    model::Document& document = session_.document();
    model::UndoMacro macro(document.undoStack(), tr("Make it hang"));
    for (const physics::HookChange& c : result.changes) {
        if (c.kind == physics::HookChange::Kind::Added)
            document.undoStack().push(new model::AddHookCommand(document, c.after));
        else if (document.hook(c.after.id))
            document.undoStack().push(new model::EditHookCommand(document, c.after));
    }
}

} // namespace app
