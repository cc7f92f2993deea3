// The shared selection (see Selection.h).
#include "views/Selection.h"

#include "model/Document.h"

namespace views {

SelectionModel::SelectionModel(QObject* parent) : QObject(parent) {}

model::HoopId SelectionModel::currentHoop() const {
    for (const SelectionItem& item : items_)
        if (item.kind == SelectionItem::Kind::Hoop)
            return model::HoopId(item.id);
    return model::HoopId();
}

QList<model::HoopId> SelectionModel::hoops() const {
    QList<model::HoopId> result;
    for (const SelectionItem& item : items_)
        if (item.kind == SelectionItem::Kind::Hoop)
            result.append(model::HoopId(item.id));
    return result;
}

void SelectionModel::setItems(const QList<SelectionItem>& items) {
    QList<SelectionItem> unique;
    for (const SelectionItem& item : items)
        if (!unique.contains(item))
            unique.append(item);
    if (unique == items_)
        return;
    items_ = unique;
    emit changed();
}

void SelectionModel::toggle(const SelectionItem& item) {
    QList<SelectionItem> next = items_;
    if (!next.removeOne(item))
        next.append(item);
    setItems(next);
}

void SelectionModel::prune(const model::Document& document) {
    QList<SelectionItem> kept;
    for (const SelectionItem& item : items_) {
        bool exists = false;
        switch (item.kind) {
        case SelectionItem::Kind::Hoop:
            exists = document.hoop(model::HoopId(item.id));
            break;
        case SelectionItem::Kind::Sector:
            exists = document.sector(model::SectorId(item.id));
            break;
        case SelectionItem::Kind::Stringing:
            exists = document.stringing(model::StringingId(item.id));
            break;
        case SelectionItem::Kind::Hook:
            exists = document.hook(model::HookId(item.id));
            break;
        }
        if (exists)
            kept.append(item);
    }
    setItems(kept);
}

} // namespace views
