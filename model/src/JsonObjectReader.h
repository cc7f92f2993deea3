// JsonObjectReader: typed, path-aware access to one JSON object of a `.sculpt` file. Each getter
// reports a missing required field or a value of the wrong type as "json.path: problem" into a
// shared error list and returns a default, so reading goes on and collects every problem; finish()
// reports fields the format does not know (usually typos).
#pragma once

#include "model/Types.h"

#include <QJsonArray>
#include <QJsonObject>
#include <QJsonValue>
#include <QSet>
#include <QStringList>

namespace model {

class JsonErrors {
public:
    explicit JsonErrors(int limit) : limit_(limit) {}
    void add(const QString& path, const QString& problem);
    const QStringList& list() const { return list_; }
    bool empty() const { return list_.isEmpty(); }

private:
    int limit_;
    QStringList list_;
};

QString jsonTypeName(const QJsonValue& value);

class JsonObjectReader {
public:
    /// value should be an object; otherwise the error is reported and every getter gives defaults.
    JsonObjectReader(JsonErrors& errors, const QJsonValue& value, QString path);
    ~JsonObjectReader() { finish(); }

    bool valid() const { return valid_; }
    const QString& path() const { return path_; }
    QString pathOf(const QString& key) const { return path_.isEmpty() ? key : path_ + "." + key; }

    /// The raw value (undefined when missing; reports a missing required field).
    QJsonValue value(const QString& key, bool required);
    double number(const QString& key, double fallback, bool required = false);
    int integer(const QString& key, int fallback, bool required = false);
    quint64 id(const QString& key); // always required, a positive integer
    QString string(const QString& key, const QString& fallback, bool required = false);
    bool boolean(const QString& key, bool fallback);
    Vec3 vec3(const QString& key, const Vec3& fallback, bool required = false);
    QColor colour(const QString& key, const QColor& fallback);
    /// An array (empty when missing or of the wrong type).
    QJsonArray array(const QString& key, bool required = false);
    void finish();

private:
    JsonErrors& errors_;
    QJsonObject object_;
    QString path_;
    QSet<QString> seen_;
    bool valid_ = true;
    bool finished_ = false;
};

/// Reads [x, y, z] (or [u, v] when size is 2) at `path` into out; reports problems.
bool readNumbers(JsonErrors& errors, const QJsonValue& value, const QString& path, int size,
                 double* out);

} // namespace model
