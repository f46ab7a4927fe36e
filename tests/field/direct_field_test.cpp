#include "coexplore/field/direct_field.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

// ln sinh(x) for x > 0 without overflow.
double log_sinh(double x) { return x + std::log1p(-std::exp(-2 * x)) - std::log(2.0); }

// A corridor one cell wide along x, cells 1..n solved, walls (0) above and below, the cell at
// x = 0 fixed at 1 and the one at x = n + 1 fixed at 0. Exact solution of the 5-point system:
// psi_i = sinh((n + 1 - i) theta) / sinh((n + 1) theta), cosh theta = 2.
struct Corridor {
    GridGeometry g;
    std::vector<FieldCellKind> kind;
    std::vector<double> fixed;
    explicit Corridor(int n) : g{n + 2, 3, 0.1, 0, 0}, kind(g.size(), FieldCellKind::Fixed), fixed(g.size(), 0.0) {
        for (int x = 1; x <= n; ++x) kind[g.index(x, 1)] = FieldCellKind::Solved;
        fixed[g.index(0, 1)] = 1.0;
    }
    double exact_log(int i) const {
        const double theta = std::acosh(2.0), n = g.width - 2;
        return log_sinh((n + 1 - i) * theta) - log_sinh((n + 1) * theta);
    }
};

}  // namespace

TEST(DirectField, MatchesADenseSolveOnARandomDomain) {
    const GridGeometry g{17, 13, 0.1, 0, 0};
    Rng rng(7);
    std::vector<FieldCellKind> kind(g.size(), FieldCellKind::Solved);
    std::vector<double> fixed(g.size(), 0.0);
    for (int i = 0; i < g.size(); ++i) {
        const Cell c = g.cell_of_index(i);
        if (c.x == 0 || c.y == 0 || c.x == g.width - 1 || c.y == g.height - 1 || rng.uniform() < 0.15) kind[i] = FieldCellKind::Fixed;
        else if (rng.uniform() < 0.03) {
            kind[i] = FieldCellKind::Fixed;
            fixed[i] = rng.uniform(0.5, 5.0);
        }
    }
    kind[g.index(3, 3)] = FieldCellKind::Fixed;
    fixed[g.index(3, 3)] = 2.0;
    // The reference: the same system, dense, by LU.
    std::vector<int> unknown(g.size(), -1);
    int n = 0;
    for (int i = 0; i < g.size(); ++i)
        if (kind[i] == FieldCellKind::Solved) unknown[i] = n++;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd b = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < g.size(); ++i) {
        if (unknown[i] < 0) continue;
        a(unknown[i], unknown[i]) = 4;
        for (const int j : {i - 1, i + 1, i - g.width, i + g.width}) {
            if (unknown[j] >= 0) a(unknown[i], unknown[j]) = -1;
            else b[unknown[i]] += fixed[j];
        }
    }
    const Eigen::VectorXd x = a.partialPivLu().solve(b);
    DirectField f(g);
    const DirectFieldStats stats = f.solve(kind, fixed);
    EXPECT_EQ(stats.unknowns, n);
    for (int i = 0; i < g.size(); ++i) {
        if (unknown[i] < 0) continue;
        if (x[unknown[i]] <= 1e-14) {  // components without a positive value are exactly 0
            EXPECT_EQ(f.psi(i), 0.0) << i;
            continue;
        }
        EXPECT_NEAR(f.psi(i), x[unknown[i]], 1e-12 * x[unknown[i]]) << i;
    }
    EXPECT_EQ(f.log_psi(g.index(3, 3)), std::log(2.0));
    EXPECT_FALSE(f.underflow());
    EXPECT_FALSE(f.long_double());
}

TEST(DirectField, ResolvesACorridorFarBelowTheRangeOfDouble) {
    // 2000 cells of a one-cell corridor: the field falls to about 1e-1144.
    const Corridor c(2000);
    DirectField f(c.g);
    f.solve(c.kind, c.fixed);
    EXPECT_FALSE(f.underflow());
    EXPECT_TRUE(f.long_double());
    for (const int x : {1, 10, 500, 1000, 1500, 1990, 2000}) {
        const int i = c.g.index(x, 1);
        EXPECT_NEAR(f.log_psi(i), c.exact_log(x), 1e-9 * std::abs(c.exact_log(x)) + 1e-12) << x;
    }
    EXPECT_LT(f.log_psi(c.g.index(2000, 1)), -1100 * std::log(10.0));  // below 1e-1100
    // Strictly decreasing all the way: the descent from the far end climbs to the source.
    for (int x = 1; x < 2000; ++x) ASSERT_GT(f.log_psi(c.g.index(x, 1)), f.log_psi(c.g.index(x + 1, 1))) << x;
}

