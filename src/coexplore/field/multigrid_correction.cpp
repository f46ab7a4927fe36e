#include "coexplore/field/multigrid_correction.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "coexplore/util/error.hpp"

// The kernels below are flat loops over a level's cells, written so that the compiler vectorises
// them; on x86-64 GCC also builds AVX2 and AVX-512 versions, chosen when the program starts. The
// arithmetic is the same in every version (no FMA contraction in ISO C++ mode, a fixed summation
// order), so results are bit-identical across processors. Not under ThreadSanitizer: the
// clones' resolver runs before its runtime starts, and its instrumentation crashes there.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && !defined(__SANITIZE_THREAD__)
#define COEX_VECTOR_CLONES __attribute__((target_clones("avx512f", "avx2", "default")))
#else
#define COEX_VECTOR_CLONES
#endif

namespace coex {

namespace {

// One colour of a red-black Gauss-Seidel sweep (over-relaxed by omega), out of place: cells of
// the colour get the new value from x, all others keep theirs.
COEX_VECTOR_CLONES void colour_pass(const float* __restrict x, float* __restrict out, const float* __restrict b,
                                    const float* __restrict colour, float which, float omega, int begin, int end, int w) {
    for (int i = begin; i < end; ++i) {
        const float keep = x[i];  // loaded unconditionally, so the select vectorises
        const float gs = 0.25f * (b[i] + x[i + 1] + x[i - 1] + x[i + w] + x[i - w]);
        out[i] = colour[i] == which ? keep + omega * (gs - keep) : keep;
    }
}

// r = b - A x on active cells, 0 elsewhere (single precision, inside the V-cycle).
COEX_VECTOR_CLONES void residual(const float* __restrict x, const float* __restrict b, float* __restrict r,
                                 const float* __restrict colour, int begin, int end, int w) {
    for (int i = begin; i < end; ++i) {
        const float ax = 4.0f * x[i] - (x[i + 1] + x[i - 1] + x[i + w] + x[i - w]);
        r[i] = colour[i] != 0.0f ? b[i] - ax : 0.0f;
    }
}

// q = A p on active cells, 0 elsewhere (double precision, for conjugate gradients).
COEX_VECTOR_CLONES void apply_laplacian(const double* __restrict p, double* __restrict q, const double* __restrict mask,
                                        int begin, int end, int w) {
    for (int i = begin; i < end; ++i) q[i] = mask[i] * (4.0 * p[i] - (p[i + 1] + p[i - 1] + p[i + w] + p[i - w]));
}

// Dot product with eight partial sums in a fixed order (reproducible).
COEX_VECTOR_CLONES double dot(const double* __restrict a, const double* __restrict b, std::size_t n) {
    double s[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const std::size_t n8 = n - n % 8;
    for (std::size_t i = 0; i < n8; i += 8)
        for (std::size_t k = 0; k < 8; ++k) s[k] += a[i + k] * b[i + k];
    for (std::size_t i = n8; i < n; ++i) s[0] += a[i] * b[i];
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// e += alpha p, r -= alpha q, and the V-cycle's right-hand side b = r in single precision.
// Returns max |r|: the bit patterns of non-negative doubles order as their values, and an
// integer maximum vectorises.
COEX_VECTOR_CLONES double cg_update(double* __restrict e, double* __restrict r, float* __restrict b,
                                    const double* __restrict p, const double* __restrict q, double alpha, std::size_t n) {
    std::uint64_t largest = 0;
    for (std::size_t i = 0; i < n; ++i) {
        e[i] += alpha * p[i];
        const double ri = r[i] - alpha * q[i];
        r[i] = ri;
        b[i] = static_cast<float>(ri);
        std::uint64_t bits;
        std::memcpy(&bits, &ri, sizeof bits);
        largest = std::max<std::uint64_t>(largest, bits & 0x7fffffffffffffffULL);
    }
    double value;
    std::memcpy(&value, &largest, sizeof value);
    return value;
}

// r . z with z the V-cycle's single-precision result.
COEX_VECTOR_CLONES double dot_mixed(const double* __restrict r, const float* __restrict z, std::size_t n) {
    double s[8] = {0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
    const std::size_t n8 = n - n % 8;
    for (std::size_t i = 0; i < n8; i += 8)
        for (std::size_t k = 0; k < 8; ++k) s[k] += r[i + k] * static_cast<double>(z[i + k]);
    for (std::size_t i = n8; i < n; ++i) s[0] += r[i] * static_cast<double>(z[i]);
    return ((s[0] + s[1]) + (s[2] + s[3])) + ((s[4] + s[5]) + (s[6] + s[7]));
}

// p = z + beta p.
COEX_VECTOR_CLONES void cg_direction(double* __restrict p, const float* __restrict z, double beta, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) p[i] = static_cast<double>(z[i]) + beta * p[i];
}

// One coarse row of the restriction: b[x] = sum of the fine residual around fine (2x, 2y), with
// r pointing at fine row 2y; x = 1 .. columns.
COEX_VECTOR_CLONES void restrict_row(const float* __restrict r, float* __restrict b, const float* __restrict colour,
                                     int columns, int fw) {
    for (int x = 1; x <= columns; ++x) {
        const int fi = 2 * x;
        const float s = r[fi] + 0.5f * (r[fi + 1] + r[fi - 1] + r[fi + fw] + r[fi - fw]) +
                        0.25f * (r[fi + fw + 1] + r[fi + fw - 1] + r[fi - fw + 1] + r[fi - fw - 1]);
        b[x] = colour[x] != 0.0f ? s : 0.0f;
    }
}

// One fine row of the prolongation from the interpolated coarse row t: fine 2X gets t[X], fine
// 2X + 1 the mean of t[X] and t[X + 1]; only active cells are corrected. X = 0 .. pairs - 1
// covers fine cells 0 .. 2 pairs - 1 (fine cell 0 is margin, inactive).
COEX_VECTOR_CLONES void prolong_row(const float* __restrict t, float* __restrict x, const float* __restrict colour, int pairs) {
    for (int X = 0; X < pairs; ++X) {
        const float even = colour[2 * X] != 0.0f ? t[X] : 0.0f;
        const float odd = colour[2 * X + 1] != 0.0f ? 0.5f * (t[X] + t[X + 1]) : 0.0f;
        x[2 * X] += even;
        x[2 * X + 1] += odd;
    }
}

double max_abs(const std::vector<double>& v) {
    double m = 0.0;
    for (double a : v) m = std::max(m, std::abs(a));
    return m;
}

}  // namespace

MultigridCorrection::MultigridCorrection(MultigridParams params) : params_(params) {
    require(params.residual_tolerance > 0.0, "MultigridCorrection: residual tolerance must be positive");
    require(params.max_iterations >= 0, "MultigridCorrection: iterations must be non-negative");
    require(params.smoother_omega > 0.0 && params.smoother_omega < 2.0, "MultigridCorrection: smoother omega must be in (0, 2)");
    require(params.smoothing_sweeps >= 1, "MultigridCorrection: at least one smoothing sweep");
    require(params.coarsest_size >= 1, "MultigridCorrection: the coarsest level needs a size");
}

void MultigridCorrection::build_hierarchy(const GridGeometry& g, const std::vector<std::uint8_t>& solved) {
    int x_min = g.width, y_min = g.height, x_max = -1, y_max = -1;
    for (int y = 0; y < g.height; ++y) {
        const std::uint8_t* row = solved.data() + static_cast<std::size_t>(y) * g.width;
        for (int x = 0; x < g.width; ++x) {
            if (!row[x]) continue;
            x_min = std::min(x_min, x);
            x_max = std::max(x_max, x);
            y_min = std::min(y_min, y);
            y_max = y;
        }
    }
    level_count_ = 0;
    if (x_max < 0) return;
    require(x_min > 0 && y_min > 0 && x_max + 1 < g.width && y_max + 1 < g.height,
            "MultigridCorrection: a solved cell lies on the grid border");
    if (levels_.empty()) levels_.resize(1);
    // Level 0: the bounding box of the solved cells with a one-cell inactive margin.
    box_x0_ = x_min - 1;
    box_y0_ = y_min - 1;
    auto reset = [](Level& l, int w, int h) {
        l.w = w;
        l.h = h;
        const std::size_t n = static_cast<std::size_t>(w) * h;
        for (std::vector<float>* v : {&l.colour, &l.x, &l.x_next, &l.b, &l.r}) v->assign(n, 0.0f);
        l.active_count = 0;
    };
    auto activate = [](Level& l, int x, int y) {
        l.colour[y * l.w + x] = (x + y) % 2 == 0 ? 1.0f : 2.0f;
        ++l.active_count;
    };
    reset(levels_[0], x_max - x_min + 3, y_max - y_min + 3);
    for (int y = 1; y + 1 < levels_[0].h; ++y) {
        const std::uint8_t* row = solved.data() + static_cast<std::size_t>(y + box_y0_) * g.width + box_x0_;
        for (int x = 1; x + 1 < levels_[0].w; ++x)
            if (row[x]) activate(levels_[0], x, y);
    }
    mask_.resize(levels_[0].colour.size());
    for (std::size_t i = 0; i < mask_.size(); ++i) mask_[i] = levels_[0].colour[i] != 0.0f ? 1.0 : 0.0;
    level_count_ = 1;
    while (levels_[level_count_ - 1].active_count > params_.coarsest_size && levels_[level_count_ - 1].w > 5 &&
           levels_[level_count_ - 1].h > 5) {
        if (levels_.size() == level_count_) levels_.emplace_back();
        const Level& f = levels_[level_count_ - 1];
        Level& c = levels_[level_count_];
        // Coarse (X, Y) is fine (2X, 2Y); one more column and row keep an inactive margin.
        reset(c, (f.w - 1) / 2 + 2, (f.h - 1) / 2 + 2);
        for (int y = 1; 2 * y < f.h; ++y)
            for (int x = 1; 2 * x < f.w; ++x)
                if (f.colour[2 * y * f.w + 2 * x] != 0.0f) activate(c, x, y);
        ++level_count_;
    }
    // Coarsest level: dense Cholesky of its (symmetric positive definite) operator.
    const Level& c = levels_[level_count_ - 1];
    std::vector<int> local(c.colour.size(), -1);
    coarsest_cells_.clear();
    for (std::size_t i = 0; i < c.colour.size(); ++i)
        if (c.colour[i] != 0.0f) {
            local[i] = static_cast<int>(coarsest_cells_.size());
            coarsest_cells_.push_back(static_cast<int>(i));
        }
    const int m = static_cast<int>(coarsest_cells_.size());
    Eigen::MatrixXd a = Eigen::MatrixXd::Zero(m, m);
    for (int k = 0; k < m; ++k) {
        const int i = coarsest_cells_[k];
        a(k, k) = 4.0;
        for (int j : {i + 1, i - 1, i + c.w, i - c.w})
            if (local[j] >= 0) a(k, local[j]) = -1.0;
    }
    coarsest_.emplace(a);
}

void MultigridCorrection::smooth(std::size_t k, bool red_first) {
    Level& l = levels_[k];
    const int begin = l.w, end = l.w * (l.h - 1);  // rows 1 .. h - 2 (the margins are inactive)
    const float omega = static_cast<float>(params_.smoother_omega);
    for (int sweep = 0; sweep < params_.smoothing_sweeps; ++sweep)
        for (int pass = 0; pass < 2; ++pass) {
            const float which = (pass == 0) == red_first ? 1.0f : 2.0f;
            colour_pass(l.x.data(), l.x_next.data(), l.b.data(), l.colour.data(), which, omega, begin, end, l.w);
            l.x.swap(l.x_next);
        }
}

void MultigridCorrection::v_cycle(std::size_t k) {
    Level& l = levels_[k];
    if (k + 1 == level_count_) {
        Eigen::VectorXd rhs(static_cast<Eigen::Index>(coarsest_cells_.size()));
        for (std::size_t q = 0; q < coarsest_cells_.size(); ++q) rhs[static_cast<Eigen::Index>(q)] = l.b[coarsest_cells_[q]];
        const Eigen::VectorXd sol = coarsest_->solve(rhs);
        for (std::size_t q = 0; q < coarsest_cells_.size(); ++q)
            l.x[coarsest_cells_[q]] = static_cast<float>(sol[static_cast<Eigen::Index>(q)]);
        return;
    }
    std::fill(l.x.begin(), l.x.end(), 0.0f);  // (the first colour pass writes all of x_next)
    smooth(k, true);
    const int begin = l.w, end = l.w * (l.h - 1);
    residual(l.x.data(), l.b.data(), l.r.data(), l.colour.data(), begin, end, l.w);
    Level& c = levels_[k + 1];
    // Restriction P^T: fine (2X + dx, 2Y + dy) with weight 1 at the centre, 1/2 beside it and 1/4
    // on the diagonals (the residual is 0 on inactive cells). Coarse cells whose fine point is
    // the fine margin or beyond are inactive and keep b = 0.
    for (int y = 1; 2 * y + 1 < l.h; ++y) {
        const int columns = (l.w - 2) / 2;  // 2x + 1 < w
        restrict_row(l.r.data() + 2 * y * l.w, c.b.data() + y * c.w, c.colour.data() + y * c.w, columns, l.w);
    }
    v_cycle(k + 1);
    // Prolongation P: bilinear from the coarse points (0 on inactive ones): first between coarse
    // rows, then along the row.
    row_.resize(static_cast<std::size_t>(c.w));
    for (int y = 1; y + 1 < l.h; ++y) {
        const float* c0 = c.x.data() + (y / 2) * c.w;
        float* t = row_.data();
        if (y % 2 == 0)
            std::copy(c0, c0 + c.w, t);
        else
            for (int x = 0; x < c.w; ++x) t[x] = 0.5f * (c0[x] + c0[x + c.w]);
        prolong_row(t, l.x.data() + y * l.w, l.colour.data() + y * l.w, l.w / 2);
    }
    smooth(k, false);
}

MultigridStats MultigridCorrection::correct(const GridGeometry& g, const std::vector<std::uint8_t>& solved, std::vector<double>& psi) {
    require(static_cast<int>(solved.size()) == g.size() && psi.size() == solved.size(),
            "MultigridCorrection: arrays differ from the grid");
    MultigridStats stats;
    build_hierarchy(g, solved);
    stats.levels = static_cast<int>(level_count_);
    const double scale = max_abs(psi);
    if (level_count_ == 0 || scale == 0.0) {
        stats.converged = true;
        return stats;
    }
    Level& f = levels_[0];
    const int gw = g.width, w = f.w, begin = w, end = w * (f.h - 1);
    const std::size_t n = f.colour.size();
    for (std::vector<double>* v : {&r_, &p_, &q_, &e_}) v->assign(n, 0.0);
    // r = b - A psi over the solved cells (Dirichlet neighbours at their values).
    for (int y = 1; y + 1 < f.h; ++y) {
        const double* ps = psi.data() + static_cast<std::size_t>(y + box_y0_) * gw + box_x0_;
        for (int x = 1; x + 1 < w; ++x) {
            const int i = y * w + x;
            r_[i] = mask_[i] * (ps[x + 1] + ps[x - 1] + ps[x + gw] + ps[x - gw] - 4.0 * ps[x]);
        }
    }
    double r_max = max_abs(r_);
    const double target = params_.residual_tolerance * scale;
    if (r_max > target) {
        // Preconditioned conjugate gradients; the V-cycle maps f.b (= r) to f.x (= z).
        for (std::size_t i = 0; i < n; ++i) f.b[i] = static_cast<float>(r_[i]);
        v_cycle(0);
        for (std::size_t i = 0; i < n; ++i) p_[i] = static_cast<double>(f.x[i]);  // x = 0 on inactive cells
        double rz = dot_mixed(r_.data(), f.x.data(), n);
        while (stats.iterations < params_.max_iterations) {
            apply_laplacian(p_.data(), q_.data(), mask_.data(), begin, end, w);
            const double pq = dot(p_.data(), q_.data(), n);
            if (!(pq > 0.0) || !(rz > 0.0)) break;  // breakdown (round-off at convergence)
            r_max = cg_update(e_.data(), r_.data(), f.b.data(), p_.data(), q_.data(), rz / pq, n);
            ++stats.iterations;
            if (r_max <= target) break;
            v_cycle(0);
            const double rz_next = dot_mixed(r_.data(), f.x.data(), n);
            cg_direction(p_.data(), f.x.data(), rz_next / rz, n);
            rz = rz_next;
        }
    }
    stats.final_residual = r_max / scale;
    stats.converged = r_max <= target;
    for (int y = 1; y + 1 < f.h; ++y) {
        double* ps = psi.data() + static_cast<std::size_t>(y + box_y0_) * gw + box_x0_;
        for (int x = 1; x + 1 < w; ++x) ps[x] += e_[y * w + x];  // e = 0 on inactive cells
    }
    return stats;
}

}  // namespace coex
