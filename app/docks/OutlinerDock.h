// OutlinerDock: the tree of hoops (with their sectors), stringings and hooks. Selecting rows
// selects in the viewports and back; names are edited in place (F2, an undoable rename); the
// context menu hides or shows hoops and deletes.
#pragma once

#include <QDockWidget>

class QTreeView;

namespace model {
class Document;
class DocumentItemModel;
} // namespace model
namespace views {
class SelectionModel;
class ViewLayout;
} // namespace views

namespace app {

class OutlinerDock : public QDockWidget {
    Q_OBJECT
public:
    OutlinerDock(model::Document& document, views::SelectionModel& selection,
                 views::ViewLayout& layout, QWidget* parent = nullptr);
    QTreeView* tree() const { return tree_; }
    model::DocumentItemModel* itemModel() const { return model_; }

signals:
    void deleteRequested();

private:
    void pushSelectionToModel();
    void pullSelectionFromModel();
    void showContextMenu(const QPoint& pos);

    model::Document& document_;
    views::SelectionModel& selection_;
    views::ViewLayout& layout_;
    QTreeView* tree_;
    model::DocumentItemModel* model_;
    bool syncing_ = false;
};

} // namespace app