TEST(DirectField, TellsWhenTheFieldFallsBelowLongDouble) {
    // 10000 cells: about 1e-5720, beyond long double's 1e-4951.
    const Corridor c(10000);
    DirectField f(c.g);
    f.solve(c.kind, c.fixed);
    EXPECT_TRUE(f.underflow());
    EXPECT_TRUE(std::isfinite(f.log_psi(c.g.index(100, 1))));
    EXPECT_EQ(f.log_psi(c.g.index(10000, 1)), -std::numeric_limits<double>::infinity());
}

TEST(DirectField, AComponentWithoutAPositiveValueIsExactlyZeroAndNotAnUnderflow) {
    Corridor c(50);
    c.kind[c.g.index(25, 1)] = FieldCellKind::Fixed;  // cuts the corridor: cells 26..50 see only zeros
    DirectField f(c.g);
    f.solve(c.kind, c.fixed);
    for (int x = 26; x <= 50; ++x) EXPECT_EQ(f.psi(c.g.index(x, 1)), 0.0) << x;
    EXPECT_GT(f.psi(c.g.index(24, 1)), 0.0);
    EXPECT_FALSE(f.underflow());
}

TEST(DirectField, AZeroComponentIsToldWithoutTheWholeFieldsCheck) {
    // 2000 cells cut at 1500: cells 1..1499 hold the source's field, down to about 1e-858
    // (beyond double), cells 1501..2000 see only zeros. Reading the zero part answers -infinity
    // from its component alone: no whole-field check, no long-double solve.
    Corridor c(2000);
    c.kind[c.g.index(1500, 1)] = FieldCellKind::Fixed;
    DirectField f(c.g);
    f.solve(c.kind, c.fixed);
    for (const int x : {1501, 1750, 2000}) {
        EXPECT_TRUE(f.zero_component(c.g.index(x, 1))) << x;
        EXPECT_EQ(f.log_psi(c.g.index(x, 1)), -std::numeric_limits<double>::infinity()) << x;
    }
    EXPECT_FALSE(f.long_double());
    EXPECT_FALSE(f.zero_component(c.g.index(1, 1)));
    EXPECT_FALSE(f.zero_component(c.g.index(1499, 1)));
    EXPECT_FALSE(f.zero_component(c.g.index(1500, 1)));  // a fixed cell
    EXPECT_FALSE(f.zero_component(c.g.index(0, 1)));
    EXPECT_FALSE(f.long_double());
    // The part holding the source, read at its far end, still needs the whole field.
    EXPECT_GT(f.log_psi(c.g.index(1499, 1)), -std::numeric_limits<double>::infinity());
    EXPECT_TRUE(f.long_double());
    EXPECT_FALSE(f.underflow());
    // Answers are per solve: with the cut moved beyond the end, every cell has the source.
    Corridor whole(2000);
    f.solve(whole.kind, whole.fixed);
    EXPECT_FALSE(f.zero_component(whole.g.index(1750, 1)));
    // And a positive value beyond the cut makes that part positive too.
    c.fixed[c.g.index(2001, 1)] = 1.0;
    f.solve(c.kind, c.fixed);
    EXPECT_FALSE(f.zero_component(c.g.index(1750, 1)));
    EXPECT_GT(f.log_psi(c.g.index(1750, 1)), -std::numeric_limits<double>::infinity());
}

TEST(DirectField, SolvesAgainAfterTheDomainChangesAndIsReproducible) {
    Corridor c(300);
    DirectField f(c.g), g(c.g);
    f.solve(c.kind, c.fixed);
    // Shorten the corridor and move the source value: the same answer as a fresh solver's.
    c.kind[c.g.index(200, 1)] = FieldCellKind::Fixed;
    c.fixed[c.g.index(0, 1)] = 3.0;
    f.solve(c.kind, c.fixed);
    g.solve(c.kind, c.fixed);
    for (int x = 1; x <= 300; ++x) ASSERT_EQ(f.log_psi(c.g.index(x, 1)), g.log_psi(c.g.index(x, 1))) << x;
    EXPECT_NEAR(f.psi(c.g.index(1, 1)), 3.0 * std::exp(c.exact_log(1)), 1e-3);
}

