// ValueCommand: the shared shape of the "set one value" commands: the value before and after are
// captured when the command is made, redo() applies `after`, undo() applies `before`. A command
// made for an object that does not exist, or with a value that fails validation, is obsolete:
// QUndoStack::push drops it without calling redo() (problems() says why, before pushing).
//
// Gestures (a drag, a held arrow key) are one undo step, always the same way: every command a
// gesture pushes carries that gesture's id (model::newGesture()), and consecutive commands of the
// same kind on the same object with the same gesture merge (QUndoCommand::mergeWith); the merged
// step takes the newest command's text ("Rotate 'Ring 2' 40° about local y"). A command without a
// gesture (id 0, e.g. one field edit in a panel) is an undo step of its own.
#pragma once

#include "model/Document.h"
#include "model/Gesture.h"

#include <QStringList>
#include <QUndoCommand>

namespace model {

template <class Value> class ValueCommand : public QUndoCommand {
public:
    void redo() override { apply(after_); }
    void undo() override { apply(before_); }
    const QStringList& problems() const { return problems_; }
    /// -1 (no merging) outside a gesture; the command kind's merge id inside one.
    int id() const override { return gesture_ ? mergeKind() : -1; }
    bool mergeWith(const QUndoCommand* other) override {
        const auto* next = dynamic_cast<const ValueCommand*>(other);
        if (!next || next->gesture_ != gesture_ || next->target_ != target_ ||
            next->mergeKind() != mergeKind())
            return false;
        after_ = next->after_;
        setText(next->text());
        return true;
    }
    quint64 gesture() const { return gesture_; }

protected:
    ValueCommand(Document& document, const QString& text)
        : QUndoCommand(text), document_(document) {}
    /// Call at the end of the subclass constructor.
    void init(const Value& before, const Value& after, QStringList problems) {
        before_ = before;
        after_ = after;
        problems_ = std::move(problems);
        if (!problems_.isEmpty())
            setObsolete(true);
    }
    void refuse(const QString& problem) {
        problems_ << problem;
        setObsolete(true);
    }
    virtual void apply(const Value& value) = 0;
    /// Makes the command part of `gesture` (0: none) acting on the object `target` (its id).
    void joinGesture(quint64 gesture, quint64 target) {
        gesture_ = gesture;
        target_ = target;
    }
    /// The kind's merge id (CommandMergeId); -1: commands of this kind never merge.
    virtual int mergeKind() const { return -1; }

    Document& document_;
    Value before_{};
    Value after_{};
    QStringList problems_;
    quint64 gesture_ = 0;
    quint64 target_ = 0;
};

} // namespace model
