// ClassroomMode: the editor as a teacher presents it (View → Classroom Mode, F11; F11 again or Esc
// leaves). Full screen, one large view on a slow turntable about the world's up axis, strings drawn
// thick, and a caption over the view that can be read from the back of a room: the file's name,
// the verdict headline, the simulation's time and the keys (Space starts, pauses and resumes the
// simulation, Home resets it, 0 1 3 7 and F are the view keys). A drag orbits the camera (never a
// tool's edit) and pauses the turntable; a second after the release the turntable resumes from
// the azimuth the drag left, with its elevation kept, upright again (the view's up is world Z).
// The view renders at presentation quality (views/RenderQuality.h: shadows cast on a lit floor,
// ambient occlusion) while the machine keeps at least 20 frames a second; when its frames take
// longer it drops to edit quality for the rest of the session and the caption says so.
// Leaving gives back exactly what it found: the window's geometry and state (normal, maximised or
// full screen), the panels and tool bars, every view's camera and render quality, single view,
// the active view, the orbit style and the string drawing.
#pragma once

#include "views/CameraPreset.h"
#include "views/RenderQuality.h"

#include <QByteArray>
#include <QObject>
#include <QPointer>

#include <vector>

class QAction;
class QLabel;
class QMainWindow;
class QTimer;
class QWidget;

namespace views {
class SceneView;
class ViewLayout;
} // namespace views

namespace app {

class EditorSession;
class ViewActions;

class ClassroomMode : public QObject {
    Q_OBJECT
public:
    /// Follows `views`' Classroom Mode action (F11); adds its keys to `window`.
    ClassroomMode(EditorSession& session, views::ViewLayout& layout, QMainWindow& window,
                  ViewActions& views, QObject* parent = nullptr);
    ~ClassroomMode() override;

    void setActive(bool on);
    bool isActive() const { return active_; }

    /// Space: start, pause or resume the simulation; Home: reset it (enabled only in the mode).
    QAction* startPauseAction() const { return startPause_; }
    QAction* resetAction() const { return reset_; }
    QAction* leaveAction() const { return leave_; }
    /// The caption over the view (a child of the view layout, shown only in the mode).
    QWidget* caption() const { return caption_; }
    /// What the caption says, line by line: file name, verdict, simulation time, keys.
    QString captionText() const;
    /// The turntable turns now (not paused by a drag, not stopped by head tracking).
    bool turntableTurning() const;
    /// Degrees per turntable step (every 40 ms).
    static constexpr double kTurnDegrees = 0.4;
    /// Presentation quality needs this many frames a second; below, the view drops to edit.
    static constexpr double kPresentationFps = 20.0;
    /// The quality the main view renders with in the mode (presentation, or edit after a drop).
    views::RenderQuality quality() const { return quality_; }
    /// What the caption says about the quality: empty while presentation holds, else why the
    /// view draws at edit quality.
    QString qualityNotice() const;
    /// The longest frame (ms) presentation quality may take; 1000 / kPresentationFps unless
    /// set (tests).
    void setFrameBudgetMs(double ms) { frameBudgetMs_ = ms; }

signals:
    void activeChanged(bool on);

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;

private:
    struct Saved {
        QByteArray geometry;
        QByteArray state;
        Qt::WindowStates windowState;
        bool menuBar = true;
        bool statusBar = true;
        std::vector<views::CameraState> cameras;
        views::SceneView* activeView = nullptr;
        bool singleView = false;
        int orbitStyle = 0;
        std::vector<views::RenderQuality> qualities;
    };
    void enter();
    void leave();
    void startOrPause();
    void turn();
    void dragging(bool on);
    void showFileName();
    void showVerdict();
    void showSimulation();
    void placeCaption();
    void checkFrameRate();

    EditorSession& session_;
    views::ViewLayout& layout_;
    QMainWindow& window_;
    ViewActions& views_;
    bool active_ = false;
    Saved saved_;
    QAction* startPause_;
    QAction* reset_;
    QAction* leave_;
    QTimer* turntable_;
    QTimer* resume_;
    bool dragging_ = false;
    bool upright_ = true; ///< the view's up is world Z (set again after a drag)
    QWidget* caption_;
    QLabel* fileName_;
    QLabel* verdict_;
    QLabel* simulation_;
    QLabel* keys_;
    QLabel* qualityLabel_;
    QTimer* qualityCheck_;
    views::RenderQuality quality_ = views::RenderQuality::Presentation;
    double frameBudgetMs_ = 1000.0 / kPresentationFps;
    quint64 framesAtEntry_ = 0;
    double simulatedSeconds_ = -1.0; ///< the last frame's time; < 0 before one
};

} // namespace app
