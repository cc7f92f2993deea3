// physics/SuggestHooks.h — "make it hang": changes only the hooks of a design (their world
// positions, tie points on the parts' surfaces, lengths, and up to maxNewHooks new ones), never a
// part or a string, so that every part hangs exactly as drawn (NNLS residual ≤ 1e-6 of its weight)
// and the static verdict is stable. The method is small and greedy:
//  1. rope hooks get the length of their design distance (a longer or shorter cord lifts or drops
//     the part);
//  2. every part that does not hold, and the parts strung directly to it, get candidate vertical
//     hooks: one tied at the surface point nearest the vertical through the part's centre of mass,
//     and one at the outermost (and highest) surface point in each of 12 directions around it,
//     each hung from a point straight above its tie point, above the whole sculpture;
//  3. the static analysis (NNLS) with all candidates picks tensions; candidates left slack are
//     dropped, then the weakest remaining ones one by one as long as the design still hangs;
//  4. an existing hook left slack on the same part is moved to a suggested place instead of adding
//     a new one; then the full static verdict (elastic sag, stability) must pass.
// When hooks cannot do it — a twist that only a stringing can cancel, more hooks than allowed, or a
// design that hangs with the hooks but is still not stable — nothing is changed and the result says
// why, with the cause and the change (a stringing, usually) that would.
#pragma once

#include "physics/Diagnosis.h"

#include <model/Types.h>

#include <QString>
#include <QStringList>
#include <optional>
#include <vector>

namespace physics {

struct SuggestHooksOptions {
    int maxNewHooks = 3;
    /// New hooks hang this far (mm) above the top of the sculpture (or level with the highest
    /// existing hook, when that is higher).
    double hookClearanceMm = 100.0;
    /// Directions around the centre of mass that get a candidate tie point each.
    int candidateDirections = 12;
};

struct HookChange {
    enum class Kind { Added, Moved, Lengthened };
    Kind kind = Kind::Added;
    model::Hook before; ///< Moved / Lengthened: the hook as it was
    model::Hook after;  ///< the hook as suggested
    QString text;       ///< in words, with positions in mm
};

struct SuggestHooksResult {
    bool ok = false;      ///< the suggested design hangs as drawn and is stable
    bool changed = false; ///< ok and some hook differs (false: it already held)
    /// ok: the document with the suggested hooks (parts, sectors, stringings untouched).
    model::DocumentData data;
    std::vector<HookChange> changes;
    int newHooks = 0;
    QString message; ///< one line: what was done, or why it cannot be done
    /// Not ok: the cause that hooks cannot fix, its text and the change that would fix it.
    std::optional<ProblemCause> cause;
    QString causeText;
    QString suggestion;
    Diagnosis before; ///< of the document as given
    Diagnosis after;  ///< of the suggested design (ok), or of the best attempt
};

SuggestHooksResult suggestHooks(const model::Document& document,
                                const SuggestHooksOptions& options = {});

} // namespace physics
