// Gesture ids: one per user gesture (a drag, a held key), so that the commands a gesture pushes
// merge into one undo step and two gestures never do (see ValueCommand.h). 0 is "no gesture".
#pragma once

#include <QtGlobal>

namespace model {

/// A fresh gesture id (never 0), unique in the process.
quint64 newGesture();

/// The merge ids of the command kinds that gestures push (QUndoCommand::id()).
enum CommandMergeId {
    MoveHoopMergeId = 0x5301,
    TransformSculptureMergeId = 0x5302,
    EditHookMergeId = 0x5303,
    EditSectorMergeId = 0x5304,
};

} // namespace model
