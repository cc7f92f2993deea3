// Tongs: moves and rotates one hoop or the whole sculpture. Drag a hoop to move it: in a
// perspective view within the horizontal working plane through the grabbed point (drawn while the
// tool is active), Alt+drag there changes its height; in an orthographic view in the view plane.
// Shift+drag rotates it about the view axis; Ctrl+drag moves the whole sculpture. The
// arrow keys and Page Up/Down move the selected hoops (or the sculpture when nothing is selected)
// in 3D by a selectable step, as the paper offers mouse-and-keyboard users. Moving a hoop goes
// through the mouse's 3D cursor, the same grasp a tracked hand makes (CursorToolDriver).
#pragma once

#include "Tool.h"

#include "model/Types.h"

#include <QPoint>

namespace app {

class TongsTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Tongs"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-tongs.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_T); }
    QString hint() const override {
        return tr("drag a hoop to move it (Shift: rotate), Ctrl+drag to move the sculpture; "
                  "arrows and Page Up/Down nudge by the step");
    }

    double step() const { return stepMm_; }
    void setStep(double mm) { stepMm_ = mm; }

    /// Moves the selected hoops, or the whole sculpture when none is selected (one undo step).
    void nudge(const Eigen::Vector3d& delta);

    void activate() override;
    void deactivate() override;
    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool keyPress(views::SceneView* view, QKeyEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;

private:
    /// Where the working plane is drawn: the selected hoop's height, else the sculpture's middle.
    double planeHeight() const;
    /// The next grab point of a perspective drag from `from` to `to` (widget pixels): moved
    /// within the horizontal plane, or (height) only vertically; false when the ray misses.
    bool movePerspective(views::SceneView* view, const QPoint& from, const QPoint& to, bool height,
                         Eigen::Vector3d* point) const;

    enum class Mode { Idle, MoveHoop, RotateHoop, MoveSculpture };
    Mode mode_ = Mode::Idle;
    model::HoopId hoop_;
    model::Pose startPose_;
    Eigen::Vector3d grabPoint_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d lastPoint_ = Eigen::Vector3d::Zero();
    Eigen::Vector3d dragPoint_ = Eigen::Vector3d::Zero(); // the grabbed point, moved so far
    QPoint pressPos_;
    QPoint lastPos_;
    bool heightDrag_ = false; // Alt at the press: the drag changes the height
    quint64 dragId_ = 0;
    double stepMm_ = 10.0;
};

} // namespace app
