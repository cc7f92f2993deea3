// bench_sweep: times the sweep hot path against VTK's vtkTubeFilter and a plain memcpy of the
// same output bytes, on one closed 10,000-point polyline with a 32-sided circular profile (best
// of 20 runs each), and the incremental stroke sweeper's cost per appended point at 1k and 10k
// points. Like vtkTubeFilter's default output (points, normals, cells), ours_ms writes float
// positions, normals and uint32 triangle indices; ours_with_uv_ms adds the (u, v) array.
// Prints key=value lines, speedup_vs_vtkTubeFilter last. --smoke: one tiny run.
#include "sweep/Profiles.h"
#include "sweep/SweepMesh.h"

#include <vtkCellArray.h>
#include <vtkNew.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkSmartPointer.h>
#include <vtkTubeFilter.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;
constexpr double kPi = 3.14159265358979323846;

double elapsedMs(const std::function<void()>& work) {
    const auto t0 = Clock::now();
    work();
    return std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
}

// Best of `runs` back-to-back runs (after one warm-up run), as each would run in a loop.
double bestMs(int runs, const std::function<void()>& job) {
    job();
    double best = 1e300;
    for (int r = 0; r < runs; ++r)
        best = std::min(best, elapsedMs(job));
    return best;
}

// A (3, 2) torus knot around a 100 mm radius, the kind of closed 3D curve a hoop follows.
std::vector<sweep::Vec3> knot(int n) {
    std::vector<sweep::Vec3> p;
    p.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i) {
        const double t = 2 * kPi * i / n;
        const double r = 100 + 30 * std::cos(3 * t);
        p.push_back({r * std::cos(2 * t), r * std::sin(2 * t), 30 * std::sin(3 * t)});
    }
    return p;
}

// Mean cost (us) of appending points [n - window, n) to a stroke.
double appendMicroseconds(const sweep::Profile& profile, int n, int window, int runs) {
    double best = 1e300;
    sweep::StrokeOptions options;
    options.minSpacing = 0.0;
    for (int r = 0; r < runs; ++r) {
        sweep::IncrementalStrokeSweeper sweeper(profile, options);
        sweeper.reserve(std::size_t(n) + 1);
        auto point = [](int i) {
            const double u = 0.01 * i;
            return sweep::Vec3(80 * std::cos(u), 80 * std::sin(u), 2.0 * u);
        };
        for (int i = 0; i < n - window; ++i)
            sweeper.append(point(i));
        const auto t0 = Clock::now();
        for (int i = n - window; i < n; ++i)
            sweeper.append(point(i));
        const double us =
            std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / window;
        best = std::min(best, us);
    }
    return best;
}

} // namespace

int main(int argc, char** argv) {
    const bool smoke = argc > 1 && std::string(argv[1]) == "--smoke";
    const int samples = smoke ? 500 : 10000;
    const int runs = smoke ? 1 : 20;
    const int sides = 32;
    const double radius = 4.0;

    const std::vector<sweep::Vec3> points = knot(samples);
    const sweep::Profile profile = sweep::Profile::circle(2 * radius, sides);

    // Ours: preallocated output, reused scratch.
    const sweep::SweepSize size =
        sweep::sweptMeshSize(points.size(), true, profile.size(), sweep::CapStyle::Round);
    std::vector<float> positions(3 * size.vertexCount), normals(3 * size.vertexCount),
        uv(2 * size.vertexCount);
    std::vector<std::uint32_t> indices(3 * size.triangleCount);
    sweep::SweepScratch scratch;
    const sweep::SweepBuffers buffers{positions.data(), normals.data(), nullptr, indices.data()};
    const sweep::SweepBuffers buffersWithUv{positions.data(), normals.data(), uv.data(),
                                            indices.data()};
    sweep::sweepPolyline(points.data(), points.size(), true, profile, buffersWithUv,
                         sweep::CapStyle::Round, &scratch);
    auto ours = [&] {
        sweep::sweepPolyline(points.data(), points.size(), true, profile, buffers,
                             sweep::CapStyle::Round, &scratch);
    };
    auto oursWithUv = [&] {
        sweep::sweepPolyline(points.data(), points.size(), true, profile, buffersWithUv,
                             sweep::CapStyle::Round, &scratch);
    };

    // VTK: the same points as one closed polyline.
    vtkNew<vtkPoints> vtkPts; // float, VTK's default, like our output
    vtkPts->SetNumberOfPoints(vtkIdType(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
        vtkPts->SetPoint(vtkIdType(i), points[i].x(), points[i].y(), points[i].z());
    vtkNew<vtkCellArray> lines;
    lines->InsertNextCell(vtkIdType(points.size() + 1));
    for (std::size_t i = 0; i <= points.size(); ++i)
        lines->InsertCellPoint(vtkIdType(i % points.size()));
    vtkNew<vtkPolyData> polyline;
    polyline->SetPoints(vtkPts);
    polyline->SetLines(lines);
    vtkIdType vtkTubePoints = 0;
    auto vtkTube = [&] {
        vtkNew<vtkTubeFilter> tube;
        tube->SetInputData(polyline);
        tube->SetNumberOfSides(sides);
        tube->SetRadius(radius);
        tube->CappingOff();
        tube->Update();
        vtkTubePoints = tube->GetOutput()->GetNumberOfPoints();
    };

    // memcpy of our output's bytes.
    const std::size_t bytes = sizeof(float) * (positions.size() + normals.size()) +
                              sizeof(std::uint32_t) * indices.size();
    std::vector<unsigned char> source(bytes, 1), target(bytes, 0);
    auto copy = [&] {
        std::memcpy(target.data(), source.data(), bytes);
        asm volatile("" : : "r"(target.data()) : "memory");
    };
    const double vtkMs = bestMs(runs, vtkTube);
    const double memcpyMs = bestMs(runs, copy);
    const double oursWithUvMs = bestMs(runs, oursWithUv);
    const double oursMs = bestMs(runs, ours);

    const int window = smoke ? 16 : 500;
    const int atLarge = smoke ? 200 : 10000, atSmall = smoke ? 100 : 1000;
    const double append1k = appendMicroseconds(profile, atSmall, window, smoke ? 1 : 7);
    const double append10k = appendMicroseconds(profile, atLarge, window, smoke ? 1 : 7);

    std::printf("samples=%d\nsides=%d\nvertices=%zu\ntriangles=%zu\noutput_bytes=%zu\nvtk_tube_"
                "points=%lld\n",
                samples, sides, size.vertexCount, size.triangleCount, bytes,
                static_cast<long long>(vtkTubePoints));
    std::printf("ours_ms=%.3f\nours_with_uv_ms=%.3f\nvtk_tube_ms=%.3f\nmemcpy_ms=%.3f\n", oursMs,
                oursWithUvMs, vtkMs, memcpyMs);
    std::printf("ours_vs_memcpy=%.2f\n", oursMs / memcpyMs);
    std::printf(
        "incremental_append_us_per_point_at_1k=%.3f\nincremental_append_us_per_point_at_10k=%.3f\n",
        append1k, append10k);
    std::printf("speedup_vs_vtkTubeFilter=%.1f\n", vtkMs / oursMs);
    return 0;
}
