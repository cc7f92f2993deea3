// tst_nnls.cpp — the Lawson–Hanson NNLS solver against problems with known solutions.
#include "physics/DocumentPhysics.h"
#include "physics/Nnls.h"
#include "physics/SceneBuilders.h"
#include "physics/StaticAnalysis.h"

#include <Eigen/QR>

#include <QtTest>

#include <random>

using physics::solveNnls;

namespace {
Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& m) {
    return m.sparseView();
}

physics::NnlsOptions withFactor(physics::NnlsOptions::Factor f) {
    physics::NnlsOptions o;
    o.factor = f;
    return o;
}

// A random problem shaped like an equilibrium matrix: `bodies` blocks of 6 rows, every column one
// or two blocks (a string, or a hook), some columns exact copies of others (repeated strings: the
// dependent columns the factor must refuse), and a right-hand side that pulls every body down.
struct RandomProblem {
    Eigen::SparseMatrix<double> A;
    Eigen::VectorXd b;
};
RandomProblem randomProblem(std::mt19937& rng, int bodies, int columns) {
    std::normal_distribution<double> N(0.0, 1.0);
    std::uniform_int_distribution<int> body(0, bodies - 1);
    std::uniform_real_distribution<double> U(0.0, 1.0);
    std::vector<Eigen::Triplet<double>> t;
    std::vector<std::vector<Eigen::Triplet<double>>> cols;
    for (int j = 0; j < columns; ++j) {
        std::vector<Eigen::Triplet<double>> c;
        if (j > 0 && U(rng) < 0.1) { // a repeated string
            c = cols[std::uniform_int_distribution<size_t>(0, cols.size() - 1)(rng)];
            for (auto& e : c)
                e = Eigen::Triplet<double>(e.row(), j, e.value());
        } else {
            const int a = body(rng);
            int bb = U(rng) < 0.15 ? -1 : body(rng); // -1: a hook
            if (bb == a)
                bb = -1;
            Eigen::Matrix<double, 6, 1> w;
            for (int k = 0; k < 6; ++k)
                w[k] = N(rng);
            for (int k = 0; k < 6; ++k)
                c.emplace_back(6 * a + k, j, w[k]);
            if (bb >= 0)
                for (int k = 0; k < 6; ++k)
                    c.emplace_back(6 * bb + k, j, (k < 3 ? -1.0 : 0.7) * w[k] + 0.1 * N(rng));
        }
        cols.push_back(c);
        t.insert(t.end(), c.begin(), c.end());
    }
    RandomProblem p;
    p.A.resize(6 * bodies, columns);
    p.A.setFromTriplets(t.begin(), t.end());
    p.b = Eigen::VectorXd::Zero(6 * bodies);
    for (int i = 0; i < bodies; ++i) {
        p.b[6 * i + 2] = 1.0 + U(rng);
        p.b[6 * i + 3] = 0.1 * N(rng);
    }
    return p;
}

// Same tensions to within 1e-7 of the largest, the same slack set (a tension counts as slack below
// 1e-9 of the largest), the same residual.
void compareSolutions(const physics::NnlsResult& dense, const physics::NnlsResult& sparse) {
    QVERIFY(!dense.sparseFactor);
    QVERIFY(sparse.sparseFactor);
    QCOMPARE(dense.x.size(), sparse.x.size());
    const double scale = std::max(1.0, dense.x.cwiseAbs().maxCoeff());
    QVERIFY2((dense.x - sparse.x).cwiseAbs().maxCoeff() <= 1e-7 * scale,
             qPrintable(QString::number((dense.x - sparse.x).cwiseAbs().maxCoeff())));
    int differentActive = 0;
    for (Eigen::Index j = 0; j < dense.x.size(); ++j)
        if ((dense.x[j] > 1e-9 * scale) != (sparse.x[j] > 1e-9 * scale))
            ++differentActive;
    QCOMPARE(differentActive, 0);
    QVERIFY(std::abs(dense.residualNorm - sparse.residualNorm) <=
            1e-9 * std::max(1.0, dense.residualNorm));
    QCOMPARE(sparse.converged, dense.converged);
}
} // namespace

