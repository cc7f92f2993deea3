// Selection: what the user has selected — hoops, sectors, stringings, hooks — shared by every
// viewport, the outliner and the tools. It is UI state, not document data: it is not saved and
// not undone. Ids of objects that disappear from the document are dropped by prune().
#pragma once

#include "model/Ids.h"

#include <QList>
#include <QObject>

namespace model {
class Document;
}

namespace views {

struct SelectionItem {
    enum class Kind { Hoop, Sector, Stringing, Hook };
    Kind kind = Kind::Hoop;
    quint64 id = 0;

    static SelectionItem hoop(model::HoopId id) { return {Kind::Hoop, id.value}; }
    static SelectionItem sector(model::SectorId id) { return {Kind::Sector, id.value}; }
    static SelectionItem stringing(model::StringingId id) { return {Kind::Stringing, id.value}; }
    static SelectionItem hook(model::HookId id) { return {Kind::Hook, id.value}; }
    friend bool operator==(const SelectionItem&, const SelectionItem&) = default;
};

class SelectionModel : public QObject {
    Q_OBJECT
public:
    explicit SelectionModel(QObject* parent = nullptr);

    const QList<SelectionItem>& items() const { return items_; }
    bool isEmpty() const { return items_.isEmpty(); }
    bool contains(const SelectionItem& item) const { return items_.contains(item); }
    /// The first selected hoop (or an invalid id).
    model::HoopId currentHoop() const;
    QList<model::HoopId> hoops() const;

    void setItems(const QList<SelectionItem>& items);
    void select(const SelectionItem& item) { setItems({item}); }
    void toggle(const SelectionItem& item);
    void clear() { setItems({}); }
    /// Drops items whose objects are no longer in the document.
    void prune(const model::Document& document);

signals:
    void changed();

private:
    QList<SelectionItem> items_;
};

} // namespace views
