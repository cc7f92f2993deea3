// The Edit menu's reactions (see EditActions.h).
#include "EditActions.h"

#include "DocumentFiles.h"
#include "Edits.h"
#include "PreferencesDialog.h"
#include "app/EditorSession.h"
#include "model/Document.h"
#include "views/Selection.h"

#include <Eigen/Core>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QAction>
#include <QApplication>
#include <QComboBox>
#include <QIcon>
#include <QKeyEvent>
#include <QLineEdit>
#include <QMenu>
#include <QPlainTextEdit>
#include <QTextEdit>
#include <QUndoStack>
#include <QWidget>

namespace app {

EditActions::EditActions(EditorSession& session, views::ViewLayout& layout, QWidget* window,
                         QObject* parent)
    : QObject(parent), session_(session), layout_(layout), window_(window) {
    QUndoStack& stack = session_.document().undoStack();
    undo_ = stack.createUndoAction(this, tr("&Undo"));
    undo_->setShortcut(QKeySequence::Undo);
    undo_->setIcon(QIcon(QStringLiteral(":/icons/undo.svg")));
    redo_ = stack.createRedoAction(this, tr("&Redo"));
    redo_->setShortcuts({QKeySequence::Redo, QKeySequence(Qt::CTRL | Qt::Key_Y)});
    redo_->setIcon(QIcon(QStringLiteral(":/icons/redo.svg")));

    delete_ = new QAction(tr("&Delete Selection"), this);
    delete_->setObjectName(QStringLiteral("DeleteAction"));
    delete_->setShortcuts({QKeySequence::Delete, QKeySequence(Qt::Key_Backspace)});
    // Window-wide: Delete removes the selected objects wherever the focus is (the Outliner, a
    // view), except in a text field, which keeps its own Delete (Qt gives the focused editor's
    // ShortcutOverride priority).
    delete_->setShortcutContext(Qt::WindowShortcut);
    delete_->setStatusTip(tr("Delete the selected hoops, sectors, stringings and hooks"));
    connect(delete_, &QAction::triggered, this, &EditActions::deleteSelection);

    selectNone_ = new QAction(tr("Select &None"), this);
    selectNone_->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_A));
    connect(selectNone_, &QAction::triggered, this, [this] { session_.selection().clear(); });

    // Nudges: enabled only while hoops are selected, so that otherwise the keys reach the focused
    // widget.
    struct Nudge {
        Qt::Key key;
        Eigen::Vector3d direction;
        QString text;
    };
    const Nudge nudges[] = {{Qt::Key_Left, {-1, 0, 0}, tr("Nudge −X")},
                            {Qt::Key_Right, {1, 0, 0}, tr("Nudge +X")},
                            {Qt::Key_Up, {0, 1, 0}, tr("Nudge +Y")},
                            {Qt::Key_Down, {0, -1, 0}, tr("Nudge −Y")},
                            {Qt::Key_PageUp, {0, 0, 1}, tr("Nudge +Z")},
                            {Qt::Key_PageDown, {0, 0, -1}, tr("Nudge −Z")}};
    const std::pair<Qt::KeyboardModifiers, double> steps[] = {
        {Qt::NoModifier, 10.0}, {Qt::ShiftModifier, 100.0}, {Qt::ControlModifier, 1.0}};
    for (const Nudge& nudge : nudges) {
        for (const auto& [modifiers, mm] : steps) {
            auto* action = new QAction(QStringLiteral("%1 (%2 mm)").arg(nudge.text).arg(mm), this);
            action->setShortcut(QKeySequence(nudge.key | modifiers));
            action->setShortcutContext(Qt::WindowShortcut);
            action->setEnabled(false);
            const Eigen::Vector3d delta = nudge.direction * mm;
            connect(action, &QAction::triggered, this, [this, delta] {
                edits::nudgeHoops(session_.document(), session_.selection().hoops(), delta);
            });
            nudges_ << action;
        }
    }
    auto followSelection = [this] {
        const bool hoops = !session_.selection().hoops().isEmpty();
        for (QAction* action : nudges_)
            action->setEnabled(hoops);
    };
    connect(&session_.selection(), &views::SelectionModel::changed, this, followSelection);
    window_->addActions(nudges_);
    qApp->installEventFilter(this);

    preferences_ = new QAction(tr("&Preferences…"), this);
    preferences_->setObjectName(QStringLiteral("PreferencesAction"));
    preferences_->setShortcut(QKeySequence::Preferences);
    preferences_->setMenuRole(QAction::PreferencesRole);
    preferences_->setStatusTip(tr("Autosave interval, orbit style and other settings"));
    connect(preferences_, &QAction::triggered, this, [this] {
        PreferencesDialog dialog(session_.files(), &layout_, window_);
        dialog.exec();
    });
}

void EditActions::fillMenu(QMenu* menu) const {
    menu->addAction(undo_);
    menu->addAction(redo_);
    menu->addSeparator();
    menu->addAction(delete_);
    menu->addAction(selectNone_);
    QMenu* nudge = menu->addMenu(tr("N&udge Selection"));
    for (int i = 0; i < nudges_.size(); i += 3)
        nudge->addAction(nudges_[i]); // 10 mm; Shift and Ctrl change the step (window shortcuts)
    menu->addSeparator();
    menu->addAction(preferences_);
}

bool EditActions::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() != QEvent::ShortcutOverride)
        return false;
    const int key = static_cast<QKeyEvent*>(event)->key();
    if (key != Qt::Key_Left && key != Qt::Key_Right && key != Qt::Key_Up && key != Qt::Key_Down &&
        key != Qt::Key_PageUp && key != Qt::Key_PageDown)
        return false;
    for (QObject* o = watched; o; o = o->parent()) {
        if (qobject_cast<QAbstractSpinBox*>(o) || qobject_cast<QLineEdit*>(o) ||
            qobject_cast<QComboBox*>(o) || qobject_cast<QAbstractSlider*>(o) ||
            qobject_cast<QTextEdit*>(o) || qobject_cast<QPlainTextEdit*>(o)) {
            event->accept(); // the key goes to the field, not to a nudge
            return false;
        }
        if (o->isWidgetType() && static_cast<QWidget*>(o)->isWindow())
            break;
    }
    return false;
}

void EditActions::deleteSelection() {
    views::SelectionModel& selection = session_.selection();
    if (edits::deleteItems(session_.document(), selection.items()))
        selection.prune(session_.document());
}

} // namespace app
