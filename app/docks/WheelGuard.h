// WheelGuard: fields in a panel take the mouse wheel only when they have the keyboard focus
// (clicked or tabbed into). Over an unfocused spin box, combo box or slider the wheel scrolls the
// panel instead of changing the value — scrolling to see more fields must never edit geometry.
#pragma once

#include <QObject>

class QWidget;

namespace app {

class WheelGuard : public QObject {
    Q_OBJECT
public:
    /// Guards every spin box, combo box and slider under `root`, now and whenever one is added.
    static void install(QWidget* root);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    explicit WheelGuard(QObject* parent) : QObject(parent) {}
    void guard(QWidget* field);
};

} // namespace app
