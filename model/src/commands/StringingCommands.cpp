// StringingCommands: see model/commands/StringingCommands.h.
#include "model/commands/StringingCommands.h"

#include "model/Patterns.h"
#include "model/Validation.h"

namespace model {
namespace {

QStringList problemsOf(const Document& document, const Stringing& s) {
    QStringList problems;
    if (!document.sector(s.from))
        problems << QStringLiteral("stringing.from: no sector with id %1").arg(s.from.value);
    if (!document.sector(s.to))
        problems << QStringLiteral("stringing.to: no sector with id %1").arg(s.to.value);
    checkStringing(s, "stringing", problems);
    // A formula must work for these sectors (else the file would not load again).
    const Sector* from = document.sector(s.from);
    const Sector* to = document.sector(s.to);
    if (problems.isEmpty() && from && to && s.pattern.kind == PatternKind::Formula) {
        const PatternEvaluation e = evaluatePattern(s.pattern, from->anchorCount, to->anchorCount);
        if (e.error.isError())
            problems << QStringLiteral("stringing.pattern.formula: for %1 and %2 holes: %3")
                            .arg(from->anchorCount)
                            .arg(to->anchorCount)
                            .arg(e.error.toString());
    }
    return problems;
}

PatternSpec completed(const PatternSpec& pattern) {
    switch (pattern.kind) {
    case PatternKind::BuiltIn:
        return PatternRegistry::instance().find(pattern.name)
                   ? PatternRegistry::instance().withDefaults(pattern)
                   : pattern;
    case PatternKind::Formula:
        return PatternRegistry::instance().withDefaults(pattern);
    case PatternKind::Drawn:
        break;
    }
    return pattern;
}

} // namespace

AddStringingCommand::AddStringingCommand(Document& document, Stringing stringing)
    : QUndoCommand(QObject::tr("Add stringing")), document_(document),
      stringing_(std::move(stringing)) {
    stringing_.pattern = completed(stringing_.pattern);
    problems_ = problemsOf(document, stringing_);
    if (!problems_.isEmpty()) {
        setObsolete(true);
        return;
    }
    stringing_.id = StringingId(document_.allocateId());
}

void AddStringingCommand::redo() {
    document_.insertStringing(int(document_.stringings().size()), stringing_);
}

void AddStringingCommand::undo() {
    document_.eraseStringing(stringing_.id);
}

RemoveStringingCommand::RemoveStringingCommand(Document& document, StringingId stringing)
    : QUndoCommand(QObject::tr("Remove stringing")), document_(document) {
    const Stringing* s = document.stringing(stringing);
    if (!s) {
        setObsolete(true);
        return;
    }
    index_ = document.indexOf(stringing);
    stringing_ = *s;
}

void RemoveStringingCommand::redo() {
    document_.eraseStringing(stringing_.id);
}

void RemoveStringingCommand::undo() {
    document_.insertStringing(index_, stringing_);
}

EditStringingCommand::EditStringingCommand(Document& document, StringingId, const QString& text)
    : ValueCommand(document, text) {}

EditStringingCommand::EditStringingCommand(Document& document, const Stringing& stringing)
    : ValueCommand(document, QObject::tr("Edit stringing")) {
    prepare(stringing.id, [&](Stringing& s) { s = stringing; });
}

void EditStringingCommand::prepare(StringingId id, const std::function<void(Stringing&)>& edit) {
    const Stringing* current = document_.stringing(id);
    if (!current) {
        refuse(QStringLiteral("no stringing with id %1").arg(id.value));
        return;
    }
    Stringing edited = *current;
    edit(edited);
    edited.id = id;
    edited.pattern = completed(edited.pattern);
    init(*current, edited, problemsOf(document_, edited));
}

SetStringingPatternCommand::SetStringingPatternCommand(Document& document, StringingId stringing,
                                                       const PatternSpec& pattern,
                                                       const QString& text)
    : EditStringingCommand(document, stringing,
                           text.isEmpty() ? QObject::tr("Set stringing pattern") : text) {
    prepare(stringing, [&](Stringing& s) { s.pattern = pattern; });
}

RecolourStringingCommand::RecolourStringingCommand(Document& document, StringingId stringing,
                                                   const QColor& colour)
    : EditStringingCommand(document, stringing, QObject::tr("Recolour strings")) {
    prepare(stringing, [&](Stringing& s) { s.colour = colour; });
}

EditStringMaterialCommand::EditStringMaterialCommand(Document& document, StringingId stringing,
                                                     const StringMaterial& material)
    : EditStringingCommand(document, stringing, QObject::tr("Edit string material")) {
    prepare(stringing, [&](Stringing& s) { s.material = material; });
}

} // namespace model
