// HookCommands: add, edit and remove hooks (fixed world points that hold a hoop by a string).
#pragma once

#include "model/commands/ValueCommand.h"

namespace model {

class AddHookCommand : public QUndoCommand {
public:
    /// hook.id is ignored: a new id is given (hookId()). hook.hoop must exist.
    AddHookCommand(Document& document, Hook hook);
    HookId hookId() const { return hook_.id; }
    const QStringList& problems() const { return problems_; }
    void redo() override;
    void undo() override;

private:
    Document& document_;
    Hook hook_;
    QStringList problems_;
};

/// Replaces every field of the hook with id hook.id (position, hoop, local point, length).
class EditHookCommand : public ValueCommand<Hook> {
public:
    /// `gesture`: the drag this edit belongs to (its steps merge), 0 for an edit of its own.
    EditHookCommand(Document& document, const Hook& hook, quint64 gesture = 0);

private:
    int mergeKind() const override { return EditHookMergeId; }
    void apply(const Hook& hook) override { document_.replaceHook(hook); }
};

class RemoveHookCommand : public QUndoCommand {
public:
    RemoveHookCommand(Document& document, HookId hook);
    void redo() override;
    void undo() override;

private:
    Document& document_;
    int index_ = -1;
    Hook hook_;
};

} // namespace model
