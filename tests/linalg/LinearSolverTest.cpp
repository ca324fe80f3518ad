#include <gtest/gtest.h>

#include "linalg/BiCgStabSolver.hpp"
#include "linalg/CholmodSolver.hpp"
#include "linalg/LinearSolver.hpp"

using namespace dfdrl;

namespace {
// 1D Laplacian with a Dirichlet end: SPD, tridiagonal.
SparseMatrix laplacian1D(int n) {
    std::vector<Eigen::Triplet<double>> t;
    for (int i = 0; i < n; ++i) {
        t.emplace_back(i, i, i == 0 ? 3.0 : 2.0);
        if (i > 0) {
            t.emplace_back(i, i - 1, -1.0);
            t.emplace_back(i - 1, i, -1.0);
        }
    }
    SparseMatrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}

// The 5-point operator on an m × m grid: diagonal 1 + 4ε, neighbours −ε.  Small ε: strongly
// diagonally dominant, like the momentum operator (ε ~ ν Δt / h²); ε large: nearly a Laplacian.
SparseMatrix gridOperator(int m, double eps) {
    std::vector<Eigen::Triplet<double>> t;
    const int n = m * m;
    for (int y = 0; y < m; ++y)
        for (int x = 0; x < m; ++x) {
            const int k = y * m + x;
            t.emplace_back(k, k, 1.0 + 4.0 * eps);
            if (x + 1 < m) {
                t.emplace_back(k, k + 1, -eps);
                t.emplace_back(k + 1, k, -eps);
            }
            if (y + 1 < m) {
                t.emplace_back(k, k + m, -eps);
                t.emplace_back(k + m, k, -eps);
            }
        }
    SparseMatrix A(n, n);
    A.setFromTriplets(t.begin(), t.end());
    return A;
}
} // namespace

class LinearSolvers : public ::testing::TestWithParam<std::string> {};

TEST_P(LinearSolvers, SolveSeveralRightHandSides) {
    const int n = 200;
    const SparseMatrix A = laplacian1D(n);
    LinearSolverSettings settings;
    auto solver = linearSolvers().create(GetParam(), {}, settings);
    solver->setMatrix(A);
    Eigen::MatrixXd xExact = Eigen::MatrixXd::Random(n, 2);
    const Eigen::MatrixXd b = A * xExact;
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, 2);
    solver->solve(b, x);
    // The iterative solvers stop at a relative residual of 1e-10; this matrix's condition number is ~1e4.
    EXPECT_LT((A * x - b).norm() / b.norm(), 1e-10) << solver->description();
    EXPECT_LT((x - xExact).norm() / xExact.norm(), 1e-5) << solver->description();
}

INSTANTIATE_TEST_SUITE_P(All, LinearSolvers, ::testing::Values("cholmod", "conjugateGradient", "biCGStab"));

// The momentum matrix of semi-implicit convection: the grid operator plus a convection of Courant number c
// (central differences along x: antisymmetric), so non-symmetric.  BiCGStab solves it from a guess, its
// tolerance relative to the guess's residual; the symmetric solvers say they cannot take it.
TEST(BiCgStabSolver, SolvesTheNonSymmetricMomentumMatrixFromAGuess) {
    const int m = 40, n = m * m;
    const double c = 0.8;
    SparseMatrix A = gridOperator(m, 0.05);
    for (int y = 0; y < m; ++y)
        for (int x = 0; x + 1 < m; ++x) {
            const int k = y * m + x;
            A.coeffRef(k, k + 1) += 0.5 * c;
            A.coeffRef(k + 1, k) -= 0.5 * c;
        }
    A.makeCompressed();
    EXPECT_GT((SparseMatrix(A.transpose()) - A).norm(), 1.0);
    LinearSolverSettings settings;
    settings.tolerance = 1e-10;
    auto solver = linearSolvers().create("biCGStab", {}, settings);
    EXPECT_TRUE(solver->acceptsNonSymmetric());
    EXPECT_FALSE(linearSolvers().create("cholmod", {}, settings)->acceptsNonSymmetric());
    EXPECT_FALSE(linearSolvers().create("conjugateGradient", {}, settings)->acceptsNonSymmetric());
    solver->setMatrix(A);
    const Eigen::MatrixXd xExact = Eigen::MatrixXd::Random(n, 2);
    const Eigen::MatrixXd b = A * xExact;
    Eigen::MatrixXd x = xExact + 1e-3 * Eigen::MatrixXd::Random(n, 2); // the previous step's velocity
    solver->solve(b, x);
    EXPECT_LT((x - xExact).norm() / xExact.norm(), 1e-11);
    // New values on the same pattern (the next step's matrix) are taken.
    SparseMatrix A2 = A;
    A2.coeffs() *= 1.5;
    solver->setMatrix(A2);
    Eigen::MatrixXd x2 = Eigen::MatrixXd::Zero(n, 2);
    solver->solve(b, x2);
    EXPECT_LT((1.5 * x2 - xExact).norm() / xExact.norm(), 1e-8);
}

