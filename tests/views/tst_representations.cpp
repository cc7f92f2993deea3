// What the scene's representations draw and pick beyond the document itself: the selection
// outline (a colour pair no lit hoop shows), the rotation rings picked in screen space, the tools'
// working plane, and the layout's "frame if small" and camera states.
#include "Builders.h"
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"
#include "views/ViewLayout.h"

#include <QApplication>
#include <QtTest>

#include <limits>

namespace {

model::HoopId addRing(model::Document& d, double diameter, const Eigen::Vector3d& position,
                      const QColor& colour) {
    model::Hoop hoop = testbuild::circle(diameter, position);
    hoop.shape.profile.width = hoop.shape.profile.height = 12.0;
    hoop.colour = colour;
    return testbuild::addHoop(d, hoop);
}

int countNear(const QImage& image, const QRect& region, const QColor& colour, int tolerance) {
    int n = 0;
    const QRect r = region.intersected(image.rect());
    for (int y = r.top(); y <= r.bottom(); ++y)
        for (int x = r.left(); x <= r.right(); ++x) {
            const QRgb p = image.pixel(x, y);
            if (std::abs(qRed(p) - colour.red()) <= tolerance &&
                std::abs(qGreen(p) - colour.green()) <= tolerance &&
                std::abs(qBlue(p) - colour.blue()) <= tolerance)
                ++n;
        }
    return n;
}

QRect screenBox(const views::SceneView& view, const Eigen::Vector3d& centre, double radius) {
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (int c = 0; c < 8; ++c) {
        const Eigen::Vector3d corner =
            centre + radius * Eigen::Vector3d(c & 1 ? 1 : -1, c & 2 ? 1 : -1, c & 4 ? 1 : -1);
        const QPointF p = view.project(corner);
        x0 = std::min(x0, p.x());
        y0 = std::min(y0, p.y());
        x1 = std::max(x1, p.x());
        y1 = std::max(y1, p.y());
    }
    return QRectF(QPointF(x0, y0), QPointF(x1, y1)).toAlignedRect();
}

} // namespace

class TestRepresentations : public QObject {
    Q_OBJECT
private slots:
    void selectedHoopIsOutlinedInAColourNoHoopShows();
    void ringsArePickedInScreenSpace();
    void workingPlaneIsDrawnWhereNotEdgeOn();
    void frameIfSmallAndCameraStates();
};

void TestRepresentations::selectedHoopIsOutlinedInAColourNoHoopShows() {
    model::Document d;
    // Two yellow hoops, the colour the old highlight had; one of them in the outline's orange.
    const QColor yellow(235, 200, 40);
    const model::HoopId a = addRing(d, 300, {-200, 0, 300}, yellow);
    const model::HoopId b = addRing(d, 300, {200, 0, 300}, views::DocumentScene::outlineColour());
    views::SelectionModel selection;
    views::SceneView view(d, &selection, QStringLiteral("Top"), views::CameraPreset::Top, true);
    view.setRenderQuality(views::RenderQuality::Draft); // exact colours: no FXAA over the edges
    view.setTubesAtRest(false);
    view.resize(600, 400);
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.zoomToFit();
    const QImage before = view.grabFramebuffer();
    const QRect regionA = screenBox(view, {-200, 0, 300}, 175);
    const QRect regionB = screenBox(view, {200, 0, 300}, 175);
    const QColor band = views::DocumentScene::outlineColour();
    const QColor edge = views::DocumentScene::outlineEdgeColour();
    // Unselected, neither hoop shows the outline's dark edge, and the yellow one not its band.
    QCOMPARE(countNear(before, regionA, band, 8), 0);
    QCOMPARE(countNear(before, regionA, edge, 8), 0);
    QCOMPARE(countNear(before, regionB, edge, 8), 0);
    const int bandInBBefore = countNear(before, regionB, band, 8);

    selection.select(views::SelectionItem::hoop(a));
    QVERIFY(view.scene().isOutlined(a));
    QVERIFY(!view.scene().isOutlined(b));
    const QImage after = view.grabFramebuffer();
    // The selected hoop: a band and its edge all round (a ring of ~950 px circumference).
    QVERIFY2(countNear(after, regionA, band, 8) > 400,
             qPrintable(QString::number(countNear(after, regionA, band, 8))));
    QVERIFY2(countNear(after, regionA, edge, 8) > 400,
             qPrintable(QString::number(countNear(after, regionA, edge, 8))));
    // The hoop itself keeps its own colour: its top is still yellow.
    const QPoint top = view.project(Eigen::Vector3d(-200, -150, 306)).toPoint();
    const QRgb p = after.pixel(top);
    QVERIFY2(qRed(p) > 170 && std::abs(qGreen(p) - yellow.green()) < 60 && qBlue(p) < 170,
             qPrintable(QColor(p).name()));
    // The unselected orange hoop did not change.
    QCOMPARE(countNear(after, regionB, edge, 8), 0);
    QCOMPARE(countNear(after, regionB, band, 8), bandInBBefore);

    // Deselected: gone; hidden hoops hide their outline too.
    selection.clear();
    QVERIFY(!view.scene().isOutlined(a));
    QCOMPARE(countNear(view.grabFramebuffer(), regionA, edge, 8), 0);
    selection.select(views::SelectionItem::hoop(a));
    view.scene().setHoopVisible(a, false);
    QCOMPARE(countNear(view.grabFramebuffer(), regionA, edge, 8), 0);
}

