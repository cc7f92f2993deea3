// TestDocuments: helpers shared by the model tests — a small sample sculpture built through
// commands, the document's serialised bytes (the "whole document" compared by the tests), and
// JSON surgery by path ("hoops[2].profile.width") to make invalid files.
#pragma once

#include <model/Document.h>
#include <model/SculptFile.h>
#include <model/commands/HookCommands.h>
#include <model/commands/HoopCommands.h>
#include <model/commands/SectorCommands.h>
#include <model/commands/StringingCommands.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

namespace testdocs {

inline QByteArray bytes(const model::Document& document) {
    return model::SculptFile::write(document.data());
}

inline model::Hoop circleHoop(double diameter, const model::Vec3& position,
                              const QColor& colour = QColor("#3366cc")) {
    model::Hoop hoop;
    hoop.name = QStringLiteral("Ring %1").arg(diameter);
    hoop.shape.curve.kind = sweep::CurveSpec::Kind::Circle;
    hoop.shape.curve.width = hoop.shape.curve.height = diameter;
    hoop.shape.profile.width = hoop.shape.profile.height = 6.0;
    hoop.shape.profile.segments = 12;
    hoop.shape.sweep.chordTolerance = 0.5;
    hoop.pose.position = position;
    hoop.colour = colour;
    return hoop;
}

struct Sample {
    std::vector<model::HoopId> hoops;
    std::vector<model::SectorId> sectors;
    std::vector<model::StringingId> stringings;
    std::vector<model::HookId> hooks;
};

template <class Command, class... Args> Command* push(model::Document& document, Args&&... args) {
    auto* command = new Command(document, std::forward<Args>(args)...);
    document.undoStack().push(command);
    return command;
}

inline model::SectorId addSector(model::Document& d, model::HoopId hoop, int holes,
                                 double start = 0.0, double end = 0.0) {
    model::Sector sector;
    sector.hoop = hoop;
    sector.anchorCount = holes;
    sector.start = start;
    sector.end = end;
    return push<model::AddSectorCommand>(d, sector)->sectorId();
}

inline model::StringingId addStringing(model::Document& d, model::SectorId from, model::SectorId to,
                                       const QString& pattern = "basic",
                                       QMap<QString, int> parameters = {}) {
    model::Stringing s;
    s.from = from;
    s.to = to;
    s.pattern = {pattern, parameters};
    return push<model::AddStringingCommand>(d, s)->stringingId();
}

/// Three stacked rings (A, B, C in order of addition), A-B and B-C strung, A hung from two hooks.
inline Sample buildSample(model::Document& d) {
    Sample s;
    s.hoops.push_back(
        push<model::AddHoopCommand>(d, circleHoop(300, {0, 0, 600}, QColor("#cc3333")))->hoopId());
    s.hoops.push_back(
        push<model::AddHoopCommand>(d, circleHoop(200, {0, 0, 400}, QColor("#33cc33")))->hoopId());
    s.hoops.push_back(
        push<model::AddHoopCommand>(d, circleHoop(250, {0, 0, 200}, QColor("#3333cc")))->hoopId());
    s.sectors.push_back(addSector(d, s.hoops[0], 12));
    s.sectors.push_back(addSector(d, s.hoops[1], 12));
    s.sectors.push_back(addSector(d, s.hoops[1], 8, 0.25, 0.75));
    s.sectors.push_back(addSector(d, s.hoops[2], 8, 0.9, 0.4));
    s.stringings.push_back(addStringing(d, s.sectors[0], s.sectors[1], "shifted", {{"k", 3}}));
    s.stringings.push_back(addStringing(d, s.sectors[2], s.sectors[3], "reversed"));
    for (double x : {-150.0, 150.0}) {
        model::Hook hook;
        hook.hoop = s.hoops[0];
        hook.position = {x, 0, 900};
        hook.localPoint = {x, 0, 0};
        hook.lengthMm = 300;
        s.hooks.push_back(push<model::AddHookCommand>(d, hook)->hookId());
    }
    return s;
}

/// Splits "hoops[2].profile.width" into {"hoops", 2, "profile", "width"} (ints as strings).
inline QStringList pathParts(const QString& path) {
    QStringList parts;
    for (const QString& piece : path.split('.')) {
        const QRegularExpressionMatch m =
            QRegularExpression(R"(^([^\[]+)((\[\d+\])*)$)").match(piece);
        parts << m.captured(1);
        for (const QRegularExpressionMatch& index :
             QRegularExpression(R"(\[(\d+)\])").globalMatch(m.captured(2)))
            parts << "#" + index.captured(1);
    }
    return parts;
}

/// Sets (or, with an undefined value, removes) the value at `parts` inside `root`.
inline QJsonValue edited(const QJsonValue& root, QStringList parts, const QJsonValue& value) {
    const QString head = parts.takeFirst();
    if (head.startsWith('#')) {
        QJsonArray array = root.toArray();
        const int i = head.mid(1).toInt();
        if (parts.isEmpty()) {
            if (value.isUndefined())
                array.removeAt(i);
            else
                array[i] = value;
        } else {
            array[i] = edited(array[i], parts, value);
        }
        return array;
    }
    QJsonObject object = root.toObject();
    if (parts.isEmpty()) {
        if (value.isUndefined())
            object.remove(head);
        else
            object[head] = value;
    } else {
        object[head] = edited(object[head], parts, value);
    }
    return object;
}

inline QByteArray withValue(const QByteArray& json, const QString& path, const QJsonValue& value) {
    const QJsonValue root = QJsonDocument::fromJson(json).object();
    return QJsonDocument(edited(root, pathParts(path), value).toObject()).toJson();
}

inline QByteArray withoutField(const QByteArray& json, const QString& path) {
    return withValue(json, path, QJsonValue(QJsonValue::Undefined));
}

} // namespace testdocs
