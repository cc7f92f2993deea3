// Wheel events only for focused fields (see WheelGuard.h).
#include "WheelGuard.h"

#include <QAbstractScrollArea>
#include <QAbstractSlider>
#include <QAbstractSpinBox>
#include <QChildEvent>
#include <QComboBox>
#include <QCoreApplication>
#include <QScrollBar>
#include <QWheelEvent>
#include <QWidget>

namespace app {

namespace {
bool isField(QObject* object) {
    return qobject_cast<QAbstractSpinBox*>(object) || qobject_cast<QComboBox*>(object) ||
           (qobject_cast<QAbstractSlider*>(object) && !qobject_cast<QScrollBar*>(object));
}
} // namespace

void WheelGuard::install(QWidget* root) {
    auto* guard = new WheelGuard(root);
    root->installEventFilter(guard); // children added later (panels rebuild their fields)
    for (QWidget* child : root->findChildren<QWidget*>())
        guard->guard(child);
}

void WheelGuard::guard(QWidget* widget) {
    if (isField(widget)) {
        widget->setFocusPolicy(Qt::StrongFocus); // click or Tab, never the wheel
        widget->removeEventFilter(this);
        widget->installEventFilter(this);
    } else if (!widget->property("stringsculptWheelGuard").toBool()) {
        // Containers: watch for the fields they get later.
        widget->setProperty("stringsculptWheelGuard", true);
        widget->installEventFilter(this);
    }
}

bool WheelGuard::eventFilter(QObject* watched, QEvent* event) {
    if (event->type() == QEvent::ChildAdded || event->type() == QEvent::ChildPolished) {
        if (auto* child = qobject_cast<QWidget*>(static_cast<QChildEvent*>(event)->child())) {
            guard(child);
            for (QWidget* grandChild : child->findChildren<QWidget*>())
                guard(grandChild);
        }
        return false;
    }
    if (event->type() != QEvent::Wheel || !isField(watched))
        return false;
    auto* field = static_cast<QWidget*>(watched);
    if (field->hasFocus())
        return false; // a focused field takes the wheel, as the user chose it
    // Hand the wheel to the panel's scroll area (the nearest one above the field).
    for (QWidget* up = field->parentWidget(); up; up = up->parentWidget()) {
        if (auto* area = qobject_cast<QAbstractScrollArea*>(up)) {
            QCoreApplication::sendEvent(area->verticalScrollBar(), event);
            return true;
        }
    }
    return true; // no scroll area: the wheel does nothing rather than edit
}

} // namespace app
