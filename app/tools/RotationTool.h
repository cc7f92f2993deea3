// Rotation: fine rotation of hoops in their local coordinate systems. While active every hoop
// shows three rings around its local axes (the paper's Figure 12); the ring nearest the cursor
// (in screen space) is highlighted before the press, and dragging it turns the hoop about that
// axis, snapped to the chosen step; the context menu edits the orientation as exact angles.
#pragma once

#include "Tool.h"

#include "model/Types.h"

#include <Eigen/Geometry>
#include <QPoint>

namespace app {

class RotationTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Rotation"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-rotation.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_R); }
    QString hint() const override {
        return tr("drag a hoop's red, green or blue ring to turn it about that local axis; "
                  "right-click for exact angles and the snap step");
    }

    double snapDegrees() const { return snapDeg_; }
    void setSnapDegrees(double degrees) { snapDeg_ = degrees; }
    /// Turns a hoop about its own local axes by the given angles (degrees, x then y then z).
    void rotateBy(model::HoopId hoop, double xDeg, double yDeg, double zDeg);
    /// A hoop's orientation as absolute Euler angles in degrees (x, y, z): the rotation is
    /// Rz(z)·Ry(y)·Rx(x), i.e. about the world x, then y, then z axes; y within ±90°.
    static Eigen::Vector3d eulerDegrees(const Eigen::Quaterniond& rotation);
    static Eigen::Quaterniond fromEulerDegrees(const Eigen::Vector3d& degrees);
    /// Sets a hoop's orientation from absolute Euler angles (degrees; see eulerDegrees).
    void setOrientation(model::HoopId hoop, const Eigen::Vector3d& degrees);
    /// The history text of a rotation: "Rotate 'Ring 2' 40° about local y".
    static QString rotationText(const QString& hoopName, double degrees, int axis);

    void activate() override;
    void deactivate() override;
    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;
    /// The exact-angles dialog, filled with the hoop's current orientation (the context menu's
    /// "Rotate by Exact Angles…"); accepting it sets the orientation.
    void editOrientation(QWidget* parent, model::HoopId hoop);

private:
    void showRings(bool visible);
    void hover(views::SceneView* view, const QPoint& pos);

    model::HoopId hoop_;
    int axis_ = -1;
    model::Pose startPose_;
    QPoint pressPos_;
    quint64 dragId_ = 0;
    double snapDeg_ = 5.0;
};

} // namespace app
