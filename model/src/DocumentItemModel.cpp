// DocumentItemModel: see model/DocumentItemModel.h. A row's internal id packs its kind (top byte)
// and the object's id (group rows: the group number). Rows and parents come from tree_, the
// model's own copy of the tree's shape, which each document signal updates between the matching
// begin/end calls; names and colours are read from the document by id.
#include "model/DocumentItemModel.h"

#include "model/Patterns.h"

#include <algorithm>

namespace model {

DocumentItemModel::DocumentItemModel(Document* document, QObject* parent)
    : QAbstractItemModel(parent), document_(document) {
    rebuildTree();
    connect(document, &Document::documentReset, this, &DocumentItemModel::resetAll);
    connect(document, &Document::hoopAdded, this, &DocumentItemModel::onHoopAdded);
    connect(document, &Document::hoopRemoved, this, &DocumentItemModel::onHoopRemoved);
    connect(document, &Document::sectorAdded, this, &DocumentItemModel::onSectorAdded);
    connect(document, &Document::sectorRemoved, this, &DocumentItemModel::onSectorRemoved);
    connect(document, &Document::sectorChanged, this, &DocumentItemModel::onSectorChanged);
    connect(document, &Document::stringingAdded, this,
            [this](StringingId id) { onTopLevelAdded(StringingsGroup, tree_.stringings, id); });
    connect(document, &Document::stringingRemoved, this,
            [this](StringingId id) { onTopLevelRemoved(StringingsGroup, tree_.stringings, id); });
    connect(document, &Document::hookAdded, this,
            [this](HookId id) { onTopLevelAdded(HooksGroup, tree_.hooks, id); });
    connect(document, &Document::hookRemoved, this,
            [this](HookId id) { onTopLevelRemoved(HooksGroup, tree_.hooks, id); });
    connect(document, &Document::hoopAppearanceChanged, this, [this](HoopId id) { refresh(id); });
    connect(document, &Document::stringingChanged, this, [this](StringingId id) { refresh(id); });
    connect(document, &Document::hookChanged, this, [this](HookId id) { refresh(id); });
}

void DocumentItemModel::rebuildTree() {
    tree_ = {};
    for (const Hoop& h : document_->hoops())
        tree_.hoops.push_back(h.id);
    for (const Sector& s : document_->sectors()) {
        tree_.sectorsOfHoop[s.hoop.value].push_back(s.id);
        tree_.hoopOfSector[s.id.value] = s.hoop;
    }
    for (const Stringing& s : document_->stringings())
        tree_.stringings.push_back(s.id);
    for (const Hook& h : document_->hooks())
        tree_.hooks.push_back(h.id);
}

void DocumentItemModel::resetAll() {
    beginResetModel();
    rebuildTree();
    endResetModel();
}

int DocumentItemModel::hoopRow(HoopId id) const {
    const auto it = std::find(tree_.hoops.begin(), tree_.hoops.end(), id);
    return it == tree_.hoops.end() ? -1 : int(it - tree_.hoops.begin());
}

void DocumentItemModel::onHoopAdded(HoopId id) {
    const int row = std::clamp(document_->indexOf(id), 0, int(tree_.hoops.size()));
    beginInsertRows(groupIndex(HoopsGroup), row, row);
    tree_.hoops.insert(tree_.hoops.begin() + row, id);
    endInsertRows();
}

void DocumentItemModel::onHoopRemoved(HoopId id) {
    const int row = hoopRow(id);
    if (row < 0)
        return;
    beginRemoveRows(groupIndex(HoopsGroup), row, row);
    tree_.hoops.erase(tree_.hoops.begin() + row);
    for (SectorId sector : tree_.sectorsOfHoop[id.value])
        tree_.hoopOfSector.erase(sector.value);
    tree_.sectorsOfHoop.erase(id.value);
    endRemoveRows();
}

void DocumentItemModel::onSectorAdded(SectorId id) {
    const Sector* s = document_->sector(id);
    const int parentRow = s ? hoopRow(s->hoop) : -1;
    if (parentRow < 0)
        return;
    const std::vector<SectorId> inDocument = document_->sectorsOf(s->hoop);
    std::vector<SectorId>& rows = tree_.sectorsOfHoop[s->hoop.value];
    const int row =
        std::clamp(int(std::find(inDocument.begin(), inDocument.end(), id) - inDocument.begin()), 0,
                   int(rows.size()));
    beginInsertRows(createIndex(parentRow, 0, pack(Kind::Hoop, s->hoop.value)), row, row);
    rows.insert(rows.begin() + row, id);
    tree_.hoopOfSector[id.value] = s->hoop;
    endInsertRows();
}

void DocumentItemModel::onSectorRemoved(SectorId id) {
    const auto owner = tree_.hoopOfSector.find(id.value);
    if (owner == tree_.hoopOfSector.end())
        return;
    const HoopId hoop = owner->second;
    std::vector<SectorId>& rows = tree_.sectorsOfHoop[hoop.value];
    const int row = int(std::find(rows.begin(), rows.end(), id) - rows.begin());
    const int parentRow = hoopRow(hoop);
    if (row >= int(rows.size()) || parentRow < 0)
        return;
    beginRemoveRows(createIndex(parentRow, 0, pack(Kind::Hoop, hoop.value)), row, row);
    rows.erase(rows.begin() + row);
    tree_.hoopOfSector.erase(id.value);
    endRemoveRows();
}

void DocumentItemModel::onSectorChanged(SectorId id) {
    const Sector* s = document_->sector(id);
    const auto owner = tree_.hoopOfSector.find(id.value);
    if (s && owner != tree_.hoopOfSector.end() && owner->second != s->hoop) {
        onSectorRemoved(id); // moved to another hoop
        onSectorAdded(id);
        return;
    }
    refresh(id);
}

template <class Id>
void DocumentItemModel::onTopLevelAdded(Group group, std::vector<Id>& rows, Id id) {
    const int row = std::clamp(document_->indexOf(id), 0, int(rows.size()));
    beginInsertRows(groupIndex(group), row, row);
    rows.insert(rows.begin() + row, id);
    endInsertRows();
}

template <class Id>
void DocumentItemModel::onTopLevelRemoved(Group group, std::vector<Id>& rows, Id id) {
    const auto it = std::find(rows.begin(), rows.end(), id);
    if (it == rows.end())
        return;
    const int row = int(it - rows.begin());
    beginRemoveRows(groupIndex(group), row, row);
    rows.erase(it);
    endRemoveRows();
}

void DocumentItemModel::refresh(const ItemId& item) {
    const QModelIndex row = indexOf(item);
    if (row.isValid())
        emit dataChanged(row, row);
}

std::optional<ItemId> DocumentItemModel::itemAt(const QModelIndex& index) const {
    if (!index.isValid())
        return std::nullopt;
    const quint64 value = valueOf(index);
    switch (kindOf(index)) {
    case Kind::Hoop:
        return ItemId(HoopId(value));
    case Kind::Sector:
        return ItemId(SectorId(value));
    case Kind::Stringing:
        return ItemId(StringingId(value));
    case Kind::Hook:
        return ItemId(HookId(value));
    case Kind::Group:
        break;
    }
    return std::nullopt;
}

QModelIndex DocumentItemModel::indexOf(const ItemId& item) const {
    auto rowIn = [](const auto& rows, const auto& id) {
        const auto it = std::find(rows.begin(), rows.end(), id);
        return it == rows.end() ? -1 : int(it - rows.begin());
    };
    if (const auto* id = std::get_if<HoopId>(&item)) {
        const int row = hoopRow(*id);
        return row < 0 ? QModelIndex() : createIndex(row, 0, pack(Kind::Hoop, id->value));
    }
    if (const auto* id = std::get_if<SectorId>(&item)) {
        const auto owner = tree_.hoopOfSector.find(id->value);
        if (owner == tree_.hoopOfSector.end())
            return {};
        const int row = rowIn(tree_.sectorsOfHoop.at(owner->second.value), *id);
        return row < 0 ? QModelIndex() : createIndex(row, 0, pack(Kind::Sector, id->value));
    }
    if (const auto* id = std::get_if<StringingId>(&item)) {
        const int row = rowIn(tree_.stringings, *id);
        return row < 0 ? QModelIndex() : createIndex(row, 0, pack(Kind::Stringing, id->value));
    }
    const HookId id = std::get<HookId>(item);
    const int row = rowIn(tree_.hooks, id);
    return row < 0 ? QModelIndex() : createIndex(row, 0, pack(Kind::Hook, id.value));
}

QModelIndex DocumentItemModel::index(int row, int column, const QModelIndex& parent) const {
    if (column != 0 || row < 0 || row >= rowCount(parent))
        return {};
    if (!parent.isValid())
        return groupIndex(Group(row));
    switch (kindOf(parent)) {
    case Kind::Group:
        switch (Group(valueOf(parent))) {
        case HoopsGroup:
            return createIndex(row, 0, pack(Kind::Hoop, tree_.hoops[row].value));
        case StringingsGroup:
            return createIndex(row, 0, pack(Kind::Stringing, tree_.stringings[row].value));
        case HooksGroup:
            return createIndex(row, 0, pack(Kind::Hook, tree_.hooks[row].value));
        }
        break;
    case Kind::Hoop:
        return createIndex(row, 0,
                           pack(Kind::Sector, tree_.sectorsOfHoop.at(valueOf(parent))[row].value));
    default:
        break;
    }
    return {};
}

QModelIndex DocumentItemModel::parent(const QModelIndex& child) const {
    if (!child.isValid())
        return {};
    switch (kindOf(child)) {
    case Kind::Group:
        return {};
    case Kind::Hoop:
        return groupIndex(HoopsGroup);
    case Kind::Stringing:
        return groupIndex(StringingsGroup);
    case Kind::Hook:
        return groupIndex(HooksGroup);
    case Kind::Sector: {
        const auto owner = tree_.hoopOfSector.find(valueOf(child));
        return owner == tree_.hoopOfSector.end() ? QModelIndex() : indexOf(ItemId(owner->second));
    }
    }
    return {};
}

int DocumentItemModel::rowCount(const QModelIndex& parent) const {
    if (!parent.isValid())
        return 3;
    if (parent.column() != 0)
        return 0;
    switch (kindOf(parent)) {
    case Kind::Group:
        switch (Group(valueOf(parent))) {
        case HoopsGroup:
            return int(tree_.hoops.size());
        case StringingsGroup:
            return int(tree_.stringings.size());
        case HooksGroup:
            return int(tree_.hooks.size());
        }
        return 0;
    case Kind::Hoop: {
        const auto it = tree_.sectorsOfHoop.find(valueOf(parent));
        return it == tree_.sectorsOfHoop.end() ? 0 : int(it->second.size());
    }
    default:
        return 0;
    }
}

int DocumentItemModel::columnCount(const QModelIndex&) const {
    return 1;
}

QVariant DocumentItemModel::data(const QModelIndex& index, int role) const {
    if (!index.isValid())
        return {};
    const Kind kind = kindOf(index);
    const quint64 value = valueOf(index);
    if (role == KindRole)
        return int(kind);
    if (role == IdRole)
        return kind == Kind::Group ? quint64(0) : value;
    if (role != Qt::DisplayRole && role != Qt::EditRole && role != Qt::DecorationRole)
        return {};
    auto named = [role](const QString& name, const QString& fallback) -> QVariant {
        return role == Qt::EditRole ? name : (name.isEmpty() ? fallback : name);
    };
    switch (kind) {
    case Kind::Group: {
        if (role != Qt::DisplayRole)
            return {};
        static const char* titles[] = {"Hoops", "Stringings", "Hooks"};
        return tr(titles[value]);
    }
    case Kind::Hoop:
        if (const Hoop* h = document_->hoop(HoopId(value)))
            return role == Qt::DecorationRole ? QVariant(h->colour)
                                              : named(h->name, tr("Hoop %1").arg(value));
        break;
    case Kind::Sector:
        if (const Sector* s = document_->sector(SectorId(value)))
            return role == Qt::DecorationRole ? QVariant()
                                              : named(s->name, tr("Sector %1").arg(value));
        break;
    case Kind::Stringing:
        if (const Stringing* s = document_->stringing(StringingId(value)))
            return role == Qt::DecorationRole
                       ? QVariant(s->colour)
                       : named(s->name,
                               tr("%1 stringing %2").arg(patternLabel(s->pattern)).arg(value));
        break;
    case Kind::Hook:
        if (const Hook* h = document_->hook(HookId(value)))
            return role == Qt::DecorationRole ? QVariant()
                                              : named(h->name, tr("Hook %1").arg(value));
        break;
    }
    return {};
}

bool DocumentItemModel::setData(const QModelIndex& index, const QVariant& value, int role) {
    const std::optional<ItemId> item = itemAt(index);
    if (!item || role != Qt::EditRole)
        return false;
    auto* command = new RenameCommand(*document_, *item, value.toString());
    const bool accepted = !command->isObsolete();
    document_->undoStack().push(command);
    return accepted;
}

Qt::ItemFlags DocumentItemModel::flags(const QModelIndex& index) const {
    if (!index.isValid())
        return Qt::NoItemFlags;
    Qt::ItemFlags flags = Qt::ItemIsEnabled | Qt::ItemIsSelectable;
    if (kindOf(index) != Kind::Group)
        flags |= Qt::ItemIsEditable;
    if (kindOf(index) == Kind::Sector || kindOf(index) == Kind::Stringing ||
        kindOf(index) == Kind::Hook)
        flags |= Qt::ItemNeverHasChildren;
    return flags;
}

} // namespace model
