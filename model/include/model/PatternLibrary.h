// PatternLibrary: patterns saved under a name, one small JSON file each, in a folder (the user's
// data folder by default): formula and drawn patterns, and built-in patterns with their
// parameters. The same file is the export/import format (docs/PATTERNS.md, "Pattern library"):
//   {"format": "stringsculpt-pattern", "version": 1, "name": "…", "description": "…",
//    "formula": "…" | "pairs": [[0, 1], …] | "builtin": "shifted", "parameters": {…}}
// Reading checks everything (JSON-path errors, a size limit); saving is atomic (QSaveFile).
#pragma once

#include "model/Types.h"

#include <QJsonObject>
#include <QList>
#include <QString>
#include <QStringList>
#include <optional>

namespace model {

struct LibraryPattern {
    QString name;
    QString description;
    PatternSpec spec; // Formula/Drawn: spec.name is `name`; BuiltIn: the registry's name
};

class PatternLibrary {
public:
    static constexpr const char* formatName = "stringsculpt-pattern";
    static constexpr int formatVersion = 1;
    /// Pattern files larger than this are refused (100,000 pairs fit).
    static constexpr qint64 maxFileBytes = 8 * 1024 * 1024;
    static constexpr int maxNameLength = 200;
    static constexpr int maxDescriptionLength = 10000;
    /// The file name ending of library files (entries() reads every *.json of the folder).
    static constexpr const char* fileSuffix = ".json";

    explicit PatternLibrary(QString directory);
    /// $STRINGSCULPT_PATTERN_DIR when set, else <GenericDataLocation>/StringSculpt/patterns.
    static QString defaultDirectory();
    const QString& directory() const;

    /// Every readable pattern file of the folder, sorted by name; a file that cannot be read is
    /// skipped and reported in `problems` ("FILE: why"). A missing folder is an empty library.
    QList<LibraryPattern> entries(QStringList* problems = nullptr) const;
    /// Saves (atomically) under a file name made from the pattern's name, replacing the pattern
    /// of the same name. Creates the folder. False with `error` when the pattern is invalid or
    /// the file cannot be written (the library is then unchanged).
    bool save(const LibraryPattern& pattern, QString* error);
    /// Removes the pattern of that name; false with `error` when there is none or it cannot be
    /// removed.
    bool remove(const QString& name, QString* error);

    static bool writeFile(const QString& path, const LibraryPattern& pattern, QString* error);
    static std::optional<LibraryPattern> readFile(const QString& path, QString* error);
    static QJsonObject toJson(const LibraryPattern& pattern);
    /// Checks everything: envelope, name, the rule (a formula that parses, pairs in range, a
    /// known built-in), parameters; error: "path: problem" lines joined by "; ".
    static std::optional<LibraryPattern> fromJson(const QJsonObject& object, QString* error);

private:
    QString fileFor(const QString& name) const;
    QString directory_;
};

} // namespace model
