// tst_nnls.cpp — the Lawson–Hanson NNLS solver against problems with known solutions.
#include "physics/Nnls.h"

#include <Eigen/QR>

#include <QtTest>

#include <random>

using physics::solveNnls;

namespace {
Eigen::SparseMatrix<double> sparse(const Eigen::MatrixXd& m) {
    return m.sparseView();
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
            const auto r = solveNnls(sparse(A), b);
            QVERIFY(r.x.minCoeff() >= 0.0);
            QVERIFY2(std::abs(r.residualNorm - best) < 1e-8,
                     qPrintable(QString::number(r.residualNorm - best)));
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