void TestRepresentations::ringsArePickedInScreenSpace() {
    model::Document d;
    const model::HoopId hoop = addRing(d, 300, {0, 0, 300}, QColor(60, 110, 200));
    views::SelectionModel selection;
    views::SceneView front(d, &selection, QStringLiteral("Front"), views::CameraPreset::Front,
                           true);
    front.resize(500, 500);
    front.show();
    QVERIFY(QTest::qWaitForWindowExposed(&front));
    front.zoomToFit();
    (void)front.grabFramebuffer();
    views::DocumentScene& scene = front.scene();
    const double r = scene.gizmoRadius(hoop);
    const Eigen::Vector3d c(0, 0, 300);
    const QPoint topOfRings = front.project(c + Eigen::Vector3d(0, 0, r)).toPoint();
    QVERIFY(!front.pickGizmoAt(topOfRings).hit); // hidden rings are not picked

    scene.setRotationGizmosVisible(true);
    (void)front.grabFramebuffer();
    // The top of the green (local y) ring, seen whole from the front: the red (x) ring, seen
    // edge-on as a vertical line, ends at the same pixel, but the green one is meant.
    for (const QPoint& offset : {QPoint(0, 0), QPoint(3, -2), QPoint(-4, 3)}) {
        const views::PickResult pick = front.pickGizmoAt(topOfRings + offset);
        QVERIFY(pick.hit);
        QCOMPARE(pick.item, views::SelectionItem::hoop(hoop));
        QCOMPARE(pick.gizmoAxis, 1);
    }
    // pickAt takes the ring first too.
    QCOMPARE(front.pickAt(topOfRings).gizmoAxis, 1);
    // Half way up the red ring's line, far from the green circle: the red ring, though edge-on.
    const views::PickResult red =
        front.pickGizmoAt(front.project(c + Eigen::Vector3d(0, 0, 0.5 * r)).toPoint());
    QVERIFY(red.hit);
    QCOMPARE(red.gizmoAxis, 0);
    // The right end of the blue (z) ring's horizontal line is on the green circle too: green.
    QCOMPARE(front.pickGizmoAt(front.project(c + Eigen::Vector3d(r, 0, 0)).toPoint()).gizmoAxis, 1);
    // Nowhere near a ring.
    QVERIFY(
        !front.pickGizmoAt(front.project(c + Eigen::Vector3d(0.7 * r, 0, 0.2 * r)).toPoint()).hit);

    // Hover highlight: set, read back, cleared when the rings are hidden.
    scene.setGizmoHover(hoop, 1);
    QCOMPARE(scene.gizmoHoverHoop(), hoop);
    QCOMPARE(scene.gizmoHoverAxis(), 1);
    scene.setGizmoHover(hoop, 7);
    QCOMPARE(scene.gizmoHoverAxis(), -1);
    scene.setGizmoHover(hoop, 2);
    scene.setRotationGizmosVisible(false);
    QCOMPARE(scene.gizmoHoverAxis(), -1);
}