TEST(DirectField, ValuesWithinTheRangeOfDoubleComeFromTheDoubleSolveAndFarOnesFromLongDouble) {
    // 2000 cells, read from the source end: the first 300 lie above 1e-280 of the source value
    // (about 0.27 per cell), so the double solve answers them; reading the far end asks for
    // the whole field, which then comes from the long-double solve.
    const Corridor c(2000);
    DirectField f(c.g);
    f.solve(c.kind, c.fixed);
    for (int x = 1; x <= 300; ++x) ASSERT_NEAR(f.log_psi(c.g.index(x, 1)), c.exact_log(x), 1e-9 * std::abs(c.exact_log(x)) + 1e-12) << x;
    EXPECT_FALSE(f.long_double());
    EXPECT_NEAR(f.log_psi(c.g.index(1800, 1)), c.exact_log(1800), 1e-9 * std::abs(c.exact_log(1800)));
    EXPECT_TRUE(f.long_double());
    // A new solve starts in double again.
    Corridor shorter(2000);
    shorter.kind[shorter.g.index(100, 1)] = FieldCellKind::Fixed;
    f.solve(shorter.kind, shorter.fixed);
    EXPECT_GT(f.log_psi(shorter.g.index(50, 1)), -200.0);
    EXPECT_FALSE(f.long_double());
}

TEST(DirectField, LazyValuesHaveTheBitsOfTheWholeSolve) {
    // The back substitution per front when a value is read gives what solving every front
    // gives, read in any order, and again after a solve with other boundary values.
    const GridGeometry g{40, 30, 0.1, 0.0, 0.0};
    std::vector<FieldCellKind> kind(static_cast<std::size_t>(g.size()), FieldCellKind::Outside);
    std::vector<double> fixed(static_cast<std::size_t>(g.size()), 0.0);
    for (int y = 1; y < g.height - 1; ++y)
        for (int x = 1; x < g.width - 1; ++x) kind[g.index(x, y)] = (x * 7 + y * 3) % 11 == 0 ? FieldCellKind::Fixed : FieldCellKind::Solved;
    for (int i = 0; i < g.size(); ++i)
        if (kind[i] == FieldCellKind::Fixed) fixed[i] = 1.0 + (i % 5);
    DirectField lazy(g), whole(g);
    for (int round = 0; round < 2; ++round) {
        lazy.solve(kind, fixed);
        whole.solve(kind, fixed);
        whole.underflow();  // checks, hence back-substitutes, the whole field first
        for (int i = g.size() - 1; i >= 0; i -= 7) ASSERT_EQ(lazy.log_psi(i), whole.log_psi(i)) << i;
        for (int i = 0; i < g.size(); ++i) ASSERT_EQ(lazy.log_psi(i), whole.log_psi(i)) << i;
        for (int i = 0; i < g.size(); ++i)
            if (kind[i] == FieldCellKind::Fixed) fixed[i] *= 2.0;
    }
}

TEST(DirectField, AWindowAroundTheNonOutsideCellsGivesTheBitsOfTheWholeGrid) {
    // A known region growing from a corner of a large grid, as exploration makes it; the
    // planner's window is its box. Every value agrees bit for bit with solves over the grid.
    const GridGeometry g{90, 70, 0.1, 0.0, 0.0};
    DirectField windowed(g), whole(g);
    for (const int size : {10, 25, 26, 50, 68}) {
        std::vector<FieldCellKind> kind(static_cast<std::size_t>(g.size()), FieldCellKind::Outside);
        std::vector<double> fixed(static_cast<std::size_t>(g.size()), 0.0);
        for (int y = 1; y < size; ++y)
            for (int x = 1; x < size; ++x) {
                const int i = g.index(x, y);
                const bool frontier = x == size - 1 || y == size - 1;
                kind[i] = frontier || (x * 5 + y * 3) % 13 == 0 ? FieldCellKind::Fixed : FieldCellKind::Solved;
                fixed[i] = frontier ? 1.0 + 0.1 * (x % 7) : 0.0;
            }
        windowed.solve(kind, fixed, GridBox{1, 1, size, size});
        whole.solve(kind, fixed);
        for (int i = 0; i < g.size(); ++i) ASSERT_EQ(windowed.log_psi(i), whole.log_psi(i)) << size << " " << i;
    }
}

TEST(DirectField, RefusesASolvedCellOnTheBorder) {
    Corridor c(10);
    c.kind[c.g.index(3, 0)] = FieldCellKind::Solved;
    DirectField f(c.g);
    EXPECT_THROW(f.solve(c.kind, c.fixed), PreconditionError);
}

}  // namespace coex
