// SculptFileNames: the words the `.sculpt` format uses for enumerations (curve and profile kinds,
// sector direction), shared by the reader and the writer.
#pragma once

#include "model/Types.h"

#include <QString>
#include <utility>

namespace model::file_names {

inline const std::pair<sweep::CurveSpec::Kind, const char*> curveKinds[] = {
    {sweep::CurveSpec::Kind::Circle, "circle"},
    {sweep::CurveSpec::Kind::Ellipse, "ellipse"},
    {sweep::CurveSpec::Kind::Rectangle, "rectangle"},
    {sweep::CurveSpec::Kind::Triangle, "triangle"},
    {sweep::CurveSpec::Kind::RegularPolygon, "regular_polygon"},
    {sweep::CurveSpec::Kind::Superellipse, "superellipse"},
    {sweep::CurveSpec::Kind::LineSegment, "line_segment"},
    {sweep::CurveSpec::Kind::Polyline, "polyline"},
    {sweep::CurveSpec::Kind::CatmullRom, "catmull_rom"},
    {sweep::CurveSpec::Kind::BSpline, "bspline"},
    {sweep::CurveSpec::Kind::Freehand, "freehand"},
};

inline const std::pair<sweep::ProfileSpec::Kind, const char*> profileKinds[] = {
    {sweep::ProfileSpec::Kind::Circle, "circle"},
    {sweep::ProfileSpec::Kind::Ellipse, "ellipse"},
    {sweep::ProfileSpec::Kind::Rectangle, "rectangle"},
    {sweep::ProfileSpec::Kind::Triangle, "triangle"},
    {sweep::ProfileSpec::Kind::Polyline, "polyline"},
};

inline const std::pair<sweep::CapStyle, const char*> capStyles[] = {
    {sweep::CapStyle::Round, "round"},
    {sweep::CapStyle::Flat, "flat"},
};

inline const std::pair<SectorDirection, const char*> directions[] = {
    {SectorDirection::Forward, "forward"},
    {SectorDirection::Reverse, "reverse"},
};

template <class Enum, size_t N>
QString nameOf(const std::pair<Enum, const char*> (&table)[N], Enum value) {
    for (const auto& entry : table)
        if (entry.first == value)
            return QString::fromLatin1(entry.second);
    return {};
}

template <class Enum, size_t N>
bool valueOf(const std::pair<Enum, const char*> (&table)[N], const QString& name, Enum* value) {
    for (const auto& entry : table)
        if (name == QLatin1String(entry.second)) {
            *value = entry.first;
            return true;
        }
    return false;
}

template <class Enum, size_t N> QString allNames(const std::pair<Enum, const char*> (&table)[N]) {
    QStringList names;
    for (const auto& entry : table)
        names << QString::fromLatin1(entry.second);
    return names.join(", ");
}

} // namespace model::file_names
