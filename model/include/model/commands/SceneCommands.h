// SceneCommands: scene settings (gravity, ground height) and renaming any object of the outliner.
#pragma once

#include "model/commands/ValueCommand.h"

#include <variant>

namespace model {

class EditSceneCommand : public ValueCommand<Scene> {
public:
    EditSceneCommand(Document& document, const Scene& scene);

private:
    void apply(const Scene& scene) override { document_.setScene(scene); }
};

/// Any object of a document, e.g. an outliner row.
using ItemId = std::variant<HoopId, SectorId, StringingId, HookId>;

class RenameCommand : public ValueCommand<QString> {
public:
    RenameCommand(Document& document, ItemId item, const QString& name);

private:
    void apply(const QString& name) override;
    ItemId item_;
};

} // namespace model
