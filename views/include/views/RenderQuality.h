// RenderQuality: how a view or an exported image is rendered, from quick to beautiful.
//   draft        — as fast as it goes: no anti-aliasing, the quick projected shadow;
//   edit         — the editor's default: FXAA (a cheap screen-space anti-aliasing) over draft;
//   presentation — a lit floor with the shadows hoops and strings cast on it (a shadow map),
//   ambient
//                  occlusion (SSAO) and FXAA. Exported images of edit and presentation quality are
//                  supersampled as well (jittered sub-pixel samples averaged).
// The same names serve `stringsculpt-cli render --quality`, File → Export Image… and classroom
// mode.
#pragma once

#include <Eigen/Core>
#include <QString>
#include <QStringList>

#include <optional>

namespace views {

enum class RenderQuality { Draft, Edit, Presentation };

/// "draft", "edit", "presentation".
QString renderQualityName(RenderQuality quality);
/// The quality of a name (case-insensitive); nullopt for anything else.
std::optional<RenderQuality> renderQualityFromName(const QString& name);
/// Every name, in order from the fastest.
QStringList renderQualityNames();
/// Presentation quality's key light, the one that casts the shadows: a unit vector (world) from
/// the sculpture towards it — high above, in front of the iso view and to its right, so shadows
/// fall behind the sculpture.
Eigen::Vector3d keyLightDirection();
/// Sub-pixel samples averaged per pixel of an exported image: 1 (draft), 4 (edit), 9
/// (presentation).
int exportSamplesPerPixel(RenderQuality quality);

} // namespace views