// The columns iterate together but each on its own scalars: a column solved from the start stays as it is,
// one far from its solution converges as it would alone, and more columns than one pass serves (four, five)
// give the same solution as solving them one by one.
TEST(BiCgStabSolver, ColumnsConvergeIndependently) {
    const int m = 30, n = m * m;
    const SparseMatrix A = gridOperator(m, 0.3);
    LinearSolverSettings settings;
    settings.tolerance = 1e-12;
    BiCgStabSolver together(settings), alone(settings);
    together.setMatrix(A);
    alone.setMatrix(A);
    for (int columns : {2, 3, 4, 5}) {
        Eigen::MatrixXd xExact = Eigen::MatrixXd::Random(n, columns);
        xExact.col(0).setZero(); // a zero right-hand side from a zero guess: solved from the start
        const Eigen::MatrixXd b = A * xExact;
        Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, columns);
        together.solve(b, x);
        EXPECT_TRUE(x.col(0).isZero(0.0)) << columns << " columns";
        for (int j = 1; j < columns; ++j) {
            Eigen::MatrixXd one = Eigen::MatrixXd::Zero(n, 1);
            alone.solve(b.col(j), one);
            EXPECT_LT((x.col(j) - xExact.col(j)).norm() / xExact.col(j).norm(), 1e-10)
                << columns << " columns";
            EXPECT_LT((x.col(j) - one).norm() / one.norm(), 1e-10) << columns << " columns, column " << j;
        }
    }
}

// The iterations a solver reports (cylinderFoamDRL's closing summary prints them): a solve counts once
// whatever its columns, with the iterations of its slowest column; a guess that already solves the system
// takes none; a direct solver has no count.
TEST(LinearSolvers, IterativeSolversCountTheirIterations) {
    const int m = 30, n = m * m;
    const SparseMatrix A = gridOperator(m, 0.3);
    LinearSolverSettings settings;
    settings.tolerance = 1e-10;
    for (const std::string name : {"biCGStab", "conjugateGradient"}) {
        auto solver = linearSolvers().create(name, {}, settings);
        solver->setMatrix(A);
        ASSERT_NE(solver->iterations(), nullptr) << name;
        EXPECT_EQ(solver->iterations()->solves, 0) << name;
        const Eigen::MatrixXd xExact = Eigen::MatrixXd::Random(n, 2);
        const Eigen::MatrixXd b = A * xExact;
        Eigen::MatrixXd far = Eigen::MatrixXd::Zero(n, 2);
        solver->solve(b, far);
        const IterationCount first = *solver->iterations();
        EXPECT_EQ(first.solves, 1) << name;
        EXPECT_GT(first.most, 2) << name;
        EXPECT_EQ(first.total, first.most) << name;
        Eigen::MatrixXd zero = Eigen::MatrixXd::Zero(n, 2);
        solver->solve(Eigen::MatrixXd::Zero(n, 2), zero); // solved by its guess
        const IterationCount& both = *solver->iterations();
        EXPECT_EQ(both.solves, 2) << name;
        EXPECT_EQ(both.total, first.total) << name;
        EXPECT_EQ(both.most, first.most) << name;
        EXPECT_DOUBLE_EQ(both.mean(), 0.5 * first.most) << name;
    }
    EXPECT_EQ(linearSolvers().create("cholmod", {}, settings)->iterations(), nullptr);
}

