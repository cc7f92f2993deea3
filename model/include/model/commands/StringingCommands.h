// StringingCommands: add and remove stringings, and edit them — pattern and its parameters,
// string colour, string material, or everything at once (EditStringingCommand, also used to
// re-join a stringing to other sectors).
#pragma once

#include "model/commands/ValueCommand.h"

#include <functional>

namespace model {

class AddStringingCommand : public QUndoCommand {
public:
    /// stringing.id is ignored: a new id is given (stringingId()). Both sectors must exist.
    /// Missing pattern parameters take their defaults.
    AddStringingCommand(Document& document, Stringing stringing);
    StringingId stringingId() const { return stringing_.id; }
    const QStringList& problems() const { return problems_; }
    void redo() override;
    void undo() override;

private:
    Document& document_;
    Stringing stringing_;
    QStringList problems_;
};

class RemoveStringingCommand : public QUndoCommand {
public:
    RemoveStringingCommand(Document& document, StringingId stringing);
    void redo() override;
    void undo() override;

private:
    Document& document_;
    int index_ = -1;
    Stringing stringing_;
};

/// Replaces every field of the stringing with id stringing.id.
class EditStringingCommand : public ValueCommand<Stringing> {
public:
    EditStringingCommand(Document& document, const Stringing& stringing);

protected:
    EditStringingCommand(Document& document, StringingId id, const QString& text);
    /// Validates `edited` against the current stringing `id` and captures both.
    void prepare(StringingId id, const std::function<void(Stringing&)>& edit);
    void apply(const Stringing& stringing) override { document_.replaceStringing(stringing); }
};

/// Sets the pattern and its parameters (missing parameters take their defaults).
class SetStringingPatternCommand : public EditStringingCommand {
public:
    /// `text` names the undo step; empty: "Set stringing pattern".
    SetStringingPatternCommand(Document& document, StringingId stringing,
                               const PatternSpec& pattern, const QString& text = {});
};

class RecolourStringingCommand : public EditStringingCommand {
public:
    RecolourStringingCommand(Document& document, StringingId stringing, const QColor& colour);
};

class EditStringMaterialCommand : public EditStringingCommand {
public:
    EditStringMaterialCommand(Document& document, StringingId stringing,
                              const StringMaterial& material);
};

} // namespace model
