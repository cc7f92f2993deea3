// CursorHub: the device-independent 3D cursor layer. It owns cursor sources, joins their partial
// updates by cursor name (pose from a tracker, buttons from a WiiMote), applies each cursor's
// calibration to tracking-space poses, keeps the latest state per named cursor, maps device
// buttons to logical actions ("draw", "grasp", ...) and counts update rates.
// Signals: cursorUpdated(name) after every merged update; actionPressed/actionReleased on button
// edges of mapped buttons (a cursor turning invalid releases everything it held).
#pragma once

#include "input/CursorCalibration.h"
#include "input/CursorSource.h"

#include <QHash>
#include <QList>
#include <QObject>
#include <QSet>
#include <QStringList>

#include <deque>
#include <optional>

namespace input {

class CursorHub : public QObject {
    Q_OBJECT
public:
    explicit CursorHub(QObject* parent = nullptr);
    ~CursorHub() override;

    /// Monotonic microseconds, the clock of every CursorState::timestampUs.
    static qint64 nowUs();

    /// Takes ownership (re-parents the source to the hub) and listens to it.
    void addSource(CursorSource* source);
    /// Stops listening and deletes the source (later, via deleteLater). The cursors it fed lose
    /// what it gave them: a pose it sent becomes untracked (the last pose is kept), buttons it
    /// sent are released — so a removed device never leaves a cursor "tracked" or holding.
    void removeSource(CursorSource* source);
    QList<CursorSource*> sources() const { return sources_; }

    void setCalibration(const QString& cursorName, const CursorCalibration& calibration);
    CursorCalibration calibration(const QString& cursorName) const;
    bool hasCalibration(const QString& cursorName) const;

    /// Button mapping: `buttonMask` bits of cursor `cursorName` ("*" = any cursor) mean `action`.
    void mapButton(const QString& cursorName, quint32 buttonMask, const QString& action);
    void clearButtonMap();
    /// Logical actions currently held on a cursor.
    QStringList heldActions(const QString& cursorName) const;
    /// Holds (or lets go of) `action` on a cursor for a trigger that is not a device button — a
    /// key or foot switch, the stroke on/off toggle, a dwell or pinch gesture — named `holder`
    /// ("key", "toggle", ...). The action is held while any holder or a mapped button holds it
    /// and the cursor is valid; edges emit actionPressed/actionReleased as buttons do. A cursor
    /// that turns invalid releases the action, and the holds are dropped with it, so a gesture
    /// never outlives lost tracking.
    void setActionHeld(const QString& cursorName, const QString& action, const QString& holder,
                       bool held);
    bool isActionHeldBy(const QString& cursorName, const QString& action,
                        const QString& holder) const;

    QStringList cursorNames() const;
    std::optional<CursorState> state(const QString& cursorName) const;
    /// Updates per second of a cursor over the last second; total updates since start.
    double updateRateHz(const QString& cursorName) const;
    quint64 updateCount(const QString& cursorName) const;

    /// Feeds an update as if a source emitted it (used by sources, replay and tests).
    void submit(const CursorState& update, CursorSource::Space space);

signals:
    void cursorUpdated(const QString& name);
    void actionPressed(const QString& cursorName, const QString& action);
    void actionReleased(const QString& cursorName, const QString& action);
    void sourcesChanged();

private:
    struct Mapping {
        QString cursor;
        quint32 mask;
        QString action;
    };
    struct Entry {
        CursorState state;
        bool poseValid = false;
        bool buttonsValid = true; ///< false while a button-only device (WiiMote) is disconnected
        bool hasPose = false;
        QStringList held;
        QSet<QString> holds; ///< "action\nholder" of setActionHeld
        quint64 count = 0;
        std::deque<qint64> recentUs; ///< arrival times over the last second
    };
    QStringList actionsFor(const QString& cursor, quint32 buttons) const;
    /// Recomputes the held actions of an entry and emits the edges.
    void updateHeld(const QString& name);
    QStringList computeHeld(const QString& name, Entry& e) const;
    void emitEdges(const QString& name, const QStringList& before, const QStringList& nowHeld);

    /// What each source has fed: cursor name -> CursorState::Field bits.
    void forgetSource(CursorSource* source);
    QHash<CursorSource*, QHash<QString, quint8>> fed_;
    QList<CursorSource*> sources_;
    QHash<QString, CursorCalibration> calibrations_;
    QList<Mapping> mappings_;
    QHash<QString, Entry> entries_;
};

} // namespace input
