// CursorSource: the one interface every producer of cursor updates implements (NatNet rigid bodies,
// WiiMote buttons, SpaceMouse, mouse and keyboard, replay of a recording). CursorHub listens to
// cursorChanged; tools never see a source directly, so every tool has one code path.
// ManualCursorSource is the mouse/keyboard (and test) source: the caller sets the state.
#pragma once

#include "input/CursorState.h"

#include <QObject>

namespace input {

class CursorSource : public QObject {
    Q_OBJECT
public:
    /// Tracking: poses need the cursor's calibration; Scene: poses are already scene mm.
    enum class Space { Tracking, Scene };

    explicit CursorSource(QObject* parent = nullptr) : QObject(parent) {}
    ~CursorSource() override;

    virtual QString sourceName() const = 0;
    virtual Space space() const { return Space::Tracking; }

signals:
    void cursorChanged(const input::CursorState& state);
    void statusChanged(const QString& text); ///< human-readable, for the Devices dock
};

class ManualCursorSource : public CursorSource {
    Q_OBJECT
public:
    explicit ManualCursorSource(QString cursorName = QStringLiteral("mouse"),
                                QObject* parent = nullptr);

    QString sourceName() const override { return QStringLiteral("manual"); }
    Space space() const override { return Space::Scene; }
    QString cursorName() const { return state_.name; }
    const CursorState& state() const { return state_; }

    void setPose(const Eigen::Vector3d& sceneMm,
                 const Eigen::Quaterniond& orientation = Eigen::Quaterniond::Identity());
    void setButtons(quint32 buttons);
    void press(quint32 button) { setButtons(state_.buttons | button); }
    void release(quint32 button) { setButtons(state_.buttons & ~button); }
    void setValid(bool valid);
    /// Which fields updates carry (default All; Pose to stand in for a tracker in tests).
    void setFields(quint8 fields) { fields_ = fields; }

private:
    void publish();
    CursorState state_;
    quint8 fields_ = CursorState::All;
};

} // namespace input
