// bench_physics.cpp — benchmark of the physics core. Prints key=value lines, headline last:
//   static_*: analyse() on a stack of 50 hoops joined by 5,000 cables (target ≤ 50 ms);
//   rank_*: the analysis of 400 hoops in one piece (8,000 cables) with the rank from SuiteSparseQR
//   of A (rank_qr_ms) against the sparse inertia of A·Aᵀ (rank_gram_ms, anchor), without the
//   elastic solve; qr_vs_gram_rank_agree=1 where the Gram method is still right;
//   nnls_*: the NNLS of that 400-hoop piece with the dense passive-set factor
//   (dense_nnls_same_run_ms) and the sparse CHOLMOD one (sparse_nnls_same_run_ms), and whether
//   they agree (same slack set, tensions within 1e-7 of the largest);
//   stress_one_piece_*: analyse() of the 1,000-hoop / 100,000-string stress sculpture joined into
//   one piece (tests/stress/stress_sculpt.cpp --one-piece), target ≤ 1/10 of the 2.4 s before the
//   sparse factor; stress_one_piece_page_faults: the minor page faults of that (first) run and
//   stress_one_piece_static_repeat_ms the same analysis repeated in the process (its memory
//   mostly mapped then); stress_one_piece_dense_static_ms: the same with the dense factor (full
//   run only); formfind_*: form-finding of a 12-strut prism started 10° off its twist
//   (formfind_prism12_ms); large_*: resources/examples/large.sculpt (50 hoops, 5,096 strings): the
//   static analysis against one sparse Cholesky factorisation of its tangent stiffness in the same
//   run (large_static_vs_cholesky, target ≤ 2), and its Bullet simulation from the design at 1 kHz,
//   simulated seconds per CPU second (large_realtime_factor, target ≥ 1, the headline);
//   bodies/cables/realtime_factor: Bullet simulation of 20 hoops and 1,000 cables at 1 kHz
//   substeps on one core, in simulated seconds per wall second (target ≥ 5).
// --smoke: a tiny, quick run with the same keys (the large example simulated for 0.05 s only).
// Times are CPU time of this (single-threaded) process, i.e. the work of one core, because the
// build machine is shared and wall time there includes waiting for a core; the wall-clock figures
// are printed alongside (*_wall).
#include "Builders.h"
#include "StaticKernels.h"
#include "StressSculpture.h"
#include "physics/DocumentPhysics.h"
#include "physics/FormFinding.h"
#include "physics/Nnls.h"
#include "physics/SceneBuilders.h"
#include "physics/Simulation.h"
#include "physics/StaticAnalysis.h"
#include "physics/TensegrityTemplate.h"

#include <Eigen/SparseCholesky>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <numbers>
#include <vector>

#include <sys/resource.h>

namespace {

/// One simulation step of `seconds`, timed: its status, CPU and wall seconds, and the largest
/// displacement of a body afterwards (m).
struct TimedStep {
    physics::StepStatus status;
    double cpu = 0.0, wall = 0.0, maxDisplacement = 0.0;
};
TimedStep timedStep(physics::Simulation& sim, double seconds) {
    const auto start = std::chrono::steady_clock::now();
    const std::clock_t c0 = std::clock();
    TimedStep t{sim.step(seconds)};
    t.cpu = double(std::clock() - c0) / CLOCKS_PER_SEC;
    t.wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    for (int i = 0; i < sim.bodyCount(); ++i)
        t.maxDisplacement = std::max(t.maxDisplacement, sim.displacement(i).norm());
    return t;
}

// Minor page faults of this process so far (first touches of fresh memory).
long minorPageFaults() {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
}

double cpuMsSince(std::clock_t c0) {
    return 1e3 * double(std::clock() - c0) / CLOCKS_PER_SEC;
}

// The NNLS of a scene's design equilibrium, as analyse() poses it (without ground supports).
struct NnlsProblem {
    Eigen::SparseMatrix<double> A;
    Eigen::VectorXd b;
};
NnlsProblem nnlsProblem(const physics::Scene& scene) {
    const double Lc = physics::characteristicLength(scene);
    const physics::detail::PoseState design = physics::detail::PoseState::design(scene);
    return {physics::detail::equilibriumMatrix(scene, design, Lc),
            -physics::detail::gravityWrench(scene)};
}

} // namespace

