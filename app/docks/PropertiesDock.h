// PropertiesDock: the fields of the selected object — hoop (name, colour, position, rotation,
// shape and profile parameters, density), sector, stringing (pattern, colour, string material) or
// hook — or the scene settings when nothing is selected. Numbers carry their units; every edit is
// one undoable command; the fields follow the document when it changes (undo, drags).
#pragma once

#include "views/Selection.h"

#include <QDockWidget>
#include <functional>
#include <vector>

class QFormLayout;
class QDoubleSpinBox;
class QWidget;

namespace model {
class Document;
}

namespace app {

class PropertiesDock : public QDockWidget {
    Q_OBJECT
public:
    PropertiesDock(model::Document& document, views::SelectionModel& selection,
                   QWidget* parent = nullptr);

    /// The field with this label, for tests ("X", "Holes", ...); nullptr when absent.
    QWidget* field(const QString& label) const;

private:
    void rebuild();
    void refresh();
    void buildHoop(model::HoopId id);
    void buildSector(model::SectorId id);
    void buildStringing(model::StringingId id);
    void buildHook(model::HookId id);
    void buildScene();

    QDoubleSpinBox* number(const QString& label, double min, double max, int decimals,
                           const QString& suffix, std::function<double()> get,
                           std::function<void(double)> set, const QString& tip = QString());
    void addRow(const QString& label, QWidget* field, std::function<void()> refresher);

    model::Document& document_;
    views::SelectionModel& selection_;
    QWidget* page_ = nullptr;
    QFormLayout* form_ = nullptr;
    std::optional<views::SelectionItem> shown_;
    bool shownHoopIsMesh_ = false; // the form was built for a mesh part (other fields)
    std::vector<std::function<void()>> refreshers_;
    QMap<QString, QWidget*> fields_;
};

} // namespace app
