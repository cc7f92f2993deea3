// The OpenGL surface format VTK needs from Qt; must be installed before the QApplication exists.
#pragma once

namespace views {

/// Sets QSurfaceFormat::setDefaultFormat to OpenGL 3.2 core, RGBA8, depth 24, stencil 8, no
/// multisampling in the context (VTK does its own). Call before constructing QApplication.
void installDefaultSurfaceFormat();

} // namespace views
