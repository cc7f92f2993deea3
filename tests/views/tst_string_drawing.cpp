// How strings are drawn (views/src/StringLineMapper.h), in real renders: at their true diameter
// when wider than a pixel (a 3 mm string three times as wide as a 1 mm one at a fixed zoom), as
// coverage when thinner (no pixel at full colour, the ink in proportion to the diameter), the
// tension colours and the selection highlight on the one merged poly-data, and picking by cell.
#include "Builders.h"
#include "model/Document.h"
#include "views/CameraPreset.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QtTest>

#include <cmath>

namespace {

constexpr int kWidth = 800, kHeight = 600;
const QColor kInk(20, 20, 24);

double luminance(QRgb p) {
    return 0.299 * qRed(p) + 0.587 * qGreen(p) + 0.114 * qBlue(p);
}

/// Two rings 400 mm apart (away from the axes at the origin), joined by one string of 1 mm (`thin`)
/// and one of 3 mm (`thick`), dark on the light background, slightly slanted (the top ring is
/// shifted) so that the rows of pixels cut them at every sub-pixel phase.
struct TwoStrings {
    model::Document d;
    model::StringingId thin, thick;
    TwoStrings() {
        const model::HoopId top = testbuild::addRing(d, 300, {312, 0, 500}, 4);
        const model::HoopId bottom = testbuild::addRing(d, 300, {300, 0, 100}, 4);
        thin = add(top, bottom, 0.20, 1.0);
        thick = add(top, bottom, 0.28, 3.0);
    }
    model::StringingId add(model::HoopId top, model::HoopId bottom, double at, double diameter) {
        model::Stringing s = testbuild::stringing(
            testbuild::addSector(d, top, 1, at, at + 0.02),
            testbuild::addSector(d, bottom, 1, at, at + 0.02),
            model::PatternSpec{QStringLiteral("basic"), {}, model::PatternKind::BuiltIn, {}, {}});
        s.colour = kInk;
        s.material.diameterMm = diameter;
        return testbuild::addStringing(d, s);
    }
    Eigen::Vector3d middle(model::StringingId id) const {
        const model::StringSegment& s = d.strings(id).front();
        return 0.5 * (s.a + s.b);
    }
};

/// A front view (orthographic, looking along +y) centred between the two strings at
/// `pxPerMm` pixels per millimetre.
void frame(views::SceneView& view, const TwoStrings& scene, double pxPerMm) {
    const Eigen::Vector3d centre = 0.5 * (scene.middle(scene.thin) + scene.middle(scene.thick));
    views::CameraState state;
    state.parallel = true;
    state.focalPoint = centre;
    state.position = centre - Eigen::Vector3d(0, 2000, 0);
    state.viewUp = Eigen::Vector3d(0, 0, 1);
    state.parallelScale = 0.5 * kHeight / pxPerMm;
    view.setCameraState(state);
}

/// The string's ink along `rows` rows around its projected middle: per row, the pixels darker
/// than half-way from the background to the string's colour (coverage above one half), and the
/// summed coverage estimate (background - pixel) / (background - ink). Averaged over the rows.
struct Ink {
    double halfCovered = 0; // px per row
    double coverage = 0;    // px per row
    double darkest = 255;   // the darkest pixel's luminance
    double background = 0;
};

Ink measure(const QImage& image, const QPointF& at, int rows, int halfWindow = 40) {
    Ink ink;
    const double inkLum = luminance(kInk.rgb());
    int counted = 0;
    for (int r = -rows / 2; r < rows / 2; ++r) {
        const int y = int(std::lround(at.y())) + r;
        const int x0 = int(std::lround(at.x())) - halfWindow;
        const int x1 = int(std::lround(at.x())) + halfWindow;
        if (y < 0 || y >= image.height() || x0 < 0 || x1 >= image.width())
            continue;
        const double bg = 0.5 * (luminance(image.pixel(x0, y)) + luminance(image.pixel(x1, y)));
        for (int x = x0; x <= x1; ++x) {
            const double l = luminance(image.pixel(x, y));
            if (l < 0.5 * (bg + inkLum))
                ink.halfCovered += 1;
            ink.coverage += std::clamp((bg - l) / (bg - inkLum), 0.0, 1.0);
            ink.darkest = std::min(ink.darkest, l);
        }
        ink.background += bg;
        ++counted;
    }
    if (counted > 0) {
        ink.halfCovered /= counted;
        ink.coverage /= counted;
        ink.background /= counted;
    }
    return ink;
}

} // namespace

