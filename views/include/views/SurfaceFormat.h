// The OpenGL surface format VTK needs from Qt; must be installed before the QApplication exists.
#pragma once

#include <QString>

namespace views {

/// Sets QSurfaceFormat::setDefaultFormat to OpenGL 3.2 core, RGBA8, depth 24, stencil 8, no
/// multisampling in the context (VTK does its own). Call before constructing QApplication.
void installDefaultSurfaceFormat();

/// Empty when this display gives an OpenGL 3.2 context of the default format (made and made
/// current once on an offscreen surface); otherwise what is missing, in words for the person at
/// the screen. Without it the views cannot draw (Qt's `offscreen` platform, an X server without
/// GLX): the editor checks first and says so instead. Needs the QGuiApplication.
QString openGLProblem();

} // namespace views
