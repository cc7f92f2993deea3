// Shared by the interchange tests: a document holding one torus, small file helpers.
#pragma once

#include <model/Document.h>

#include <QFile>
#include <QString>

namespace testsupport {

/// One torus (200 mm circle swept with a 20 mm round profile), moved off the origin.
inline model::HoopId addTorus(model::DocumentData& data, const model::Vec3& position = model::Vec3(30, -20, 150))
{
    model::Hoop hoop;
    hoop.id = model::HoopId(data.nextId++);
    hoop.name = QStringLiteral("Torus");
    hoop.shape.curve.kind = sweep::CurveSpec::Kind::Circle;
    hoop.shape.curve.width = 200.0;
    hoop.shape.profile.kind = sweep::ProfileSpec::Kind::Circle;
    hoop.shape.profile.width = 20.0;
    hoop.shape.profile.segments = 16;
    hoop.shape.sweep.chordTolerance = 0.5;
    hoop.pose.position = position;
    hoop.pose.rotation = Eigen::Quaterniond(Eigen::AngleAxisd(0.4, model::Vec3(1, 0.5, 0).normalized()));
    hoop.colour = QColor(200, 40, 30);
    data.hoops.push_back(hoop);
    return hoop.id;
}

inline bool writeFile(const QString& path, const QByteArray& bytes)
{
    QFile file(path);
    if (!file.open(QIODevice::WriteOnly | QIODevice::Truncate)) return false;
    return file.write(bytes) == bytes.size();
}

inline QByteArray readFile(const QString& path)
{
    QFile file(path);
    return file.open(QIODevice::ReadOnly) ? file.readAll() : QByteArray();
}

inline bool isOneLine(const QString& text) { return !text.trimmed().isEmpty() && !text.trimmed().contains(QLatin1Char('\n')); }

} // namespace testsupport
