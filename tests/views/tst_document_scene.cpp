// The VTK picture of a document: incremental updates (moving a hoop rebuilds no mesh and only the
// strings that touch it), picking with surface coordinates, the coarse meshes while interacting,
// and stereo modes.
#include "Builders.h"
#include "PaintSpy.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/SectorCommands.h"
#include "model/commands/StringingCommands.h"
#include "views/DocumentScene.h"
#include "views/HoopMeshCache.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QOpenGLContext>
#include <QtTest>
#include <memory>
#include <numbers>

namespace {

model::HoopId addRing(model::Document& d, double diameter, const Eigen::Vector3d& position) {
    return testbuild::addRing(d, diameter, position, 10.0);
}

model::SectorId addSector(model::Document& d, model::HoopId hoop, int holes) {
    return testbuild::addSector(d, hoop, holes);
}

model::StringingId string(model::Document& d, model::SectorId a, model::SectorId b) {
    model::Stringing s;
    s.from = a;
    s.to = b;
    auto* add = new model::AddStringingCommand(d, s);
    const model::StringingId id = add->stringingId();
    d.undoStack().push(add);
    return id;
}

} // namespace

class TestDocumentScene : public QObject {
    Q_OBJECT
private slots:
    void movingAHoopRebuildsOnlyWhatChanged();
    void pickingFindsHoopsAndStrings();
    void interactiveDetailIsCoarserAndStillPicks();
    void stereoModes();
    void fourViewsShareTheirHoopMeshes();
    void aMovingCursorRepaintsItsRectanglesOnly();
    void mergedHolesAndShadowsFollowTheirHoop();
    void coarseHoopsAreMergedWhileInteracting();
};

namespace {
using testbuild::PaintSpy;

int colourDistance(QRgb a, QColor b) {
    return std::max({std::abs(qRed(a) - b.red()), std::abs(qGreen(a) - b.green()),
                     std::abs(qBlue(a) - b.blue())});
}
} // namespace

void TestDocumentScene::aMovingCursorRepaintsItsRectanglesOnly() {
    // A tracked hand moves its marker at display rate: the scene is not rendered again, and only
    // where the marker was and is now is repainted (a window flush of a few rectangles).
    model::Document d;
    addRing(d, 300, {0, 0, 300});
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Front"), views::CameraPreset::Front, true);
    view.resize(480, 360);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QColor colour(25, 190, 230);
    const Eigen::Vector3d first(-250, 0, 450), second(250, 0, 450);
    view.setCursorMarkers({views::SceneView::CursorMarker{first, QString(), colour}});
    (void)view.grabFramebuffer();
    QTest::qWait(100);
    QWidget* overlay = view.findChild<QWidget*>(QStringLiteral("CursorOverlay"));
    QVERIFY(overlay);
    PaintSpy viewPaints(&view), overlayPaints(overlay);
    const quint64 frames = view.frameCount();

    view.setCursorMarkers({views::SceneView::CursorMarker{second, QString(), colour}});
    QTRY_VERIFY(overlayPaints.paints > 0);
    QTest::qWait(50);
    QCOMPARE(view.frameCount(), frames); // no render
    const QPoint was = view.project(first).toPoint(), now = view.project(second).toPoint();
    QVERIFY(overlayPaints.region.contains(was));
    QVERIFY(overlayPaints.region.contains(now));
    // The ball, its drop line and shadow: a small part of the view, not all of it.
    qint64 area = 0;
    for (const QRect& r : overlayPaints.region)
        area += qint64(r.width()) * r.height();
    QVERIFY2(area < qint64(view.width()) * view.height() / 5, qPrintable(QString::number(area)));
    QVERIFY(viewPaints.region.boundingRect().width() < view.width());
    // What the window shows: the marker at its new place, the scene where it was.
    const QImage shown = view.grab().toImage();
    const qreal dpr = shown.devicePixelRatio();
    QVERIFY2(colourDistance(shown.pixel((QPointF(now) * dpr).toPoint()), colour) < 40,
             qPrintable(QString::number(shown.pixel((QPointF(now) * dpr).toPoint()), 16)));
    QVERIFY(colourDistance(shown.pixel((QPointF(was) * dpr).toPoint()), colour) > 60);
}

