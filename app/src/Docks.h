// Docks: creates the editor's seven dock panels — Outliner, Properties, Pattern editor, Physics,
// History, Shape library and Devices — each a view of the editor session, and adds them to the main
// window with toggle actions in the View menu. The fields of every panel take the mouse wheel only
// when focused (WheelGuard).
#pragma once

#include <QList>

class QDockWidget;
class QMainWindow;
class QMenu;

namespace model {
class Document;
}
namespace views {
class SelectionModel;
class ViewLayout;
} // namespace views

namespace app {

class EditorSession;
class MainWindow;
class OutlinerDock;
class PropertiesDock;
class PatternEditorDock;
class PhysicsDock;
class DevicesDock;
class ShapeLibraryDock;

class Docks {
public:
    Docks(MainWindow& window, EditorSession& session, views::ViewLayout& layout);
    void addTo(QMainWindow* window, QMenu* viewMenu);

    OutlinerDock* outliner() const { return outliner_; }
    PropertiesDock* properties() const { return properties_; }
    PatternEditorDock* patternEditor() const { return patterns_; }
    ShapeLibraryDock* shapeLibrary() const { return shapes_; }
    PhysicsDock* physics() const { return physics_; }
    DevicesDock* devices() const { return devices_; }
    QDockWidget* history() const { return history_; }

private:
    OutlinerDock* outliner_;
    PropertiesDock* properties_;
    PatternEditorDock* patterns_;
    ShapeLibraryDock* shapes_;
    PhysicsDock* physics_;
    DevicesDock* devices_;
    QDockWidget* history_;
};

} // namespace app
