// The outliner (see OutlinerDock.h).
#include "OutlinerDock.h"

#include "model/DocumentItemModel.h"
#include "views/Selection.h"
#include "views/ViewLayout.h"

#include <QHeaderView>
#include <QItemSelectionModel>
#include <QMenu>
#include <QTreeView>

namespace app {

namespace {

std::optional<views::SelectionItem> toSelection(const model::ItemId& item) {
    return std::visit(
        [](const auto& id) -> std::optional<views::SelectionItem> {
            using T = std::decay_t<decltype(id)>;
            if constexpr (std::is_same_v<T, model::HoopId>)
                return views::SelectionItem::hoop(id);
            else if constexpr (std::is_same_v<T, model::SectorId>)
                return views::SelectionItem::sector(id);
            else if constexpr (std::is_same_v<T, model::StringingId>)
                return views::SelectionItem::stringing(id);
            else
                return views::SelectionItem::hook(id);
        },
        item);
}

model::ItemId toItemId(const views::SelectionItem& item) {
    switch (item.kind) {
    case views::SelectionItem::Kind::Hoop:
        return model::HoopId(item.id);
    case views::SelectionItem::Kind::Sector:
        return model::SectorId(item.id);
    case views::SelectionItem::Kind::Stringing:
        return model::StringingId(item.id);
    case views::SelectionItem::Kind::Hook:
        return model::HookId(item.id);
    }
    return model::HoopId(item.id);
}

} // namespace

OutlinerDock::OutlinerDock(model::Document& document, views::SelectionModel& selection,
                           views::ViewLayout& layout, QWidget* parent)
    : QDockWidget(tr("Outliner"), parent), document_(document), selection_(selection),
      layout_(layout) {
    setObjectName(QStringLiteral("OutlinerDock"));
    tree_ = new QTreeView(this);
    tree_->setObjectName(QStringLiteral("OutlinerTree"));
    model_ = new model::DocumentItemModel(&document, this);
    tree_->setModel(model_);
    tree_->header()->hide();
    tree_->setSelectionMode(QAbstractItemView::ExtendedSelection);
    // F2 or a double-click renames; a click on a selected row only selects (Delete then deletes
    // the object, not the text of its name).
    tree_->setEditTriggers(QAbstractItemView::EditKeyPressed | QAbstractItemView::DoubleClicked);
    tree_->setContextMenuPolicy(Qt::CustomContextMenu);
    tree_->expandAll();
    setWidget(tree_);

    connect(tree_->selectionModel(), &QItemSelectionModel::selectionChanged, this,
            &OutlinerDock::pushSelectionToModel);
    connect(&selection_, &views::SelectionModel::changed, this,
            &OutlinerDock::pullSelectionFromModel);
    connect(model_, &QAbstractItemModel::modelReset, this, [this] {
        tree_->expandAll();
        pullSelectionFromModel();
    });
    connect(model_, &QAbstractItemModel::rowsInserted, this,
            [this](const QModelIndex& parent, int first, int last) {
                tree_->expand(parent);
                for (int row = first; row <= last; ++row)
                    tree_->expand(model_->index(row, 0, parent));
            });
    connect(tree_, &QWidget::customContextMenuRequested, this, &OutlinerDock::showContextMenu);
}

void OutlinerDock::pushSelectionToModel() {
    if (syncing_)
        return;
    QList<views::SelectionItem> items;
    for (const QModelIndex& index : tree_->selectionModel()->selectedIndexes()) {
        if (auto item = model_->itemAt(index))
            if (auto s = toSelection(*item))
                items.append(*s);
    }
    syncing_ = true;
    selection_.setItems(items);
    syncing_ = false;
}

void OutlinerDock::pullSelectionFromModel() {
    if (syncing_)
        return;
    syncing_ = true;
    QItemSelection rows;
    for (const views::SelectionItem& item : selection_.items()) {
        const QModelIndex index = model_->indexOf(toItemId(item));
        if (index.isValid())
            rows.select(index, index);
    }
    tree_->selectionModel()->select(rows, QItemSelectionModel::ClearAndSelect);
    if (!rows.isEmpty())
        tree_->scrollTo(rows.indexes().front());
    syncing_ = false;
}

void OutlinerDock::showContextMenu(const QPoint& pos) {
    const QModelIndex index = tree_->indexAt(pos);
    const auto item = model_->itemAt(index);
    if (!item)
        return;
    QMenu menu(this);
    connect(menu.addAction(tr("Rename")), &QAction::triggered, this,
            [this, index] { tree_->edit(index); });
    if (const auto* hoop = std::get_if<model::HoopId>(&*item)) {
        const model::HoopId id = *hoop;
        const bool visible = layout_.isHoopVisible(id);
        connect(menu.addAction(visible ? tr("Hide") : tr("Show")), &QAction::triggered, this,
                [this, id, visible] { layout_.setHoopVisible(id, !visible); });
    }
    menu.addSeparator();
    connect(menu.addAction(tr("Delete")), &QAction::triggered, this,
            &OutlinerDock::deleteRequested);
    menu.exec(tree_->viewport()->mapToGlobal(pos));
}

} // namespace app
