// SculptFile: reading and writing `.sculpt` files (JSON, "format": "stringsculpt", "version": 1, or 2 when
// the file holds an imported mesh part; docs/FILE_FORMAT.md describes every field). Writing is deterministic — sorted keys, shortest
// round-trip numbers — so save -> load -> save is byte-identical, and saving to disk is atomic
// (QSaveFile). Reading validates everything and reports each problem with its JSON path; it builds
// a fresh DocumentData, so a failed read never touches an open document.
#pragma once

#include "model/Types.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace model {

class SculptFile {
public:
    /// The newest version written and read: 2 (mesh parts). Files without mesh parts are written as 1.
    static constexpr int formatVersion = 2;
    static constexpr const char* formatName = "stringsculpt";

    struct ReadResult {
        bool ok = false;
        DocumentData data;  // meaningful only when ok
        QStringList errors; // "json.path: problem", at most maxErrors of them
    };
    static constexpr int maxErrors = 100;

    static QByteArray write(const DocumentData& data);
    static ReadResult read(const QByteArray& bytes);
    /// Missing or unreadable file: one error line naming the path.
    static ReadResult readFile(const QString& path);
    static bool writeFile(const QString& path, const DocumentData& data, QString* error = nullptr);
};

} // namespace model
