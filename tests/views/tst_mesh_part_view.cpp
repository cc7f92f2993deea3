// A document with an imported mesh part, drawn: pixels of the part's colour appear at rest, while
// interacting (the same mesh) and in the offscreen renderer; clicking it picks the part; its
// shadow darkens the ground beneath it; a recolour repaints it.
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "model/commands/ImportMeshPartCommand.h"
#include "views/HoopMeshCache.h"
#include "views/OffscreenRenderer.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <QApplication>
#include <QTemporaryDir>
#include <QtTest>

#include <vtkDataArray.h>
#include <vtkPointData.h>
#include <vtkPolyData.h>

#include <cmath>
#include <numbers>

namespace {

sweep::TriangleMesh boxMesh(double a, double b, double c) {
    sweep::TriangleMesh m;
    for (int i = 0; i < 8; ++i) {
        m.positions.push_back(float((i & 1) ? a : 0.0));
        m.positions.push_back(float((i & 2) ? b : 0.0));
        m.positions.push_back(float((i & 4) ? c : 0.0));
    }
    m.indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                 2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
    return m;
}

/// Pixels that are clearly red (the part's colour under lighting) or clearly green.
int countPixels(const QImage& image, bool red) {
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x) {
            const QColor c = image.pixelColor(x, y);
            const int main = red ? c.red() : c.green(),
                      other = red ? std::max(c.green(), c.blue()) : std::max(c.red(), c.blue());
            if (main > 90 && main > 2 * other + 30)
                ++n;
        }
    return n;
}

model::HoopId importPart(model::Document& d, double height = 300) {
    model::MeshPartOptions options;
    options.name = "Block";
    options.colour = QColor(255, 0, 0);
    options.position = Eigen::Vector3d(0, 0, height);
    auto* command = new model::ImportMeshPartCommand(d, boxMesh(120, 80, 60), options);
    const model::HoopId id = command->hoopId();
    d.undoStack().push(command);
    return id;
}

} // namespace

