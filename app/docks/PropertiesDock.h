// PropertiesDock: the fields of the selected object — hoop (name, colour, finish, position,
// rotation, shape and profile parameters, density), sector, stringing (pattern, colour, finish,
// string material) or hook — or the scene settings when nothing is selected. Numbers carry their
// units; every edit is one undoable command; the fields follow the document when it changes (undo,
// drags).
#pragma once

#include "views/Selection.h"

#include <QDockWidget>
#include <QMap>
#include <QSet>
#include <functional>
#include <vector>

class QColor;
class QComboBox;
class QFormLayout;
class QUndoCommand;
class QVBoxLayout;
class QDoubleSpinBox;
class QWidget;

namespace model {
class Document;
enum class FinishTarget;
} // namespace model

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
    /// The "Finish" row: the plain colour and the finishes that suit `target`, each with a
    /// swatch; choosing one pushes command(id) (one undo step, "Set Finish of 'Ring 2' to
    /// Brass").
    QComboBox* finishCombo(model::FinishTarget target, std::function<QString()> finish,
                           std::function<QColor()> colour,
                           std::function<QUndoCommand*(const QString&)> command);
    /// Starts a collapsible group of fields ("Pose", "Shape", …); later rows go into it.
    void beginSection(const QString& title);
    /// Pushes an edit, named after the field being edited when there is one.
    void push(QUndoCommand* command);
    /// "'Ring 2'", "the scene": what the panel shows, for History's text.
    QString shownName() const;
    void buildHoopIdentity(model::HoopId id);
    void buildHoopPose(model::HoopId id);
    void buildMeshPart(model::HoopId id);
    void buildHoopShape(model::HoopId id);
    void buildHoopProfile(model::HoopId id);

    model::Document& document_;
    views::SelectionModel& selection_;
    QWidget* page_ = nullptr;
    QVBoxLayout* column_ = nullptr;
    QFormLayout* form_ = nullptr;
    QString editText_;        ///< History's text for the field edit in progress
    QSet<QString> collapsed_; ///< sections the user closed (kept while the editor runs)
    std::optional<views::SelectionItem> shown_;
    bool shownHoopIsMesh_ = false; // the form was built for a mesh part (other fields)
    std::vector<std::function<void()>> refreshers_;
    QMap<QString, QWidget*> fields_;
};

} // namespace app
