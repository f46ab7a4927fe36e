#include "coexplore/traj/qp_solver.hpp"

#include <Eigen/OrderingMethods>
#include <Eigen/SparseCholesky>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "coexplore/util/error.hpp"

namespace coex {

const char* to_string(QpStatus s) {
    switch (s) {
        case QpStatus::Solved: return "solved";
        case QpStatus::PrimalInfeasible: return "primal infeasible";
        case QpStatus::DualInfeasible: return "dual infeasible (unbounded)";
        case QpStatus::IterationLimit: return "iteration limit";
        case QpStatus::NumericalError: return "numerical error";
        case QpStatus::Stalled: return "stalled (the equality residual stopped falling: infeasible, most likely)";
    }
    return "unknown";
}

namespace {

using SpMat = Eigen::SparseMatrix<double>;
using Vec = Eigen::VectorXd;

constexpr double kInfinity = 1e20;

double inf_norm(const Vec& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

// Largest step in (0, 1] keeping v + a dv >= 0 (strictly: the caller scales by 0.99).
double max_step(const Vec& v, const Vec& dv) {
    double a = 1.0;
    for (Eigen::Index i = 0; i < v.size(); ++i)
        if (dv[i] < 0) a = std::min(a, -v[i] / dv[i]);
    return a;
}

// The problem in the solver's form: E x = b (equalities), G x + s = h, s >= 0.
struct StandardForm {
    SpMat E, G;
    Vec b, h;
    std::vector<int> g_row;    // row of A behind each G row
    std::vector<double> g_sign;  // +1 upper bound, -1 lower bound
    std::vector<int> e_row;    // row of A behind each E row
};

StandardForm to_standard_form(const QpProblem& p) {
    StandardForm f;
    const Eigen::Index m = p.A.rows(), n = p.A.cols();
    SpMat At = p.A.transpose();  // column k of At is row k of A
    std::vector<Eigen::Triplet<double>> te, tg;
    std::vector<double> b, h;
    for (Eigen::Index i = 0; i < m; ++i) {
        const bool has_l = p.l[i] > -kInfinity, has_u = p.u[i] < kInfinity;
        auto add_row = [&](std::vector<Eigen::Triplet<double>>& t, int row, double sign) {
            for (SpMat::InnerIterator it(At, i); it; ++it) t.emplace_back(row, static_cast<int>(it.row()), sign * it.value());
        };
        if (has_l && has_u && p.l[i] == p.u[i]) {
            add_row(te, static_cast<int>(b.size()), 1.0);
            b.push_back(p.u[i]);
            f.e_row.push_back(static_cast<int>(i));
            continue;
        }
        if (has_u) {
            add_row(tg, static_cast<int>(h.size()), 1.0);
            h.push_back(p.u[i]);
            f.g_row.push_back(static_cast<int>(i));
            f.g_sign.push_back(1.0);
        }
        if (has_l) {
            add_row(tg, static_cast<int>(h.size()), -1.0);
            h.push_back(-p.l[i]);
            f.g_row.push_back(static_cast<int>(i));
            f.g_sign.push_back(-1.0);
        }
    }
    f.E.resize(static_cast<Eigen::Index>(b.size()), n);
    f.E.setFromTriplets(te.begin(), te.end());
    f.G.resize(static_cast<Eigen::Index>(h.size()), n);
    f.G.setFromTriplets(tg.begin(), tg.end());
    f.b = Eigen::Map<const Vec>(b.data(), static_cast<Eigen::Index>(b.size()));
    f.h = Eigen::Map<const Vec>(h.data(), static_cast<Eigen::Index>(h.size()));
    return f;
}

// Regularised KKT system with a fixed sparsity pattern (the pattern of P + G'G and E),
//   K(w, delta) = [P + G'WG + delta I   E'; E   -delta I],
// stored once, permuted by AMD (computed once per problem) into the upper triangle that the
// LDL' reads without a copy; each interior-point iteration writes the values in place: P's
// entries, w_r g_ra g_rb for every pair of entries of each inequality row r, the
// regularisation, E's entries. The symbolic analysis is done once per problem.
class KktSystem {
public:
    KktSystem(const SpMat& P, const StandardForm& f) {
        n_ = P.rows();
        me_ = f.E.rows();
        const Eigen::Index nk = n_ + me_;
        // The entries of the symmetric K, in the original order (both triangles for AMD).
        std::vector<Eigen::Triplet<double>> t;
        std::vector<std::pair<int, int>> upper;  // (i, j), i <= j, of each term in visiting order
        visit_terms(P, f, [&](Eigen::Index i, Eigen::Index j, Eigen::Index, double) {
            upper.emplace_back(static_cast<int>(i), static_cast<int>(j));
            t.emplace_back(i, j, 1.0);
            if (i != j) t.emplace_back(j, i, 1.0);
        });
        for (Eigen::Index k = 0; k < nk; ++k) t.emplace_back(k, k, 1.0);
        SpMat full(nk, nk);
        full.setFromTriplets(t.begin(), t.end());
        Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
        Eigen::AMDOrdering<int> amd;
        amd(full, pinv);
        const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm = pinv.inverse();
        perm_.assign(perm.indices().data(), perm.indices().data() + nk);
        // The permuted upper triangle: entry (i, j) of K goes to (min, max) of (perm i, perm j).
        std::vector<Eigen::Triplet<double>> u;
        u.reserve(t.size());
        for (const auto& e : t) {
            const int pi = perm_[e.row()], pj = perm_[e.col()];
            if (pi <= pj) u.emplace_back(pi, pj, 0.0);
        }
        K_.resize(nk, nk);
        K_.setFromTriplets(u.begin(), u.end());
        K_.makeCompressed();
        auto slot = [&](Eigen::Index i, Eigen::Index j) {
            int pi = perm_[i], pj = perm_[j];
            if (pi > pj) std::swap(pi, pj);
            const int* rows = K_.innerIndexPtr() + K_.outerIndexPtr()[pj];
            const int* end = K_.innerIndexPtr() + K_.outerIndexPtr()[pj + 1];
            return static_cast<int>(std::lower_bound(rows, end, pi) - K_.innerIndexPtr());
        };
        terms_.reserve(upper.size());
        for (const auto& [i, j] : upper) terms_.push_back({slot(i, j), -1, 0.0});
        for (Eigen::Index k = 0; k < nk; ++k) diag_slot_.push_back(slot(k, k));
        ldlt_.analyzePattern(K_);
        reg_.resize(nk);
        pattern_ = pattern_of(P, f);
    }

    // The sparsity pattern this system was built for: P's, E's and G's index arrays.
    static std::vector<int> pattern_of(const SpMat& P, const StandardForm& f) {
        std::vector<int> out;
        for (const SpMat* m : {&P, &f.E, &f.G}) {
            out.push_back(static_cast<int>(m->rows()));
            out.push_back(static_cast<int>(m->cols()));
            out.insert(out.end(), m->outerIndexPtr(), m->outerIndexPtr() + m->outerSize() + 1);
            out.insert(out.end(), m->innerIndexPtr(), m->innerIndexPtr() + m->nonZeros());
        }
        return out;
    }
    bool matches(const SpMat& P, const StandardForm& f) const { return pattern_of(P, f) == pattern_; }

    // The coefficients of a problem of this pattern and the solve's settings.
    void set_problem(const SpMat& P, const StandardForm& f, double delta, int refinement_steps) {
        delta_ = delta;
        refinement_steps_ = refinement_steps;
        std::size_t k = 0;
        visit_terms(P, f, [&](Eigen::Index, Eigen::Index, Eigen::Index row, double value) {
            terms_[k].row = static_cast<int>(row);
            terms_[k++].value = value;
        });
    }

    // Factorises with the regularisation delta; when the pivots break down (z/s spans many
    // orders of magnitude near the optimum) retries with a larger one: iterative refinement
    // against the unregularised system keeps the directions exact.
    bool factor(const Vec& w) {
        for (double delta = delta_; delta <= delta_ * 1e6; delta *= 1e3)
            if (factor_with(w, delta)) return true;
        return false;
    }

    bool factor_with(const Vec& w, double delta) {
        double* v = K_.valuePtr();
        std::fill(v, v + K_.nonZeros(), 0.0);
        for (const Term& e : terms_) v[e.slot] += e.row < 0 ? e.value : w[e.row] * e.value;
        for (Eigen::Index k = 0; k < n_ + me_; ++k) {
            const double d = k < n_ ? delta : -delta;
            v[diag_slot_[k]] += d;
            reg_[perm_[k]] = d;
        }
        ldlt_.factorize(K_);
        return ldlt_.info() == Eigen::Success;
    }

    // Solves the unregularised system by iterative refinement on the regularised factor.
    void solve(const Vec& rx, const Vec& ry, Vec& dx, Vec& dy) const {
        const Eigen::Index nk = n_ + me_;
        Vec rhs(nk);
        for (Eigen::Index k = 0; k < n_; ++k) rhs[perm_[k]] = rx[k];
        for (Eigen::Index k = 0; k < me_; ++k) rhs[perm_[n_ + k]] = ry[k];
        Vec sol = ldlt_.solve(rhs);
        const double scale = 1e-14 * (1.0 + inf_norm(rhs));
        for (int k = 0; k < refinement_steps_; ++k) {
            // The residual against K without the regularisation.
            Vec res = rhs - (K_.selfadjointView<Eigen::Upper>() * sol - reg_.cwiseProduct(sol));
            if (inf_norm(res) <= scale) break;
            sol += ldlt_.solve(res);
        }
        dx.resize(n_);
        dy.resize(me_);
        for (Eigen::Index k = 0; k < n_; ++k) dx[k] = sol[perm_[k]];
        for (Eigen::Index k = 0; k < me_; ++k) dy[k] = sol[perm_[n_ + k]];
    }

private:
    // The terms of K's upper triangle in a fixed order (the diagonal regularisation apart):
    // visit(i, j, r, value) for P's entries (i <= j), for each pair of entries a <= b of
    // inequality row r of G (value g_ra g_rb, to be multiplied by w_r), then for E's entries
    // (row n + r, column c; r = -1 where no w applies). The slots of E are off the diagonal and
    // apart from P's and G's, so adding them before the regularisation changes no sum.
    template <typename Visit>
    static void visit_terms(const SpMat& P, const StandardForm& f, Visit&& visit) {
        for (Eigen::Index c = 0; c < P.outerSize(); ++c)
            for (SpMat::InnerIterator it(P, c); it; ++it)
                if (it.row() <= it.col()) visit(it.row(), it.col(), -1, it.value());
        const SpMat Gt = f.G.transpose();  // column r of Gt is row r of G
        for (Eigen::Index r = 0; r < Gt.outerSize(); ++r)
            for (SpMat::InnerIterator a(Gt, r); a; ++a)
                for (SpMat::InnerIterator b(Gt, r); b; ++b)
                    if (a.row() <= b.row()) visit(a.row(), b.row(), r, a.value() * b.value());
        const Eigen::Index n = P.rows();
        for (Eigen::Index c = 0; c < f.E.outerSize(); ++c)
            for (SpMat::InnerIterator it(f.E, c); it; ++it) visit(it.col(), n + it.row(), -1, it.value());
    }
    struct Term {
        int slot;      // index into K_'s values
        int row;       // the inequality row whose w_r multiplies the value, -1 for none
        double value;  // the coefficient
    };
    double delta_ = 0.0;
    int refinement_steps_ = 0;
    std::vector<int> pattern_;
    Eigen::Index n_ = 0, me_ = 0;
    std::vector<int> perm_;  // permuted index of each original one
    SpMat K_;                // upper triangle of the permuted K
    std::vector<Term> terms_;
    std::vector<int> diag_slot_;
    Vec reg_;  // the regularisation on the permuted diagonal
    Eigen::SimplicialLDLT<SpMat, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
};

}  // namespace

struct QpWorkspace::Impl {
    std::unique_ptr<KktSystem> kkt;
};

QpWorkspace::QpWorkspace() : impl_(std::make_unique<Impl>()) {}
QpWorkspace::~QpWorkspace() = default;
QpWorkspace::QpWorkspace(QpWorkspace&&) noexcept = default;
QpWorkspace& QpWorkspace::operator=(QpWorkspace&&) noexcept = default;

QpResult solve_qp(const QpProblem& p, const QpSettings& settings) {
    QpWorkspace workspace;
    return solve_qp(p, settings, workspace);
}

QpResult solve_qp(const QpProblem& p, const QpSettings& settings, QpWorkspace& workspace) {
    const Eigen::Index n = p.P.rows();
    require(p.P.cols() == n && p.q.size() == n && p.A.cols() == n && p.l.size() == p.A.rows() && p.u.size() == p.A.rows(),
            "solve_qp: inconsistent problem dimensions");
    for (Eigen::Index i = 0; i < p.l.size(); ++i)
        if (p.l[i] > p.u[i]) {
            QpResult r;
            r.status = QpStatus::PrimalInfeasible;
            return r;
        }
    const StandardForm f = to_standard_form(p);
    const Eigen::Index me = f.E.rows(), mi = f.G.rows();
    const double tol = settings.tolerance;
    require(settings.refinement_steps >= 0, "solve_qp: refinement_steps must not be negative");
    std::unique_ptr<KktSystem>& kept = workspace.impl_->kkt;
    if (!kept || !kept->matches(p.P, f)) kept = std::make_unique<KktSystem>(p.P, f);
    KktSystem& kkt = *kept;
    kkt.set_problem(p.P, f, settings.regularisation, settings.refinement_steps);

    // Start: the least-squares-like point of the KKT system with W = I, slacks pushed inside.
    Vec x(n), y(me), z = Vec::Ones(mi), s(mi);
    if (!kkt.factor(Vec::Ones(mi))) return {};
    kkt.solve(-p.q + f.G.transpose() * f.h, f.b, x, y);
    s = f.h - f.G * x;
    for (Eigen::Index i = 0; i < mi; ++i) s[i] = std::max(s[i], 1.0);

    const double scale_b = 1.0 + inf_norm(f.b), scale_h = 1.0 + inf_norm(f.h), scale_q = 1.0 + inf_norm(p.q);
    QpResult result;
    result.status = QpStatus::IterationLimit;
    double best_equality = std::numeric_limits<double>::infinity();  // relative residual, for the stall test
    int best_equality_at = 0;
    for (int it = 0; it < settings.max_iterations; ++it) {
        result.iterations = it;
        // Each product once per iteration (the sums in the same order as written out).
        const Vec px = p.P * x, ety = f.E.transpose() * y, gtz = f.G.transpose() * z, ex = f.E * x, gx = f.G * x;
        const Vec rd = px + p.q + ety + gtz;
        const Vec re = ex - f.b;
        const Vec ri = gx + s - f.h;
        const double gap = mi ? s.dot(z) : 0.0;
        const double mu = mi ? gap / static_cast<double>(mi) : 0.0;
        const double pobj = 0.5 * x.dot(px) + p.q.dot(x);
        // Residuals relative to the size of the terms that make them up (as OSQP does): an
        // absolute dual tolerance is unreachable when P x and A'y are large and q is 0.
        const double dual_scale = std::max({scale_q, inf_norm(px), inf_norm(ety), inf_norm(gtz)});
        if (inf_norm(re) <= tol * std::max(scale_b, inf_norm(ex)) && inf_norm(ri) <= tol * std::max(scale_h, inf_norm(gx)) &&
            inf_norm(rd) <= tol * dual_scale &&
            gap <= tol * std::max(1.0, std::abs(pobj))) {
            result.status = QpStatus::Solved;
            break;
        }
        if (settings.stall_iterations > 0) {
            const double relative_equality = inf_norm(re) / std::max(scale_b, inf_norm(ex));
            if (relative_equality < 0.9 * best_equality) {
                best_equality = relative_equality;
                best_equality_at = it;
            }
            if (relative_equality > 1e3 * tol && it - best_equality_at >= settings.stall_iterations) {
                result.status = QpStatus::Stalled;
                break;
            }
        }
        // Farkas certificates, tested once the iterates grow large.
        const double yz_norm = std::max(inf_norm(y), inf_norm(z));
        if (yz_norm > 1e6) {
            const double t = -(f.b.dot(y) + f.h.dot(z));
            if (t > 0 && inf_norm(f.E.transpose() * y + f.G.transpose() * z) <= 1e-7 * t) {
                result.status = QpStatus::PrimalInfeasible;
                break;
            }
        }
        if (inf_norm(x) > 1e6) {
            const double t = -p.q.dot(x);
            if (t > 0 && inf_norm(p.P * x) <= 1e-7 * t && inf_norm(f.E * x) <= 1e-7 * t && (mi == 0 || gx.maxCoeff() <= 1e-7 * t)) {
                result.status = QpStatus::DualInfeasible;
                break;
            }
        }
        const Vec w = z.cwiseQuotient(s);
        if (!kkt.factor(w)) {
            result.status = QpStatus::NumericalError;
            break;
        }
        // Newton direction for the complementarity target rc (Nocedal & Wright Eq. 16.58).
        auto direction = [&](const Vec& rc, Vec& dx, Vec& dy, Vec& dz, Vec& ds) {
            const Vec t = (z.cwiseProduct(ri) - rc).cwiseQuotient(s);
            kkt.solve(-rd - f.G.transpose() * t, -re, dx, dy);
            const Vec gdx = f.G * dx;
            dz = w.cwiseProduct(gdx) + t;
            ds = -ri - gdx;
        };
        Vec dx, dy, dz, ds;
        direction(s.cwiseProduct(z), dx, dy, dz, ds);  // predictor (affine scaling)
        const double a_aff = std::min(max_step(s, ds), max_step(z, dz));
        if (mi > 0) {
            const double mu_aff = (s + a_aff * ds).dot(z + a_aff * dz) / static_cast<double>(mi);
            const double sigma = std::pow(mu_aff / mu, 3.0);
            const Vec rc = s.cwiseProduct(z) + ds.cwiseProduct(dz) - Vec::Constant(mi, sigma * mu);
            direction(rc, dx, dy, dz, ds);  // corrector
        }
        const double a = std::min(1.0, 0.99 * std::min(max_step(s, ds), max_step(z, dz)));
        x += a * dx;
        y += a * dy;
        z += a * dz;
        s += a * ds;
        if (!x.allFinite() || !z.allFinite()) {
            result.status = QpStatus::NumericalError;
            break;
        }
    }
    result.x = x;
    result.y = Vec::Zero(p.A.rows());
    for (Eigen::Index k = 0; k < me; ++k) result.y[f.e_row[k]] += y[k];
    for (Eigen::Index k = 0; k < mi; ++k) result.y[f.g_row[k]] += f.g_sign[k] * z[k];
    result.objective = 0.5 * x.dot(p.P * x) + p.q.dot(x) + p.r;
    const Vec ax = p.A * x;
    result.primal_residual = 0.0;
    for (Eigen::Index i = 0; i < ax.size(); ++i) {
        if (p.u[i] < kInfinity) result.primal_residual = std::max(result.primal_residual, ax[i] - p.u[i]);
        if (p.l[i] > -kInfinity) result.primal_residual = std::max(result.primal_residual, p.l[i] - ax[i]);
    }
    result.dual_residual = inf_norm(p.P * x + p.q + p.A.transpose() * result.y);
    const double dual_scale = std::max({scale_q, inf_norm(p.P * x), inf_norm(p.A.transpose() * result.y)});
    // No silent wrong answers: a "solved" result must satisfy its own residual checks.
    if (result.status == QpStatus::Solved &&
        (result.primal_residual > 1e-6 * std::max({scale_b, scale_h, inf_norm(ax)}) || result.dual_residual > 1e-6 * dual_scale))
        result.status = QpStatus::NumericalError;
    return result;
}

}  // namespace coex
