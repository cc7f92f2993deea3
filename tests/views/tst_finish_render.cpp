// tst_finish_render: materials (issue #22) change the rendered colour of a lit hoop as the
// material says. A ring stands facing the camera, rendered offscreen on a transparent background:
// the mean colour of its opaque pixels keeps the hoop's hue when plain, turns the yellow of brass
// with "brass" and grey with "steel"; a tinted finish (painted wood) keeps the hoop's own colour;
// the finish lighting (image-based) is on in the renderer exactly while a finish is used, and a
// plain hoop beside a finished one looks as it does alone.
#include "Builders.h"

#include "model/Document.h"
#include "model/Finishes.h"
#include "model/commands/FinishCommands.h"
#include "views/DocumentScene.h"
#include "views/OffscreenRenderer.h"
#include "views/RenderQuality.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QtTest>

#include <vtkNew.h>
#include <vtkRenderer.h>

#include <cmath>

namespace {

struct Mean {
    QColor colour;
    int pixels = 0;
};

/// The mean colour of the opaque pixels of `image` with x in [x0, x1).
Mean meanColour(const QImage& image, int x0 = 0, int x1 = -1) {
    if (x1 < 0)
        x1 = image.width();
    double sum[3] = {0, 0, 0};
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = x0; x < x1; ++x) {
            const QColor c = image.pixelColor(x, y);
            if (c.alpha() < 255)
                continue;
            sum[0] += c.red();
            sum[1] += c.green();
            sum[2] += c.blue();
            ++n;
        }
    Mean m;
    m.pixels = n;
    if (n > 0)
        m.colour = QColor(int(std::lround(sum[0] / n)), int(std::lround(sum[1] / n)),
                          int(std::lround(sum[2] / n)));
    return m;
}

/// Degrees between two hues, 0..180.
double hueDistance(const QColor& a, const QColor& b) {
    const double d = std::abs(a.hsvHueF() - b.hsvHueF()) * 360.0;
    return std::min(d, 360.0 - d);
}

QString describe(const QColor& c) {
    return QStringLiteral("rgb(%1, %2, %3) hue %4° saturation %5")
        .arg(c.red())
        .arg(c.green())
        .arg(c.blue())
        .arg(c.hsvHueF() * 360.0, 0, 'f', 0)
        .arg(c.hsvSaturationF(), 0, 'f', 2);
}

/// A thick ring standing upright (in the XZ plane) at `x`, facing the front camera.
model::HoopId addStandingRing(model::Document& d, double x, const QColor& colour) {
    const Eigen::Quaterniond upright(Eigen::AngleAxisd(90 * testbuild::kDeg, model::Vec3::UnitX()));
    return testbuild::addHoop(
        d, testbuild::ring("Ring", 200, 30, testbuild::at({x, 0, 500}, upright), colour));
}

QImage render(const model::Document& d, QSize size = QSize(240, 240),
              views::RenderQuality quality = views::RenderQuality::Draft) {
    views::OffscreenRenderRequest request;
    request.quality = quality;
    request.document = &d;
    request.size = size;
    request.view = views::CameraPreset::Front;
    request.transparentBackground = true;
    request.gridAndAxes = false;
    QString error;
    const QImage image = views::renderToImage(request, &error);
    if (image.isNull())
        qWarning("render failed: %s", qPrintable(error));
    return image;
}

} // namespace

class TestFinishRender : public QObject {
    Q_OBJECT
private slots:
    void finishChangesTheLitColourAsItSays() {
        model::Document d;
        const QColor own(0xc0, 0x8a, 0x4b); // the default hoop colour: a light brown
        const model::HoopId id = addStandingRing(d, 0, own);

        const Mean plain = meanColour(render(d));
        QVERIFY2(plain.pixels > 2000, qPrintable(QString::number(plain.pixels)));
        qInfo("plain: %s", qPrintable(describe(plain.colour)));
        QVERIFY2(hueDistance(plain.colour, own) < 12, qPrintable(describe(plain.colour)));

        testbuild::pushValid<model::SetHoopFinishCommand>(d, id, QString("brass"));
        const Mean brass = meanColour(render(d));
        qInfo("brass: %s", qPrintable(describe(brass.colour)));
        QCOMPARE(brass.pixels, plain.pixels); // the same hoop, only its look changed
        const QColor brassBase = model::findFinish("brass")->baseColour;
        QVERIFY2(hueDistance(brass.colour, brassBase) < 10, qPrintable(describe(brass.colour)));
        QVERIFY2(brass.colour.hsvSaturationF() > 0.35, qPrintable(describe(brass.colour)));
        // Yellower than the plain brown: its hue moved towards yellow (60°).
        QVERIFY2(hueDistance(brass.colour, Qt::yellow) + 4 < hueDistance(plain.colour, Qt::yellow),
                 qPrintable(describe(brass.colour) + " vs " + describe(plain.colour)));

        testbuild::pushValid<model::SetHoopFinishCommand>(d, id, QString("steel"));
        const Mean steel = meanColour(render(d));
        qInfo("steel: %s", qPrintable(describe(steel.colour)));
        QVERIFY2(steel.colour.hsvSaturationF() < 0.08, qPrintable(describe(steel.colour)));
        QVERIFY2(steel.colour.hsvSaturationF() + 0.25 < plain.colour.hsvSaturationF(),
                 qPrintable(describe(steel.colour)));
        QVERIFY2(steel.colour.value() > 60, qPrintable(describe(steel.colour))); // lit, not black

        // Back to plain (undo twice): exactly the first image's colour again.
        d.undoStack().undo();
        d.undoStack().undo();
        const Mean again = meanColour(render(d));
        QCOMPARE(again.colour, plain.colour);
    }