TEST(BiCgStabSolver, NoConvergenceIsAnErrorWithTheResidual) {
    const SparseMatrix A = gridOperator(30, 10.0); // nearly a Laplacian: far more than 3 iterations
    LinearSolverSettings settings;
    settings.tolerance = 1e-12;
    settings.maxIterations = 3;
    BiCgStabSolver solver(settings);
    solver.setMatrix(A);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Ones(A.rows(), 2);
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(A.rows(), 2);
    try {
        solver.solve(b, x);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no convergence to 1e-12 in 3 iterations (relative residual"),
                  std::string::npos)
            << e.what();
    }
}

TEST(BiCgStabSolver, MissingDiagonalIsNamed) {
    SparseMatrix A = laplacian1D(6);
    A.coeffRef(3, 3) = 0.0;
    BiCgStabSolver solver(LinearSolverSettings{});
    try {
        solver.setMatrix(A);
        FAIL() << "no error";
    } catch (const Error& e) {
        EXPECT_NE(std::string(e.what()).find("no diagonal entry in row 3"), std::string::npos) << e.what();
    }
}

TEST(CholmodSolver, SingularMatrixIsReported) {
    SparseMatrix A = laplacian1D(5);
    A.coeffRef(0, 0) = 1.0; // pure Neumann at both ends: singular
    A.coeffRef(4, 4) = 1.0;
    LinearSolverSettings s;
    CholmodSolver solver(s);
    EXPECT_THROW(solver.setMatrix(A), Error);
}

TEST(CholmodSolver, UnknownSolverNameListsChoices) {
    try {
        linearSolvers().create("gamg", SourceLocation{"system/fvSolution", 3, "solvers.p.solver"}, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("system/fvSolution:3:solvers.p.solver"), std::string::npos);
        EXPECT_NE(std::string(e.what()).find("cholmod, conjugateGradient"), std::string::npos);
    }
}

// Dropping the factor entries below 1e-16 (scaled) leaves the solution the same to round-off,
// for one, two and three right-hand sides (on this matrix 40 % of the factor is dropped).
TEST(CholmodSolver, DroppedFactorEntriesLeaveTheSolutionToRoundOff) {
    const SparseMatrix A = gridOperator(60, 0.02);
    LinearSolverSettings exactSettings;
    exactSettings.dropTolerance = 0.0;
    CholmodSolver exact(exactSettings), truncated(LinearSolverSettings{});
    exact.setMatrix(A);
    truncated.setMatrix(A);
    EXPECT_DOUBLE_EQ(exact.keptShare(), 1.0);
    EXPECT_LT(truncated.keptShare(), 0.6) << truncated.description();
    EXPECT_NE(truncated.description().find("kept above 1e-16"), std::string::npos) << truncated.description();
    for (int columns = 1; columns <= 3; ++columns) {
        const Eigen::MatrixXd b = Eigen::MatrixXd::Random(A.rows(), columns);
        Eigen::MatrixXd x0 = Eigen::MatrixXd::Zero(A.rows(), columns), x1 = x0;
        exact.solve(b, x0);
        truncated.solve(b, x1);
        EXPECT_LT((x1 - x0).cwiseAbs().maxCoeff() / x0.cwiseAbs().maxCoeff(), 1e-14) << columns << " columns";
        EXPECT_LT((A * x1 - b).norm() / b.norm(), 1e-14) << columns << " columns";
    }
}

// A Laplacian's factor does not decay: nothing worth dropping, CHOLMOD's own solve is kept.
TEST(CholmodSolver, LaplacianFactorIsKeptWhole) {
    SparseMatrix A = gridOperator(40, 1e6);
    CholmodSolver solver(LinearSolverSettings{});
    solver.setMatrix(A);
    EXPECT_GT(solver.keptShare(), 0.6);
    EXPECT_EQ(solver.description().find("kept above"), std::string::npos) << solver.description();
}

TEST(CholmodSolver, NegativeDropToleranceIsRefused) {
    LinearSolverSettings s;
    s.dropTolerance = -1.0;
    EXPECT_THROW(CholmodSolver solver(s), InputError);
}
