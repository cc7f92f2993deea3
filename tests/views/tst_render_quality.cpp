// Render qualities (issue #22) on real VTK images under Xvfb: the edges of strings get
// intermediate shades (coverage) at presentation quality and none at draft (hard-edged, as plain
// lines), the silhouettes of solids too; the shadow map of the
// presentation quality darkens the floor where the key light's shadow falls, not elsewhere; the
// names; and a view switching between the qualities keeps rendering.
#include "Builders.h"
#include "model/Document.h"
#include "views/OffscreenRenderer.h"
#include "views/RenderQuality.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QtTest>

#include <algorithm>
#include <cmath>
#include <tuple>

namespace {

/// Two rings one above the other, strung: 12 slanted strings between them.
void strungRings(model::Document& d) {
    model::Hoop top = testbuild::circle(300, {0, 0, 500});
    model::Hoop bottom = testbuild::circle(300, {0, 0, 100});
    const model::HoopId a = testbuild::addHoop(d, top);
    const model::HoopId b = testbuild::addHoop(d, bottom);
    const model::SectorId sa = testbuild::addSector(d, a, 12);
    const model::SectorId sb = testbuild::addSector(d, b, 12);
    testbuild::addStringing(d, sa, sb, QStringLiteral("shifted"), {{QStringLiteral("k"), 3}});
}

QImage render(const model::Document& d, views::RenderQuality quality, QSize size,
              std::optional<views::CameraState> camera = std::nullopt,
              views::CameraPreset preset = views::CameraPreset::Front) {
    views::OffscreenRenderRequest request;
    request.document = &d;
    request.size = size;
    request.quality = quality;
    request.gridAndAxes = false;
    request.view = preset;
    request.camera = camera;
    QString error;
    QImage image = views::renderToImage(request, &error);
    if (image.isNull())
        qWarning("render failed: %s", qPrintable(error));
    return image.convertToFormat(QImage::Format_RGB888);
}

int difference(QRgb a, QRgb b) {
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)),
                     std::abs(qBlue(a) - qBlue(b))});
}

struct Edges {
    int runs = 0;     ///< runs of string pixels crossed by the rows
    int softRuns = 0; ///< of these, runs with a pixel between background and the run's peak
};

/// Scans the rows of `band` (only strings and the sky in it): per row the background is the
/// leftmost pixel (the sky's gradient is vertical), a run is a stretch of pixels that differ from
/// it, and a run is soft when one of its pixels differs by less than 60% of the run's peak.
Edges stringEdges(const QImage& image, const QRect& band) {
    Edges e;
    for (int y = band.top(); y <= band.bottom(); ++y) {
        const QRgb background = image.pixel(band.left(), y);
        int x = band.left();
        while (x <= band.right()) {
            if (difference(image.pixel(x, y), background) <= 10) {
                ++x;
                continue;
            }
            int peak = 0, from = x;
            while (x <= band.right() && difference(image.pixel(x, y), background) > 10)
                peak = std::max(peak, difference(image.pixel(x++, y), background));
            // The run with its fringe: a soft edge may start within the threshold.
            bool soft = false;
            for (int i = std::max(band.left(), from - 1); i <= std::min(band.right(), x); ++i) {
                const int d = difference(image.pixel(i, y), background);
                soft = soft || (d > 4 && d < 0.6 * peak);
            }
            ++e.runs;
            e.softRuns += soft;
        }
    }
    return e;
}

/// Silhouette edges of solids (runs at least 4 px long): a run's end pixel is soft when it differs
/// from the background by less than 60% of the pixel next to it inside the run.
Edges solidEdges(const QImage& image) {
    Edges e;
    for (int y = 1; y < image.height() - 1; ++y) {
        const QRgb background = image.pixel(0, y);
        int x = 0;
        while (x < image.width()) {
            if (difference(image.pixel(x, y), background) <= 10) {
                ++x;
                continue;
            }
            const int from = x;
            while (x < image.width() && difference(image.pixel(x, y), background) > 10)
                ++x;
            const int to = x - 1;
            if (to - from < 3 || from == 0 || x == image.width())
                continue;
            // The ends with the pixels just outside (a soft edge may start within the threshold).
            for (auto [outer, edge, inner] :
                 {std::tuple{from - 1, from, from + 1}, std::tuple{to + 1, to, to - 1}}) {
                const int dInner = difference(image.pixel(inner, y), background);
                const int dEdge = difference(image.pixel(edge, y), background);
                const int dOuter = difference(image.pixel(outer, y), background);
                ++e.runs;
                e.softRuns += dEdge < 0.6 * dInner || (dOuter > 3 && dOuter < 0.6 * dEdge);
            }
        }
    }
    return e;
}

double meanGrey(const QImage& image, QPoint centre, int radius) {
    double sum = 0;
    int n = 0;
    for (int y = centre.y() - radius; y <= centre.y() + radius; ++y)
        for (int x = centre.x() - radius; x <= centre.x() + radius; ++x) {
            sum += qGray(image.pixel(x, y));
            ++n;
        }
    return sum / std::max(1, n);
}

} // namespace

