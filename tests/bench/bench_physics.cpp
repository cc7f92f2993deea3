// bench_physics.cpp — benchmark of the physics core. Prints key=value lines, headline last:
//   static_*: analyse() on a stack of 50 hoops joined by 5,000 cables (target ≤ 50 ms);
//   bodies/cables/realtime_factor: Bullet simulation of 20 hoops and 1,000 cables at 1 kHz
//   substeps on one core, in simulated seconds per wall second (target ≥ 5);
//   rank_*: the analysis of 400 hoops in one piece (8,000 cables) with the rank from SuiteSparseQR
//   of A (rank_qr_ms) against the sparse inertia of A·Aᵀ (rank_gram_ms, anchor), without the
//   elastic solve; qr_vs_gram_rank_agree=1 where the Gram method is still right;
//   formfind_*: form-finding of a 12-strut prism started 10° off its twist (formfind_prism12_ms).
// --smoke: a tiny, quick run with the same keys.
// Times are CPU time of this (single-threaded) process, i.e. the work of one core, because the
// build machine is shared and wall time there includes waiting for a core; the wall-clock figures
// are printed alongside (*_wall).
#include "physics/FormFinding.h"
#include "physics/SceneBuilders.h"
#include "physics/Simulation.h"
#include "physics/StaticAnalysis.h"
#include "physics/TensegrityTemplate.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <vector>

int main(int argc, char** argv) {
    const bool smoke = argc > 1 && std::strcmp(argv[1], "--smoke") == 0;
    const int staticHoops = smoke ? 5 : 50, staticCables = smoke ? 200 : 5000;
    const int simHoops = smoke ? 4 : 20, simCables = smoke ? 100 : 1000;
    const double simSeconds = smoke ? 0.2 : 3.0;

    // Static: best of a few runs.
    const physics::Scene big = physics::makeHoopStack(staticHoops, staticCables);
    physics::StaticAnalysis a;
    double bestCpu = 1e300, bestWall = 1e300;
    for (int run = 0; run < (smoke ? 1 : 5); ++run) {
        const std::clock_t c0 = std::clock();
        a = physics::analyse(big);
        bestCpu = std::min(bestCpu, 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC);
        bestWall = std::min(bestWall, a.solveMilliseconds);
    }
    std::printf("static_bodies=%zu\nstatic_cables=%zu\n", big.bodies.size(), big.cables.size());
    std::printf("static_can_hang=%d\nstatic_nnls_iterations=%d\nstatic_elastic_converged=%d\n",
                a.canHangAsDesigned ? 1 : 0, a.nnlsIterations, a.elastic.converged ? 1 : 0);
    std::printf("static_max_sag_mm=%.4f\nstatic_stable=%d\n", a.elastic.maxDisplacement * 1000.0,
                a.stability.stable ? 1 : 0);
    std::printf("static_solve_wall_ms=%.2f\nstatic_solve_ms=%.2f\n", bestWall, bestCpu);

    // Rank of one big connected group: SuiteSparseQR on A itself (rank_qr) against the earlier
    // sparse inertia of the Gram matrix A·Aᵀ (rank_gram, the anchor), in analyses without the
    // elastic solve, so that the difference is the rank computation. Both at the bare relative
    // tolerance 1e-6, where the Gram method is still right for a hoop stack, so that they can
    // agree.
    {
        const int rankHoops = smoke ? 40 : 400, rankCables = smoke ? 800 : 8000;
        physics::Scene piece = physics::makeHoopStack(rankHoops, rankCables);
        piece.fabricationTolerance = 0.0;
        physics::StaticOptions gram, qr;
        gram.solveElastic = qr.solveElastic = false;
        gram.rankMethod = physics::StaticOptions::RankMethod::GramSparse;
        qr.rankMethod = physics::StaticOptions::RankMethod::Sparse;
        std::clock_t c0 = std::clock();
        const physics::StaticAnalysis g = physics::analyse(piece, gram);
        const double gramMs = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
        c0 = std::clock();
        const physics::StaticAnalysis q = physics::analyse(piece, qr);
        const double qrMs = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
        std::printf("rank_bodies=%zu\nrank_cables=%zu\nrank=%d\nqr_vs_gram_rank_agree=%d\n",
                    piece.bodies.size(), piece.cables.size(), q.rank,
                    q.rank == g.rank && q.mechanisms == g.mechanisms ? 1 : 0);
        std::printf("rank_gram_ms=%.1f\nrank_qr_ms=%.1f\n", gramMs, qrMs);
    }

    // Form-finding: a 12-strut prism (12 mm struts, holes on their surface) started 10° off its
    // twist.
    {
        physics::PrismOptions o;
        o.struts = smoke ? 4 : 12;
        o.twistDeg = physics::selfStressedTwistDeg(o.struts) + 10.0;
        o.formFind = false;
        const physics::PrismResult prism = physics::makeTensegrityPrism(o);
        model::Document d;
        d.reset(prism.data);
        const auto t0 = std::chrono::steady_clock::now();
        const std::clock_t c0 = std::clock();
        const physics::DocumentFormFind form = physics::findForm(d);
        const double cpuMs = 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
        const double wallMs =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0)
                .count();
        std::printf("formfind_struts=%d\nformfind_found=%d\nformfind_iterations=%d\nformfind_"
                    "residual=%.3g\n",
                    o.struts, form.ok ? 1 : 0, form.iterations, form.residual);
        std::printf("formfind_prism%d_wall_ms=%.1f\nformfind_prism12_ms=%.1f\n", o.struts, wallMs,
                    cpuMs);
    }

    // Simulation.
    const physics::Scene scene = physics::makeHoopStack(simHoops, simCables);
    physics::SimulationOptions options;
    options.substepHz = 1000.0;
    physics::Simulation sim(scene, options);
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    const physics::StepStatus status = sim.step(simSeconds);
    const double cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    double maxDisp = 0.0;
    for (int i = 0; i < sim.bodyCount(); ++i)
        maxDisp = std::max(maxDisp, sim.displacement(i).norm());
    std::printf("bodies=%zu\ncables=%zu\nsubstep_hz=%.0f\n", scene.bodies.size(),
                scene.cables.size(), options.substepHz);
    std::printf("simulated_s=%.3f\nwall_s=%.3f\ncpu_s=%.3f\nstep_us=%.1f\n", sim.time(), wall, cpu,
                1e6 * cpu / double(std::max<long long>(1, sim.substeps())));
    std::printf("sim_ok=%d\nsim_max_displacement_mm=%.3f\ncontacts=%zu\n",
                status == physics::StepStatus::Ok ? 1 : 0, maxDisp * 1000.0,
                sim.contactsEver().size());
    std::printf("realtime_factor_wall=%.2f\n", sim.time() / wall);
    std::printf("realtime_factor=%.2f\n", sim.time() / std::max(cpu, 1e-9));
    return status == physics::StepStatus::Ok ? 0 : 1;
}
