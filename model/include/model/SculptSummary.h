// SculptSummary: the figures `stringsculpt-cli info` prints about a document — object counts,
// number and total length of strings, world bounding box — as a struct, as one JSON object and as
// human-readable lines. Computing the bounds sweeps every hoop.
#pragma once

#include "model/Document.h"

#include <QJsonObject>
#include <QString>

namespace model {

struct SculptSummary {
    int hoops = 0;
    int sectors = 0;
    int stringings = 0;
    int strings = 0;
    int hooks = 0;
    double totalStringLengthMm = 0.0;
    Eigen::AlignedBox3d boundsMm;

    static SculptSummary of(const Document& document);
    /// Keys: hoops, sectors, stringings, strings, hooks, total_string_length_mm,
    /// bounds_mm {min: [x,y,z], max: [x,y,z], size: [x,y,z]} (null when empty).
    QJsonObject toJson() const;
    QString toText() const;
};

} // namespace model
