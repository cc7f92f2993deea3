// Offscreen rendering of a scene to images through VTK, for `stringsculpt-cli render`, the GUI's
// File → Export Image and the build sheet's summary. Debian's VTK 9.1 has X only (no EGL/OSMesa),
// so this needs an X display (Xvfb in tests).
#pragma once

#include "views/CameraPreset.h"
#include "views/RenderQuality.h"

#include <QImage>
#include <QSize>
#include <QString>

#include <functional>
#include <optional>

namespace model {
class Document;
}

namespace views {

/// Largest image side offered (8K: 7680x4320 UHD and 8192x8192 both fit).
constexpr int kMaxOffscreenSide = 8192;

struct OffscreenRenderRequest {
    QString
        outputPng; // renderToPng: the file (with turntableFrames, the name the frames derive from)
    QSize size{1280, 800};
    CameraPreset view = CameraPreset::Iso;
    /// A given camera (e.g. the current view's) instead of the preset fitted to the sculpture.
    std::optional<CameraState> camera;
    bool transparentBackground = false; // PNG alpha 0 where nothing is drawn
    bool gridAndAxes = true;            // the ground grid and the world axes
    int multiSamples = 0;
    /// Draft as the views drew before; edit and presentation are supersampled (jittered sub-pixel
    /// samples averaged, exportSamplesPerPixel, fewer for very large images), presentation with a
    /// lit floor, shadow-mapped shadows and ambient occlusion (views/RenderQuality.h).
    RenderQuality quality = RenderQuality::Draft;
    /// > 0: renderToPng writes this many images, the camera turning 360°/N each about the
    /// vertical axis through the sculpture's centre, named by turntableFrameName().
    int turntableFrames = 0;
    const model::Document* document = nullptr; // nullptr: the empty scene (ground grid, axes)
};

/// "out/turn.png", frame 3 of 36 -> "out/turn_0003.png" (at least four digits, more when needed).
QString turntableFrameName(const QString& outputPng, int index, int count);

/// Called after each image written; return false to cancel (renderToPng then fails with
/// "cancelled" and leaves the images already written).
using RenderProgress = std::function<bool(int done, int total)>;

/// Called with each image after it is written (e.g. to encode a video of the turntable); return
/// false with a reason to stop (renderToPng then fails with it).
using RenderedFrameSink = std::function<bool(int index, const QImage& image, QString* error)>;

/// Renders and writes the PNG (or the turntable's PNGs). Returns false with a one-line reason.
bool renderToPng(const OffscreenRenderRequest& request, QString* error,
                 const RenderProgress& progress = {}, const RenderedFrameSink& sink = {});

/// The sub-pixel samples renderToPng averages per pixel for this quality and size: the quality's
/// (exportSamplesPerPixel) while the samples of the whole image stay under about 64 million, a
/// square number, at least 1.
int offscreenSamplesPerPixel(RenderQuality quality, QSize size);

/// Renders one image (turntableFrames is ignored). Returns a null image with a one-line reason.
QImage renderToImage(const OffscreenRenderRequest& request, QString* error);

} // namespace views
