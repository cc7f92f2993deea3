// PhysicsActions: the Physics menu, one small reaction per action (after ParaView's pqReaction),
// wired to the editor session: Find Form (Ctrl+Alt+F: the parts glide to the nearest pose where the
// strings' pretensions balance, then one undo step), Make It Hang (Ctrl+Alt+H: hooks only —
// moved, lengthened or up to three new ones — previewed in a dialog that lists every change and
// the verdict after it, then one undo step), Simulate (Ctrl+R) and Check Now. Where an action
// cannot help it says why, names the cause and what would, and changes nothing.
#pragma once

#include <QObject>

class QAction;
class QVariantAnimation;
class QWidget;

namespace physics {
struct SuggestHooksResult;
}
namespace views {
class ViewLayout;
}

namespace app {

class EditorSession;

class PhysicsActions : public QObject {
    Q_OBJECT
public:
    PhysicsActions(EditorSession& session, views::ViewLayout& layout, QWidget* dialogParent,
                   QObject* parent = nullptr);

    QAction* findFormAction() const { return findForm_; }
    QAction* makeItHangAction() const { return makeItHang_; }
    QAction* simulateAction() const { return simulate_; }
    QAction* checkNowAction() const { return checkNow_; }
    QList<QAction*> actions() const { return {findForm_, makeItHang_, simulate_, checkNow_}; }

    /// Finds the form and animates it over `milliseconds` (0: at once) before applying it. False
    /// (and a message box saying why) when there is no form nearby.
    bool findForm(int milliseconds = 700);
    /// Suggests hooks; with `confirm` shows the preview and applies on Apply, else applies at once.
    /// False when hooks cannot do it (a message box says why) or the preview was cancelled.
    bool makeItHang(bool confirm = true);
    /// The last message (what an action did, or why it changed nothing).
    QString lastMessage() const { return message_; }

signals:
    void message(const QString& text);

private:
    void applyHooks(const physics::SuggestHooksResult& result);

    EditorSession& session_;
    views::ViewLayout& layout_;
    QWidget* dialogParent_;
    QAction* findForm_;
    QAction* makeItHang_;
    QAction* simulate_;
    QAction* checkNow_;
    QVariantAnimation* animation_ = nullptr;
    QString message_;
};

} // namespace app
