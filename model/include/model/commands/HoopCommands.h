// HoopCommands: the undoable edits of hoops — add, move (drag steps merge), transform the whole
// sculpture (drag steps merge), edit shape, edit profile, recolour, edit material. Removing a hoop
// (with the eraser rule) is RemoveHoopCommand.h. Each takes the document and ids, never UI state;
// push it onto Document::undoStack(), which calls redo().
#pragma once

#include "model/commands/ValueCommand.h"

namespace model {

class AddHoopCommand : public QUndoCommand {
public:
    /// hoop.id is ignored: the command gives the hoop a new id (hoopId()), the same on every redo.
    AddHoopCommand(Document& document, Hoop hoop);
    HoopId hoopId() const { return hoop_.id; }
    const QStringList& problems() const { return problems_; }
    void redo() override;
    void undo() override;

private:
    Document& document_;
    Hoop hoop_;
    QStringList problems_;
};

/// Sets a hoop's pose. `gesture` is required: the moves of one drag (newGesture() at its start)
/// merge into one undo step; 0 makes the move an undo step of its own (a field edit). The text
/// says what happened ("Move 'Ring 2'", "Rotate 'Ring 2'"); callers may say more with setText().
class MoveHoopCommand : public ValueCommand<Pose> {
public:
    MoveHoopCommand(Document& document, HoopId hoop, const Pose& newPose, quint64 gesture);
    bool mergeWith(const QUndoCommand* other) override;

private:
    int mergeKind() const override { return MoveHoopMergeId; }
    void apply(const Pose& pose) override { document_.setHoopPose(hoop_, pose); }
    HoopId hoop_;
};

/// Moves every hoop and hook by `delta` (world), e.g. to place or rotate the whole sculpture.
/// Consecutive transforms with the same gesture id (model::newGesture()) merge into one undo step;
/// 0: a step of its own.
class TransformSculptureCommand : public QUndoCommand {
public:
    TransformSculptureCommand(Document& document, const Eigen::Isometry3d& delta, quint64 gesture);
    int id() const override { return dragId_ ? int(TransformSculptureMergeId) : -1; }
    bool mergeWith(const QUndoCommand* other) override;
    void redo() override;
    void undo() override;

private:
    struct State {
        std::vector<std::pair<HoopId, Pose>> hoops;
        std::vector<std::pair<HookId, Vec3>> hooks;
    };
    void apply(const State& state);
    Document& document_;
    State before_, after_;
    quint64 dragId_;
};

/// Replaces the curve, profile and sweep options (the hoop is swept again).
class EditHoopShapeCommand : public ValueCommand<HoopShape> {
public:
    EditHoopShapeCommand(Document& document, HoopId hoop, const HoopShape& shape);

protected:
    EditHoopShapeCommand(Document& document, HoopId hoop, const QString& text);
    void apply(const HoopShape& shape) override;
    HoopId hoop_;
};

/// Replaces only the profile (cross-section) of a hoop.
class EditHoopProfileCommand : public EditHoopShapeCommand {
public:
    EditHoopProfileCommand(Document& document, HoopId hoop, const sweep::ProfileSpec& profile);
};

class RecolourHoopCommand : public ValueCommand<QColor> {
public:
    RecolourHoopCommand(Document& document, HoopId hoop, const QColor& colour);

private:
    void apply(const QColor& colour) override;
    HoopId hoop_;
};

/// Sets the hoop material's density (g/cm^3).
class EditHoopMaterialCommand : public ValueCommand<double> {
public:
    EditHoopMaterialCommand(Document& document, HoopId hoop, double densityGPerCm3);

private:
    void apply(const double& density) override { document_.setHoopDensity(hoop_, density); }
    HoopId hoop_;
};

} // namespace model