class TestRenderQuality : public QObject {
    Q_OBJECT
private slots:
    void names();
    void stringEdgesHaveCoverageAtPresentationOnly();
    void solidEdgesHaveCoverageAtPresentationOnly();
    void shadowMapDarkensTheFloorUnderTheLight();
    void viewSwitchesQualities();
    void editQualityDropsFxaaWhileMovingAndGetsItBack();
};

void TestRenderQuality::names() {
    QCOMPARE(views::renderQualityNames(),
             (QStringList{QStringLiteral("draft"), QStringLiteral("edit"),
                          QStringLiteral("presentation")}));
    for (const QString& name : views::renderQualityNames())
        QCOMPARE(views::renderQualityName(*views::renderQualityFromName(name)), name);
    QCOMPARE(views::renderQualityFromName(QStringLiteral("Presentation")),
             std::optional(views::RenderQuality::Presentation));
    QVERIFY(!views::renderQualityFromName(QStringLiteral("best")));
    QVERIFY(!views::renderQualityFromName(QString()));
    QCOMPARE(views::exportSamplesPerPixel(views::RenderQuality::Draft), 1);
    QCOMPARE(views::offscreenSamplesPerPixel(views::RenderQuality::Presentation, {1280, 800}), 9);
    QCOMPARE(views::offscreenSamplesPerPixel(views::RenderQuality::Edit, {1280, 800}), 4);
    // 8K: fewer samples, never none.
    QCOMPARE(views::offscreenSamplesPerPixel(views::RenderQuality::Presentation, {7680, 4320}), 1);
    QCOMPARE(views::offscreenSamplesPerPixel(views::RenderQuality::Presentation, {3840, 2160}), 4);
}

void TestRenderQuality::stringEdgesHaveCoverageAtPresentationOnly() {
    model::Document d;
    strungRings(d);
    const QSize size(400, 400);
    const QImage presentation = render(d, views::RenderQuality::Presentation, size);
    QVERIFY(!presentation.isNull());
    // Seen from the front, the rings are at the top and bottom: the middle fifth is strings
    // against the sky.
    const QRect band(2, size.height() * 2 / 5, size.width() - 4, size.height() / 5);
    const Edges soft = stringEdges(presentation, band);
    qInfo("presentation: %d of %d string runs soft", soft.softRuns, soft.runs);
    QVERIFY2(soft.runs > 10 * band.height() / 2, "the strings are missing from the presentation");
    QVERIFY2(soft.softRuns >= soft.runs / 2,
             qPrintable(QStringLiteral("presentation has intermediate shades at only %1 of %2 "
                                       "string edges")
                            .arg(soft.softRuns)
                            .arg(soft.runs)));

    const QImage draft = render(d, views::RenderQuality::Draft, size);
    QVERIFY(!draft.isNull());
    const Edges hard = stringEdges(draft, band);
    qInfo("draft: %d of %d string runs soft", hard.softRuns, hard.runs);
    QVERIFY2(hard.runs > 10 * band.height() / 2, "the strings are missing from the draft");
    QVERIFY2(hard.softRuns <= hard.runs / 10,
             qPrintable(QStringLiteral("draft has intermediate shades at %1 of %2 string edges")
                            .arg(hard.softRuns)
                            .arg(hard.runs)));
}

void TestRenderQuality::solidEdgesHaveCoverageAtPresentationOnly() {
    // One thick ring seen from the iso direction: an ellipse whose silhouette crosses the rows
    // at every slant. (Strings carry their own coverage at every quality, StringLineMapper.h.)
    model::Document d;
    model::Hoop ring = testbuild::circle(300, {0, 0, 300});
    ring.shape.profile.width = ring.shape.profile.height = 30.0;
    testbuild::addHoop(d, ring);
    const QSize size(400, 300);
    const QImage draft =
        render(d, views::RenderQuality::Draft, size, std::nullopt, views::CameraPreset::Iso);
    const QImage presentation =
        render(d, views::RenderQuality::Presentation, size, std::nullopt, views::CameraPreset::Iso);
    QVERIFY(!draft.isNull() && !presentation.isNull());
    // Each row's background is its leftmost pixel (sky, or the floor at presentation quality).
    const Edges hard = solidEdges(draft);
    const Edges soft = solidEdges(presentation);
    qInfo("draft: %d of %d silhouette edges soft; presentation: %d of %d", hard.softRuns, hard.runs,
          soft.softRuns, soft.runs);
    QVERIFY2(hard.runs > 100, "the ring is missing from the draft");
    QVERIFY2(soft.runs > 100, "the ring is missing from the presentation");
    QVERIFY2(hard.softRuns <= hard.runs / 10,
             qPrintable(QStringLiteral("draft has intermediate shades at %1 of %2 edges")
                            .arg(hard.softRuns)
                            .arg(hard.runs)));
    QVERIFY2(soft.softRuns >= soft.runs / 2,
             qPrintable(QStringLiteral("presentation has intermediate shades at only %1 of %2 "
                                       "edges")
                            .arg(soft.softRuns)
                            .arg(soft.runs)));
}

