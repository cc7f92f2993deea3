// Edits: the one path for the document edits that several places offer — a tool's context menu, a
// panel field, a menu action. Each function builds the command, pushes it (one undo step) and
// returns false when the edit does not apply (the object is gone, nothing would change). Edits
// made of one field of one object stay with the panel that shows the field.
#pragma once

#include "model/Ids.h"

#include <Eigen/Core>

#include <QColor>
#include <QList>
#include <QString>

namespace model {
class Document;
struct PatternSpec;
} // namespace model
namespace views {
struct SelectionItem;
}

namespace app::edits {

/// Sets a stringing's pattern by its registry name, with the pattern's default parameters.
bool setPattern(model::Document& document, model::StringingId stringing, const QString& name);
/// Sets a stringing's whole pattern — built-in, formula or drawn — as one undo step named `text`
/// (empty: "Set stringing pattern"). False when nothing would change; false with *problem when
/// the pattern is refused (e.g. a formula that fails for these sectors).
bool setPatternSpec(model::Document& document, model::StringingId stringing,
                    const model::PatternSpec& spec, const QString& text = {},
                    QString* problem = nullptr);
/// Sets one parameter of a stringing's pattern (e.g. "offset").
bool setPatternParameter(model::Document& document, model::StringingId stringing,
                         const QString& key, int value);
bool recolourStringing(model::Document& document, model::StringingId stringing,
                       const QColor& colour);
/// The number of anchor holes of a sector. False with *problem when it is refused (e.g. a
/// stringing's formula would point past the new holes).
bool setSectorHoles(model::Document& document, model::SectorId sector, int holes,
                    QString* problem = nullptr);
/// Reverses the order of a sector's holes.
bool reverseSector(model::Document& document, model::SectorId sector);
/// Deletes the items (hooks and stringings first, then sectors, then hoops, so nothing is removed
/// twice) in one undo step; false when none of them exists.
bool deleteItems(model::Document& document, const QList<views::SelectionItem>& items);

/// Moves the hoops by `delta` (world, mm) in one undo step ("Nudge 'Ring 2'"); false when none
/// exists.
bool nudgeHoops(model::Document& document, const QList<model::HoopId>& hoops,
                const Eigen::Vector3d& delta);

} // namespace app::edits
