// CursorHub: merging of partial cursor updates, calibration, button-to-action mapping and rates.
#include "input/CursorHub.h"

#include <QElapsedTimer>

namespace input {

namespace {
const QElapsedTimer& monotonicClock() {
    static const QElapsedTimer timer = [] {
        QElapsedTimer t;
        t.start();
        return t;
    }();
    return timer;
}
} // namespace

CursorHub::CursorHub(QObject* parent) : QObject(parent) {
    qRegisterMetaType<input::CursorState>();
    monotonicClock();
}

CursorHub::~CursorHub() {
    // Delete the sources while the hub's members are alive (their last signals must not reach it).
    const QList<CursorSource*> sources = sources_;
    for (CursorSource* s : sources) {
        disconnect(s, nullptr, this, nullptr);
        delete s;
    }
}

qint64 CursorHub::nowUs() {
    return monotonicClock().nsecsElapsed() / 1000;
}

void CursorHub::addSource(CursorSource* source) {
    if (!source || sources_.contains(source))
        return;
    source->setParent(this);
    sources_.append(source);
    connect(source, &CursorSource::cursorChanged, this, [this, source](const CursorState& s) {
        if (!s.name.isEmpty())
            fed_[source][s.name] |= s.fields;
        submit(s, source->space());
    });
    connect(source, &QObject::destroyed, this, [this, source] {
        sources_.removeAll(source);
        forgetSource(source);
        emit sourcesChanged();
    });
    emit sourcesChanged();
}

void CursorHub::removeSource(CursorSource* source) {
    if (!sources_.removeAll(source))
        return;
    disconnect(source, nullptr, this, nullptr);
    source->deleteLater();
    forgetSource(source);
    emit sourcesChanged();
}

void CursorHub::forgetSource(CursorSource* source) {
    const QHash<QString, quint8> fed = fed_.take(source);
    for (auto it = fed.begin(); it != fed.end(); ++it) {
        // Only what no other source still feeds.
        quint8 others = 0;
        for (auto s = fed_.cbegin(); s != fed_.cend(); ++s)
            others |= s->value(it.key(), 0);
        CursorState gone;
        gone.name = it.key();
        gone.timestampUs = nowUs();
        if ((it.value() & CursorState::Pose) && !(others & CursorState::Pose)) {
            gone.fields = CursorState::Pose; // untracked, the last pose kept
            gone.valid = false;
            submit(gone, CursorSource::Space::Scene);
        }
        if ((it.value() & CursorState::Buttons) && !(others & CursorState::Buttons)) {
            gone.fields = CursorState::Buttons; // released, not "disconnected"
            gone.valid = true;
            gone.buttons = 0;
            submit(gone, CursorSource::Space::Scene);
        }
    }
}

void CursorHub::setCalibration(const QString& cursorName, const CursorCalibration& calibration) {
    calibrations_.insert(cursorName, calibration);
}

CursorCalibration CursorHub::calibration(const QString& cursorName) const {
    return calibrations_.value(cursorName);
}

bool CursorHub::hasCalibration(const QString& cursorName) const {
    return calibrations_.contains(cursorName);
}

void CursorHub::setActionHeld(const QString& cursorName, const QString& action,
                              const QString& holder, bool held) {
    if (cursorName.isEmpty() || action.isEmpty())
        return;
    auto it = entries_.find(cursorName);
    if (it == entries_.end()) {
        if (!held)
            return;
        it = entries_.insert(cursorName, Entry{});
        it->state.name = cursorName;
        it->state.valid = false; // nothing known yet: the hold waits for the cursor
    }
    const QString key = action + QLatin1Char('\n') + holder;
    if (held && it->state.valid)
        it->holds.insert(key);
    else if (!held)
        it->holds.remove(key);
    else
        return; // an untracked cursor cannot start a gesture
    updateHeld(cursorName);
}

bool CursorHub::isActionHeldBy(const QString& cursorName, const QString& action,
                               const QString& holder) const {
    const auto it = entries_.constFind(cursorName);
    return it != entries_.constEnd() && it->holds.contains(action + QLatin1Char('\n') + holder);
}

QStringList CursorHub::computeHeld(const QString& name, Entry& e) const {
    if (!e.state.valid)
        e.holds.clear(); // lost tracking ends every gesture; holders must press again
    QStringList nowHeld = e.state.valid ? actionsFor(name, e.state.buttons) : QStringList{};
    for (const QString& key : std::as_const(e.holds)) {
        const QString action = key.section(QLatin1Char('\n'), 0, 0);
        if (!nowHeld.contains(action))
            nowHeld.append(action);
    }
    return nowHeld;
}

void CursorHub::emitEdges(const QString& name, const QStringList& before,
                          const QStringList& nowHeld) {
    for (const QString& a : before)
        if (!nowHeld.contains(a))
            emit actionReleased(name, a);
    for (const QString& a : nowHeld)
        if (!before.contains(a))
            emit actionPressed(name, a);
}

void CursorHub::updateHeld(const QString& name) {
    const auto it = entries_.find(name);
    if (it == entries_.end())
        return;
    const QStringList nowHeld = computeHeld(name, *it);
    const QStringList before = it->held;
    it->held = nowHeld;
    emitEdges(name, before, nowHeld);
}

void CursorHub::mapButton(const QString& cursorName, quint32 buttonMask, const QString& action) {
    mappings_.append({cursorName, buttonMask, action});
}

void CursorHub::clearButtonMap() {
    mappings_.clear();
}

QStringList CursorHub::heldActions(const QString& cursorName) const {
    return entries_.value(cursorName).held;
}

QStringList CursorHub::cursorNames() const {
    QStringList names = entries_.keys();
    names.sort();
    return names;
}

std::optional<CursorState> CursorHub::state(const QString& cursorName) const {
    const auto it = entries_.constFind(cursorName);
    if (it == entries_.constEnd())
        return std::nullopt;
    return it->state;
}

double CursorHub::updateRateHz(const QString& cursorName) const {
    const auto it = entries_.constFind(cursorName);
    if (it == entries_.constEnd())
        return 0.0;
    const qint64 cutoff = nowUs() - 1'000'000;
    int n = 0;
    for (qint64 t : it->recentUs)
        n += t >= cutoff ? 1 : 0;
    return n;
}

quint64 CursorHub::updateCount(const QString& cursorName) const {
    return entries_.value(cursorName).count;
}

QStringList CursorHub::actionsFor(const QString& cursor, quint32 buttons) const {
    QStringList actions;
    for (const Mapping& m : mappings_)
        if ((m.cursor == cursor || m.cursor == QLatin1String("*")) && (buttons & m.mask) &&
            !actions.contains(m.action))
            actions.append(m.action);
    return actions;
}

void CursorHub::submit(const CursorState& update, CursorSource::Space space) {
    if (update.name.isEmpty())
        return;
    Entry& e = entries_[update.name];
    e.state.name = update.name;
    if (update.fields & CursorState::Pose) {
        CursorState pose = update;
        if (space == CursorSource::Space::Tracking) {
            const auto cal = calibrations_.constFind(update.name);
            if (cal != calibrations_.constEnd())
                cal->apply(pose);
        }
        const bool finite = pose.position.allFinite() && pose.orientation.coeffs().allFinite();
        e.poseValid = update.valid && finite;
        if (finite && update.valid) { // an invalid update keeps the last good pose
            e.state.position = pose.position;
            e.state.orientation = pose.orientation;
        }
        e.hasPose = true;
    }
    if (update.fields & CursorState::Buttons) {
        e.state.buttons = update.valid ? update.buttons : 0u;
        e.buttonsValid = update.valid;
    }
    e.state.valid = (e.hasPose ? e.poseValid : true) && e.buttonsValid;
    e.state.timestampUs = update.timestampUs ? update.timestampUs : nowUs();
    e.state.fields = CursorState::All;

    e.count += 1;
    const qint64 now = nowUs();
    e.recentUs.push_back(now);
    while (!e.recentUs.empty() && e.recentUs.front() < now - 1'000'000)
        e.recentUs.pop_front();

    // Button edges -> actions. An invalid cursor holds nothing, so a lost device ends gestures.
    const QStringList nowHeld = computeHeld(update.name, e);
    const QStringList before = e.held;
    e.held = nowHeld;
    const QString name = update.name; // `e` may move if a slot adds cursors
    emit cursorUpdated(name);
    emitEdges(name, before, nowHeld);
}

} // namespace input
