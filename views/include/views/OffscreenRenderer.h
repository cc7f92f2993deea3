// Offscreen rendering of a scene to a PNG file through VTK, for `stringsculpt-cli render`.
// Debian's VTK 9.1 has X only (no EGL/OSMesa), so this needs an X display (Xvfb in tests).
#pragma once

#include "views/CameraPreset.h"

#include <QSize>
#include <QString>

namespace model {
class Document;
}

namespace views {

struct OffscreenRenderRequest {
    QString outputPng;
    QSize size{1280, 800};
    CameraPreset view = CameraPreset::Iso;
    int multiSamples = 0;
    const model::Document* document = nullptr; // nullptr: the empty scene (ground grid, axes)
};

/// Renders and writes the PNG. Returns false with a one-line reason in *error.
bool renderToPng(const OffscreenRenderRequest& request, QString* error);

} // namespace views
