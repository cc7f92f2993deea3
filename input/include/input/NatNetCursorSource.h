// NatNetCursorSource: OptiTrack rigid bodies as cursors. Owns a NatNetClient; each frame's mapped
// rigid bodies (by streaming id, or by the name from MODELDEF) become pose updates of their named
// cursor ("right hand" ...), in tracking space (CursorHub applies the cursor's calibration).
// Three labelled markers can pose a cursor as well (mapMarkerTriangle). A mapped body (or triangle)
// missing from a frame, untracked, or a lost server makes its cursor invalid.
#pragma once

#include "input/CursorSource.h"
#include "input/NatNetClient.h"

#include <QHash>
#include <QSet>

namespace input {

class NatNetCursorSource : public CursorSource {
    Q_OBJECT
public:
    explicit NatNetCursorSource(QObject* parent = nullptr);
    ~NatNetCursorSource() override;

    QString sourceName() const override { return QStringLiteral("OptiTrack"); }
    NatNetClient& client() { return client_; }

    void mapRigidBodyId(qint32 id, const QString& cursorName);
    void mapRigidBodyName(const QString& rigidBodyName, const QString& cursorName);
    /// A cursor posed by three labelled markers (e.g. glued on a WiiMote), via
    /// poseFromThreeMarkers.
    void mapMarkerTriangle(qint32 markerA, qint32 markerB, qint32 markerC,
                           const QString& cursorName);
    /// Cursor for a rigid body, or empty when it is not mapped.
    QString cursorFor(qint32 id) const;

private:
    void onFrame(const natnet::Frame& frame);
    void invalidateAll();

    NatNetClient client_;
    QHash<qint32, QString> byId_;
    QHash<QString, QString> byName_;
    struct Triangle {
        qint32 ids[3];
        QString cursor;
    };
    QList<Triangle> triangles_;
    QSet<QString> live_; ///< cursors currently reported valid
};

} // namespace input
