// DocumentItemModel: a QAbstractItemModel over a Document for the outliner (QtCore only). Three
// top-level groups — "Hoops" (each hoop with its sectors as children), "Stringings", "Hooks" — one
// column. Names are editable: setData pushes a RenameCommand onto the document's undo stack.
// The model keeps its own copy of the tree's shape and updates it row by row from the document's
// signals (rowsInserted / rowsRemoved / dataChanged), so views keep selection and expansion;
// only documentReset() resets the model.
#pragma once

#include "model/Document.h"
#include "model/commands/SceneCommands.h"

#include <QAbstractItemModel>
#include <unordered_map>

namespace model {

class DocumentItemModel : public QAbstractItemModel {
    Q_OBJECT
public:
    enum class Kind { Group, Hoop, Sector, Stringing, Hook };
    enum Role {
        KindRole = Qt::UserRole + 1, // int(Kind)
        IdRole,                      // quint64 id value (0 for groups)
    };
    enum Group { HoopsGroup, StringingsGroup, HooksGroup };

    explicit DocumentItemModel(Document* document, QObject* parent = nullptr);

    /// The object a row shows (std::nullopt for group rows and invalid indexes).
    std::optional<ItemId> itemAt(const QModelIndex& index) const;
    QModelIndex indexOf(const ItemId& item) const;

    QModelIndex index(int row, int column, const QModelIndex& parent = {}) const override;
    QModelIndex parent(const QModelIndex& child) const override;
    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role = Qt::DisplayRole) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role = Qt::EditRole) override;
    Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    static quint64 pack(Kind kind, quint64 value) { return (quint64(kind) << 56) | value; }
    static Kind kindOf(const QModelIndex& index) { return Kind(index.internalId() >> 56); }
    static quint64 valueOf(const QModelIndex& index) {
        return index.internalId() & ((quint64(1) << 56) - 1);
    }
    void refresh(const ItemId& item);
    void resetAll();
    void rebuildTree();
    void onHoopAdded(HoopId id);
    void onHoopRemoved(HoopId id);
    void onSectorAdded(SectorId id);
    void onSectorRemoved(SectorId id);
    void onSectorChanged(SectorId id);
    template <class Id> void onTopLevelAdded(Group group, std::vector<Id>& rows, Id id);
    template <class Id> void onTopLevelRemoved(Group group, std::vector<Id>& rows, Id id);
    int hoopRow(HoopId id) const;
    QModelIndex groupIndex(Group group) const {
        return createIndex(group, 0, pack(Kind::Group, group));
    }

    Document* document_;
    // The tree as the views last saw it (the document may be a step ahead inside a signal).
    struct Tree {
        std::vector<HoopId> hoops;
        std::unordered_map<quint64, std::vector<SectorId>> sectorsOfHoop;
        std::unordered_map<quint64, HoopId> hoopOfSector;
        std::vector<StringingId> stringings;
        std::vector<HookId> hooks;
    } tree_;
};

} // namespace model
