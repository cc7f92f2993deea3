// UndoMacro: a scoped guard that groups every command pushed during its lifetime into one undo
// step (QUndoStack::beginMacro in the constructor, endMacro in the destructor), so a multi-step
// edit can never leave a macro open:
//     { model::UndoMacro macro(doc.undoStack(), "Add hoop with sector");
//       doc.undoStack().push(new AddHoopCommand(doc, hoop)); ... }
#pragma once

#include <QString>
#include <QUndoStack>

namespace model {

class UndoMacro {
public:
    UndoMacro(QUndoStack& stack, const QString& text) : stack_(stack) { stack_.beginMacro(text); }
    ~UndoMacro() { stack_.endMacro(); }
    UndoMacro(const UndoMacro&) = delete;
    UndoMacro& operator=(const UndoMacro&) = delete;

private:
    QUndoStack& stack_;
};

} // namespace model
