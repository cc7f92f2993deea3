// RemoveHoopCommand: deletes a hoop with its sectors and hooks and applies the eraser rule of
// docs/MODEL.md: a stringing that loses one of its two sectors is re-joined to the first sector of
// the next remaining hoop in order of addition (counting on from the deleted hoop, wrapping round,
// skipping the hoop of its surviving sector); it is removed when there is no such hoop or when the
// new pair of sectors is already strung. Stringings with both sectors on the hoop are removed.
// Undo restores every object at its old position in the order of addition.
#pragma once

#include "model/Document.h"

#include <QUndoCommand>

namespace model {

class RemoveHoopCommand : public QUndoCommand {
public:
    RemoveHoopCommand(Document& document, HoopId hoop);
    void redo() override;
    void undo() override;

    /// What the eraser rule decided (for tests and for status messages).
    struct Rejoin {
        Stringing before;
        Stringing after;
    };
    const std::vector<Rejoin>& rejoined() const { return rejoined_; }
    std::vector<StringingId> removedStringings() const;

private:
    template <class T> struct Placed {
        int index;
        T item;
    };
    Document& document_;
    Placed<Hoop> hoop_{-1, {}};
    std::vector<Placed<Sector>> sectors_;
    std::vector<Placed<Stringing>> stringings_;
    std::vector<Placed<Hook>> hooks_;
    std::vector<Rejoin> rejoined_;
};

} // namespace model
