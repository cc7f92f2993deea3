// Paint: draws a freehand hoop. With the mouse the stroke lies on a working plane (the view plane
// through the sculpture's centre in the orthographic views, a horizontal plane at the working
// height in the perspective view, drawn while the tool is active); the stroke becomes a smoothed
// curve swept with the current profile, closed when it ends near its start. The mouse moves the
// "mouse" 3D cursor on that plane and holds its button; the CursorToolDriver draws the stroke, as
// for tracked hands.
#pragma once

#include "Tool.h"

#include <Eigen/Core>
#include <vector>

namespace app {

class PaintTool : public Tool {
    Q_OBJECT
public:
    using Tool::Tool;
    QString name() const override { return tr("Paint"); }
    QString iconPath() const override { return QStringLiteral(":/icons/tool-paint.svg"); }
    QKeySequence shortcut() const override { return QKeySequence(Qt::Key_P); }
    QString hint() const override {
        return tr("drag to draw a hoop; end near the start to close it; right-click for the "
                  "profile and working height");
    }

    enum class Closing { Auto, Always, Never };
    void setClosing(Closing closing) { closing_ = closing; }
    void setProfileDiameter(double mm) { profileDiameter_ = mm; }
    double profileDiameter() const { return profileDiameter_; }
    /// Height (mm above the ground) of the working plane, which the views draw while active.
    void setWorkingHeight(double mm);
    double workingHeight() const { return workingHeight_; }

    /// The device-independent stroke path (mouse here, tracked hands later).
    void beginStroke();
    void addStrokePoint(const Eigen::Vector3d& world);
    /// Creates the hoop; false (with a status message) when the stroke is too short.
    bool finishStroke();
    const std::vector<Eigen::Vector3d>& stroke() const { return stroke_; }

    void activate() override;
    void deactivate() override;
    bool mousePress(views::SceneView* view, QMouseEvent* event) override;
    bool mouseMove(views::SceneView* view, QMouseEvent* event) override;
    bool mouseRelease(views::SceneView* view, QMouseEvent* event) override;
    bool fillContextMenu(views::SceneView* view, const QPoint& pos, QMenu* menu) override;

private:
    bool planePoint(views::SceneView* view, const QPoint& pos, Eigen::Vector3d* world) const;

    void showPlane();

    std::vector<Eigen::Vector3d> stroke_;
    bool active_ = false;
    views::SceneView* strokeView_ = nullptr;
    Closing closing_ = Closing::Auto;
    double profileDiameter_ = 6.0; // mm
    double workingHeight_ = 300.0; // mm above the ground
};

} // namespace app
