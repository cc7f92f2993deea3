// SculptFile: reading and writing `.sculpt` files (JSON, "format": "stringsculpt", "version": 1, 2
// when the file holds an imported mesh part, 3 when it uses prestress, 4 when a pattern is a
// formula or drawn, 5 when a hoop or stringing has a finish; docs/FILE_FORMAT.md
// describes every field). Writing is deterministic — sorted keys, shortest round-trip numbers — so
// save -> load -> save is byte-identical, and saving to disk is atomic (QSaveFile). Reading
// validates everything and reports each problem with its JSON path; it builds a fresh DocumentData,
// so a failed read never touches an open document.
#pragma once

#include "model/Types.h"

#include <QByteArray>
#include <QString>
#include <QStringList>

namespace model {

class SculptFile {
public:
    /// The newest version written and read: 5 (a hoop's or stringing's "finish", the rendered
    /// material of model/Finishes.h). 4: a stringing's pattern.formula or pattern.pairs
    /// (formula and drawn patterns). 3: prestress (material.pretension_n, hook pretension_n,
    /// scene fabrication_tolerance_mm and ground_friction). 2: mesh parts. A file is written with
    /// the lowest version that holds what it uses (requiredVersion), so older files stay
    /// byte-identical.
    static constexpr int formatVersion = 5;
    static int requiredVersion(const DocumentData& data);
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
