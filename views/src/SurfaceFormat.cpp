// Default OpenGL surface format for VTK inside Qt (see SurfaceFormat.h).
#include "views/SurfaceFormat.h"

#include <QGuiApplication>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QStringList>
#include <QSurfaceFormat>

#include <utility>

namespace views {

void installDefaultSurfaceFormat() {
    QSurfaceFormat format;
    format.setRenderableType(QSurfaceFormat::OpenGL);
    format.setVersion(3, 2);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setRedBufferSize(8);
    format.setGreenBufferSize(8);
    format.setBlueBufferSize(8);
    format.setAlphaBufferSize(8);
    format.setDepthBufferSize(24);
    format.setStencilBufferSize(8);
    format.setSamples(0);
    format.setSwapBehavior(QSurfaceFormat::DoubleBuffer);
    QSurfaceFormat::setDefaultFormat(format);
}

QString openGLProblem() {
    const QString platform = QGuiApplication::platformName();
    // Qt platforms that draw windows into memory and give widgets no OpenGL of their own. Until
    // 18 Dec 2026 the views were QOpenGLWidgets, which Qt 6.4 crashed composing there; they now
    // render offscreen, but these platforms are still refused: whether they give a usable GL
    // context depends on how Qt was built, and Qt says so only through private API
    // (QPlatformIntegration::OpenGL).
    static const QStringList withoutGLWidgets = {
        QStringLiteral("offscreen"), QStringLiteral("minimal"), QStringLiteral("minimalegl"),
        QStringLiteral("vnc"), QStringLiteral("linuxfb")};
    if (withoutGLWidgets.contains(platform))
        return QStringLiteral("this display gives no OpenGL (Qt platform '%1'): the 3D views need "
                              "OpenGL 3.2 in a window. Run on a desktop (X11 or Wayland) with "
                              "OpenGL drivers (Mesa's llvmpipe will do)")
            .arg(platform);
    QOpenGLContext context;
    context.setFormat(QSurfaceFormat::defaultFormat());
    if (!context.create())
        return QStringLiteral("this display gives no OpenGL (Qt platform '%1'): the 3D views need "
                              "OpenGL 3.2. Run on a desktop with OpenGL drivers (Mesa's llvmpipe "
                              "will do), or over X with GLX")
            .arg(platform);
    QOffscreenSurface surface;
    surface.setFormat(context.format());
    surface.create();
    if (!surface.isValid() || !context.makeCurrent(&surface))
        return QStringLiteral("an OpenGL context was made but cannot be used on this display (Qt "
                              "platform '%1'): the 3D views need OpenGL 3.2")
            .arg(platform);
    const QSurfaceFormat got = context.format();
    context.doneCurrent();
    if (std::pair(got.majorVersion(), got.minorVersion()) < std::pair(3, 2))
        return QStringLiteral("this display gives OpenGL %1.%2; the 3D views need 3.2 or newer "
                              "(update the graphics driver, or use Mesa's llvmpipe)")
            .arg(got.majorVersion())
            .arg(got.minorVersion());
    return {};
}

} // namespace views
