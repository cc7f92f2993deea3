// HookCommands and SceneCommands: see model/commands/HookCommands.h and SceneCommands.h.
#include "model/commands/HookCommands.h"
#include "model/commands/SceneCommands.h"

#include "model/Validation.h"

namespace model {

AddHookCommand::AddHookCommand(Document& document, Hook hook)
    : QUndoCommand(QObject::tr("Add hook")), document_(document), hook_(std::move(hook)) {
    if (!document.hoop(hook_.hoop))
        problems_ << QStringLiteral("hook.hoop: no hoop with id %1").arg(hook_.hoop.value);
    checkHook(hook_, "hook", problems_);
    if (!problems_.isEmpty()) {
        setObsolete(true);
        return;
    }
    hook_.id = HookId(document_.allocateId());
}

void AddHookCommand::redo() {
    document_.insertHook(int(document_.hooks().size()), hook_);
}

void AddHookCommand::undo() {
    document_.eraseHook(hook_.id);
}

EditHookCommand::EditHookCommand(Document& document, const Hook& hook, quint64 gesture)
    : ValueCommand(document, QObject::tr("Edit hook")) {
    joinGesture(gesture, hook.id.value);
    const Hook* current = document.hook(hook.id);
    if (!current) {
        refuse(QStringLiteral("no hook with id %1").arg(hook.id.value));
        return;
    }
    QStringList problems;
    if (!document.hoop(hook.hoop))
        problems << QStringLiteral("hook.hoop: no hoop with id %1").arg(hook.hoop.value);
    checkHook(hook, "hook", problems);
    init(*current, hook, problems);
}

RemoveHookCommand::RemoveHookCommand(Document& document, HookId hook)
    : QUndoCommand(QObject::tr("Remove hook")), document_(document) {
    const Hook* h = document.hook(hook);
    if (!h) {
        setObsolete(true);
        return;
    }
    index_ = document.indexOf(hook);
    hook_ = *h;
}

void RemoveHookCommand::redo() {
    document_.eraseHook(hook_.id);
}

void RemoveHookCommand::undo() {
    document_.insertHook(index_, hook_);
}

EditSceneCommand::EditSceneCommand(Document& document, const Scene& scene)
    : ValueCommand(document, QObject::tr("Edit scene settings")) {
    QStringList problems;
    checkScene(scene, "scene", problems);
    init(document.scene(), scene, problems);
}

namespace {
struct CurrentName {
    const Document& document;
    const QString* operator()(HoopId id) const {
        return document.hoop(id) ? &document.hoop(id)->name : nullptr;
    }
    const QString* operator()(SectorId id) const {
        return document.sector(id) ? &document.sector(id)->name : nullptr;
    }
    const QString* operator()(StringingId id) const {
        return document.stringing(id) ? &document.stringing(id)->name : nullptr;
    }
    const QString* operator()(HookId id) const {
        return document.hook(id) ? &document.hook(id)->name : nullptr;
    }
};
} // namespace

RenameCommand::RenameCommand(Document& document, ItemId item, const QString& name)
    : ValueCommand(document, QObject::tr("Rename")), item_(item) {
    const QString* current = std::visit(CurrentName{document}, item);
    if (!current) {
        refuse(QStringLiteral("no such object"));
        return;
    }
    init(*current, name, {});
}

void RenameCommand::apply(const QString& name) {
    Document& d = document_;
    std::visit(
        [&](auto id) {
            using Id = decltype(id);
            if constexpr (std::is_same_v<Id, HoopId>) {
                if (const Hoop* h = d.hoop(id))
                    d.setHoopAppearance(id, name, h->colour);
            } else if constexpr (std::is_same_v<Id, SectorId>) {
                if (const Sector* s = d.sector(id)) {
                    Sector renamed = *s;
                    renamed.name = name;
                    d.replaceSector(renamed);
                }
            } else if constexpr (std::is_same_v<Id, StringingId>) {
                if (const Stringing* s = d.stringing(id)) {
                    Stringing renamed = *s;
                    renamed.name = name;
                    d.replaceStringing(renamed);
                }
            } else {
                if (const Hook* h = d.hook(id)) {
                    Hook renamed = *h;
                    renamed.name = name;
                    d.replaceHook(renamed);
                }
            }
        },
        item_);
}

} // namespace model
