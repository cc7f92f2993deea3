// NatNetCursorSource: OptiTrack rigid bodies as cursors. Owns a NatNetClient; each frame's mapped
// rigid bodies become pose updates of their named cursor ("right hand" ...), in tracking space
// (CursorHub applies the cursor's calibration). A cursor is assigned a body by its Motive name,
// falling back to its streaming id when no body of that name is defined (assignBody), or by the
// older fixed maps (mapRigidBodyId, mapRigidBodyName). Three labelled markers can pose a cursor
// as well (mapMarkerTriangle). A mapped body (or triangle) missing from a frame, untracked, or a
// lost server makes its cursor invalid. Every streamed body is listed with its name, id, tracking
// state, mean marker error and rate (bodies()), for the Devices panel. A NatNet device (the
// frame's devices section: an NI-DAQ channel a foot switch is wired to, or natnet-sim's scripted
// buttons) with the id of a cursor's body, or mapped by mapDeviceButtons, gives that cursor its
// buttons: channel k above 0.5 sets bit k.
#pragma once

#include "input/CursorSource.h"
#include "input/NatNetClient.h"

#include <QHash>
#include <QSet>

namespace input {

class NatNetCursorSource : public CursorSource {
    Q_OBJECT
public:
    /// Which body a cursor follows: the one Motive names `name`, else the one with `id`
    /// (-1 and an empty name: none).
    struct BodyRef {
        QString name;
        qint32 id = -1;
        bool isNull() const { return name.isEmpty() && id < 0; }
        bool operator==(const BodyRef&) const = default;
    };
    /// One streamed (or defined) rigid body.
    struct BodyInfo {
        qint32 id = 0;
        QString name;           ///< from MODELDEF; empty when not defined
        bool inStream = false;  ///< in the latest frame
        bool tracked = false;   ///< in the latest frame and tracked
        float meanError = 0.0f; ///< mean marker error (tracking units; Motive: metres)
        double rateHz = 0.0;    ///< frames with this body over the last whole second
        quint64 frames = 0;     ///< frames with this body since the connection
        QString cursor;         ///< the cursor it drives, or empty
    };

    explicit NatNetCursorSource(QObject* parent = nullptr);
    ~NatNetCursorSource() override;

    QString sourceName() const override { return QStringLiteral("OptiTrack"); }
    NatNetClient& client() { return client_; }

    /// Assigns a body to a cursor (replacing what it had); a null ref unassigns it.
    void assignBody(const QString& cursorName, const BodyRef& body);
    BodyRef assignedBody(const QString& cursorName) const { return assigned_.value(cursorName); }
    QStringList assignedCursors() const { return assigned_.keys(); }
    /// The streaming id an assignment resolves to now (its name in MODELDEF, else its id), or -1.
    qint32 resolvedId(const QString& cursorName) const;
    /// Empty while the cursor's body streams tracked; otherwise why not, e.g. "body 'Hand_R' not
    /// in the stream", "body 'Hand_R' (7) not tracked", "no body assigned".
    QString cursorProblem(const QString& cursorName) const;

    void mapRigidBodyId(qint32 id, const QString& cursorName);
    void mapRigidBodyName(const QString& rigidBodyName, const QString& cursorName);
    /// A cursor posed by three labelled markers (e.g. glued on a WiiMote), via
    /// poseFromThreeMarkers.
    void mapMarkerTriangle(qint32 markerA, qint32 markerB, qint32 markerC,
                           const QString& cursorName);
    /// The buttons of `cursorName` come from NatNet device `deviceId`.
    void mapDeviceButtons(qint32 deviceId, const QString& cursorName);
    /// Cursor for a rigid body, or empty when it is not mapped.
    QString cursorFor(qint32 id) const;

    /// Every body defined in MODELDEF or seen in a frame since the connection, by id.
    QList<BodyInfo> bodies() const;

signals:
    /// The list of bodies changed (a body appeared, models arrived, an assignment changed).
    void bodiesChanged();

private:
    void onFrame(const natnet::Frame& frame);
    void invalidateAll();
    void resolve(); ///< rebuilds resolved_ from the assignments and the models

    NatNetClient client_;
    QHash<qint32, QString> byId_;
    QHash<QString, QString> byName_;
    QHash<QString, BodyRef> assigned_;
    QHash<qint32, QString> resolved_; ///< body id -> cursor, from assigned_
    QHash<qint32, QString> deviceButtons_;
    QHash<QString, quint32> lastButtons_;
    struct Triangle {
        qint32 ids[3];
        QString cursor;
    };
    QList<Triangle> triangles_;
    QSet<QString> live_; ///< cursors currently reported valid
    struct BodyStats {
        bool inStream = false, tracked = false;
        float meanError = 0.0f;
        quint64 frames = 0, windowFrames = 0;
        double rateHz = 0.0;
    };
    QHash<qint32, BodyStats> stats_;
    qint64 rateWindowStartUs_ = 0;
};

} // namespace input