class TestNnls : public QObject {
    Q_OBJECT
private slots:
    void unconstrainedSolutionIsPositive() {
        Eigen::MatrixXd A(3, 2);
        A << 1, 0, 0, 1, 1, 1;
        const Eigen::Vector2d xTrue(2.0, 3.0);
        const auto r = solveNnls(sparse(A), A * xTrue);
        QVERIFY(r.converged);
        QVERIFY((r.x - xTrue).norm() < 1e-9);
        QVERIFY(r.residualNorm < 1e-9);
    }
    void negativeComponentIsClampedToZero() {
        // min ‖x − b‖ with b = (1, −2): x = (1, 0) exactly.
        Eigen::MatrixXd A = Eigen::MatrixXd::Identity(2, 2);
        const auto r = solveNnls(sparse(A), Eigen::Vector2d(1.0, -2.0));
        QVERIFY(r.converged);
        QCOMPARE(r.x[1], 0.0);
        QVERIFY(std::abs(r.x[0] - 1.0) < 1e-12);
        QVERIFY(std::abs(r.residualNorm - 2.0) < 1e-12);
    }
    void matchesBruteForceOnRandomProblems() {
        // Compare with enumeration of all active sets on small random problems.
        std::mt19937 rng(7);
        std::normal_distribution<double> N(0.0, 1.0);
        for (int trial = 0; trial < 50; ++trial) {
            const int m = 6, n = 5;
            Eigen::MatrixXd A(m, n);
            Eigen::VectorXd b(m);
            for (int i = 0; i < m; ++i) {
                b[i] = N(rng);
                for (int j = 0; j < n; ++j)
                    A(i, j) = N(rng);
            }
            double best = 1e300;
            for (int mask = 0; mask < (1 << n); ++mask) {
                std::vector<int> cols;
                for (int j = 0; j < n; ++j)
                    if (mask & (1 << j))
                        cols.push_back(j);
                Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
                if (!cols.empty()) {
                    Eigen::MatrixXd AP(m, static_cast<int>(cols.size()));
                    for (size_t k = 0; k < cols.size(); ++k)
                        AP.col(static_cast<int>(k)) = A.col(cols[k]);
                    const Eigen::VectorXd z = AP.colPivHouseholderQr().solve(b);
                    if (z.minCoeff() < 0.0)
                        continue;
                    for (size_t k = 0; k < cols.size(); ++k)
                        x[cols[k]] = z[static_cast<int>(k)];
                }
                best = std::min(best, (A * x - b).norm());
            }
            for (auto f :
                 {physics::NnlsOptions::Factor::Dense, physics::NnlsOptions::Factor::Sparse}) {
                const auto r = solveNnls(sparse(A), b, withFactor(f));
                QVERIFY(r.x.minCoeff() >= 0.0);
                QVERIFY2(std::abs(r.residualNorm - best) < 1e-8,
                         qPrintable(QString::number(r.residualNorm - best)));
            }
        }
    }
    // The sparse passive-set factor (CHOLMOD row add / row delete) takes the dense one's steps:
    // random problems with hooks and repeated (dependent) columns, under- and over-determined.
    void sparseFactorMatchesDenseOnRandomProblems() {
        using F = physics::NnlsOptions::Factor;
        std::mt19937 rng(11);
        int withSlack = 0;
        for (int trial = 0; trial < 60; ++trial) {
            const int bodies = 2 + trial % 13;
            const int columns = (trial % 3 == 0 ? 2 : 8) * bodies + trial % 5;
            const RandomProblem p = randomProblem(rng, bodies, columns);
            const auto dense = solveNnls(p.A, p.b, withFactor(F::Dense));
            const auto sparse = solveNnls(p.A, p.b, withFactor(F::Sparse));
            compareSolutions(dense, sparse);
            if ((dense.x.array() == 0.0).any())
                ++withSlack;
        }
        QVERIFY(withSlack > 30); // the active sets were not trivial
    }
    // Real equilibrium problems: a 120-hoop stack in one piece (2,400 strings) and the large
    // example, through the whole static analysis with either factor.
    void sparseFactorMatchesDenseOnRealProblems() {
        using F = physics::NnlsOptions::Factor;
        std::vector<physics::Scene> scenes{physics::makeHoopStack(120, 2400)};
        model::Document large;
        QString error;
        QVERIFY2(large.load(qEnvironmentVariable("STRINGSCULPT_SOURCE_DIR", ".") +
                                "/resources/examples/large.sculpt",
                            &error),
                 qPrintable(error));
        scenes.push_back(physics::sceneFromDocument(large));
        for (const physics::Scene& scene : scenes) {
            physics::StaticOptions dense, sparse;
            dense.nnlsFactor = F::Dense;
            sparse.nnlsFactor = F::Sparse;
            dense.solveElastic = sparse.solveElastic = false;
            const physics::StaticAnalysis a = physics::analyse(scene, dense);
            const physics::StaticAnalysis b = physics::analyse(scene, sparse);
            QVERIFY(a.errors.empty() && b.errors.empty());
            QCOMPARE(b.canHangAsDesigned, a.canHangAsDesigned);
            QCOMPARE(b.slackCablesInDesign, a.slackCablesInDesign);
            QCOMPARE(b.nnlsIterations, a.nnlsIterations);
            double largest = 0.0, worst = 0.0;
            int sameSlack = 0;
            for (size_t j = 0; j < a.cables.size(); ++j) {
                largest = std::max(largest, a.cables[j].designTension);
                worst = std::max(worst,
                                 std::abs(a.cables[j].designTension - b.cables[j].designTension));
                sameSlack += a.cables[j].slackInDesign == b.cables[j].slackInDesign ? 1 : 0;
            }
            QCOMPARE(sameSlack, static_cast<int>(a.cables.size()));
            QVERIFY2(worst <= 1e-7 * largest, qPrintable(QString::number(worst / largest)));
            QVERIFY(a.slackCablesInDesign > 0); // a real active set, not all taut
        }
    }
    // Which column enters first: the largest gradient, and among gradients equal to 1e-9 of the
    // largest the smallest column index. 600 candidates, so the candidates are put in order by
    // the packed radix sort, not std::sort (which takes fewer than 256).
    void bestCandidateEntersFirstAndTiesGoByIndex() {
        using F = physics::NnlsOptions::Factor;
        const int n = 600;
        Eigen::VectorXd v(6);
        v << 1.0, -2.0, 0.5, 0.25, 3.0, -1.0;
        // Distinct scales (a permutation of 1 + k/600): the best column is the one with k = 599.
        Eigen::MatrixXd distinct(6, n), tied(6, n);
        int best = -1;
        for (int j = 0; j < n; ++j) {
            const int k = (j * 37) % n;
            distinct.col(j) = (1.0 + k / double(n)) * v;
            if (k == n - 1)
                best = j;
            // Equal gradients: the smallest index wins (a reversed radix pass would pick 599).
            tied.col(j) = v;
        }
        for (const F f : {F::Dense, F::Sparse}) {
            const auto r = solveNnls(sparse(distinct), v, withFactor(f));
            QVERIFY(r.converged);
            QCOMPARE(int((r.x.array() != 0.0).count()), 1);
            QVERIFY2(r.x[best] > 0.0, qPrintable(QString::number(best)));
            QVERIFY(std::abs(r.x[best] - 1.0 / (1.0 + (n - 1) / double(n))) < 1e-12);

            const auto t = solveNnls(sparse(tied), v, withFactor(f));
            QVERIFY(t.converged);
            QCOMPARE(int((t.x.array() != 0.0).count()), 1);
            QVERIFY(t.x[0] > 0.0);
        }
    }
    void zeroRightHandSideGivesZero() {
        Eigen::MatrixXd A = Eigen::MatrixXd::Random(4, 6);
        const auto r = solveNnls(sparse(A), Eigen::VectorXd::Zero(4));
        QVERIFY(r.converged);
        QCOMPARE(r.x.norm(), 0.0);
    }
};

QTEST_APPLESS_MAIN(TestNnls)
#include "tst_nnls.moc"
