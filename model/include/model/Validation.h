// Validation: the value ranges of everything in a document, checked the same way for a file being
// loaded (SculptFile) and for an edit about to be made (the commands refuse invalid values). Each
// check appends "path: problem" lines, where path is the JSON path of the field, e.g.
// "hoops[2].profile.width: must be a number in (0, 1000] (got -3)".
#pragma once

#include "model/Types.h"

#include <QStringList>

namespace model::limits {
constexpr int maxAnchorsPerSector = 10000;
constexpr int maxCurvePoints = 100000;
constexpr int maxProfilePoints = 10000;
constexpr double maxCoordinateMm = 1e7;
constexpr int maxMeshNameLength = 1000; // mesh source file name and units
} // namespace model::limits

namespace model {

void checkShape(const HoopShape& shape, const QString& path, QStringList& problems);
/// A mesh part's mesh is checked in full (sweep::meshProblem: sizes, finite, indices, closed,
/// positive volume) — O(mesh size); done when a mesh enters the document (file, import, shape
/// edit).
void checkHoop(const Hoop& hoop, const QString& path, QStringList& problems);
/// Only the pose (for moves, which keep the already checked shape).
void checkPose(const Pose& pose, const QString& path, QStringList& problems);
/// The one-line refusal for holes on a mesh part (imported mesh parts carry no holes).
QString meshPartHasNoHolesMessage();
void checkSector(const Sector& sector, const QString& path, QStringList& problems);
void checkStringing(const Stringing& stringing, const QString& path, QStringList& problems);
void checkHook(const Hook& hook, const QString& path, QStringList& problems);
void checkScene(const Scene& scene, const QString& path, QStringList& problems);
/// Every object's values, ids unique and non-zero, every referenced id present.
QStringList checkDocument(const DocumentData& data);

} // namespace model
