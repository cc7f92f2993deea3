// TestDocuments: helpers of the model tests — the document's serialised bytes (the "whole
// document" compared by the tests) and JSON surgery by path ("hoops[2].profile.width") to make
// invalid files. The documents themselves come from the shared builders (tests/support/Builders.h).
#pragma once

#include "Builders.h"

#include <model/Document.h>
#include <model/SculptFile.h>

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QRegularExpression>

namespace testdocs {

inline QByteArray bytes(const model::Document& document) {
    return model::SculptFile::write(document.data());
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
