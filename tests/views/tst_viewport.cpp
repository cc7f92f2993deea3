// The Qt 6 <-> VTK adapter renders into the widget: a known object appears where it should and the
// rest of the image is the unchanged background; camera presets and interaction work.
#include "PaintSpy.h"
#include "views/SurfaceFormat.h"
#include "views/ViewportWidget.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkNew.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkRenderer.h>
#include <vtkSphereSource.h>

#include <QApplication>
#include <QtTest>

using views::ViewportWidget;

namespace {

int channelDistance(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

vtkSmartPointer<vtkActor> redSphere(double x, double y, double z, double radius) {
    vtkNew<vtkSphereSource> sphere;
    sphere->SetCenter(x, y, z);
    sphere->SetRadius(radius);
    sphere->SetThetaResolution(48);
    sphere->SetPhiResolution(32);
    vtkNew<vtkPolyDataMapper> mapper;
    mapper->SetInputConnection(sphere->GetOutputPort());
    auto actor = vtkSmartPointer<vtkActor>::New();
    actor->SetMapper(mapper);
    actor->GetProperty()->SetColor(0.9, 0.1, 0.1);
    actor->GetProperty()->SetAmbient(0.6);
    actor->GetProperty()->SetDiffuse(0.4);
    return actor;
}

} // namespace

class TestViewport : public QObject {
    Q_OBJECT
private slots:
    void rendersKnownSceneIntoWidget();
    void cameraPresetsLookAlongTheirAxes();
    void mouseDragOrbitsTheCamera();
    void repaintShowsTheLastFrameWithoutRendering();
};

void TestViewport::rendersKnownSceneIntoWidget() {
    ViewportWidget widget;
    widget.resize(400, 300);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    widget.setCameraPreset(views::CameraPreset::Front);

    const QImage before = widget.grabFramebuffer();
    QCOMPARE(before.size(), QSize(400, 300) * widget.devicePixelRatio());
    QVERIFY(widget.frameCount() > 0);
    // The background is not black: the adapter blitted VTK's frame and fixed alpha.
    const QRgb corner = before.pixel(2, 2);
    QVERIFY2(qRed(corner) + qGreen(corner) + qBlue(corner) > 300, "background looks black");

    // A sphere above the ground, where the camera sees it; find where it projects.
    widget.renderer()->AddActor(redSphere(0, 0, 250, 120));
    const QImage after = widget.grabFramebuffer();
    widget.renderer()->SetWorldPoint(0, 0, 250, 1);
    widget.renderer()->WorldToDisplay();
    double display[3];
    widget.renderer()->GetDisplayPoint(display);
    const QPoint centre(static_cast<int>(display[0]),
                        after.height() - 1 - static_cast<int>(display[1]));
    QVERIFY(after.rect().contains(centre));
    const QRgb c = after.pixel(centre);
    QVERIFY2(qRed(c) > 150 && qGreen(c) < 90 && qBlue(c) < 90,
             qPrintable(QStringLiteral("centre pixel %1 is not red").arg(c, 8, 16)));
    QVERIFY(channelDistance(c, before.pixel(centre)) > 60);

    // Far from the sphere nothing changed (within a small tolerance).
    int changedFar = 0;
    int samplesFar = 0;
    const double sphereRadiusPx = 0.5 * after.height() * 0.3; // generous upper bound at this zoom
    for (int y = 0; y < after.height(); y += 4) {
        for (int x = 0; x < after.width(); x += 4) {
            if (std::hypot(x - centre.x(), y - centre.y()) < 2.5 * sphereRadiusPx)
                continue;
            ++samplesFar;
            if (channelDistance(after.pixel(x, y), before.pixel(x, y)) > 8)
                ++changedFar;
        }
    }
    QVERIFY(samplesFar > 1000);
    QCOMPARE(changedFar, 0);
}

void TestViewport::cameraPresetsLookAlongTheirAxes() {
    ViewportWidget widget;
    widget.resize(200, 150);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    struct Expect {
        views::CameraPreset preset;
        double dx, dy, dz;
    };
    for (const Expect& e :
         {Expect{views::CameraPreset::Top, 0, 0, -1}, Expect{views::CameraPreset::Front, 0, 1, 0},
          Expect{views::CameraPreset::Side, -1, 0, 0}}) {
        widget.setCameraPreset(e.preset);
        double dop[3];
        widget.renderer()->GetActiveCamera()->GetDirectionOfProjection(dop);
        QVERIFY(std::abs(dop[0] - e.dx) < 1e-9);
        QVERIFY(std::abs(dop[1] - e.dy) < 1e-9);
        QVERIFY(std::abs(dop[2] - e.dz) < 1e-9);
        QCOMPARE(widget.cameraPreset(), e.preset);
    }
    QCOMPARE(views::cameraPresetFromName(QStringLiteral("SIDE")), views::CameraPreset::Side);
    QVERIFY(!views::cameraPresetFromName(QStringLiteral("diagonal")));
}

void TestViewport::mouseDragOrbitsTheCamera() {
    ViewportWidget widget;
    widget.resize(300, 200);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    widget.setCameraPreset(views::CameraPreset::Front);
    (void)widget.grabFramebuffer();
    double before[3];
    widget.renderer()->GetActiveCamera()->GetPosition(before);
    const quint64 framesBeforeDrag = widget.frameCount();
    QTest::mousePress(&widget, Qt::LeftButton, Qt::NoModifier, QPoint(150, 100));
    for (int i = 1; i <= 10; ++i)
        QTest::mouseMove(&widget, QPoint(150 + 8 * i, 100));
    QTest::mouseRelease(&widget, Qt::LeftButton, Qt::NoModifier, QPoint(230, 100));
    double after[3];
    widget.renderer()->GetActiveCamera()->GetPosition(after);
    const double moved = std::hypot(after[0] - before[0], after[1] - before[1]);
    QVERIFY2(moved > 1.0, "dragging did not orbit the camera");
    // The interaction asked Qt for repaints, and they happened.
    QTRY_VERIFY(widget.frameCount() > framesBeforeDrag);
}

using testbuild::PaintSpy;

void TestViewport::repaintShowsTheLastFrameWithoutRendering() {
    ViewportWidget widget;
    widget.resize(320, 240);
    widget.show();
    QVERIFY(QTest::qWaitForWindowExposed(&widget));
    widget.setCameraPreset(views::CameraPreset::Front);
    widget.renderer()->AddActor(redSphere(0, 0, 250, 120));
    widget.requestRender();
    QTRY_VERIFY(widget.frameCount() > 0);
    QTest::qWait(50);
    const quint64 frames = widget.frameCount();
    PaintSpy spy(&widget);

    // A repaint that is not a new frame (an expose, a widget over the view) renders nothing.
    widget.update(QRect(10, 10, 40, 30));
    QTRY_VERIFY(spy.paints > 0);
    QCOMPARE(widget.frameCount(), frames);
    QCOMPARE(spy.region.boundingRect(), QRect(10, 10, 40, 30));
    // What the widget paints is VTK's frame, pixel for pixel.
    const QImage frame = widget.grabFramebuffer();
    const QImage shown = widget.grab().toImage().convertToFormat(QImage::Format_RGB32);
    QCOMPARE(shown.size(), frame.size());
    int differing = 0;
    for (int y = 0; y < frame.height(); y += 3)
        for (int x = 0; x < frame.width(); x += 3)
            if (channelDistance(shown.pixel(x, y), frame.pixel(x, y)) > 2)
                ++differing;
    QCOMPARE(differing, 0);

    // Requests in one event-loop turn are one frame.
    const quint64 grabbed = widget.frameCount();
    for (int i = 0; i < 5; ++i)
        widget.requestRender();
    QTRY_VERIFY(widget.frameCount() > grabbed);
    QTest::qWait(50);
    QCOMPARE(widget.frameCount(), grabbed + 1);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestViewport test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_viewport.moc"
