// The QP solver on the Maros-Meszaros problems of tests/data and on infeasible problems.
#include "coexplore/traj/qp_solver.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "../test_support.hpp"
#include "coexplore/util/atomic_file.hpp"

namespace coex {

namespace {

Eigen::SparseMatrix<double> triplets(const nlohmann::json& j, Eigen::Index rows, Eigen::Index cols) {
    std::vector<Eigen::Triplet<double>> t;
    const auto& r = j["rows"];
    const auto& c = j["cols"];
    const auto& v = j["vals"];
    for (std::size_t k = 0; k < r.size(); ++k) t.emplace_back(r[k].get<int>(), c[k].get<int>(), v[k].get<double>());
    Eigen::SparseMatrix<double> m(rows, cols);
    m.setFromTriplets(t.begin(), t.end());
    return m;
}

Eigen::VectorXd vec(const nlohmann::json& j) {
    Eigen::VectorXd v(static_cast<Eigen::Index>(j.size()));
    for (std::size_t k = 0; k < j.size(); ++k) v[static_cast<Eigen::Index>(k)] = j[k].is_null() ? 0.0 : j[k].get<double>();
    return v;
}

// One problem of tests/data/maros_meszaros.json.
QpProblem load_problem(const nlohmann::json& pj) {
    const Eigen::Index n = pj["n"], m = pj["m"];
    QpProblem p;
    p.P = triplets(pj["P"], n, n);
    p.q = vec(pj["q"]);
    p.A = triplets(pj["A"], m, n);
    p.l = vec(pj["l"]);
    p.u = vec(pj["u"]);
    p.r = pj["r"];
    return p;
}

}  // namespace

TEST(QpSolver, MarosMeszarosProblemsReachTheirOptima) {
    const auto data = nlohmann::json::parse(read_file(test::data_path("maros_meszaros.json")));
    int solved = 0;
    for (const auto& pj : data["problems"]) {
        const std::string name = pj["name"];
        const QpProblem p = load_problem(pj);
        const double expected = pj["objective"];
        const QpResult r = solve_qp(p);
        EXPECT_EQ(r.status, QpStatus::Solved) << name << ": " << to_string(r.status) << " after " << r.iterations << " iterations, primal " << r.primal_residual << " dual " << r.dual_residual << " objective " << r.objective;
        if (name == "HS268") EXPECT_NEAR(r.objective, expected, 1e-5) << name;
        else EXPECT_NEAR(r.objective, expected, 1e-6 * std::abs(expected) + (expected == 0.0 ? 1e-9 : 0.0)) << name;
        EXPECT_LT(r.primal_residual, 1e-6) << name;
        solved += r.status == QpStatus::Solved;
    }
    EXPECT_EQ(solved, 20);
}

TEST(QpSolver, DetectsInfeasibleProblems) {
    // x >= 1 and x <= 0 through two rows; and x + y = 1, x + y = 2.
    QpProblem a;
    a.P.resize(1, 1);
    a.q = Eigen::VectorXd::Ones(1);
    a.A.resize(2, 1);
    a.A.insert(0, 0) = 1.0;
    a.A.insert(1, 0) = 1.0;
    a.l = Eigen::Vector2d(1.0, -1e30);
    a.u = Eigen::Vector2d(1e30, 0.0);
    EXPECT_EQ(solve_qp(a).status, QpStatus::PrimalInfeasible);

    QpProblem b;
    b.P.resize(2, 2);
    b.P.insert(0, 0) = 1.0;
    b.P.insert(1, 1) = 1.0;
    b.q = Eigen::VectorXd::Zero(2);
    b.A.resize(2, 2);
    b.A.insert(0, 0) = b.A.insert(0, 1) = 1.0;
    b.A.insert(1, 0) = b.A.insert(1, 1) = 1.0;
    b.l = b.u = Eigen::Vector2d(1.0, 2.0);
    EXPECT_EQ(solve_qp(b).status, QpStatus::PrimalInfeasible);

    // Box 0 <= x <= 1 with 2 <= x0 + x1 <= 3 reachable only at... infeasible: x0 + x1 >= 2.5.
    QpProblem c;
    c.P.resize(2, 2);
    c.q = Eigen::Vector2d(1.0, 1.0);
    c.A.resize(3, 2);
    c.A.insert(0, 0) = 1.0;
    c.A.insert(1, 1) = 1.0;
    c.A.insert(2, 0) = c.A.insert(2, 1) = 1.0;
    c.l = Eigen::Vector3d(0.0, 0.0, 2.5);
    c.u = Eigen::Vector3d(1.0, 1.0, 1e30);
    EXPECT_EQ(solve_qp(c).status, QpStatus::PrimalInfeasible);
}

TEST(QpSolver, DetectsUnboundedProblems) {
    QpProblem p;
    p.P.resize(2, 2);
    p.P.insert(0, 0) = 1.0;  // x1 free and linear in the objective, only bounded below: unbounded
    p.q = Eigen::Vector2d(0.0, -1.0);
    p.A.resize(1, 2);
    p.A.insert(0, 1) = 1.0;
    p.l = Eigen::VectorXd::Constant(1, 0.0);
    p.u = Eigen::VectorXd::Constant(1, 1e30);
    EXPECT_EQ(solve_qp(p).status, QpStatus::DualInfeasible);
}

}  // namespace coex

namespace coex {

TEST(QpSolver, AWorkspaceSharedByProblemsOfOnePatternGivesTheirOwnSolutionsBitForBit) {
    // Every Maros-Meszaros problem twice through one workspace, with its values scaled the
    // second time (same pattern, other numbers), interleaved with the others (other patterns):
    // each result equals the one without a workspace.
    const auto data = nlohmann::json::parse(read_file(test::data_path("maros_meszaros.json")));
    QpWorkspace workspace;
    int compared = 0;
    for (const auto& pj : data["problems"]) {
        const QpProblem p = load_problem(pj);
        for (const double scale : {1.0, 1.5}) {
            QpProblem s = p;
            s.P *= scale;
            s.q *= 1.0 / scale;
            const QpResult alone = solve_qp(s);
            const QpResult shared = solve_qp(s, {}, workspace);
            EXPECT_EQ(alone.status, shared.status) << pj["name"];
            EXPECT_EQ(alone.iterations, shared.iterations) << pj["name"];
            ASSERT_EQ(alone.x.size(), shared.x.size());
            for (Eigen::Index k = 0; k < alone.x.size(); ++k) EXPECT_EQ(alone.x[k], shared.x[k]) << pj["name"] << " x" << k;
            ++compared;
        }
    }
    EXPECT_EQ(compared, 40);
}

}  // namespace coex
