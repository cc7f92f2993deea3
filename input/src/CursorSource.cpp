// CursorSource's out-of-line destructor (anchors the vtable) and ManualCursorSource, the
// mouse/keyboard/test source that publishes whatever its caller sets.
#include "input/CursorSource.h"

#include "input/CursorHub.h"

namespace input {

CursorSource::~CursorSource() = default;

ManualCursorSource::ManualCursorSource(QString cursorName, QObject* parent) : CursorSource(parent) {
    state_.name = std::move(cursorName);
    state_.valid = true;
}

void ManualCursorSource::setPose(const Eigen::Vector3d& sceneMm,
                                 const Eigen::Quaterniond& orientation) {
    state_.position = sceneMm;
    state_.orientation = orientation.normalized();
    publish();
}

void ManualCursorSource::setButtons(quint32 buttons) {
    state_.buttons = buttons;
    publish();
}

void ManualCursorSource::setValid(bool valid) {
    state_.valid = valid;
    publish();
}

void ManualCursorSource::publish() {
    state_.timestampUs = CursorHub::nowUs();
    state_.fields = fields_;
    emit cursorChanged(state_);
}

} // namespace input
