// PatternLibrary: see model/PatternLibrary.h.
#include "model/PatternLibrary.h"

#include "JsonObjectReader.h"
#include "PatternJson.h"
#include "model/Patterns.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

namespace model {

PatternLibrary::PatternLibrary(QString directory) : directory_(std::move(directory)) {}

QString PatternLibrary::defaultDirectory() {
    const QString overridden = qEnvironmentVariable("STRINGSCULPT_PATTERN_DIR");
    if (!overridden.isEmpty())
        return overridden;
    return QStandardPaths::writableLocation(QStandardPaths::GenericDataLocation) +
           QStringLiteral("/StringSculpt/patterns");
}

const QString& PatternLibrary::directory() const {
    return directory_;
}

QJsonObject PatternLibrary::toJson(const LibraryPattern& pattern) {
    QJsonObject o{{"format", QString::fromLatin1(formatName)},
                  {"version", formatVersion},
                  {"name", pattern.name},
                  {"description", pattern.description}};
    writePatternRule(pattern.spec, o);
    if (pattern.spec.kind == PatternKind::BuiltIn)
        o.insert("builtin", pattern.spec.name);
    return o;
}

std::optional<LibraryPattern> PatternLibrary::fromJson(const QJsonObject& object, QString* error) {
    JsonErrors errors(20);
    LibraryPattern pattern;
    {
        JsonObjectReader root(errors, object, QString());
        const QString format = root.string("format", {}, true);
        if (errors.empty() && format != QLatin1String(formatName))
            errors.add("format", QStringLiteral("expected \"%1\", got \"%2\" (not a pattern file)")
                                     .arg(QLatin1String(formatName), format));
        const int version = root.integer("version", 0, true);
        if (errors.empty() && version < 1)
            errors.add("version", QStringLiteral("expected a positive integer"));
        if (errors.empty() && version > formatVersion)
            errors.add("version", QStringLiteral("this pattern file is version %1, written by a "
                                                 "newer StringSculpt; this version reads %2")
                                      .arg(version)
                                      .arg(formatVersion));
        if (!errors.empty()) {
            root.finish();
            if (error)
                *error = errors.list().join(QStringLiteral("; "));
            return std::nullopt;
        }
        pattern.name = root.string("name", {}, true).trimmed();
        if (errors.empty() && pattern.name.isEmpty())
            errors.add("name", QStringLiteral("must not be empty"));
        if (pattern.name.size() > maxNameLength)
            errors.add("name", QStringLiteral("longer than %1 characters").arg(maxNameLength));
        pattern.description = root.string("description", {});
        if (pattern.description.size() > maxDescriptionLength)
            errors.add("description",
                       QStringLiteral("longer than %1 characters").arg(maxDescriptionLength));
        readPatternRule(errors, root, pattern.spec);
        const QJsonValue builtin = root.value("builtin", false);
        if (!builtin.isUndefined()) {
            if (pattern.spec.kind != PatternKind::BuiltIn)
                errors.add("builtin", QStringLiteral("a pattern has a \"builtin\", a \"formula\" "
                                                     "or \"pairs\", only one"));
            else if (!builtin.isString())
                errors.add("builtin",
                           QStringLiteral("expected a string, got %1").arg(jsonTypeName(builtin)));
            else
                pattern.spec.name = builtin.toString();
        } else if (pattern.spec.kind == PatternKind::BuiltIn) {
            errors.add(QString(), QStringLiteral("a pattern file needs a \"formula\", \"pairs\" "
                                                 "or \"builtin\""));
        }
        if (pattern.spec.kind != PatternKind::BuiltIn)
            pattern.spec.name = pattern.name;
    }
    if (errors.empty()) {
        const QString problem = PatternRegistry::instance().check(pattern.spec);
        if (!problem.isEmpty())
            errors.add(pattern.spec.kind == PatternKind::BuiltIn   ? QStringLiteral("builtin")
                       : pattern.spec.kind == PatternKind::Formula ? QStringLiteral("formula")
                                                                   : QStringLiteral("pairs"),
                       problem);
    }
    if (!errors.empty()) {
        if (error)
            *error = errors.list().join(QStringLiteral("; "));
        return std::nullopt;
    }
    return pattern;
}

bool PatternLibrary::writeFile(const QString& path, const LibraryPattern& pattern, QString* error) {
    QString problem;
    if (!fromJson(toJson(pattern), &problem)) {
        if (error)
            *error = QStringLiteral("not a valid pattern: %1").arg(problem);
        return false;
    }
    QSaveFile file(path);
    const QByteArray bytes = QJsonDocument(toJson(pattern)).toJson(QJsonDocument::Indented);
    if (!file.open(QIODevice::WriteOnly) || file.write(bytes) != bytes.size()) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    if (!file.commit()) {
        if (error)
            *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

std::optional<LibraryPattern> PatternLibrary::readFile(const QString& path, QString* error) {
    QFile file(path);
    const QFileInfo info(path);
    if (info.isDir() || !file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("cannot open: %1")
                         .arg(info.isDir() ? QStringLiteral("a folder") : file.errorString());
        return std::nullopt;
    }
    if (file.size() > maxFileBytes) {
        if (error)
            *error = QStringLiteral("larger than %1 bytes: not a pattern file").arg(maxFileBytes);
        return std::nullopt;
    }
    const QByteArray bytes = file.read(maxFileBytes + 1);
    if (bytes.size() > maxFileBytes) {
        if (error)
            *error = QStringLiteral("larger than %1 bytes: not a pattern file").arg(maxFileBytes);
        return std::nullopt;
    }
    QJsonParseError parseError;
    const QJsonDocument json = QJsonDocument::fromJson(bytes, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        if (error)
            *error = QStringLiteral("malformed JSON at offset %1: %2")
                         .arg(parseError.offset)
                         .arg(parseError.errorString());
        return std::nullopt;
    }
    if (!json.isObject()) {
        if (error)
            *error = QStringLiteral("expected an object");
        return std::nullopt;
    }
    return fromJson(json.object(), error);
}

QList<LibraryPattern> PatternLibrary::entries(QStringList* problems) const {
    QList<LibraryPattern> list;
    const QDir dir(directory_);
    if (!dir.exists())
        return list;
    const QStringList files =
        dir.entryList({QStringLiteral("*") + QLatin1String(fileSuffix)}, QDir::Files, QDir::Name);
    for (const QString& name : files) {
        QString why;
        if (std::optional<LibraryPattern> p = readFile(dir.filePath(name), &why))
            list << *p;
        else if (problems)
            *problems << QStringLiteral("%1: %2").arg(dir.filePath(name), why);
    }
    std::stable_sort(list.begin(), list.end(),
                     [](const LibraryPattern& a, const LibraryPattern& b) {
                         const int c = QString::compare(a.name, b.name, Qt::CaseInsensitive);
                         return c != 0 ? c < 0 : a.name < b.name;
                     });
    return list;
}

QString PatternLibrary::fileFor(const QString& name) const {
    const QDir dir(directory_);
    // The file that holds this name already, if any (names differ only by sanitising).
    for (const QString& file :
         dir.entryList({QStringLiteral("*") + QLatin1String(fileSuffix)}, QDir::Files)) {
        if (std::optional<LibraryPattern> p = readFile(dir.filePath(file), nullptr);
            p && p->name == name)
            return dir.filePath(file);
    }
    QString stem;
    for (const QChar c : name) {
        if ((c >= QLatin1Char('a') && c <= QLatin1Char('z')) ||
            (c >= QLatin1Char('A') && c <= QLatin1Char('Z')) ||
            (c >= QLatin1Char('0') && c <= QLatin1Char('9')) || c == QLatin1Char('-') ||
            c == QLatin1Char('_'))
            stem += c;
        else if (!stem.endsWith(QLatin1Char('_')))
            stem += QLatin1Char('_');
    }
    stem = stem.left(64);
    if (stem.isEmpty() || stem == QLatin1String("_"))
        stem = QStringLiteral("pattern");
    QString path = dir.filePath(stem + QLatin1String(fileSuffix));
    for (int k = 2; QFileInfo::exists(path); ++k)
        path = dir.filePath(QStringLiteral("%1-%2%3").arg(stem).arg(k).arg(fileSuffix));
    return path;
}

bool PatternLibrary::save(const LibraryPattern& pattern, QString* error) {
    LibraryPattern saved = pattern;
    saved.name = saved.name.trimmed();
    if (saved.spec.kind != PatternKind::BuiltIn)
        saved.spec.name = saved.name;
    QString problem;
    if (!fromJson(toJson(saved), &problem)) {
        if (error)
            *error = QStringLiteral("cannot save \"%1\": %2").arg(saved.name, problem);
        return false;
    }
    if (!QDir().mkpath(directory_)) {
        if (error)
            *error = QStringLiteral("%1: cannot create the folder").arg(directory_);
        return false;
    }
    return writeFile(fileFor(saved.name), saved, error);
}

bool PatternLibrary::remove(const QString& name, QString* error) {
    const QDir dir(directory_);
    for (const QString& file :
         dir.entryList({QStringLiteral("*") + QLatin1String(fileSuffix)}, QDir::Files)) {
        std::optional<LibraryPattern> p = readFile(dir.filePath(file), nullptr);
        if (!p || p->name != name)
            continue;
        QFile f(dir.filePath(file));
        if (!f.remove()) {
            if (error)
                *error = QStringLiteral("%1: cannot remove: %2").arg(f.fileName(), f.errorString());
            return false;
        }
        return true;
    }
    if (error)
        *error = QStringLiteral("no pattern \"%1\" in %2").arg(name, directory_);
    return false;
}

} // namespace model
