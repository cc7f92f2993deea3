// Setting a hoop's or a stringing's finish (see FinishCommands.h).
#include "model/commands/FinishCommands.h"

#include "model/Finishes.h"

namespace model {

SetHoopFinishCommand::SetHoopFinishCommand(Document& document, HoopId hoop, const QString& finish)
    : ValueCommand(document, QObject::tr("Set hoop finish")), hoop_(hoop) {
    const Hoop* h = document.hoop(hoop);
    if (!h) {
        refuse(QStringLiteral("no hoop with id %1").arg(hoop.value));
        return;
    }
    const QString problem = finishProblem(finish, FinishTarget::Hoop);
    init(h->finish, finish, problem.isEmpty() ? QStringList{} : QStringList{"finish: " + problem});
}

SetStringingFinishCommand::SetStringingFinishCommand(Document& document, StringingId stringing,
                                                     const QString& finish)
    : EditStringingCommand(document, stringing, QObject::tr("Set string finish")) {
    const QString problem = finishProblem(finish, FinishTarget::Stringing);
    if (!problem.isEmpty()) {
        refuse("finish: " + problem);
        return;
    }
    prepare(stringing, [&](Stringing& s) { s.finish = finish; });
}

} // namespace model