/// A welded torus grid (major radius R, minor r), outward triangles, no normals.
sweep::TriangleMesh torusMesh(int n, int m, double R, double r) {
    sweep::TriangleMesh t;
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            const double u = 2 * std::numbers::pi * i / n, v = 2 * std::numbers::pi * j / m;
            t.positions.push_back(float((R + r * std::cos(v)) * std::cos(u)));
            t.positions.push_back(float((R + r * std::cos(v)) * std::sin(u)));
            t.positions.push_back(float(r * std::sin(v)));
        }
    auto at = [n, m](int i, int j) { return std::uint32_t(((i + n) % n) * m + (j + m) % m); };
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < m; ++j) {
            t.indices.insert(t.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
            t.indices.insert(t.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
        }
    return t;
}

class TestMeshPartView : public QObject {
    Q_OBJECT
private slots:
    void meshPartsGetCreaseNormals() {
        // Mesh parts come without normals (a .sculpt file keeps positions and triangles): the
        // drawn mesh gets normals split at creases — a block keeps its edges sharp (every normal
        // along an axis, 4 points per face), a torus is smooth (no point split, normals radial
        // from the tube's centre circle) — and the triangles keep their order for picking.
        model::Document d;
        const model::HoopId block = importPart(d);
        model::MeshPartOptions options;
        options.name = "Ring";
        options.centre = false;
        auto* command =
            new model::ImportMeshPartCommand(d, torusMesh(48, 24, 100.0, 30.0), options);
        const model::HoopId ring = command->hoopId();
        d.undoStack().push(command);
        views::HoopMeshCache cache(d);

        vtkPolyData* b = cache.fullMesh(block);
        QVERIFY(b && b->GetPointData()->GetNormals());
        QCOMPARE(b->GetNumberOfCells(), vtkIdType(12));
        QCOMPARE(b->GetNumberOfPoints(), vtkIdType(24));
        vtkDataArray* bn = b->GetPointData()->GetNormals();
        for (vtkIdType p = 0; p < bn->GetNumberOfTuples(); ++p) {
            double n[3];
            bn->GetTuple(p, n);
            const double largest = std::max({std::abs(n[0]), std::abs(n[1]), std::abs(n[2])});
            QVERIFY2(
                std::abs(largest - 1.0) < 1e-5,
                qPrintable(
                    QStringLiteral("point %1: %2 %3 %4").arg(p).arg(n[0]).arg(n[1]).arg(n[2])));
        }

        vtkPolyData* t = cache.fullMesh(ring);
        QVERIFY(t && t->GetPointData()->GetNormals());
        QCOMPARE(t->GetNumberOfPoints(), vtkIdType(48 * 24));
        QCOMPARE(t->GetNumberOfCells(), vtkIdType(2 * 48 * 24));
        const sweep::TriangleMesh& model = d.solid(ring).mesh();
        vtkDataArray* tn = t->GetPointData()->GetNormals();
        for (vtkIdType p = 0; p < t->GetNumberOfPoints(); ++p) {
            double x[3], n[3];
            t->GetPoint(p, x);
            tn->GetTuple(p, n);
            const Eigen::Vector3d pos(x[0], x[1], x[2]);
            Eigen::Vector3d centre(pos.x(), pos.y(), 0.0);
            centre = centre.normalized() * 100.0;
            const Eigen::Vector3d radial = (pos - centre).normalized();
            QVERIFY2(radial.dot(Eigen::Vector3d(n[0], n[1], n[2])) > 0.99,
                     qPrintable(QString::number(p)));
        }
        // Cell k is still the model's triangle k (picking maps cells to the model mesh).
        for (vtkIdType c : {vtkIdType(0), vtkIdType(777), t->GetNumberOfCells() - 1}) {
            const vtkIdType* ids = nullptr;
            vtkIdType count = 0;
            t->GetCellPoints(c, count, ids);
            QCOMPARE(count, vtkIdType(3));
            for (int k = 0; k < 3; ++k) {
                const std::uint32_t v = model.indices[std::size_t(3 * c + k)];
                double x[3];
                t->GetPoint(ids[k], x);
                QVERIFY(std::abs(x[0] - model.positions[3 * v]) < 1e-4 &&
                        std::abs(x[2] - model.positions[3 * v + 2]) < 1e-4);
            }
        }
    }
    void drawnPickedAndShadowed() {
        model::Document d;
        const model::HoopId id = importPart(d);
        QVERIFY(d.hoop(id));
        views::SelectionModel selection;
        views::SceneView view(d, &selection, QStringLiteral("Perspective"),
                              views::CameraPreset::Iso, false);
        view.resize(400, 400);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.zoomToFit();
        const QImage rest = view.grabFramebuffer();
        const int red = countPixels(rest, true);
        QVERIFY2(red > 2000, qPrintable(QString::number(red)));

        // Picking: the part's centre projected into the view.
        const views::PickResult hit =
            view.pickAt(view.project(Eigen::Vector3d(0, 0, 300)).toPoint());
        QVERIFY(hit.hit);
        QCOMPARE(hit.item, views::SelectionItem::hoop(id));

        // Interacting: the same mesh, still red, still picks.
        view.beginInteraction();
        const QImage moving = view.grabFramebuffer();
        QVERIFY(countPixels(moving, true) > 2000);
        QCOMPARE(view.pickAt(view.project(Eigen::Vector3d(0, 0, 300)).toPoint()).item,
                 views::SelectionItem::hoop(id));
        view.endInteraction();
        QTRY_VERIFY(!view.isInteracting());

        // Recolour: green now, no red left.
        d.undoStack().push(new model::RecolourHoopCommand(d, id, QColor(0, 255, 0)));
        const QImage green = view.grabFramebuffer();
        QVERIFY(countPixels(green, false) > 2000);
        QVERIFY(countPixels(green, true) < 50);
    }

    void shadowOnTheGround() {
        // A part hovering 100 mm up: its shadow (projected straight down) darkens the ground
        // below it, and is gone once the part is moved far away.
        model::Document d;
        const model::HoopId id = importPart(d, 100);
        views::SelectionModel selection;
        views::SceneView view(d, &selection, QStringLiteral("Perspective"),
                              views::CameraPreset::Iso, false);
        view.resize(400, 400);
        view.show();
        QVERIFY(QTest::qWaitForWindowExposed(&view));
        view.zoomToFit();
        const QImage withPart = view.grabFramebuffer();
        model::Pose away;
        away.position = Eigen::Vector3d(5000, 5000, 100);
        d.undoStack().push(new model::MoveHoopCommand(d, id, away, 0));
        QCOMPARE(d.hoop(id)->pose.position, away.position);
        const QImage without = view.grabFramebuffer();
        // Ground points under the part's near half: darker with the part above them than without.
        int darker = 0, seen = 0;
        for (double x = -50; x <= 50; x += 10)
            for (double y = -30; y <= 30; y += 10) {
                const QPoint p = view.project(Eigen::Vector3d(x, y, 0)).toPoint();
                if (!withPart.rect().contains(p))
                    continue;
                ++seen;
                if (qGray(withPart.pixel(p)) + 20 < qGray(without.pixel(p)))
                    ++darker;
            }
        QVERIFY(seen >= 20);
        QVERIFY2(
            darker >= 5,
            qPrintable(QStringLiteral("%1 of %2 ground points in shadow").arg(darker).arg(seen)));
    }

    void offscreenRenderShowsThePart() {
        model::Document d;
        importPart(d);
        QTemporaryDir dir;
        views::OffscreenRenderRequest request;
        request.outputPng = dir.filePath("part.png");
        request.size = QSize(320, 240);
        request.document = &d;
        QString error;
        QVERIFY2(views::renderToPng(request, &error), qPrintable(error));
        const QImage image(request.outputPng);
        QVERIFY(!image.isNull());
        QVERIFY(countPixels(image, true) > 1000);
    }
};

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    TestMeshPartView test;
    return QTest::qExec(&test, argc, argv);
}

#include "tst_mesh_part_view.moc"
