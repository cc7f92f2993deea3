// ShapeLibraryDock: the predefined hoops (circle, ellipse, rectangle, triangle, polygon,
// superellipse, strut) drawn from their real outlines; double-click or "Place" adds one beside
// the sculpture — the easy start for newcomers the paper describes.
#pragma once

#include "model/Types.h"

#include <QDockWidget>

class QListWidget;

namespace model {
class Document;
}
namespace views {
class SelectionModel;
}

namespace app {

class ShapeLibraryDock : public QDockWidget {
    Q_OBJECT
public:
    ShapeLibraryDock(model::Document& document, views::SelectionModel& selection,
                     QWidget* parent = nullptr);
    QListWidget* list() const { return list_; }
    /// Adds the library's shape number `row` to the document; returns the new hoop.
    model::HoopId place(int row);

private:
    struct Entry {
        QString name;
        sweep::CurveSpec curve;
    };
    model::Document& document_;
    views::SelectionModel& selection_;
    QListWidget* list_;
    std::vector<Entry> entries_;
};

} // namespace app