/// The parallel front view of a scene at kWidth×kHeight without shadows, shown.
struct FrontView {
    views::SelectionModel selection;
    views::SceneView view;
    explicit FrontView(TwoStrings& scene)
        : view(scene.d, &selection, QStringLiteral("Front"), views::CameraPreset::Front, true) {
        view.scene().setShadowsVisible(false);
        view.resize(kWidth, kHeight);
        view.show();
    }
};

class TestStringDrawing : public QObject {
    Q_OBJECT
private slots:
    void trueDiameterWhenWiderThanAPixel();
    void coverageWhenThinnerThanAPixel();
    void tensionsSelectionAndPickingOnTheMergedStrings();
};

void TestStringDrawing::trueDiameterWhenWiderThanAPixel() {
    TwoStrings scene;
    FrontView front(scene);
    views::SceneView& view = front.view;
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    constexpr double pxPerMm = 5.0;
    frame(view, scene, pxPerMm);
    const QImage image = view.grabFramebuffer();
    const Ink thin = measure(image, view.project(scene.middle(scene.thin)), 60);
    const Ink thick = measure(image, view.project(scene.middle(scene.thick)), 60);
    const QString figures = QStringLiteral("1 mm: %1 px, 3 mm: %2 px (coverage %3, %4)")
                                .arg(thin.halfCovered)
                                .arg(thick.halfCovered)
                                .arg(thin.coverage)
                                .arg(thick.coverage);
    // The true diameter at 5 px/mm: 5 px and 15 px (the slant widens a row by 0.1 %).
    QVERIFY2(std::abs(thin.halfCovered - 1.0 * pxPerMm) <= 1.0, qPrintable(figures));
    QVERIFY2(std::abs(thick.halfCovered - 3.0 * pxPerMm) <= 1.0, qPrintable(figures));
    // Three times as wide, within a pixel.
    QVERIFY2(std::abs(thick.halfCovered - 3.0 * thin.halfCovered) <= 1.0, qPrintable(figures));
    // Shaded as a cylinder, and solid: its darkest pixel is near the string's own colour.
    QVERIFY2(thick.darkest < luminance(kInk.rgb()) + 40, qPrintable(figures));

    // The switch between the two drawings is invisible while zooming: from sub-pixel to wide,
    // each string's ink (coverage) grows with the zoom and the thick one's is three times the
    // thin one's. (The estimate reads the cylinder's lighter middle as less ink: ~15 % low.)
    for (double zoom : {0.4, 0.8, 1.5, 3.0}) {
        frame(view, scene, zoom);
        const QImage z = view.grabFramebuffer();
        const Ink a = measure(z, view.project(scene.middle(scene.thin)), 40, 12);
        const Ink b = measure(z, view.project(scene.middle(scene.thick)), 40, 12);
        const QString at = QStringLiteral("%1 px/mm: coverage %2 and %3 px")
                               .arg(zoom)
                               .arg(a.coverage)
                               .arg(b.coverage);
        QVERIFY2(a.coverage > 0.6 * zoom && a.coverage < 1.15 * zoom, qPrintable(at));
        QVERIFY2(b.coverage > 0.7 * 3.0 * zoom && b.coverage < 1.15 * 3.0 * zoom, qPrintable(at));
        QVERIFY2(b.coverage > 2.3 * a.coverage && b.coverage < 3.7 * a.coverage, qPrintable(at));
    }
}