    void tintedFinishKeepsTheHoopsColour() {
        model::Document d;
        const QColor blue(0x30, 0x60, 0xd0);
        const model::HoopId id = addStandingRing(d, 0, blue);
        testbuild::pushValid<model::SetHoopFinishCommand>(d, id, QString("painted_wood"));
        const Mean painted = meanColour(render(d));
        qInfo("painted wood, blue: %s", qPrintable(describe(painted.colour)));
        QVERIFY2(hueDistance(painted.colour, blue) < 12, qPrintable(describe(painted.colour)));
        QVERIFY2(painted.colour.hsvSaturationF() > 0.3, qPrintable(describe(painted.colour)));
        // Brass on the same blue hoop: its own yellow, whatever the hoop's colour.
        testbuild::pushValid<model::SetHoopFinishCommand>(d, id, QString("brass"));
        const Mean brass = meanColour(render(d));
        QVERIFY2(hueDistance(brass.colour, model::findFinish("brass")->baseColour) < 10,
                 qPrintable(describe(brass.colour)));
    }

    void plainHoopsLookTheSameBesideAFinish() {
        model::Document d;
        const QColor own(0xc0, 0x8a, 0x4b);
        addStandingRing(d, -150, own);
        const model::HoopId right = addStandingRing(d, 150, own);
        const QSize size(480, 240);
        const Mean alone = meanColour(render(d, size), 0, size.width() / 2);
        testbuild::pushValid<model::SetHoopFinishCommand>(d, right, QString("steel"));
        const QImage image = render(d, size);
        const Mean beside = meanColour(image, 0, size.width() / 2);
        QCOMPARE(beside.pixels, alone.pixels);
        QCOMPARE(beside.colour, alone.colour);
        const Mean steel = meanColour(image, size.width() / 2, size.width());
        QVERIFY(steel.colour.hsvSaturationF() < 0.08);
    }

    void presentationQualityShadesFinishesToo() {
        // The presentation pipeline (shadow map, SSAO, supersampling) over PBR surfaces: the
        // same hues, and no shader failure.
        model::Document d;
        const model::HoopId brass = addStandingRing(d, -150, Qt::red);
        const model::HoopId steel = addStandingRing(d, 150, Qt::red);
        testbuild::pushValid<model::SetHoopFinishCommand>(d, brass, QString("brass"));
        testbuild::pushValid<model::SetHoopFinishCommand>(d, steel, QString("steel"));
        const QSize size(480, 240);
        const QImage image = render(d, size, views::RenderQuality::Presentation);
        QVERIFY(!image.isNull());
        const Mean left = meanColour(image, 0, size.width() / 2);
        const Mean right = meanColour(image, size.width() / 2, size.width());
        qInfo("presentation: brass %s, steel %s", qPrintable(describe(left.colour)),
              qPrintable(describe(right.colour)));
        QVERIFY(left.pixels > 1000 && right.pixels > 1000);
        QVERIFY2(hueDistance(left.colour, model::findFinish("brass")->baseColour) < 12,
                 qPrintable(describe(left.colour)));
        QVERIFY2(right.colour.hsvSaturationF() < 0.1, qPrintable(describe(right.colour)));
    }

    void finishLightingFollowsTheDocument() {
        model::Document d;
        const model::HoopId id = addStandingRing(d, 0, Qt::red);
        vtkNew<vtkRenderer> renderer;
        views::DocumentScene scene(d, renderer);
        QVERIFY(!renderer->GetUseImageBasedLighting());
        testbuild::pushValid<model::SetHoopFinishCommand>(d, id, QString("brass"));
        QVERIFY(renderer->GetUseImageBasedLighting());
        QVERIFY(renderer->GetEnvironmentTexture());
        d.undoStack().undo();
        QVERIFY(!renderer->GetUseImageBasedLighting());
        // A stringing's finish needs it too.
        const model::HoopId other = addStandingRing(d, 300, Qt::red);
        const model::StringingId strings = testbuild::addStringing(
            d, testbuild::addSector(d, id, 8), testbuild::addSector(d, other, 8));
        QVERIFY(!renderer->GetUseImageBasedLighting());
        testbuild::pushValid<model::SetStringingFinishCommand>(d, strings, QString("cotton"));
        QVERIFY(renderer->GetUseImageBasedLighting());
        // A second renderer added later gets it at once.
        vtkNew<vtkRenderer> second;
        scene.addRenderer(second);
        QVERIFY(second->GetUseImageBasedLighting());
        d.undoStack().undo();
        QVERIFY(!renderer->GetUseImageBasedLighting());
        QVERIFY(!second->GetUseImageBasedLighting());
    }
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestFinishRender test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_finish_render.moc"
