// Private to views/: how a finish of the library (model/Finishes.h) is drawn — VTK's physically
// based shading (metallic / roughness) lit by the lights and by a small studio environment made in
// code (image-based lighting). Representations call applyAppearance() for each surface they
// shade; the renderer's environment is switched by updateFinishLighting(), which the
// HoopRepresentation calls for hoops and stringings alike, so nobody else needs to.
#pragma once

#include "model/Finishes.h"

#include <QColor>
#include <QString>

class vtkProperty;
class vtkRenderer;
class vtkTexture;

namespace views::detail {

struct SceneContext;

/// What a property draws: a lit surface (solids, tubes) or lines.
enum class FinishShading { Surface, Lines };

/// Shades `property` with `finish` for an object of colour `own` (tinted finishes use it): PBR
/// base colour (linear), metallic, roughness and opacity for surfaces; for lines (no normals, no
/// PBR) only the finish's colour and opacity.
void applyFinish(vtkProperty* property, const model::Finish& finish, const QColor& own,
                 FinishShading shading = FinishShading::Surface);
/// The plain look: `colour`, Gouraud shading, opaque (what a property without a finish has).
void applyPlain(vtkProperty* property, const QColor& colour);
/// The one call for a representation: the finish with id `finishId` when there is one (see
/// model::findFinish), else the plain `colour`.
void applyAppearance(vtkProperty* property, const QString& finishId, const QColor& colour,
                     FinishShading shading = FinishShading::Surface);

/// Image-based lighting on `renderer` with the built-in studio environment (on) or off. Plain
/// (Phong) actors look the same either way; PBR surfaces need it (metals mirror their
/// surroundings: with lights alone they look black).
void setFinishLighting(vtkRenderer* renderer, bool on);
bool finishLighting(vtkRenderer* renderer);
/// True when any hoop or stringing of the document has a known finish.
bool documentUsesFinishes(const SceneContext& context);
/// Sets the finish lighting of every renderer of the context to documentUsesFinishes().
void updateFinishLighting(const SceneContext& context);

/// sRGB (0..1) -> linear (0..1), for PBR base colours.
double linearFromSrgb(double c);

} // namespace views::detail
