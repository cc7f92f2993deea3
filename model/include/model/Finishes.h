// Finishes: the small library of materials a hoop or a stringing can be rendered with — brass,
// steel, painted wood, acrylic, nylon and cotton thread — as plain data for physically based
// shading (base colour, metallic, roughness, opacity). A hoop or stringing names its finish by id
// (Hoop::finish, Stringing::finish; the `.sculpt` field "finish"); an empty id means the plain
// colour. Painted wood, acrylic and the threads are tinted: their base colour is the object's own
// colour (paint, dye); the metals have their own. Rendering is views/src/Finish.h; nothing here
// knows VTK.
#pragma once

#include <QColor>
#include <QString>
#include <QStringList>

#include <vector>

namespace model {

/// What a finish is put on.
enum class FinishTarget { Hoop, Stringing };

struct Finish {
    QString id;             ///< as stored in the file: "brass", "painted_wood", ...
    QString displayName;    ///< "Brass", "Painted wood", ...
    QString description;    ///< one sentence for the tooltip
    QColor baseColour;      ///< sRGB; the swatch and the untinted base colour
    double metallic = 0.0;  ///< 0 dielectric .. 1 metal
    double roughness = 0.5; ///< 0 mirror .. 1 matte
    double opacity = 1.0;   ///< < 1: see-through (acrylic)
    bool tinted = false;    ///< the base colour is the object's own colour (paint, dye)
    bool forHoops = false;
    bool forStrings = false;

    /// The colour the surface is rendered with for an object of colour `own`.
    QColor colourFor(const QColor& own) const { return tinted ? own : baseColour; }
    bool suits(FinishTarget target) const {
        return target == FinishTarget::Hoop ? forHoops : forStrings;
    }
};

/// Every finish, in the order the Properties panel lists them.
const std::vector<Finish>& finishes();
/// The finish with this id; nullptr for an unknown id (and for the empty id: the plain colour).
const Finish* findFinish(const QString& id);
/// The ids of the finishes that suit `target`, in library order.
QStringList finishIds(FinishTarget target);
/// Why `id` cannot be the finish of a `target` (unknown, or not one for that kind of object);
/// empty when it can. The empty id (the plain colour) is always fine.
QString finishProblem(const QString& id, FinishTarget target);

} // namespace model
