// Shared tool helpers (see ToolSupport.h).
#include "ToolSupport.h"

#include "Edits.h"

#include "model/Document.h"
#include "model/Patterns.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "views/Selection.h"

#include <QActionGroup>
#include <QColorDialog>
#include <QInputDialog>
#include <QMenu>
#include <QMessageBox>

namespace app {

void addStringingMenu(QMenu* menu, model::Document& document, model::StringingId id,
                      QWidget* dialogParent) {
    const model::Stringing* stringing = document.stringing(id);
    if (!stringing)
        return;
    const QString title = stringing->name.isEmpty() ? QObject::tr("Stringing") : stringing->name;
    QMenu* sub = menu->addMenu(title);
    QMenu* patterns = sub->addMenu(QObject::tr("Pattern"));
    auto* group = new QActionGroup(patterns);
    const model::PatternRegistry& registry = model::PatternRegistry::instance();
    for (const QString& name : registry.names()) {
        const model::PatternDefinition* def = registry.find(name);
        QAction* action = patterns->addAction(def->displayName);
        action->setToolTip(def->description);
        action->setCheckable(true);
        action->setChecked(stringing->pattern.name == name);
        group->addAction(action);
        QObject::connect(action, &QAction::triggered, dialogParent,
                         [&document, id, name] { edits::setPattern(document, id, name); });
    }
    if (const model::PatternDefinition* def = registry.find(stringing->pattern.name)) {
        for (const model::PatternParameter& parameter : def->parameters) {
            QAction* action = sub->addAction(QObject::tr("%1…").arg(parameter.label));
            QObject::connect(action, &QAction::triggered, dialogParent,
                             [&document, id, parameter, dialogParent] {
                                 const model::Stringing* s = document.stringing(id);
                                 if (!s)
                                     return;
                                 bool ok = false;
                                 const int current = s->pattern.parameters.value(
                                     parameter.key, parameter.defaultValue);
                                 const int value = QInputDialog::getInt(
                                     dialogParent, parameter.label, parameter.label, current,
                                     parameter.minimum, parameter.maximum, 1, &ok);
                                 if (ok)
                                     edits::setPatternParameter(document, id, parameter.key, value);
                             });
        }
    }
    QObject::connect(sub->addAction(QObject::tr("String Colour…")), &QAction::triggered,
                     dialogParent, [&document, id, dialogParent] {
                         const model::Stringing* s = document.stringing(id);
                         if (!s)
                             return;
                         const QColor colour = QColorDialog::getColor(s->colour, dialogParent,
                                                                      QObject::tr("String Colour"));
                         edits::recolourStringing(document, id, colour);
                     });
    sub->addSeparator();
    QObject::connect(sub->addAction(QObject::tr("Remove Stringing")), &QAction::triggered,
                     dialogParent, [&document, id] {
                         document.undoStack().push(new model::RemoveStringingCommand(document, id));
                     });
}

void addSectorMenu(QMenu* menu, model::Document& document, views::SelectionModel& selection,
                   model::SectorId id, QWidget* dialogParent) {
    const model::Sector* sector = document.sector(id);
    if (!sector)
        return;
    QObject::connect(menu->addAction(QObject::tr("Holes in Sector…")), &QAction::triggered,
                     dialogParent, [&document, id, dialogParent] {
                         const model::Sector* s = document.sector(id);
                         if (!s)
                             return;
                         bool ok = false;
                         const int n = QInputDialog::getInt(dialogParent, QObject::tr("Holes"),
                                                            QObject::tr("Number of anchor holes:"),
                                                            s->anchorCount, 1, 10000, 1, &ok);
                         QString problem;
                         if (ok && !edits::setSectorHoles(document, id, n, &problem) &&
                             !problem.isEmpty())
                             QMessageBox::information(
                                 dialogParent, QObject::tr("Holes"),
                                 QObject::tr("The holes were not changed: %1").arg(problem));
                     });
    QObject::connect(menu->addAction(QObject::tr("Reverse Hole Order")), &QAction::triggered,
                     dialogParent, [&document, id] { edits::reverseSector(document, id); });
    // Connect to the other selected sector.
    for (const views::SelectionItem& item : selection.items()) {
        if (item.kind != views::SelectionItem::Kind::Sector || item.id == id.value)
            continue;
        const model::SectorId other(item.id);
        const model::Sector* o = document.sector(other);
        if (!o)
            continue;
        QObject::connect(menu->addAction(QObject::tr("String to “%1”").arg(o->name)),
                         &QAction::triggered, dialogParent, [&document, id, other] {
                             model::Stringing stringing;
                             stringing.from = other;
                             stringing.to = id;
                             document.undoStack().push(
                                 new model::AddStringingCommand(document, stringing));
                         });
    }
    for (model::StringingId s : document.stringingsOf(id))
        addStringingMenu(menu, document, s, dialogParent);
    menu->addSeparator();
    QObject::connect(menu->addAction(QObject::tr("Delete Sector")), &QAction::triggered,
                     dialogParent, [&document, id] {
                         document.undoStack().push(new model::RemoveSectorCommand(document, id));
                     });
}

} // namespace app