void TestRenderQuality::shadowMapDarkensTheFloorUnderTheLight() {
    // A small ring high above the floor, seen straight from above at 1 px per mm: the key light
    // comes from above, in front and to the right, so its shadow falls behind and to the left.
    model::Document d;
    model::Hoop ring = testbuild::circle(100, {0, 0, 400});
    ring.shape.profile.width = ring.shape.profile.height = 24.0;
    testbuild::addHoop(d, ring);
    views::CameraState top;
    top.position = Eigen::Vector3d(0, 0, 3000);
    top.focalPoint = Eigen::Vector3d(0, 0, 0);
    top.viewUp = Eigen::Vector3d(0, 1, 0);
    top.parallel = true;
    top.parallelScale = 300; // 600 px = 600 mm
    const QSize size(600, 600);
    const QImage image = render(d, views::RenderQuality::Presentation, size, top);
    const QImage edit = render(d, views::RenderQuality::Edit, size, top);
    QVERIFY(!image.isNull() && !edit.isNull());
    const auto pixel = [](double x, double y) {
        return QPoint(int(std::lround(300 + x)), int(std::lround(300 - y)));
    };
    // The shadow of the ring's rim (radius 50 mm) at height 400 falls displaced by
    // views::kKeyLightDirection; the mirrored point, as far from the sculpture, stays lit.
    const Eigen::Vector3d toLight = views::keyLightDirection();
    const Eigen::Vector2d offset = -400.0 / toLight.z() * toLight.head<2>();
    const Eigen::Vector2d rim = offset + 50.0 * offset.normalized();
    // The reference: the same row (the sky's gradient is vertical), mirrored about the ring.
    const double shadowed = meanGrey(image, pixel(rim.x(), rim.y()), 3);
    const double lit = meanGrey(image, pixel(-rim.x(), rim.y()), 3);
    const double editThere = meanGrey(edit, pixel(rim.x(), rim.y()), 3);
    qInfo("floor under the shadow %.1f, mirrored %.1f; edit quality there %.1f", shadowed, lit,
          editThere);
    QVERIFY2(shadowed < 0.8 * lit, "the shadow does not darken the floor");
    QVERIFY2(lit > 120, "the floor is not lit");
    // The projected shadow of the edit quality lies straight under the ring, not there.
    QVERIFY2(std::abs(meanGrey(edit, pixel(rim.x(), rim.y()), 3) -
                      meanGrey(edit, pixel(-rim.x(), rim.y()), 3)) < 4,
             "edit quality is not symmetric about the ring");
}

void TestRenderQuality::viewSwitchesQualities() {
    model::Document d;
    strungRings(d);
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Perspective"), views::CameraPreset::Iso,
                          false);
    QCOMPARE(view.renderQuality(), views::RenderQuality::Edit);
    view.resize(320, 240);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    for (views::RenderQuality q :
         {views::RenderQuality::Presentation, views::RenderQuality::Draft,
          views::RenderQuality::Edit, views::RenderQuality::Presentation}) {
        view.setRenderQuality(q);
        QCOMPARE(view.renderQuality(), q);
        const quint64 before = view.frameCount();
        view.renderNow();
        QVERIFY(view.frameCount() > before);
        QVERIFY(view.lastFrameMs() > 0.0);
        const QImage frame = view.grabFramebuffer();
        QVERIFY(!frame.isNull());
        QSet<QRgb> colours;
        for (int y = 0; y < frame.height(); y += 4)
            for (int x = 0; x < frame.width(); x += 4)
                colours.insert(frame.pixel(x, y));
        QVERIFY2(colours.size() > 20, qPrintable(views::renderQualityName(q)));
    }
    QVERIFY(view.recentFrameMs() > 0.0);
}

// Edit quality: FXAA at rest, none while the camera moves (the view frees VTK's idle FXAA filter,
// which slowed every later frame on llvmpipe), and the same picture as before at rest again.
void TestRenderQuality::editQualityDropsFxaaWhileMovingAndGetsItBack() {
    model::Document d;
    strungRings(d);
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Perspective"), views::CameraPreset::Iso,
                          false);
    view.setRenderQuality(views::RenderQuality::Edit);
    view.resize(320, 240);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage rest = view.grabFramebuffer();
    for (int round = 0; round < 2; ++round) {
        view.beginInteraction();
        const QImage moving = view.grabFramebuffer();
        QVERIFY(!moving.isNull());
        QVERIFY(moving != rest); // coarse hoops, no FXAA
        view.setInteracting(false);
        const QImage again = view.grabFramebuffer();
        QCOMPARE(again.size(), rest.size());
        int differing = 0;
        for (int y = 0; y < rest.height(); ++y)
            for (int x = 0; x < rest.width(); ++x)
                differing += rest.pixel(x, y) != again.pixel(x, y) ? 1 : 0;
        QVERIFY2(
            differing == 0,
            qPrintable(
                QStringLiteral("round %1: %2 pixels differ at rest").arg(round).arg(differing)));
    }
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestRenderQuality test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_render_quality.moc"