int main(int argc, char** argv) {
    // --smoke, and --only SECTION (static, rank, nnls, stress, formfind, large, sim: profile one).
    bool smoke = false;
    const char* only = nullptr;
    for (int i = 1; i < argc; ++i) {
        if (std::strcmp(argv[i], "--smoke") == 0)
            smoke = true;
        else if (std::strcmp(argv[i], "--only") == 0 && i + 1 < argc)
            only = argv[++i];
    }
    auto want = [&](const char* section) { return !only || std::strcmp(only, section) == 0; };
    const int staticHoops = smoke ? 5 : 50, staticCables = smoke ? 200 : 5000;
    const int simHoops = smoke ? 4 : 20, simCables = smoke ? 100 : 1000;
    const double simSeconds = smoke ? 0.2 : 3.0;

    // Static: best of a few runs.
    if (want("static")) {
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
        std::printf("static_max_sag_mm=%.4f\nstatic_stable=%d\n",
                    a.elastic.maxDisplacement * 1000.0, a.stability.stable ? 1 : 0);
        std::printf("static_solve_wall_ms=%.2f\nstatic_solve_ms=%.2f\n", bestWall, bestCpu);
    }

    // Rank of one big connected group: SuiteSparseQR on A itself (rank_qr) against the earlier
    // sparse inertia of the Gram matrix A·Aᵀ (rank_gram, the anchor), in analyses without the
    // elastic solve, so that the difference is the rank computation. Both at the bare relative
    // tolerance 1e-6, where the Gram method is still right for a hoop stack, so that they can
    // agree.
    if (want("rank")) {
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

    // The NNLS of the 400-hoop piece with either passive-set factor, in the same run.
    if (want("nnls")) {
        const int hoops = smoke ? 40 : 400, cables = smoke ? 800 : 8000;
        const NnlsProblem p = nnlsProblem(physics::makeHoopStack(hoops, cables));
        physics::NnlsOptions dense, sparse;
        dense.relativeTolerance = sparse.relativeTolerance = 1e-10; // as analyse()
        dense.factor = physics::NnlsOptions::Factor::Dense;
        sparse.factor = physics::NnlsOptions::Factor::Sparse;
        std::clock_t c0 = std::clock();
        const physics::NnlsResult d = physics::solveNnls(p.A, p.b, dense);
        const double denseMs = cpuMsSince(c0);
        c0 = std::clock();
        const physics::NnlsResult q = physics::solveNnls(p.A, p.b, sparse);
        const double sparseMs = cpuMsSince(c0);
        const double scale = std::max(1.0, d.x.cwiseAbs().maxCoeff());
        // The same answer: the same slack set (tensions below 1e-7 of the largest count as slack)
        // and every tension within 1e-7 of the largest.
        const double maxDiff = (d.x - q.x).cwiseAbs().maxCoeff();
        int activeDiffer = 0;
        for (Eigen::Index j = 0; j < d.x.size(); ++j)
            activeDiffer += (d.x[j] > 1e-7 * scale) != (q.x[j] > 1e-7 * scale) ? 1 : 0;
        const bool same = q.sparseFactor && d.iterations == q.iterations &&
                          maxDiff <= 1e-7 * scale && activeDiffer == 0;
        std::printf("nnls_max_tension_difference=%.3g\nnnls_slack_set_differences=%d\n",
                    maxDiff / scale, activeDiffer);
        std::printf("nnls_bodies=%d\nnnls_cables=%ld\nnnls_iterations=%d\nnnls_passive=%ld\n",
                    hoops, long(p.A.cols()), q.iterations,
                    long((q.x.array() > 1e-7 * scale).count()));
        std::printf("nnls_same_answer=%d\n", same ? 1 : 0);
        std::printf("dense_nnls_same_run_ms=%.1f\nsparse_nnls_same_run_ms=%.1f\n", denseMs,
                    sparseMs);
    }

    // The 1,000-hoop stress sculpture in one piece: the whole static analysis (default options:
    // sparse rank and sparse NNLS factor above 100 bodies).
    if (want("stress")) {
        const int hoops = smoke ? 40 : 1000, strings = smoke ? 4000 : 100000;
        model::Document d;
        d.reset(testbuild::stressSculpture(hoops, strings, true));
        const physics::Scene scene = physics::sceneFromDocument(d);
        const long faults0 = minorPageFaults();
        std::clock_t c0 = std::clock();
        const physics::StaticAnalysis a = physics::analyse(scene);
        const double ms = cpuMsSince(c0);
        const long faults = minorPageFaults() - faults0;
        // The same analysis again: its memory is then mostly mapped already, so the difference
        // is the first touch of fresh pages (each a page fault, ≈ 10 µs on this VM).
        c0 = std::clock();
        (void)physics::analyse(scene);
        const double repeatMs = cpuMsSince(c0);
        std::printf("stress_one_piece_bodies=%zu\nstress_one_piece_cables=%zu\n",
                    scene.bodies.size(), scene.cables.size());
        std::printf("stress_one_piece_can_hang=%d\nstress_one_piece_stable=%d\n",
                    a.canHangAsDesigned ? 1 : 0, a.stability.stable ? 1 : 0);
        std::printf("stress_one_piece_nnls_iterations=%d\n", a.nnlsIterations);
        std::printf("stress_one_piece_page_faults=%ld\nstress_one_piece_static_repeat_ms=%.1f\n",
                    faults, repeatMs);
        std::printf("stress_one_piece_static_wall_ms=%.1f\nstress_one_piece_static_ms=%.1f\n",
                    a.solveMilliseconds, ms);
        if (!smoke && !only) {
            physics::StaticOptions denseOptions;
            denseOptions.nnlsFactor = physics::NnlsOptions::Factor::Dense;
            c0 = std::clock();
            const physics::StaticAnalysis b = physics::analyse(scene, denseOptions);
            std::printf("stress_one_piece_dense_static_ms=%.1f\n", cpuMsSince(c0));
            std::printf("stress_one_piece_same_verdict=%d\n",
                        a.canHangAsDesigned == b.canHangAsDesigned &&
                                a.stability.stable == b.stability.stable &&
                                a.slackCablesInDesign == b.slackCablesInDesign
                            ? 1
                            : 0);
        }
    }

    // Form-finding: a 12-strut prism (12 mm struts, holes on their surface) started 10° off its
    // twist.
    if (want("formfind")) {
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

    // The large example: static analysis against one sparse Cholesky factorisation of its
    // stiffness, and its simulation from the design.
    double largeRealtime = 0.0;
    if (want("large")) {
        model::Document d;
        QString error;
        if (!d.load(
                QStringLiteral(STRINGSCULPT_SOURCE_DIR_DEFAULT "/resources/examples/large.sculpt"),
                &error)) {
            std::fprintf(stderr, "bench_physics: cannot load large.sculpt: %s\n",
                         qPrintable(error));
            return 1;
        }
        const physics::Scene large = physics::sceneFromDocument(d);
        double staticMs = 1e300;
        physics::StaticAnalysis a;
        for (int run = 0; run < (smoke ? 1 : 5); ++run) {
            const std::clock_t c0 = std::clock();
            a = physics::analyse(large);
            staticMs = std::min(staticMs, cpuMsSince(c0));
        }
        // The anchor: the tangent stiffness K (6·bodies square) of every cable at the design,
        // as the elastic solve and the stability check assemble it, factorised once by the sparse
        // Cholesky they use (pattern analysis included). Assembly is timed on its own.
        const double Lc = physics::characteristicLength(large);
        const physics::detail::PoseState design = physics::detail::PoseState::design(large);
        const std::vector<physics::detail::CableState> cs =
            physics::detail::evaluateCables(large, design);
        const std::vector<char> active(cs.size(), 1);
        const int repeats = smoke ? 3 : 50;
        double assembleMs = 1e300, choleskyMs = 1e300;
        Eigen::SparseMatrix<double> K;
        for (int run = 0; run < repeats; ++run) {
            auto t0 = std::chrono::steady_clock::now();
            K = physics::detail::tangentStiffness(large, cs, active, design, Lc);
            auto t1 = std::chrono::steady_clock::now();
            assembleMs =
                std::min(assembleMs, std::chrono::duration<double, std::milli>(t1 - t0).count());
            Eigen::SparseMatrix<double> I(K.rows(), K.cols());
            I.setIdentity();
            const Eigen::SparseMatrix<double> Kr = K + 1e-10 * K.diagonal().maxCoeff() * I;
            t0 = std::chrono::steady_clock::now();
            Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(Kr);
            t1 = std::chrono::steady_clock::now();
            if (ldlt.info() == Eigen::Success)
                choleskyMs = std::min(choleskyMs,
                                      std::chrono::duration<double, std::milli>(t1 - t0).count());
        }
        std::printf("large_bodies=%zu\nlarge_cables=%zu\nlarge_stiffness_rows=%ld\n"
                    "large_stiffness_nonzeros=%ld\n",
                    large.bodies.size(), large.cables.size(), long(K.rows()), long(K.nonZeros()));
        std::printf("large_can_hang=%d\nlarge_static_stable=%d\nlarge_nnls_iterations=%d\n",
                    a.canHangAsDesigned ? 1 : 0, a.stability.stable ? 1 : 0, a.nnlsIterations);
        std::printf("large_static_ms=%.2f\nlarge_stiffness_assembly_ms=%.3f\n"
                    "large_cholesky_ms=%.3f\n",
                    staticMs, assembleMs, choleskyMs);
        std::printf("large_static_vs_assembly_and_cholesky=%.1f\n",
                    staticMs / std::max(assembleMs + choleskyMs, 1e-9));
        std::printf("large_static_vs_cholesky=%.1f\n", staticMs / std::max(choleskyMs, 1e-9));

        const double seconds = smoke ? 0.05 : 2.0;
        physics::Simulation sim(large);
        const auto [status, cpu, wall, maxDisp] = timedStep(sim, seconds);
        std::printf("large_sim_ok=%d\nlarge_simulated_s=%.3f\nlarge_sim_cpu_s=%.3f\n"
                    "large_step_us=%.1f\nlarge_sim_max_displacement_mm=%.3f\n",
                    status == physics::StepStatus::Ok ? 1 : 0, sim.time(), cpu,
                    1e6 * cpu / double(std::max<long long>(1, sim.substeps())), maxDisp * 1e3);
        std::printf("large_realtime_factor_wall=%.2f\n", sim.time() / std::max(wall, 1e-9));
        largeRealtime = sim.time() / std::max(cpu, 1e-9);
    }

    // Simulation.
    bool simOk = true;
    if (want("sim")) {
        const physics::Scene scene = physics::makeHoopStack(simHoops, simCables);
        physics::SimulationOptions options;
        options.substepHz = 1000.0;
        physics::Simulation sim(scene, options);
        const auto [status, cpu, wall, maxDisp] = timedStep(sim, simSeconds);
        std::printf("bodies=%zu\ncables=%zu\nsubstep_hz=%.0f\n", scene.bodies.size(),
                    scene.cables.size(), options.substepHz);
        std::printf("simulated_s=%.3f\nwall_s=%.3f\ncpu_s=%.3f\nstep_us=%.1f\n", sim.time(), wall,
                    cpu, 1e6 * cpu / double(std::max<long long>(1, sim.substeps())));
        std::printf("sim_ok=%d\nsim_max_displacement_mm=%.3f\ncontacts=%zu\n",
                    status == physics::StepStatus::Ok ? 1 : 0, maxDisp * 1000.0,
                    sim.contactsEver().size());
        std::printf("realtime_factor_wall=%.2f\n", sim.time() / wall);
        std::printf("realtime_factor=%.2f\n", sim.time() / std::max(cpu, 1e-9));
        simOk = status == physics::StepStatus::Ok;
    }
    std::printf("large_realtime_factor=%.2f\n", largeRealtime);
    return simOk ? 0 : 1;
}
