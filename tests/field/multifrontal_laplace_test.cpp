#include "coexplore/field/multifrontal_laplace.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>

#include "coexplore/util/error.hpp"
#include "coexplore/util/rng.hpp"

namespace coex {

namespace {

// A random domain: interior cells in the domain with probability 1 - holes, the border never.
std::vector<std::uint8_t> random_domain(const GridGeometry& g, Rng& rng, double holes) {
    std::vector<std::uint8_t> d(g.size(), 0);
    for (int i = 0; i < g.size(); ++i) {
        const Cell c = g.cell_of_index(i);
        d[i] = c.x > 0 && c.y > 0 && c.x < g.width - 1 && c.y < g.height - 1 && rng.uniform() >= holes;
    }
    return d;
}

// The reference: the 5-point system on the domain, dense, by LU.
std::vector<double> dense_solve(const GridGeometry& g, const std::vector<std::uint8_t>& d, const std::vector<double>& b) {
    std::vector<int> id(g.size(), -1);
    int n = 0;
    for (int i = 0; i < g.size(); ++i)
        if (d[i]) id[i] = n++;
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
    Eigen::VectorXd r(n);
    for (int i = 0; i < g.size(); ++i) {
        if (!d[i]) continue;
        a(id[i], id[i]) = 4;
        r[id[i]] = b[i];
        for (const int j : {i - g.width, i - 1, i + 1, i + g.width})
            if (d[j]) a(id[i], id[j]) = -1;
    }
    const Eigen::VectorXd x = a.partialPivLu().solve(r);
    std::vector<double> out(g.size(), 0.0);
    for (int i = 0; i < g.size(); ++i)
        if (d[i]) out[i] = x[id[i]];
    return out;
}

std::vector<double> random_rhs(const GridGeometry& g, Rng& rng) {
    std::vector<double> b(g.size());
    for (double& v : b) v = rng.uniform() < 0.1 ? rng.uniform(0.0, 3.0) : 0.0;
    return b;
}

double max_relative_difference(const std::vector<double>& a, const std::vector<double>& b, const std::vector<std::uint8_t>& d) {
    double worst = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (d[i]) worst = std::max(worst, std::abs(a[i] - b[i]) / std::max(std::abs(b[i]), 1e-300));
    return worst;
}

// Factorises and solves (d, b) in the window w and on the whole grid: the same bits?
::testing::AssertionResult windowed_equals_whole(MultifrontalLaplace& windowed, MultifrontalLaplace& whole, const std::vector<std::uint8_t>& d,
                                                 const GridBox& w, const std::vector<double>& b) {
    windowed.factorise(d, w);
    whole.factorise(d);
    std::vector<double> xw, xa;
    windowed.solve(b, xw);
    whole.solve(b, xa);
    if (xw == xa) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the windowed solve differs from the whole grid's";
}

}  // namespace

TEST(MultifrontalLaplace, MatchesADenseSolveOnRandomDomains) {
    Rng rng(11);
    for (const GridGeometry g : {GridGeometry{23, 17, 0.1, 0, 0}, GridGeometry{9, 40, 0.1, 0, 0}, GridGeometry{3, 3, 0.1, 0, 0}}) {
        const std::vector<std::uint8_t> d = random_domain(g, rng, 0.2);
        const std::vector<double> b = random_rhs(g, rng);
        MultifrontalLaplace mf(g);
        mf.factorise(d);
        std::vector<double> x;
        mf.solve(b, x);
        EXPECT_LT(max_relative_difference(x, dense_solve(g, d, b), d), 1e-10) << g.width << " x " << g.height;
    }
}

TEST(MultifrontalLaplace, RefactorisesOnlyTheFrontsAroundAChangeAndGivesTheBitsOfAFreshFactorisation) {
    const GridGeometry g{44, 36, 0.1, 0, 0};
    Rng rng(3);
    std::vector<std::uint8_t> d = random_domain(g, rng, 0.1);
    const std::vector<double> b = random_rhs(g, rng);
    MultifrontalLaplace kept(g);
    const MultifrontalStats first = kept.factorise(d);
    EXPECT_GT(first.factorised, 100);
    // Two cells change near one corner: a path of fronts to the root is factorised again.
    d[g.index(5, 5)] ^= 1;
    d[g.index(6, 5)] ^= 1;
    const MultifrontalStats second = kept.factorise(d);
    EXPECT_GT(second.factorised, 0);
    EXPECT_LT(second.factorised * 10, first.factorised);
    EXPECT_LT(second.factorised_entries * 2, second.factor_entries);
    std::vector<double> x_kept, x_fresh;
    kept.solve(b, x_kept);
    MultifrontalLaplace fresh(g);
    fresh.factorise(d);
    fresh.solve(b, x_fresh);
    EXPECT_EQ(x_kept, x_fresh);  // bit for bit
    EXPECT_LT(max_relative_difference(x_kept, dense_solve(g, d, b), d), 1e-10);
}

TEST(MultifrontalLaplace, AWorkerForTheSecondSubtreeGivesTheBitsOfOneThread) {
    // The root's second subtree factorised on a worker: the same solutions, bit for bit, and
    // the same counts, on a fresh factorisation, after changes in one half, in both halves and
    // in a window, and on grids whose root has fronts on one side only.
    WorkerThread worker;
    Rng rng(17);
    for (const GridGeometry g : {GridGeometry{44, 36, 0.1, 0, 0}, GridGeometry{9, 60, 0.1, 0, 0}, GridGeometry{4, 4, 0.1, 0, 0}}) {
        std::vector<std::uint8_t> d = random_domain(g, rng, 0.15);
        MultifrontalLaplace one(g), two(g);
        two.use_worker(&worker);
        for (int step = 0; step < 6; ++step) {
            const MultifrontalStats a = one.factorise(d), b = two.factorise(d);
            EXPECT_EQ(a.fronts, b.fronts);
            EXPECT_EQ(a.factorised, b.factorised);
            EXPECT_EQ(a.factor_entries, b.factor_entries);
            EXPECT_EQ(a.factorised_entries, b.factorised_entries);
            const std::vector<double> rhs = random_rhs(g, rng);
            std::vector<double> xa, xb;
            one.solve(rhs, xa);
            two.solve(rhs, xb);
            ASSERT_EQ(xa, xb) << g.width << " x " << g.height << ", step " << step;
            if (g.width * g.height > 16) {
                EXPECT_LT(max_relative_difference(xb, dense_solve(g, d, rhs), d), 1e-10);
            }
            // Changes: near one corner (one subtree), then at random anywhere (both).
            for (int k = 0; k < 1 + 4 * (step % 2); ++k) {
                const int x = step % 2 ? 1 + static_cast<int>(rng.uniform() * (g.width - 2)) : 1 + k % 2;
                const int y = step % 2 ? 1 + static_cast<int>(rng.uniform() * (g.height - 2)) : 1;
                if (x < g.width - 1 && y < g.height - 1) d[g.index(x, y)] ^= 1;
            }
        }
    }
}

TEST(MultifrontalLaplace, NewBoundaryValuesOnTheSameDomainNeedNoFactorisation) {
    const GridGeometry g{30, 30, 0.1, 0, 0};
    Rng rng(5);
    const std::vector<std::uint8_t> d = random_domain(g, rng, 0.15);
    MultifrontalLaplace mf(g);
    mf.factorise(d);
    EXPECT_EQ(mf.factorise(d).factorised, 0);
    const std::vector<double> b = random_rhs(g, rng);
    std::vector<double> x;
    mf.solve(b, x);
    EXPECT_LT(max_relative_difference(x, dense_solve(g, d, b), d), 1e-10);
}

TEST(MultifrontalLaplace, AChangedRightHandSideRecomputesTheForwardSubstitutionAboveItOnly) {
    const GridGeometry g{40, 40, 0.1, 0, 0};
    Rng rng(9);
    // A random domain over the whole grid, and a strip 3 cells high along the bottom, which the
    // vertical separators cross and the horizontal ones miss: fronts without own cells lie
    // between the changed cells' fronts and the root.
    std::vector<std::uint8_t> strip(g.size(), 0);
    for (int y = 1; y < 4; ++y)
        for (int x = 1; x < g.width - 1; ++x) strip[g.index(x, y)] = 1;
    for (const bool whole : {true, false}) {
        const std::vector<std::uint8_t> d = whole ? random_domain(g, rng, 0.1) : strip;
        std::vector<double> b = random_rhs(g, rng);
        MultifrontalLaplace mf(g);
        const MultifrontalStats s = mf.factorise(d);
        std::vector<double> x;
        mf.solve(b, x);
        for (const Cell c : {Cell{5, 2}, Cell{20, 1}, Cell{33, 3}}) {
            b[g.index(c)] += 1.0;  // one value changes: the fronts from its owner to the root
            mf.solve(b, x);
            EXPECT_LT(mf.forward_computed() * (whole ? 5 : 2), s.fronts);
            MultifrontalLaplace fresh(g);
            fresh.factorise(d);
            std::vector<double> x_fresh;
            fresh.solve(b, x_fresh);
            EXPECT_EQ(x, x_fresh);  // bit for bit
            EXPECT_LT(max_relative_difference(x, dense_solve(g, d, b), d), 1e-10);
        }
    }
}

TEST(MultifrontalLaplace, ASolutionReadPerCellBackSubstitutesTheFrontsAboveItOnlyWithTheSameBits) {
    const GridGeometry g{60, 50, 0.1, 0, 0};
    Rng rng(13);
    const std::vector<std::uint8_t> d = random_domain(g, rng, 0.1);
    const std::vector<double> b = random_rhs(g, rng);
    MultifrontalLaplace whole(g), lazy(g);
    const MultifrontalStats s = whole.factorise(d);
    std::vector<double> x;
    whole.solve(b, x);
    lazy.factorise(d);
    lazy.forward(b);
    EXPECT_EQ(lazy.back_computed(), 0);
    // One cell: its front and those above it, a small part of all.
    const int cell = g.index(7, 9);
    ASSERT_TRUE(d[cell]);
    EXPECT_EQ(lazy.solution(cell), x[cell]);
    const int one = lazy.back_computed();
    EXPECT_GT(one, 0);
    EXPECT_LT(one * 5, s.fronts);
    EXPECT_EQ(lazy.solution(cell), x[cell]);
    EXPECT_EQ(lazy.back_computed(), one);  // once per forward
    // Every cell, in an order against the tree's: the bits of the whole solve; 0 outside.
    for (int i = g.size() - 1; i >= 0; --i) ASSERT_EQ(lazy.solution(i), d[i] ? x[i] : 0.0) << i;
    // A new forward forgets the back substitution; a new factorisation asks for a forward.
    lazy.forward(b);
    EXPECT_EQ(lazy.back_computed(), 0);
    lazy.factorise(d);
    EXPECT_THROW(lazy.solution(cell), PreconditionError);
}

TEST(MultifrontalLaplace, AGrowingWindowGivesTheBitsOfTheWholeGrid) {
    // Domains that grow from one corner of a 70 x 60 grid, each inside its window; windowed and
    // whole-grid factorisations and solves agree bit for bit, also when a window stops holding
    // the last one (then the whole grid is compared again).
    const GridGeometry g{70, 60, 0.1, 0, 0};
    Rng rng(21);
    MultifrontalLaplace windowed(g), whole(g);
    const std::vector<std::uint8_t> full = random_domain(g, rng, 0.1);
    const std::vector<GridBox> windows{{1, 1, 12, 9}, {1, 1, 30, 20}, {1, 1, 31, 40}, {5, 5, 25, 25}, {1, 1, 69, 59}};
    for (const GridBox& w : windows) {
        std::vector<std::uint8_t> d(g.size(), 0);
        for (int y = w.y0; y < w.y1; ++y)
            for (int x = w.x0; x < w.x1; ++x) d[g.index(x, y)] = full[g.index(x, y)];
        const std::vector<double> b = random_rhs(g, rng);
        const MultifrontalStats sw = windowed.factorise(d, w), sa = whole.factorise(d);
        EXPECT_EQ(sw.fronts, sa.fronts);
        EXPECT_EQ(sw.factor_entries, sa.factor_entries);
        std::vector<double> xw, xa;
        windowed.solve(b, xw);
        whole.solve(b, xa);
        ASSERT_EQ(xw, xa) << w.x1 << " x " << w.y1;
        std::vector<int> order;
        windowed.elimination_order(w, order);
        std::vector<int> in_domain, all_in_domain;
        for (const int c : order)
            if (d[c]) in_domain.push_back(c);
        for (const int c : windowed.elimination_order())
            if (d[c]) all_in_domain.push_back(c);
        EXPECT_EQ(in_domain, all_in_domain);  // the same order of the domain, fewer cells walked
        EXPECT_LE(order.size(), static_cast<std::size_t>(g.size()));
    }
}

TEST(MultifrontalLaplace, ACellThatLeavesTheDomainIsZeroAndTheRestAreAFreshSolvesBits) {
    // Kept between solves: cells leave and join the domain, the right-hand side changes in a few
    // cells; every solution, outside the domain too, is that of a fresh factorisation, bit for
    // bit (the forward substitution starts only the fronts it redoes from b, so x outside the
    // domain is only what factorise cleared).
    const GridGeometry g{36, 30, 0.1, 0, 0};
    Rng rng(41);
    std::vector<std::uint8_t> d = random_domain(g, rng, 0.15);
    std::vector<double> b = random_rhs(g, rng);
    MultifrontalLaplace kept(g);
    for (int step = 0; step < 12; ++step) {
        if (step > 0) {
            for (int k = 0; k < 8; ++k) {
                const int i = g.index(1 + static_cast<int>(rng.uniform() * (g.width - 2)), 1 + static_cast<int>(rng.uniform() * (g.height - 2)));
                d[i] = step % 3 == 0 ? 1 : 0;  // mostly leaving
            }
            for (int k = 0; k < 3; ++k) b[static_cast<std::size_t>(rng.uniform() * g.size())] = rng.uniform(0.0, 3.0);
        }
        kept.factorise(d);
        std::vector<double> x;
        kept.solve(b, x);
        MultifrontalLaplace fresh(g);
        fresh.factorise(d);
        std::vector<double> x_fresh;
        fresh.solve(b, x_fresh);
        for (int i = 0; i < g.size(); ++i) {
            if (!d[i]) {
                ASSERT_EQ(x[i], 0.0) << "step " << step << " cell " << i;
            }
            ASSERT_EQ(x[i], x_fresh[i]) << "step " << step << " cell " << i;
        }
    }
}

TEST(MultifrontalLaplace, RandomChangesAlongTheEdgeOfAGrowingWindowGiveTheBitsOfTheWholeGrid) {
    // Many small steps: the window grows by a cell or two now and then, and cells flip in and
    // out of the domain, most of them on the window's edge (whose neighbours outside mark
    // fronts that are not walked). Windowed and whole-grid solves agree bit for bit throughout.
    const GridGeometry g{64, 48, 0.1, 0, 0};
    Rng rng(33);
    MultifrontalLaplace windowed(g), whole(g);
    GridBox w{1, 1, 6, 5};
    std::vector<std::uint8_t> d(g.size(), 0);
    for (int step = 0; step < 150; ++step) {
        if (rng.uniform() < 0.3) w = {1, 1, std::min(g.width - 1, w.x1 + 1 + static_cast<int>(rng.uniform() * 2)), std::min(g.height - 1, w.y1 + (rng.uniform() < 0.5 ? 1 : 0))};
        for (int k = 0; k < 12; ++k) {
            const bool edge = rng.uniform() < 0.7;
            int x = w.x0 + static_cast<int>(rng.uniform() * (w.x1 - w.x0)), y = w.y0 + static_cast<int>(rng.uniform() * (w.y1 - w.y0));
            if (edge && rng.uniform() < 0.5) x = w.x1 - 1;  // the right edge
            else if (edge) y = w.y1 - 1;                    // the top edge
            d[g.index(x, y)] ^= 1;
        }
        ASSERT_TRUE(windowed_equals_whole(windowed, whole, d, w, random_rhs(g, rng))) << "step " << step;
    }
}

TEST(MultifrontalLaplace, AFrontLeftDirtyOutsideTheWindowPassesItsNextChangeOnToItsAncestors) {
    // Fronts outside the window are not walked, so they stay dirty: from the first call (a
    // large map's tree is factorised only where its window is), or marked as neighbours of a
    // changed cell on the window's edge. When the window later grows over one and cells inside
    // it, away from the old window, join the domain, its ancestors, walked and clean, must be
    // factorised again too. Windowed and whole-grid solves agree bit for bit at each step.
    const GridGeometry g{48, 40, 0.1, 0, 0};
    for (const bool flip_edge : {false, true}) {
        MultifrontalLaplace windowed(g), whole(g);
        std::vector<std::uint8_t> d(g.size(), 0);
        const GridBox small{1, 1, 10, 9};
        for (int y = small.y0; y < small.y1; ++y)
            for (int x = small.x0; x < small.x1; ++x) d[g.index(x, y)] = 1;
        Rng rng(flip_edge ? 5 : 4);
        auto step = [&](const GridBox& w, const char* what) {
            ASSERT_TRUE(windowed_equals_whole(windowed, whole, d, w, random_rhs(g, rng))) << what << (flip_edge ? ", after a flip on the edge" : "");
        };
        step(small, "the first window");
        if (flip_edge) {
            d[g.index(small.x1 - 1, 5)] = 0;  // its neighbour outside the window is marked, not walked
            step(small, "a cell on the edge");
        }
        const GridBox all{1, 1, g.width - 1, g.height - 1};
        for (int y = 3; y < 8; ++y)  // apart from the old window (no changed cell beside it), across the root's line
            for (int x = 14; x < 34; ++x) d[g.index(x, y)] = 1;
        step(all, "a block outside the first window");
        for (int y = 20; y < 30; ++y)
            for (int x = 30; x < 40; ++x) d[g.index(x, y)] = 1;
        step(all, "a second block");
    }
}

TEST(MultifrontalLaplace, SmallValuesFarFromTheSourceKeepTheirRelativeAccuracy) {
    // A one-cell corridor of 400 cells with 1 at one end: the solution decays by 2 - sqrt 3 per
    // cell, to about 1e-229 at the far end; every value comes out with a small relative error.
    const int n = 400;
    const GridGeometry g{n + 2, 3, 0.1, 0, 0};
    std::vector<std::uint8_t> d(g.size(), 0);
    std::vector<double> b(g.size(), 0.0);
    for (int x = 1; x <= n; ++x) d[g.index(x, 1)] = 1;
    b[g.index(1, 1)] = 1.0;
    MultifrontalLaplace mf(g);
    mf.factorise(d);
    std::vector<double> x;
    mf.solve(b, x);
    const double theta = std::acosh(2.0);
    for (int i = 1; i <= n; i += 37) {
        // psi_i = sinh((n + 1 - i) theta) / sinh((n + 1) theta), in logarithms.
        auto log_sinh = [](double v) { return v + std::log1p(-std::exp(-2 * v)) - std::log(2.0); };
        const double exact = log_sinh((n + 1 - i) * theta) - log_sinh((n + 1) * theta);
        EXPECT_NEAR(std::log(x[g.index(i, 1)]), exact, 1e-9) << i;
    }
}

TEST(MultifrontalLaplace, RefusesADomainCellOnTheBorder) {
    const GridGeometry g{6, 5, 0.1, 0, 0};
    std::vector<std::uint8_t> d(g.size(), 0);
    d[g.index(5, 2)] = 1;
    MultifrontalLaplace mf(g);
    EXPECT_THROW(mf.factorise(d), PreconditionError);
    std::vector<double> x;
    EXPECT_THROW(mf.solve(std::vector<double>(g.size(), 0.0), x), PreconditionError);  // nothing factorised
}

TEST(MultifrontalLaplace, AnEmptyDomainSolvesToNothing) {
    const GridGeometry g{8, 8, 0.1, 0, 0};
    MultifrontalLaplace mf(g);
    const MultifrontalStats s = mf.factorise(std::vector<std::uint8_t>(g.size(), 0));
    EXPECT_EQ(s.fronts, 0);
    std::vector<double> x;
    mf.solve(std::vector<double>(g.size(), 1.0), x);
    for (double v : x) EXPECT_EQ(v, 0.0);
}

}  // namespace coex
