// bench_views: how fast the editor's viewport is on the large example (≥ 3,000 strings) and on
// the stress sculpture (1,000 hoops, 100,000 strings; tests/stress/stress_sculpt.cpp makes it) at
// 1280x800 without anti-aliasing: the median frame at rest (full detail, strings at their true
// diameter, as the editor shows them), the median frame while orbiting (coarse hoops, as while
// interacting), and the time from moving one hoop to the updated frame. The anchor, in the same
// run: the same strings as plain lines in a bare offscreen VTK render window (the physical limit:
// one draw of the vertex buffer). Prints key=value lines; the headline orbit_vs_anchor last.
#include "model/Document.h"
#include "model/commands/HoopCommands.h"
#include "views/DocumentScene.h"
#include "views/RenderQuality.h"
#include "views/SceneView.h"
#include "views/Selection.h"
#include "views/SurfaceFormat.h"

#include "StringLineMapper.h" // views/src: the strings' mapper, for the --mapper-cost experiment

#include <vtkActor.h>
#include <vtkActor2D.h>
#include <vtkAxesActor.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkFloatArray.h>
#include <vtkNew.h>
#include <vtkPointData.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkPropCollection.h>
#include <vtkProperty.h>
#include <vtkRenderWindow.h>
#include <vtkRenderer.h>
#include <vtkUnsignedCharArray.h>

#include <QApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QProcess>
#include <QTemporaryDir>

#include <sys/resource.h>

#include <algorithm>
#include <array>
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

double cpuSeconds() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return double(usage.ru_utime.tv_sec + usage.ru_stime.tv_sec) +
           1e-6 * double(usage.ru_utime.tv_usec + usage.ru_stime.tv_usec);
}