void TestStringDrawing::coverageWhenThinnerThanAPixel() {
    TwoStrings scene;
    FrontView front(scene);
    views::SceneView& view = front.view;
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    frame(view, scene, 0.25); // 1 mm: a quarter of a pixel
    const QImage image = view.grabFramebuffer();
    const Ink thin = measure(image, view.project(scene.middle(scene.thin)), 40, 10);
    const QString figures = QStringLiteral("darkest %1 over background %2, coverage %3 px")
                                .arg(thin.darkest)
                                .arg(thin.background)
                                .arg(thin.coverage);
    // Seen, but no pixel at full colour: anti-aliased with the pixel's coverage as alpha, not an
    // aliased one-pixel line (whose pixels would all be at the string's colour).
    QVERIFY2(thin.darkest < thin.background - 15, qPrintable(figures));
    QVERIFY2(thin.darkest > luminance(kInk.rgb()) + 0.4 * (thin.background - luminance(kInk.rgb())),
             qPrintable(figures));
    QVERIFY2(thin.halfCovered < 0.01, qPrintable(figures));
    // Its ink: the least width a string keeps (0.35 px), not a whole pixel.
    QVERIFY2(thin.coverage > 0.2 && thin.coverage < 0.55, qPrintable(figures));

    // Without tubes (plain lines), every string is a one-pixel hairline: full ink again.
    view.setTubesAtRest(false);
    const Ink hairline =
        measure(view.grabFramebuffer(), view.project(scene.middle(scene.thin)), 40, 10);
    QVERIFY2(std::abs(hairline.coverage - 1.0) < 0.3,
             qPrintable(QString::number(hairline.coverage)));
}

void TestStringDrawing::tensionsSelectionAndPickingOnTheMergedStrings() {
    TwoStrings scene;
    FrontView front(scene);
    views::SelectionModel& selection = front.selection;
    views::SceneView& view = front.view;
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    frame(view, scene, 5.0);
    const QPoint thinAt = view.project(scene.middle(scene.thin)).toPoint();
    const QPoint thickAt = view.project(scene.middle(scene.thick)).toPoint();
    // Colours a little off the middle (the cylinder's glint is there).
    const QPoint thinColourAt = thinAt + QPoint(1, 0);
    const QPoint thickColourAt = thickAt + QPoint(4, 0);

    // Picking: each string's own stringing and index, from the one merged poly-data.
    views::PickResult hit = view.pickAt(thickAt);
    QVERIFY(hit.hit);
    QCOMPARE(hit.item.kind, views::SelectionItem::Kind::Stringing);
    QCOMPARE(hit.item.id, scene.thick.value);
    QCOMPARE(hit.stringIndex, 0);
    hit = view.pickAt(thinAt);
    QVERIFY(hit.hit);
    QCOMPARE(hit.item.id, scene.thin.value);

    // Tension colours: an overloaded string red, the other one keeps its colour.
    const double breaking = scene.d.stringing(scene.thick)->material.breakingLoadN;
    view.scene().setStringTensions(scene.thick, {2.0 * breaking});
    QImage image = view.grabFramebuffer();
    QRgb p = image.pixel(thickColourAt);
    QVERIFY2(qRed(p) > 180 && qGreen(p) < 120 && qBlue(p) < 100, qPrintable(QColor(p).name()));
    QVERIFY2(luminance(image.pixel(thinColourAt)) < 100,
             qPrintable(QColor(image.pixel(thinColourAt)).name()));
    view.scene().clearStringTensions();
    QVERIFY(luminance(view.grabFramebuffer().pixel(thickColourAt)) < 100);

    // The selection highlight, on the selected stringing only.
    selection.select(views::SelectionItem::stringing(scene.thin));
    image = view.grabFramebuffer();
    p = image.pixel(thinColourAt);
    QVERIFY2(qRed(p) > 200 && qGreen(p) > 120 && qBlue(p) < 80, qPrintable(QColor(p).name()));
    QVERIFY(luminance(image.pixel(thickColourAt)) < 100);

    // A stringing removed and added again: the merged ranges follow, picking too.
    scene.d.undoStack().undo(); // the thick stringing
    QVERIFY(!scene.d.stringing(scene.thick));
    hit = view.pickAt(thickAt);
    QVERIFY(!hit.hit || hit.item.kind != views::SelectionItem::Kind::Stringing);
    hit = view.pickAt(thinAt);
    QVERIFY(hit.hit);
    QCOMPARE(hit.item.id, scene.thin.value);
    scene.d.undoStack().redo();
    hit = view.pickAt(thickAt);
    QVERIFY(hit.hit);
    QCOMPARE(hit.item.kind, views::SelectionItem::Kind::Stringing);
    QCOMPARE(hit.item.id, scene.thick.value);
    QVERIFY(luminance(view.grabFramebuffer().pixel(thickColourAt)) < 100);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestStringDrawing test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_string_drawing.moc"
