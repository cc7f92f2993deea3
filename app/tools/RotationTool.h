// Rotation: fine rotation of hoops in their local coordinate systems. While active every hoop
// shows three rings around its local axes (the paper's Figure 12); dragging a ring turns the hoop
// about that axis, snapped to the chosen step; the context menu takes exact angles.
#pragma once

#include "Tool.h"

#include "model/Types.h"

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

    void activate() override;
    void deactivate() override;
    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;

private:
    void showRings(bool visible);

    model::HoopId hoop_;
    int axis_ = -1;
    model::Pose startPose_;
    QPoint pressPos_;
    quint64 dragId_ = 0;
    double snapDeg_ = 5.0;
};

} // namespace app
