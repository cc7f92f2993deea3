// The dock panels of the main window (see Docks.h).
#include "Docks.h"

#include "DeviceServices.h"
#include "app/EditorSession.h"
#include "app/MainWindow.h"
#include "docks/DevicesDock.h"
#include "docks/OutlinerDock.h"
#include "docks/PatternEditorDock.h"
#include "docks/PhysicsDock.h"
#include "docks/PropertiesDock.h"
#include "docks/ShapeLibraryDock.h"
#include "docks/WheelGuard.h"
#include "model/Document.h"

#include <QDockWidget>
#include <QMenu>
#include <QUndoView>

namespace app {

Docks::Docks(MainWindow& window, EditorSession& session, views::ViewLayout& layout) {
    model::Document& document = session.document();
    views::SelectionModel& selection = session.selection();
    outliner_ = new OutlinerDock(document, selection, layout, &window);
    QObject::connect(outliner_, &OutlinerDock::deleteRequested, &window,
                     &MainWindow::deleteSelection);
    properties_ = new PropertiesDock(document, selection, &window);
    patterns_ = new PatternEditorDock(document, selection, &window);
    shapes_ = new ShapeLibraryDock(document, selection, &window);
    physics_ = new PhysicsDock(session, layout, &window);
    devices_ = new DevicesDock(session.devices(), &window);
    history_ = new QDockWidget(QObject::tr("History"), &window);
    history_->setObjectName(QStringLiteral("HistoryDock"));
    auto* undoView = new QUndoView(&document.undoStack(), history_);
    undoView->setEmptyLabel(QObject::tr("<opened document>"));
    history_->setWidget(undoView);
    for (QDockWidget* dock :
         std::initializer_list<QDockWidget*>{patterns_, shapes_, physics_, devices_})
        WheelGuard::install(dock);
}

void Docks::addTo(QMainWindow* window, QMenu* viewMenu) {
    window->addDockWidget(Qt::LeftDockWidgetArea, outliner_);
    window->addDockWidget(Qt::LeftDockWidgetArea, shapes_);
    window->addDockWidget(Qt::LeftDockWidgetArea, devices_);
    window->tabifyDockWidget(shapes_, devices_);
    shapes_->raise();
    window->addDockWidget(Qt::RightDockWidgetArea, properties_);
    window->addDockWidget(Qt::RightDockWidgetArea, patterns_);
    window->addDockWidget(Qt::RightDockWidgetArea, history_);
    window->addDockWidget(Qt::RightDockWidgetArea, physics_);
    window->tabifyDockWidget(patterns_, history_);
    window->tabifyDockWidget(patterns_, physics_);
    physics_->raise(); // the verdict is what a newcomer wants to see first
    window->resizeDocks({outliner_, properties_}, {230, 290}, Qt::Horizontal);
    // Properties gets most of the right column: a hoop's pose and profile fit without scrolling.
    window->resizeDocks({properties_, patterns_}, {520, 200}, Qt::Vertical);
    QMenu* panels = viewMenu->addMenu(QObject::tr("P&anels"));
    for (QDockWidget* dock : std::initializer_list<QDockWidget*>{
             outliner_, properties_, patterns_, physics_, history_, shapes_, devices_})
        panels->addAction(dock->toggleViewAction());
}

} // namespace app
