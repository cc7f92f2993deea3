// CursorSource's out-of-line destructor (anchors the vtable) and ManualCursorSource, the
// mouse/keyboard/test source that publishes whatever its caller sets.
#include "input/CursorSource.h"

#include "input/CursorHub.h"

namespace input {

CursorSource::~CursorSource() = default;

ManualCursorSource::ManualCursorSource(QString cursorName, QObject* parent) : CursorSource(parent) {
    m_state.name = std::move(cursorName);
    m_state.valid = true;
}

void ManualCursorSource::setPose(const Eigen::Vector3d& sceneMm,
                                 const Eigen::Quaterniond& orientation) {
    m_state.position = sceneMm;
    m_state.orientation = orientation.normalized();
    publish();
}

void ManualCursorSource::setButtons(quint32 buttons) {
    m_state.buttons = buttons;
    publish();
}

void ManualCursorSource::setValid(bool valid) {
    m_state.valid = valid;
    publish();
}

void ManualCursorSource::publish() {
    m_state.timestampUs = CursorHub::nowUs();
    m_state.fields = m_fields;
    emit cursorChanged(m_state);
}

} // namespace input
