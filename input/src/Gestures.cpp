// Dwell and pinch gestures (see Gestures.h).
#include "input/Gestures.h"

#include <cmath>

namespace input {

bool DwellDetector::setSettings(const Settings& settings) {
    if (!std::isfinite(settings.radiusMm) || !std::isfinite(settings.holdS) ||
        settings.radiusMm <= 0.0 || settings.holdS <= 0.0)
        return false;
    settings_ = settings;
    return true;
}

void DwellDetector::reset() {
    anchor_.reset();
    anchorUs_ = 0;
    armed_ = true;
    pressed_ = false;
}

DwellDetector::Edge DwellDetector::update(const Eigen::Vector3d& p, qint64 us, bool valid) {
    if (!valid || !p.allFinite()) {
        const bool was = pressed_;
        reset();
        return was ? Edge::Released : Edge::None;
    }
    if (!anchor_ || (p - *anchor_).norm() > settings_.radiusMm) {
        // Moving: a new still period may begin here; after a toggle the hand has now moved away.
        if (anchor_)
            armed_ = true;
        anchor_ = p;
        anchorUs_ = us;
        return Edge::None;
    }
    if (!armed_ || double(us - anchorUs_) * 1e-6 < settings_.holdS)
        return Edge::None;
    armed_ = false;
    pressed_ = !pressed_;
    return pressed_ ? Edge::Pressed : Edge::Released;
}

double DwellDetector::stillSeconds(qint64 us) const {
    if (!anchor_ || !armed_)
        return 0.0;
    return std::max(0.0, double(us - anchorUs_) * 1e-6);
}

bool PinchDetector::setSettings(const Settings& settings) {
    if (!std::isfinite(settings.pressMm) || !std::isfinite(settings.releaseMm) ||
        settings.pressMm <= 0.0 || settings.releaseMm < settings.pressMm)
        return false;
    settings_ = settings;
    return true;
}

PinchDetector::Edge PinchDetector::update(const Eigen::Vector3d& a, bool aValid,
                                          const Eigen::Vector3d& b, bool bValid) {
    const bool tracked = aValid && bValid && a.allFinite() && b.allFinite();
    const double d = tracked ? (a - b).norm() : 0.0;
    const bool now = tracked && (pressed_ ? d <= settings_.releaseMm : d < settings_.pressMm);
    if (now == pressed_)
        return Edge::None;
    pressed_ = now;
    return now ? Edge::Pressed : Edge::Released;
}

} // namespace input