namespace {
// The share of pixels within `radius` of `at` that are within `tolerance` of `colour`.
double shareNear(const QImage& image, QPointF at, int radius, QColor colour, int tolerance) {
    int near = 0, all = 0;
    for (int dy = -radius; dy <= radius; ++dy)
        for (int dx = -radius; dx <= radius; ++dx) {
            const QPoint p = at.toPoint() + QPoint(dx, dy);
            if (!image.rect().contains(p))
                continue;
            ++all;
            near += colourDistance(image.pixel(p), colour) <= tolerance ? 1 : 0;
        }
    return all ? double(near) / all : 0.0;
}

// A 500 x 500 perspective view of `d` from the iso corner, shown.
std::unique_ptr<views::SceneView> shownIsoView(model::Document& d,
                                               views::SelectionModel& selection) {
    auto view = std::make_unique<views::SceneView>(d, &selection, QStringLiteral("Perspective"),
                                                   views::CameraPreset::Iso, true);
    view->resize(500, 500);
    view->show();
    return view;
}
} // namespace

// The holes of every sector are one poly-data (and the selected ones another), the hoops'
// shadows one per level of detail: they still draw where their hoop is, follow it when it moves
// (rewritten in place, not laid out again), and go when it is hidden.
void TestDocumentScene::mergedHolesAndShadowsFollowTheirHoop() {
    model::Document d;
    const model::HoopId ring = addRing(d, 300, {0, 0, 300});
    const model::HoopId other = addRing(d, 300, {0, 500, 300});
    const model::SectorId sector = addSector(d, ring, 8);
    addSector(d, other, 8);
    views::SelectionModel selection;
    const std::unique_ptr<views::SceneView> shown = shownIsoView(d, selection);
    views::SceneView& view = *shown;
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.zoomToFit();
    views::DocumentScene& scene = view.scene();
    const QColor shadow(175, 177, 182); // makeShadowActor(0.35): 0.86 - 0.175, +0.01, +0.03
    const double groundZ = d.scene().groundHeightMm;
    auto shadowAt = [&](const QImage& image, double x, double y) {
        return shareNear(image, view.project(Eigen::Vector3d(x, y, groundZ)), 1, shadow, 10);
    };
    QImage frame = view.grabFramebuffer();
    QVERIFY2(shadowAt(frame, 0, -150) > 0.5, "the ring's shadow is drawn under it");
    QVERIFY(shadowAt(frame, 400, -150) < 0.2);
    const quint64 shadowLayouts = scene.hoopShadowLayouts();
    const quint64 holeLayouts = scene.holeLayouts();

    // Moved: its shadow follows, rewritten in place.
    model::Pose pose = d.hoop(ring)->pose;
    pose.position.x() += 400;
    d.undoStack().push(new model::MoveHoopCommand(d, ring, pose, 0));
    view.zoomToFit(); // both hoops in the frame again
    frame = view.grabFramebuffer();
    QVERIFY2(shadowAt(frame, 400, -150) > 0.5, "the shadow moved with its hoop");
    QVERIFY(shadowAt(frame, 0, -150) < 0.2);
    QVERIFY2(shadowAt(frame, 0, 350) > 0.5, "the other hoop's shadow stays");
    QCOMPARE(scene.hoopShadowLayouts(), shadowLayouts);
    QCOMPARE(scene.holeLayouts(), holeLayouts);
    // Interacting: the coarse shadows, in the same place.
    view.beginInteraction();
    frame = view.grabFramebuffer();
    QVERIFY(shadowAt(frame, 400, -150) > 0.5);
    QVERIFY(shadowAt(frame, 0, 350) > 0.5);
    view.setInteracting(false);

    // The holes: dark points on the hoop, highlighted when their sector is selected.
    const model::Vec3 hole = d.anchorPoints(sector).front();
    const QColor holeColour(82, 69, 56);
    frame = view.grabFramebuffer();
    QVERIFY2(shareNear(frame, view.project(hole), 1, holeColour, 30) > 0.0, "a hole is drawn");
    QCOMPARE(shareNear(frame, view.project(hole), 2, views::DocumentScene::outlineColour(), 40),
             0.0);
    selection.select(views::SelectionItem::sector(sector));
    frame = view.grabFramebuffer();
    QVERIFY2(shareNear(frame, view.project(hole), 2, QColor(255, 170, 0), 40) > 0.2,
             "a selected sector's holes are highlighted");

    // Hidden: the hoop's shadow and holes go; the other's stay.
    selection.clear();
    scene.setHoopVisible(ring, false);
    frame = view.grabFramebuffer();
    QVERIFY(shadowAt(frame, 400, -150) < 0.2);
    QVERIFY(shadowAt(frame, 0, 350) > 0.5);
    QCOMPARE(shareNear(frame, view.project(hole), 1, holeColour, 30), 0.0);

    // Many changes before a frame: one layout each, at that frame (not one per change: a
    // thousand hoops added one by one would otherwise lay out a thousand times).
    scene.setHoopVisible(ring, true);
    (void)view.grabFramebuffer();
    const quint64 shadowsBefore = scene.hoopShadowLayouts(), holesBefore = scene.holeLayouts();
    for (int i = 0; i < 5; ++i)
        addSector(d, addRing(d, 100, {-300.0, 150.0 * i, 200}), 6);
    QCOMPARE(scene.hoopShadowLayouts(), shadowsBefore);
    QCOMPARE(scene.holeLayouts(), holesBefore);
    frame = view.grabFramebuffer();
    QCOMPARE(scene.hoopShadowLayouts(), shadowsBefore + 1);
    QCOMPARE(scene.holeLayouts(), holesBefore + 1);
    QVERIFY(shadowAt(frame, 400, -150) > 0.5);
}

