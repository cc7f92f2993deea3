// bench_views: how fast the editor's viewport is on the large example (≥ 3,000 strings) at
// 1280x800 without anti-aliasing: the median frame time while orbiting (strings as lines, as
// while interacting), and the time from moving one hoop to the updated frame. The anchor, in the
// same run: the same strings as plain lines in a bare offscreen VTK render window.
// Prints key=value lines; the headline orbit_frame_ms last.
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/DocumentScene.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include <vtkActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>

#include <QApplication>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>

#include <algorithm>
#include <cstdio>
#include <vector>

namespace {

double median(std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.empty() ? 0.0 : v[v.size() / 2];
}

// One synchronous frame of the widget, finished on the GPU side too.
double frameMs(views::SceneView& view) {
    QElapsedTimer t;
    t.start();
    view.renderNow();
    return t.nsecsElapsed() / 1e6;
}

// Median frame time of a bare offscreen 1280x800 VTK window orbiting `renderer`'s content.
double medianOrbitFrameMs(vtkRenderer* renderer, int frames) {
    vtkNew<vtkRenderWindow> window;
    window->SetOffScreenRendering(1);
    window->SetMultiSamples(0);
    window->SetSize(1280, 800);
    window->AddRenderer(renderer);
    renderer->ResetCamera();
    window->Render();
    std::vector<double> times;
    for (int i = 0; i < frames; ++i) {
        renderer->GetActiveCamera()->Azimuth(2.0);
        QElapsedTimer t;
        t.start();
        window->Render();
        window->WaitForCompletion();
        times.push_back(t.nsecsElapsed() / 1e6);
    }
    window->Finalize();
    return median(times);
}

// The strings as plain lines in a bare offscreen render window, split over `actorCount` actors.
double anchorPlainLines(const model::Document& document, int frames, int actorCount = 1) {
    std::vector<std::pair<model::Vec3, model::Vec3>> segments;
    for (const model::Stringing& s : document.stringings())
        for (const model::StringSegment& seg : document.strings(s.id))
            segments.emplace_back(seg.a, seg.b);
    vtkNew<vtkRenderer> renderer;
    for (int part = 0; part < actorCount; ++part) {
        vtkNew<vtkPoints> points;
        vtkNew<vtkCellArray> lines;
        const size_t from = segments.size() * part / actorCount;
        const size_t to = segments.size() * (part + 1) / actorCount;
        for (size_t i = from; i < to; ++i) {
            const vtkIdType a = points->InsertNextPoint(segments[i].first.data());
            const vtkIdType b = points->InsertNextPoint(segments[i].second.data());
            lines->InsertNextCell({a, b});
        }
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        poly->SetLines(lines);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        renderer->AddActor(actor);
    }
    return medianOrbitFrameMs(renderer, frames);
}

// The hoop meshes alone, one actor each, in a bare offscreen render window (diagnostic).
double anchorHoopMeshes(const model::Document& document, int frames) {
    vtkNew<vtkRenderer> renderer;
    for (const model::Hoop& hoop : document.hoops()) {
        const sweep::TriangleMesh& mesh = document.solid(hoop.id).mesh();
        const Eigen::Isometry3d pose = document.hoopTransform(hoop.id);
        vtkNew<vtkPoints> points;
        for (size_t i = 0; i < mesh.vertexCount(); ++i) {
            const Eigen::Vector3d p =
                pose * Eigen::Vector3d(mesh.positions[3 * i], mesh.positions[3 * i + 1],
                                       mesh.positions[3 * i + 2]);
            points->InsertNextPoint(p.data());
        }
        vtkNew<vtkCellArray> polys;
        for (size_t t = 0; t < mesh.triangleCount(); ++t)
            polys->InsertNextCell({vtkIdType(mesh.indices[3 * t]),
                                   vtkIdType(mesh.indices[3 * t + 1]),
                                   vtkIdType(mesh.indices[3 * t + 2])});
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        poly->SetPolys(polys);
        vtkNew<vtkPolyDataMapper> mapper;
        mapper->SetInputData(poly);
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        renderer->AddActor(actor);
    }
    return medianOrbitFrameMs(renderer, frames);
}

} // namespace

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    const bool smoke = app.arguments().contains(QStringLiteral("--smoke"));
    const int frames = smoke ? 3 : 60;
    QString file = QStringLiteral(STRINGSCULPT_SOURCE_DIR_DEFAULT) +
                   QStringLiteral("/resources/examples/large.sculpt");
    for (const QString& arg : app.arguments().mid(1))
        if (!arg.startsWith(QLatin1String("--")))
            file = arg;

    model::Document document;
    QString error;
    if (!document.load(file, &error)) {
        std::fprintf(stderr, "bench_views: cannot load %s: %s\n", qPrintable(file),
                     qPrintable(error));
        return 2;
    }
    views::SelectionModel selection;
    views::SceneView view(document, &selection, QStringLiteral("Perspective"),
                          views::CameraPreset::Iso, false);
    view.setTubesAtRest(false); // strings as lines, as while the user orbits
    if (app.arguments().contains(QStringLiteral("--no-hoops")))
        for (const model::Hoop& h : document.hoops())
            view.scene().setHoopVisible(h.id, false);
    if (app.arguments().contains(QStringLiteral("--no-shadows")))
        view.scene().setShadowsVisible(false);
    view.resize(1280, 800);
    view.show();
    for (int i = 0; i < 100 && view.frameCount() == 0; ++i)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    view.zoomToFit();
    frameMs(view); // warm-up: uploads the full geometry
    std::vector<double> rest;
    for (int i = 0; i < std::max(3, frames / 10); ++i) {
        view.orbit(2.0);
        rest.push_back(frameMs(view));
    }
    // Orbiting and dragging draw as the editor does meanwhile: lines and coarse hoops.
    view.beginInteraction();
    frameMs(view); // warm-up: uploads the coarse geometry

    std::vector<double> orbit;
    for (int i = 0; i < frames; ++i) {
        view.orbit(2.0);
        orbit.push_back(frameMs(view));
    }

    // Move one hoop: the document updates its derived strings, the scene its actors, one frame.
    std::vector<double> moves;
    const model::HoopId hoop = document.hoops().front().id;
    for (int i = 0; i < std::max(3, frames / 4); ++i) {
        model::Pose pose = document.hoop(hoop)->pose;
        pose.position.x() += (i % 2 ? -5.0 : 5.0);
        QElapsedTimer t;
        t.start();
        document.undoStack().push(new model::MoveHoopCommand(document, hoop, pose, quint64(i + 1)));
        frameMs(view);
        moves.push_back(t.nsecsElapsed() / 1e6);
    }
    const double anchor = anchorPlainLines(document, frames);

    std::printf("file=%s\n", qPrintable(file));
    std::printf("hoops=%zu\n", document.hoops().size());
    std::printf("strings=%d\n", document.stringCount());
    std::printf("size=1280x800\nmultisamples=0\n");
    std::printf("anchor_plain_vtk_lines_frame_ms=%.2f\n", anchor);
    if (app.arguments().contains(QStringLiteral("--diagnose")))
        std::printf("diagnostic_bare_vtk_hoop_meshes_ms=%.2f\n",
                    anchorHoopMeshes(document, frames));
    if (app.arguments().contains(QStringLiteral("--actor-cost")))
        std::printf("experiment_200_actors_same_lines_ms=%.2f\n",
                    anchorPlainLines(document, frames, 200));
    std::printf("rest_frame_full_detail_ms=%.2f\n", median(rest));
    std::printf("move_hoop_to_frame_ms=%.2f\n", median(moves));
    std::printf("frames_rendered=%llu\n", static_cast<unsigned long long>(view.frameCount()));
    std::printf("orbit_frame_ms=%.2f\n", median(orbit));
    return 0;
}
