// HoopCommands: see model/commands/HoopCommands.h.
#include "model/commands/HoopCommands.h"

#include "model/Validation.h"

#include <atomic>

namespace model {

quint64 newGesture() {
    static std::atomic<quint64> counter{1};
    return counter++;
}

namespace {
QString missingHoop(HoopId id) {
    return QStringLiteral("no hoop with id %1").arg(id.value);
}
} // namespace

AddHoopCommand::AddHoopCommand(Document& document, Hoop hoop)
    : QUndoCommand(QObject::tr("Add hoop")), document_(document), hoop_(std::move(hoop)) {
    checkHoop(hoop_, "hoop", problems_);
    if (!problems_.isEmpty()) {
        setObsolete(true);
        return;
    }
    hoop_.id = HoopId(document_.allocateId());
}

void AddHoopCommand::redo() {
    document_.insertHoop(int(document_.hoops().size()), hoop_);
}

void AddHoopCommand::undo() {
    document_.eraseHoop(hoop_.id);
}

MoveHoopCommand::MoveHoopCommand(Document& document, HoopId hoop, const Pose& newPose,
                                 quint64 gesture)
    : ValueCommand(document, QObject::tr("Move hoop")), hoop_(hoop) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(missingHoop(hoop));
        return;
    }
    const bool turned = !h->pose.rotation.isApprox(newPose.rotation, 1e-12);
    const QString name = h->name.isEmpty() ? QObject::tr("hoop") : h->name;
    setText(turned ? QObject::tr("Rotate '%1'").arg(name) : QObject::tr("Move '%1'").arg(name));
    joinGesture(gesture, hoop.value);
    QStringList problems;
    checkPose(newPose, "hoop", problems); // the shape was checked when it entered the document
    init(h->pose, newPose, problems);
}

bool MoveHoopCommand::mergeWith(const QUndoCommand* other) {
    if (!ValueCommand::mergeWith(other))
        return false;
    if (after_ == before_)
        setObsolete(true); // dragged back to where it started: no undo step
    return true;
}

TransformSculptureCommand::TransformSculptureCommand(Document& document,
                                                     const Eigen::Isometry3d& delta, quint64 dragId)
    : QUndoCommand(QObject::tr("Transform sculpture")), document_(document), dragId_(dragId) {
    for (const Hoop& h : document.hoops()) {
        before_.hoops.emplace_back(h.id, h.pose);
        after_.hoops.emplace_back(h.id, Pose::fromIsometry(delta * h.pose.isometry()));
    }
    for (const Hook& h : document.hooks()) {
        before_.hooks.emplace_back(h.id, h.position);
        after_.hooks.emplace_back(h.id, delta * h.position);
    }
}

bool TransformSculptureCommand::mergeWith(const QUndoCommand* other) {
    const auto* transform = static_cast<const TransformSculptureCommand*>(other);
    if (transform->dragId_ != dragId_ || transform->before_.hoops.size() != after_.hoops.size() ||
        transform->before_.hooks.size() != after_.hooks.size())
        return false;
    after_ = transform->after_;
    return true;
}

void TransformSculptureCommand::apply(const State& state) {
    for (const auto& [id, pose] : state.hoops)
        document_.setHoopPose(id, pose);
    for (const auto& [id, position] : state.hooks) {
        if (const Hook* h = document_.hook(id)) {
            Hook moved = *h;
            moved.position = position;
            document_.replaceHook(moved);
        }
    }
}

void TransformSculptureCommand::redo() {
    apply(after_);
}

void TransformSculptureCommand::undo() {
    apply(before_);
}

EditHoopShapeCommand::EditHoopShapeCommand(Document& document, HoopId hoop, const QString& text)
    : ValueCommand(document, text), hoop_(hoop) {}

EditHoopShapeCommand::EditHoopShapeCommand(Document& document, HoopId hoop, const HoopShape& shape)
    : EditHoopShapeCommand(document, hoop, QObject::tr("Edit hoop shape")) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(missingHoop(hoop));
        return;
    }
    QStringList problems;
    checkShape(shape, "hoop", problems);
    if (shape.isMesh() && !document.sectorsOf(hoop).empty())
        problems << "hoop.mesh: the hoop has sectors, and " + meshPartHasNoHolesMessage() +
                        " (remove its sectors first)";
    init(h->shape, shape, problems);
}

void EditHoopShapeCommand::apply(const HoopShape& shape) {
    if (const Hoop* h = document_.hoop(hoop_))
        document_.setHoopShape(hoop_, shape, h->fromFreehand);
}

EditHoopProfileCommand::EditHoopProfileCommand(Document& document, HoopId hoop,
                                               const sweep::ProfileSpec& profile)
    : EditHoopShapeCommand(document, hoop, QObject::tr("Edit hoop profile")) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(missingHoop(hoop));
        return;
    }
    if (h->shape.isMesh()) {
        refuse(QStringLiteral("hoop.profile: an imported mesh part has no profile to edit"));
        return;
    }
    HoopShape shape = h->shape;
    shape.profile = profile;
    QStringList problems;
    checkShape(shape, "hoop", problems);
    init(h->shape, shape, problems);
}

RecolourHoopCommand::RecolourHoopCommand(Document& document, HoopId hoop, const QColor& colour)
    : ValueCommand(document, QObject::tr("Recolour hoop")), hoop_(hoop) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(missingHoop(hoop));
        return;
    }
    init(h->colour, colour, colour.isValid() ? QStringList{} : QStringList{"colour: not a colour"});
}

void RecolourHoopCommand::apply(const QColor& colour) {
    if (const Hoop* h = document_.hoop(hoop_))
        document_.setHoopAppearance(hoop_, h->name, colour);
}

EditHoopMaterialCommand::EditHoopMaterialCommand(Document& document, HoopId hoop,
                                                 double densityGPerCm3)
    : ValueCommand(document, QObject::tr("Edit hoop material")), hoop_(hoop) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(missingHoop(hoop));
        return;
    }
    Hoop edited = *h;
    edited.densityGPerCm3 = densityGPerCm3;
    QStringList problems;
    checkHoop(edited, "hoop", problems);
    init(h->densityGPerCm3, densityGPerCm3, problems);
}

} // namespace model
