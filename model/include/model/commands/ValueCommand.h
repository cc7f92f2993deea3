// ValueCommand: the shared shape of the "set one value" commands: the value before and after are
// captured when the command is made, redo() applies `after`, undo() applies `before`. A command
// made for an object that does not exist, or with a value that fails validation, is obsolete:
// QUndoStack::push drops it without calling redo() (problems() says why, before pushing).
#pragma once

#include "model/Document.h"

#include <QStringList>
#include <QUndoCommand>

namespace model {

template <class Value> class ValueCommand : public QUndoCommand {
public:
    void redo() override { apply(after_); }
    void undo() override { apply(before_); }
    const QStringList& problems() const { return problems_; }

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

    Document& document_;
    Value before_{};
    Value after_{};
    QStringList problems_;
};

} // namespace model