// The strings in one actor in a bare window, drawn by the strings' own mapper with the given
// radius (mm) and least half width (px): what the shader-expanded strips cost over plain lines.
// Prints the median frame and the CPU time per frame (all threads: robust on a loaded machine).
void mapperCost(const model::Document& document, int frames) {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    for (const model::Stringing& s : document.stringings())
        for (const model::StringSegment& seg : document.strings(s.id)) {
            const vtkIdType a = points->InsertNextPoint(seg.a.data());
            const vtkIdType b = points->InsertNextPoint(seg.b.data());
            lines->InsertNextCell({a, b});
        }
    struct Variant {
        const char* name;
        bool stringMapper;
        float radius, least;
    };
    for (const Variant& v : {Variant{"plain_lines", false, 0, 0},
                             Variant{"string_mapper_true_0.3mm", true, 0.3f, 0.175f},
                             Variant{"string_mapper_hairline", true, 0.0f, 0.5f},
                             Variant{"string_mapper_3px", true, 0.0f, 1.5f}}) {
        vtkNew<vtkPolyData> poly;
        poly->SetPoints(points);
        poly->SetLines(lines);
        vtkNew<vtkFloatArray> widths;
        widths->SetName(views::detail::StringLineMapper::widthArrayName());
        widths->SetNumberOfComponents(2);
        widths->SetNumberOfTuples(points->GetNumberOfPoints());
        vtkNew<vtkUnsignedCharArray> colours;
        colours->SetNumberOfComponents(3);
        colours->SetNumberOfTuples(points->GetNumberOfPoints());
        for (vtkIdType i = 0; i < points->GetNumberOfPoints(); ++i) {
            widths->SetTypedComponent(i, 0, v.radius);
            widths->SetTypedComponent(i, 1, v.least);
            for (int c = 0; c < 3; ++c)
                colours->SetTypedComponent(i, c, 60);
        }
        poly->GetPointData()->AddArray(widths);
        poly->GetPointData()->SetScalars(colours);
        vtkSmartPointer<vtkPolyDataMapper> mapper =
            v.stringMapper ? vtkSmartPointer<vtkPolyDataMapper>(
                                 vtkSmartPointer<views::detail::StringLineMapper>::New())
                           : vtkSmartPointer<vtkPolyDataMapper>::New();
        mapper->SetInputData(poly);
        mapper->SetColorModeToDirectScalars();
        vtkNew<vtkActor> actor;
        actor->SetMapper(mapper);
        actor->GetProperty()->LightingOff();
        vtkNew<vtkRenderer> renderer;
        renderer->AddActor(actor);
        const double cpu0 = cpuSeconds();
        const double ms = medianOrbitFrameMs(renderer, frames);
        const double cpuMs = 1000.0 * (cpuSeconds() - cpu0) / (frames + 1);
        std::printf("experiment_%s_frame_ms=%.2f\nexperiment_%s_cpu_ms_per_frame=%.2f\n", v.name,
                    ms, v.name, cpuMs);
    }
    // Six small actors of 2.5 px lines (the hooks' width): VTK draws them with its wide-line
    // geometry shader.
    for (float width : {1.0f, 2.5f}) {
        vtkNew<vtkRenderer> renderer;
        for (int k = 0; k < 6; ++k) {
            vtkNew<vtkPoints> p;
            vtkNew<vtkCellArray> l;
            for (int i = 0; i < 4; ++i) {
                const vtkIdType a = p->InsertNextPoint(100.0 * k, 10.0 * i, 0);
                const vtkIdType b = p->InsertNextPoint(100.0 * k + 50, 10.0 * i, 300);
                l->InsertNextCell({a, b});
            }
            vtkNew<vtkPolyData> poly;
            poly->SetPoints(p);
            poly->SetLines(l);
            vtkNew<vtkPolyDataMapper> mapper;
            mapper->SetInputData(poly);
            vtkNew<vtkActor> actor;
            actor->SetMapper(mapper);
            actor->GetProperty()->SetLineWidth(width);
            renderer->AddActor(actor);
        }
        const double cpu0 = cpuSeconds();
        const double ms = medianOrbitFrameMs(renderer, frames);
        std::printf("experiment_6_actors_lines_%.1fpx_frame_ms=%.2f cpu_ms_per_frame=%.2f\n", width,
                    ms, 1000.0 * (cpuSeconds() - cpu0) / (frames + 1));
    }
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

struct Figures {
    double anchor = 0, rest = 0, orbit = 0, move = 0;
    double orbitCpu = 0, anchorCpu = 0; // CPU ms per frame, all threads (diagnostic)
    unsigned long long frames = 0;
};

// The editor's perspective view of `document` at 1280x800: rest, orbit and move frames, and the
// plain-lines anchor of the same strings, all in this run.
Figures measureView(model::Document& document, const QStringList& args, int frames) {
    views::SelectionModel selection;
    views::SceneView view(document, &selection, QStringLiteral("Perspective"),
                          views::CameraPreset::Iso, false);
    view.setTubesAtRest(true); // as the editor shows strings (the default): true diameter
    if (args.contains(QStringLiteral("--no-hoops")))
        for (const model::Hoop& h : document.hoops())
            view.scene().setHoopVisible(h.id, false);
    if (args.contains(QStringLiteral("--no-shadows")))
        view.scene().setShadowsVisible(false);
    // Diagnostics: without the decorations (axes, the view's title), to see what they cost.
    if (args.contains(QStringLiteral("--no-decorations"))) {
        vtkPropCollection* props = view.renderer()->GetViewProps();
        props->InitTraversal();
        while (vtkProp* prop = props->GetNextProp())
            if (vtkAxesActor::SafeDownCast(prop) || vtkActor2D::SafeDownCast(prop))
                prop->SetVisibility(false);
    }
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
    // Orbiting and dragging draw as the editor does meanwhile: coarse hoops.
    view.beginInteraction();
    frameMs(view); // warm-up: uploads the coarse geometry
    // Diagnostics: --hide=CLASS hides the actors whose mapper is a CLASS (e.g. StringLineMapper),
    // --hide=lwW those with line width W (after the switch to coarse hoops, which sets their
    // visibility).
    for (const QString& arg : args)
        if (arg.startsWith(QLatin1String("--hide="))) {
            const QByteArray name = arg.mid(7).toLatin1();
            vtkPropCollection* props = view.renderer()->GetViewProps();
            props->InitTraversal();
            while (vtkProp* prop = props->GetNextProp())
                if (auto* actor = vtkActor::SafeDownCast(prop))
                    if (actor->GetMapper() &&
                        (name == actor->GetMapper()->GetClassName() ||
                         (name.startsWith("lw") &&
                          actor->GetProperty()->GetLineWidth() == name.mid(2).toFloat())))
                        actor->SetVisibility(false);
        }

    std::vector<double> orbit;
    const double cpu0 = cpuSeconds();
    for (int i = 0; i < frames; ++i) {
        view.orbit(2.0);
        orbit.push_back(frameMs(view));
    }
    const double orbitCpuMs = 1000.0 * (cpuSeconds() - cpu0) / std::max(1, frames);

    // Diagnostics: what each visible actor's mapper took to draw in the last frame (GL timer).
    if (args.contains(QStringLiteral("--prop-times"))) {
        vtkPropCollection* props = view.renderer()->GetViewProps();
        props->InitTraversal();
        while (vtkProp* prop = props->GetNextProp()) {
            auto* actor = vtkActor::SafeDownCast(prop);
            if (!actor || !actor->GetVisibility() || !actor->GetMapper())
                continue;
            vtkDataSet* input = actor->GetMapper()->GetInput();
            std::printf("diagnostic_prop %s cells=%lld lw=%.1f ps=%.1f draw_ms=%.3f\n",
                        actor->GetMapper()->GetClassName(),
                        input ? (long long)input->GetNumberOfCells() : -1LL,
                        actor->GetProperty()->GetLineWidth(), actor->GetProperty()->GetPointSize(),
                        1000.0 * actor->GetMapper()->GetTimeToDraw());
        }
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
    Figures f;
    f.rest = median(rest);
    f.orbit = median(orbit);
    f.move = median(moves);
    f.frames = static_cast<unsigned long long>(view.frameCount());
    f.orbitCpu = orbitCpuMs;
    const double cpu1 = cpuSeconds();
    f.anchor = anchorPlainLines(document, frames);
    f.anchorCpu = 1000.0 * (cpuSeconds() - cpu1) / (frames + 1);
    return f;
}

// The stress sculpture, written by stress_sculpt (built beside this benchmark) into `dir`.
QString generateStress(const QString& dir, bool smoke) {
    const QString tool = QCoreApplication::applicationDirPath() + QStringLiteral("/stress_sculpt");
    const QString file = dir + QStringLiteral("/stress.sculpt");
    QStringList args{QStringLiteral("--generate"), file};
    if (smoke) // a tenth of it: the smoke run only checks that the step works
        args << QStringLiteral("--hoops") << QStringLiteral("100") << QStringLiteral("--strings")
             << QStringLiteral("10000");
    QProcess process;
    process.start(tool, args);
    if (!process.waitForFinished(300000) || process.exitStatus() != QProcess::NormalExit ||
        process.exitCode() != 0) {
        std::fprintf(stderr, "bench_views: %s could not generate the stress sculpture: %s\n",
                     qPrintable(tool), qPrintable(QString::fromLocal8Bit(process.readAll())));
        return QString();
    }
    return file;
}

// Issue #22 (render quality): the median frame of the editor's view at rest at draft quality,
// edit quality (FXAA) and presentation quality (shadow map, SSAO, FXAA), 1280x800, one camera
// path.
std::array<double, 3> renderQualityFrameMs(model::Document& document, int frames) {
    views::SelectionModel selection;
    views::SceneView view(document, &selection, QStringLiteral("Perspective"),
                          views::CameraPreset::Iso, false);
    view.resize(1280, 800);
    view.show();
    for (int i = 0; i < 100 && view.frameCount() == 0; ++i)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    view.zoomToFit();
    std::array<double, 3> result{};
    size_t k = 0;
    for (views::RenderQuality q : {views::RenderQuality::Draft, views::RenderQuality::Edit,
                                   views::RenderQuality::Presentation}) {
        view.setRenderQuality(q);
        frameMs(view); // warm-up: shaders, the shadow map
        std::vector<double> times;
        for (int i = 0; i < std::max(3, frames / 4); ++i) {
            view.orbit(2.0);
            times.push_back(frameMs(view));
        }
        result[k++] = median(times);
    }
    return result;
}

} // namespace

int main(int argc, char** argv) {
    views::installDefaultSurfaceFormat();
    QApplication app(argc, argv);
    const QStringList args = app.arguments();
    const bool smoke = args.contains(QStringLiteral("--smoke"));
    const int frames = smoke ? 3 : 60;
    QString file = QStringLiteral(STRINGSCULPT_SOURCE_DIR_DEFAULT) +
                   QStringLiteral("/resources/examples/large.sculpt");
    for (const QString& arg : args.mid(1))
        if (!arg.startsWith(QLatin1String("--")))
            file = arg;

    model::Document document;
    QString error;
    if (!document.load(file, &error)) {
        std::fprintf(stderr, "bench_views: cannot load %s: %s\n", qPrintable(file),
                     qPrintable(error));
        return 2;
    }
    const Figures large = measureView(document, args, frames);

    std::printf("file=%s\n", qPrintable(file));
    std::printf("hoops=%zu\n", document.hoops().size());
    std::printf("strings=%d\n", document.stringCount());
    std::printf("size=1280x800\nmultisamples=0\n");
    std::printf("anchor_plain_vtk_lines_frame_ms=%.2f\n", large.anchor);
    if (args.contains(QStringLiteral("--diagnose")))
        std::printf("diagnostic_bare_vtk_hoop_meshes_ms=%.2f\n",
                    anchorHoopMeshes(document, frames));
    if (args.contains(QStringLiteral("--mapper-cost")))
        mapperCost(document, frames);
    if (args.contains(QStringLiteral("--actor-cost")))
        std::printf("experiment_200_actors_same_lines_ms=%.2f\n",
                    anchorPlainLines(document, frames, 200));
    std::printf("rest_frame_full_detail_ms=%.2f\n", large.rest);
    std::printf("move_hoop_to_frame_ms=%.2f\n", large.move);
    std::printf("frames_rendered=%llu\n", large.frames);
    std::printf("orbit_frame_ms=%.2f\n", large.orbit);
    std::printf("diagnostic_orbit_cpu_ms_per_frame=%.2f\n", large.orbitCpu);
    std::printf("diagnostic_anchor_cpu_ms_per_frame=%.2f\n", large.anchorCpu);
    std::printf("rest_vs_anchor=%.2f\n", large.rest / std::max(1e-9, large.anchor));
    std::printf("move_vs_anchor=%.2f\n", large.move / std::max(1e-9, large.anchor));

    // The stress sculpture: its own plain-lines anchor, the same orbit target.
    if (!args.contains(QStringLiteral("--no-stress"))) {
        QTemporaryDir dir;
        const QString stressFile = generateStress(dir.path(), smoke);
        model::Document stress;
        if (stressFile.isEmpty() || !stress.load(stressFile, &error)) {
            std::fprintf(stderr, "bench_views: no stress sculpture: %s\n", qPrintable(error));
            return 1;
        }
        const Figures s = measureView(stress, args, smoke ? 3 : 20);
        std::printf("stress_hoops=%zu\n", stress.hoops().size());
        std::printf("stress_strings=%d\n", stress.stringCount());
        std::printf("stress_anchor_plain_vtk_lines_frame_ms=%.2f\n", s.anchor);
        std::printf("stress_rest_frame_full_detail_ms=%.2f\n", s.rest);
        std::printf("stress_move_hoop_to_frame_ms=%.2f\n", s.move);
        std::printf("stress_orbit_frame_ms=%.2f\n", s.orbit);
        std::printf("stress_orbit_vs_anchor=%.2f\n", s.orbit / std::max(1e-9, s.anchor));
    }
    // Render quality (issue #22): draft, edit and presentation frames of large.sculpt, beside
    // the anchor.
    const auto [draftMs, editMs, presentationMs] = renderQualityFrameMs(document, frames);
    std::printf("draft_quality_frame_ms=%.2f\n", draftMs);
    std::printf("edit_quality_frame_ms=%.2f\n", editMs);
    std::printf("presentation_frame_ms=%.2f\n", presentationMs);
    std::printf("orbit_vs_anchor=%.2f\n", large.orbit / std::max(1e-9, large.anchor));
    return 0;
}
