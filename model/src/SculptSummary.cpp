// SculptSummary: see model/SculptSummary.h.
#include "model/SculptSummary.h"

#include <QJsonArray>

namespace model {

SculptSummary SculptSummary::of(const Document& document) {
    SculptSummary s;
    s.hoops = int(document.hoops().size());
    s.sectors = int(document.sectors().size());
    s.stringings = int(document.stringings().size());
    s.hooks = int(document.hooks().size());
    s.strings = document.stringCount();
    s.totalStringLengthMm = document.totalStringLength();
    s.boundsMm = document.bounds();
    return s;
}

QJsonObject SculptSummary::toJson() const {
    auto vec = [](const Vec3& v) { return QJsonArray{v.x(), v.y(), v.z()}; };
    QJsonValue bounds = QJsonValue::Null;
    if (!boundsMm.isEmpty())
        bounds = QJsonObject{{"min", vec(boundsMm.min())},
                             {"max", vec(boundsMm.max())},
                             {"size", vec(boundsMm.sizes())}};
    return QJsonObject{
        {"hoops", hoops},           {"sectors", sectors},
        {"stringings", stringings}, {"strings", strings},
        {"hooks", hooks},           {"total_string_length_mm", totalStringLengthMm},
        {"bounds_mm", bounds},
    };
}

QString SculptSummary::toText() const {
    auto vec = [](const Vec3& v) {
        return QStringLiteral("(%1, %2, %3)")
            .arg(v.x(), 0, 'f', 1)
            .arg(v.y(), 0, 'f', 1)
            .arg(v.z(), 0, 'f', 1);
    };
    QString text;
    text += QStringLiteral("hoops:        %1\n").arg(hoops);
    text += QStringLiteral("sectors:      %1\n").arg(sectors);
    text += QStringLiteral("stringings:   %1\n").arg(stringings);
    text += QStringLiteral("strings:      %1\n").arg(strings);
    text += QStringLiteral("hooks:        %1\n").arg(hooks);
    text += QStringLiteral("string total: %1 mm\n").arg(totalStringLengthMm, 0, 'f', 1);
    if (boundsMm.isEmpty())
        text += QStringLiteral("bounds:       (empty)\n");
    else
        text += QStringLiteral("bounds:       %1 to %2 mm, size %3 mm\n")
                    .arg(vec(boundsMm.min()), vec(boundsMm.max()), vec(boundsMm.sizes()));
    return text;
}

} // namespace model