void TestRepresentations::workingPlaneIsDrawnWhereNotEdgeOn() {
    model::Document d;
    addRing(d, 300, {0, 0, 300}, QColor(60, 110, 200));
    views::SelectionModel selection;
    views::ViewLayout layout(d, &selection);
    layout.resize(800, 600);
    layout.show();
    QVERIFY(QTest::qWaitForWindowExposed(&layout));
    views::SceneView* top = layout.views()[1];
    top->zoomToFit();
    const QImage before = top->grabFramebuffer();
    const QColor planeColour = QColor::fromRgbF(0.2f, 0.5f, 0.85f);
    layout.showWorkingPlane(150.0);
    QVERIFY(layout.views()[0]->workingPlaneDrawn()); // perspective
    QVERIFY(top->workingPlaneDrawn());
    QVERIFY(!layout.views()[2]->workingPlaneDrawn()); // front: edge-on
    QVERIFY(!layout.views()[3]->workingPlaneDrawn()); // side: edge-on
    QCOMPARE(top->workingPlaneHeight(), 150.0);
    QVERIFY(top->workingPlaneHalfSize() >= 300.0);
    const QImage shown = top->grabFramebuffer();
    QVERIFY2(countNear(shown, shown.rect(), planeColour, 10) >
                 countNear(before, before.rect(), planeColour, 10) + 200,
             "the working plane's grid is not drawn in the top view");
    layout.showWorkingPlane(std::numeric_limits<double>::quiet_NaN()); // ignored
    QCOMPARE(top->workingPlaneHeight(), 150.0);
    layout.hideWorkingPlane();
    QVERIFY(!top->workingPlaneShown());
    QVERIFY(!layout.views()[0]->workingPlaneDrawn());
    QCOMPARE(countNear(top->grabFramebuffer(), shown.rect(), planeColour, 10),
             countNear(before, before.rect(), planeColour, 10));
}

void TestRepresentations::frameIfSmallAndCameraStates() {
    model::Document d;
    addRing(d, 1500, {0, 0, 800}, QColor(60, 110, 200));
    views::SelectionModel selection;
    views::ViewLayout layout(d, &selection);
    layout.resize(800, 600);
    layout.show();
    QVERIFY(QTest::qWaitForWindowExposed(&layout));
    for (views::SceneView* view : layout.views())
        (void)view->grabFramebuffer();
    layout.zoomAllToFit();
    const std::vector<views::CameraState> saved = layout.cameraStates();
    QCOMPARE(saved.size(), size_t(4));

    views::SceneView* active = layout.activeView();
    // A big box is left as it is.
    QVERIFY(!layout.frameIfSmall(
        Eigen::AlignedBox3d(Eigen::Vector3d(-700, -700, 100), Eigen::Vector3d(700, 700, 1500))));
    QVERIFY((active->cameraState().position - saved[0].position).norm() < 1e-9);
    // A 10 mm box far smaller than a tenth of the view is framed, in the active view only.
    const Eigen::AlignedBox3d small(Eigen::Vector3d(745, -5, 795), Eigen::Vector3d(755, 5, 805));
    QVERIFY(layout.frameIfSmall(small));
    const QPointF a = active->project(small.min());
    const QPointF b = active->project(small.max());
    QVERIFY(std::hypot(a.x() - b.x(), a.y() - b.y()) > 0.1 * active->height());
    QVERIFY((layout.views()[1]->cameraState().position - saved[1].position).norm() < 1e-9);
    QVERIFY(!layout.frameIfSmall(Eigen::AlignedBox3d())); // empty: nothing

    // Presentation mode leaves: the saved cameras come back.
    for (views::SceneView* view : layout.views())
        view->orbit(30.0);
    layout.setCameraStates(saved);
    const std::vector<views::CameraState> restored = layout.cameraStates();
    for (size_t i = 0; i < saved.size(); ++i) {
        QVERIFY((restored[i].position - saved[i].position).norm() < 1e-6);
        QVERIFY((restored[i].focalPoint - saved[i].focalPoint).norm() < 1e-6);
        QVERIFY((restored[i].viewUp - saved[i].viewUp).norm() < 1e-6);
        QCOMPARE(restored[i].parallel, saved[i].parallel);
    }
    layout.setCameraStates({}); // the wrong length: ignored
    QVERIFY((layout.cameraStates()[0].position - saved[0].position).norm() < 1e-6);
}

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestRepresentations test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_representations.moc"
