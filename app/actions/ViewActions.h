// ViewActions: the View menu — camera presets (0 1 3 7), Zoom to Fit (F), Single View, the
// projection (5), shadows, tubes, anti-aliasing, stereo (the ticked mode is always the one the view
// shows: a refused mode leaves the previous one ticked) and the Classroom Mode toggle (F11; the
// mode itself is app/src/ClassroomMode). The view keys are the window's too, so they work with
// the menus hidden (classroom mode).
#pragma once

#include "views/CameraPreset.h"

#include <QList>
#include <QObject>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;

namespace views {
class SceneView;
class ViewLayout;
} // namespace views

namespace app {

class ViewActions : public QObject {
    Q_OBJECT
public:
    ViewActions(views::ViewLayout& layout, QMainWindow& window, QObject* parent = nullptr);

    const QList<QAction*>& presetActions() const { return presets_; }
    QAction* zoomFitAction() const { return zoomFit_; }
    QAction* singleViewAction() const { return singleView_; }
    QAction* perspectiveAction() const { return perspective_; }
    QAction* antiAliasAction() const { return antiAlias_; }
    QAction* presentationAction() const { return presentation_; }
    QAction* tubesAction() const { return tubes_; }
    QActionGroup* stereoGroup() const { return stereo_; }
    QAction* resetLayoutAction() const { return resetLayout_; }
    /// Adds the view actions to the View menu (the panels' toggles come after them).
    void fillMenu(QMenu* menu) const;

    /// Ticks (or unticks) Classroom Mode: ClassroomMode follows the action.
    void setPresentationMode(bool on);
    bool presentationMode() const;
    /// Ticks the stereo mode the active view shows.
    void showStereoMode();

signals:
    void message(const QString& text);

private:
    void chooseStereo(QAction* action);

    views::ViewLayout& layout_;
    QMainWindow& window_;
    QList<QAction*> presets_;
    QAction* zoomFit_;
    QAction* singleView_;
    QAction* perspective_;
    QAction* antiAlias_;
    QAction* shadows_;
    QAction* tubes_;
    QAction* presentation_;
    QAction* resetLayout_;
    QActionGroup* stereo_;
};

} // namespace app