// While the user drags or orbits, the plain hoops' coarse meshes are one merged poly-data: each
// hoop still in its colour and place, following a move or a new colour in place.
void TestDocumentScene::coarseHoopsAreMergedWhileInteracting() {
    model::Document d;
    const model::HoopId ring = addRing(d, 300, {0, 0, 300});
    const model::HoopId other = addRing(d, 300, {0, 500, 300});
    views::SelectionModel selection;
    const std::unique_ptr<views::SceneView> shown = shownIsoView(d, selection);
    views::SceneView& view = *shown;
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    views::DocumentScene& scene = view.scene();
    // The nearest point of a ring's rim (towards the camera's side, -y), on its surface.
    auto rim = [&](model::HoopId id) -> Eigen::Vector3d {
        return d.hoop(id)->pose.position + Eigen::Vector3d(0, -150, 5);
    };
    auto colourAt = [&](const QImage& image, const Eigen::Vector3d& p, QColor c) {
        return shareNear(image, view.project(p), 2, c, 70);
    };
    const QColor plain = d.hoop(ring)->colour;
    view.beginInteraction();
    view.zoomToFit();
    QImage frame = view.grabFramebuffer();
    QVERIFY2(colourAt(frame, rim(ring), plain) > 0.1, "the ring is drawn while interacting");
    QVERIFY(colourAt(frame, rim(other), plain) > 0.1);
    const quint64 layouts = scene.coarseHoopLayouts();
    QVERIFY(layouts > 0);

    // Moved while interacting: drawn at its new place, the merged mesh rewritten in place.
    const Eigen::Vector3d before = rim(ring);
    model::Pose pose = d.hoop(ring)->pose;
    pose.position.x() += 400;
    d.undoStack().push(new model::MoveHoopCommand(d, ring, pose, 0));
    view.zoomToFit();
    frame = view.grabFramebuffer();
    QVERIFY2(colourAt(frame, rim(ring), plain) > 0.1, "the ring moved");
    QCOMPARE(colourAt(frame, before, plain), 0.0);
    QCOMPARE(scene.coarseHoopLayouts(), layouts);

    // Recoloured: the new colour, in place too.
    const QColor blue(40, 70, 220);
    d.undoStack().push(new model::RecolourHoopCommand(d, other, blue));
    frame = view.grabFramebuffer();
    QVERIFY2(colourAt(frame, rim(other), blue) > 0.1, "the other ring is blue");
    QCOMPARE(colourAt(frame, rim(other), plain), 0.0);
    QVERIFY(colourAt(frame, rim(ring), plain) > 0.1);
    QCOMPARE(scene.coarseHoopLayouts(), layouts);

    // A new hoop is laid out with the others.
    const model::HoopId third = addRing(d, 300, {-400, 0, 300});
    view.zoomToFit();
    frame = view.grabFramebuffer();
    QVERIFY(colourAt(frame, rim(third), plain) > 0.1);
    QCOMPARE(scene.coarseHoopLayouts(), layouts + 1);
}

void TestDocumentScene::fourViewsShareTheirHoopMeshes() {
    model::Document d;
    const model::HoopId a = addRing(d, 300, {0, 0, 300});
    addRing(d, 200, {0, 0, 100});
    views::SelectionModel selection;
    views::ViewLayout layout(d, &selection);
    QCOMPARE(layout.views().size(), 4);
    QCOMPARE(layout.meshes().builds(), quint64(4)); // 2 hoops x (full + coarse), not x 4 views
    model::HoopShape shape = d.hoop(a)->shape;
    shape.curve.width = shape.curve.height = 320;
    d.undoStack().push(new model::EditHoopShapeCommand(d, a, shape));
    QCOMPARE(layout.meshes().builds(), quint64(6)); // the reshaped hoop alone, once
}

