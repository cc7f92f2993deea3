// JsonObjectReader: see JsonObjectReader.h.
#include "JsonObjectReader.h"

#include <cmath>
#include <limits>

namespace model {

void JsonErrors::add(const QString& path, const QString& problem) {
    if (list_.size() < limit_)
        list_ << (path.isEmpty() ? problem : path + ": " + problem);
    else if (list_.size() == limit_)
        list_ << QStringLiteral("(more errors not shown)");
}

QString jsonTypeName(const QJsonValue& value) {
    switch (value.type()) {
    case QJsonValue::Null:
        return QStringLiteral("null");
    case QJsonValue::Bool:
        return QStringLiteral("a boolean");
    case QJsonValue::Double:
        return QStringLiteral("a number");
    case QJsonValue::String:
        return QStringLiteral("a string");
    case QJsonValue::Array:
        return QStringLiteral("an array");
    case QJsonValue::Object:
        return QStringLiteral("an object");
    case QJsonValue::Undefined:
        break;
    }
    return QStringLiteral("nothing");
}

JsonObjectReader::JsonObjectReader(JsonErrors& errors, const QJsonValue& value, QString path)
    : errors_(errors), path_(std::move(path)) {
    if (value.isObject()) {
        object_ = value.toObject();
    } else {
        valid_ = false;
        errors_.add(path_, QStringLiteral("expected an object, got %1").arg(jsonTypeName(value)));
    }
}

QJsonValue JsonObjectReader::value(const QString& key, bool required) {
    seen_.insert(key);
    const QJsonValue v = object_.value(key);
    if (v.isUndefined() && required && valid_)
        errors_.add(pathOf(key), QStringLiteral("missing"));
    return v;
}

double JsonObjectReader::number(const QString& key, double fallback, bool required) {
    const QJsonValue v = value(key, required);
    if (v.isUndefined())
        return fallback;
    if (!v.isDouble()) {
        errors_.add(pathOf(key), QStringLiteral("expected a number, got %1").arg(jsonTypeName(v)));
        return fallback;
    }
    return v.toDouble();
}

int JsonObjectReader::integer(const QString& key, int fallback, bool required) {
    const QJsonValue v = value(key, required);
    if (v.isUndefined())
        return fallback;
    const double d = v.toDouble(std::numeric_limits<double>::quiet_NaN());
    if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2147483647.0) {
        errors_.add(pathOf(key),
                    QStringLiteral("expected an integer, got %1")
                        .arg(v.isDouble() ? QString::number(d, 'g', 17) : jsonTypeName(v)));
        return fallback;
    }
    return int(d);
}

quint64 JsonObjectReader::id(const QString& key) {
    const QJsonValue v = value(key, true);
    if (v.isUndefined())
        return 0;
    const double d = v.toDouble(-1.0);
    if (!v.isDouble() || d != std::floor(d) || d < 1.0 || d > 9007199254740992.0) {
        errors_.add(pathOf(key),
                    QStringLiteral("expected a positive integer id, got %1")
                        .arg(v.isDouble() ? QString::number(d, 'g', 17) : jsonTypeName(v)));
        return 0;
    }
    return quint64(d);
}

QString JsonObjectReader::string(const QString& key, const QString& fallback, bool required) {
    const QJsonValue v = value(key, required);
    if (v.isUndefined())
        return fallback;
    if (!v.isString()) {
        errors_.add(pathOf(key), QStringLiteral("expected a string, got %1").arg(jsonTypeName(v)));
        return fallback;
    }
    return v.toString();
}

bool JsonObjectReader::boolean(const QString& key, bool fallback) {
    const QJsonValue v = value(key, false);
    if (v.isUndefined())
        return fallback;
    if (!v.isBool()) {
        errors_.add(pathOf(key),
                    QStringLiteral("expected true or false, got %1").arg(jsonTypeName(v)));
        return fallback;
    }
    return v.toBool();
}

Vec3 JsonObjectReader::vec3(const QString& key, const Vec3& fallback, bool required) {
    const QJsonValue v = value(key, required);
    if (v.isUndefined())
        return fallback;
    Vec3 out;
    return readNumbers(errors_, v, pathOf(key), 3, out.data()) ? out : fallback;
}

QColor JsonObjectReader::colour(const QString& key, const QColor& fallback) {
    const QJsonValue v = value(key, false);
    if (v.isUndefined())
        return fallback;
    const QString text = v.toString();
    const bool wellFormed =
        v.isString() && text.size() == 7 && text.startsWith('#') && QColor::isValidColorName(text);
    if (!wellFormed) {
        errors_.add(pathOf(key), QStringLiteral("expected a colour \"#rrggbb\", got %1")
                                     .arg(v.isString() ? "\"" + text + "\"" : jsonTypeName(v)));
        return fallback;
    }
    return QColor::fromString(text);
}

QJsonArray JsonObjectReader::array(const QString& key, bool required) {
    const QJsonValue v = value(key, required);
    if (v.isUndefined())
        return {};
    if (!v.isArray()) {
        errors_.add(pathOf(key), QStringLiteral("expected an array, got %1").arg(jsonTypeName(v)));
        return {};
    }
    return v.toArray();
}

void JsonObjectReader::finish() {
    if (finished_ || !valid_)
        return;
    finished_ = true;
    for (auto it = object_.begin(); it != object_.end(); ++it)
        if (!seen_.contains(it.key()))
            errors_.add(pathOf(it.key()), QStringLiteral("unknown field"));
}

bool readNumbers(JsonErrors& errors, const QJsonValue& value, const QString& path, int size,
                 double* out) {
    const QJsonArray array = value.toArray();
    if (!value.isArray() || array.size() != size) {
        errors.add(path, QStringLiteral("expected an array of %1 numbers, got %2")
                             .arg(size)
                             .arg(value.isArray() ? QStringLiteral("%1 items").arg(array.size())
                                                  : jsonTypeName(value)));
        return false;
    }
    for (int i = 0; i < size; ++i) {
        if (!array[i].isDouble()) {
            errors.add(QStringLiteral("%1[%2]").arg(path).arg(i),
                       QStringLiteral("expected a number, got %1").arg(jsonTypeName(array[i])));
            return false;
        }
        out[i] = array[i].toDouble();
    }
    return true;
}

} // namespace model
