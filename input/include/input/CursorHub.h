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
    /// Stops listening and deletes the source (later, via deleteLater).
    void removeSource(CursorSource* source);
    QList<CursorSource*> sources() const { return sources_; }

    void setCalibration(const QString& cursorName, const CursorCalibration& calibration);
    CursorCalibration calibration(const QString& cursorName) const;

    /// Button mapping: `buttonMask` bits of cursor `cursorName` ("*" = any cursor) mean `action`.
    void mapButton(const QString& cursorName, quint32 buttonMask, const QString& action);
    void clearButtonMap();
    /// Logical actions currently held on a cursor.
    QStringList heldActions(const QString& cursorName) const;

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
        quint64 count = 0;
        std::deque<qint64> recentUs; ///< arrival times over the last second
    };
    QStringList actionsFor(const QString& cursor, quint32 buttons) const;

    QList<CursorSource*> sources_;
    QHash<QString, CursorCalibration> calibrations_;
    QList<Mapping> mappings_;
    QHash<QString, Entry> entries_;
};

} // namespace input