void TestDocumentScene::movingAHoopRebuildsOnlyWhatChanged() {
    model::Document d;
    const model::HoopId a = addRing(d, 300, {0, 0, 500});
    const model::HoopId b = addRing(d, 300, {0, 0, 200});
    const model::HoopId c = addRing(d, 300, {600, 0, 200});
    const model::SectorId sa = addSector(d, a, 16);
    const model::SectorId sb = addSector(d, b, 16);
    const model::SectorId sc = addSector(d, c, 16);
    string(d, sa, sb);
    string(d, sb, sc);
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Front"), views::CameraPreset::Front, true);
    views::DocumentScene& scene = view.scene();
    QCOMPARE(scene.hoopMeshBuilds(), quint64(3));
    const quint64 strings = scene.stringingBuilds();

    model::Pose pose = d.hoop(a)->pose;
    pose.position.x() += 40;
    d.undoStack().push(new model::MoveHoopCommand(d, a, pose, 0));
    QCOMPARE(scene.hoopMeshBuilds(), quint64(3));   // moved, not re-swept
    QCOMPARE(scene.stringingBuilds(), strings + 1); // only a-b's strings moved

    model::HoopShape shape = d.hoop(c)->shape;
    shape.curve.width = shape.curve.height = 350;
    d.undoStack().push(new model::EditHoopShapeCommand(d, c, shape));
    QCOMPARE(scene.hoopMeshBuilds(), quint64(4)); // c alone re-swept
    addRing(d, 100, {0, 0, 0});
    QCOMPARE(scene.hoopMeshBuilds(), quint64(5));
}

void TestDocumentScene::pickingFindsHoopsAndStrings() {
    model::Document d;
    const model::HoopId top = addRing(d, 300, {0, 0, 500});
    const model::HoopId bottom = addRing(d, 300, {0, 0, 100});
    const model::StringingId stringing = string(d, addSector(d, top, 12), addSector(d, bottom, 12));
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Front"), views::CameraPreset::Front, true);
    view.resize(500, 500);
    view.setTubesAtRest(false);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.zoomToFit();
    (void)view.grabFramebuffer();

    // The front-most point of the top ring, on its surface.
    const sweep::HoopSolid& solid = d.solid(top);
    const Eigen::Vector3d p =
        d.hoopTransform(top) * solid.evaluate(0.75 * solid.length(), 0.0).position;
    views::PickResult hit = view.pickAt(view.project(p).toPoint());
    QVERIFY(hit.hit);
    QCOMPARE(hit.item, views::SelectionItem::hoop(top));
    QVERIFY(hit.arcLength >= 0.0 && hit.arcLength <= solid.length() + 1e-6);

    // Half way down a string.
    const model::StringSegment& s = d.strings(stringing)[3];
    hit = view.pickAt(view.project(0.5 * (s.a + s.b)).toPoint());
    QVERIFY(hit.hit);
    QCOMPARE(hit.item.kind, views::SelectionItem::Kind::Stringing);
    QVERIFY(hit.stringIndex >= 0);

    // Empty space.
    QVERIFY(!view.pickAt(QPoint(3, 3)).hit);
}

void TestDocumentScene::interactiveDetailIsCoarserAndStillPicks() {
    model::Document d;
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300});
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Top"), views::CameraPreset::Top, true);
    view.resize(400, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage rest = view.grabFramebuffer();
    view.beginInteraction();
    QVERIFY(view.isInteracting());
    QVERIFY(view.scene().isInteractive());
    const QImage moving = view.grabFramebuffer();
    QVERIFY(rest != moving); // another mesh is drawn
    const Eigen::Vector3d onTop =
        d.hoopTransform(hoop) * d.solid(hoop).evaluate(0.0, std::numbers::pi / 2).position;
    const views::PickResult hit = view.pickAt(view.project(onTop).toPoint());
    QVERIFY(hit.hit);
    QCOMPARE(hit.item, views::SelectionItem::hoop(hoop));
    view.endInteraction();
    QTRY_VERIFY(!view.isInteracting());
}

void TestDocumentScene::stereoModes() {
    model::Document d;
    addRing(d, 300, {0, 0, 300});
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Perspective"), views::CameraPreset::Iso,
                          false);
    view.resize(300, 300);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    const QImage mono = view.grabFramebuffer();
    QVERIFY(view.setStereoMode(views::StereoMode::Anaglyph));
    const QImage anaglyph = view.grabFramebuffer();
    QVERIFY(mono != anaglyph);
    QVERIFY(view.setStereoMode(views::StereoMode::SideBySide));
    QVERIFY(view.grabFramebuffer() != mono);
    QString problem;
    // Refused with a reason (the views render offscreen); the mode in force stays.
    QVERIFY(!view.setStereoMode(views::StereoMode::QuadBuffer, &problem));
    QVERIFY(problem.contains(QStringLiteral("stereo")));
    QCOMPARE(view.stereoMode(), views::StereoMode::SideBySide);
    QVERIFY(view.setStereoMode(views::StereoMode::Off));
    QCOMPARE(view.stereoMode(), views::StereoMode::Off);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestDocumentScene test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_document_scene.moc"
