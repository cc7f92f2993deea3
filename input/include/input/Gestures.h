// Gestures of tracked hands that stand in for a button: plain classes working on cursor positions
// (scene mm) and time (microseconds, CursorHub::nowUs()), without Qt signals or devices.
//  - DwellDetector: holding still within `radiusMm` for `holdS` seconds toggles the gesture —
//    the first dwell presses (a stroke starts), the next one releases (the stroke ends). After a
//    toggle the hand must first leave the radius before another dwell counts, so one long rest
//    does not start and end a stroke at once.
//  - PinchDetector: two tracked bodies closer than `pressMm` are pressed; they are released when
//    they are farther apart than `releaseMm` (>= pressMm: a little hysteresis against jitter).
#pragma once

#include <Eigen/Core>
#include <QtGlobal>

#include <optional>

namespace input {

class DwellDetector {
public:
    struct Settings {
        double radiusMm = 15.0; ///< the hand counts as still within this radius
        double holdS = 1.0;     ///< ... for this long
    };
    /// What an update did to the gesture.
    enum class Edge { None, Pressed, Released };

    DwellDetector() = default;
    explicit DwellDetector(const Settings& settings) : settings_(settings) {}

    /// Settings with a non-finite or non-positive radius or hold time are refused (false).
    bool setSettings(const Settings& settings);
    const Settings& settings() const { return settings_; }

    /// One tracked position at time `us`. An untracked hand (`valid` false) releases a pressed
    /// gesture and starts over.
    Edge update(const Eigen::Vector3d& positionMm, qint64 us, bool valid = true);
    bool isPressed() const { return pressed_; }
    /// Seconds the hand has been still so far (0 while it moves or must first move away).
    double stillSeconds(qint64 us) const;
    void reset();

private:
    Settings settings_;
    std::optional<Eigen::Vector3d> anchor_; ///< where the current still period began
    qint64 anchorUs_ = 0;
    bool armed_ = true; ///< false after a toggle until the hand leaves the radius
    bool pressed_ = false;
};

class PinchDetector {
public:
    struct Settings {
        double pressMm = 40.0;   ///< closer than this: pressed
        double releaseMm = 60.0; ///< farther than this: released
    };
    enum class Edge { None, Pressed, Released };

    PinchDetector() = default;
    explicit PinchDetector(const Settings& settings) : settings_(settings) {}
    /// Refused (false) unless 0 < pressMm <= releaseMm, both finite.
    bool setSettings(const Settings& settings);
    const Settings& settings() const { return settings_; }

    /// The two bodies' positions; either untracked releases.
    Edge update(const Eigen::Vector3d& a, bool aValid, const Eigen::Vector3d& b, bool bValid);
    bool isPressed() const { return pressed_; }
    void reset() { pressed_ = false; }

private:
    Settings settings_;
    bool pressed_ = false;
};

} // namespace input
