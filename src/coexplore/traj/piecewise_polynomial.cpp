#include "coexplore/traj/piecewise_polynomial.hpp"

#include <algorithm>
#include <cmath>

#include "coexplore/util/error.hpp"

namespace coex {

double polynomial_derivative(const Eigen::VectorXd& c, double t, int order) {
    double value = 0.0;
    for (Eigen::Index j = c.size() - 1; j >= order; --j) {
        double factor = 1.0;
        for (Eigen::Index k = 0; k < order; ++k) factor *= static_cast<double>(j - k);
        value = value * t + factor * c[j];
    }
    return value;
}

PiecewisePolynomial braking_stop(Vec2 p, Vec2 v, double decel_mps2) {
    require(decel_mps2 > 0.0, "braking_stop: the deceleration must be positive");
    const double speed = std::hypot(v.x, v.y);
    if (speed == 0.0) return {};
    PolynomialPiece piece;
    piece.duration_s = speed / decel_mps2;
    piece.x = Eigen::Vector3d(p.x, v.x, -0.5 * decel_mps2 * v.x / speed);
    piece.y = Eigen::Vector3d(p.y, v.y, -0.5 * decel_mps2 * v.y / speed);
    return PiecewisePolynomial({piece});
}

PiecewisePolynomial::PiecewisePolynomial(std::vector<PolynomialPiece> pieces) : pieces_(std::move(pieces)) {
    for (const PolynomialPiece& p : pieces_) {
        require(p.duration_s > 0.0 && p.x.size() == p.y.size(), "PiecewisePolynomial: bad piece");
        start_times_.push_back(duration_);
        duration_ += p.duration_s;
    }
}

Vec2 PiecewisePolynomial::evaluate_piece(int k, double t, int order) const {
    const PolynomialPiece& p = pieces_[static_cast<std::size_t>(k)];
    return {polynomial_derivative(p.x, t, order), polynomial_derivative(p.y, t, order)};
}

Vec2 PiecewisePolynomial::evaluate(double t, int order) const {
    require(!pieces_.empty(), "PiecewisePolynomial: empty trajectory");
    t = std::clamp(t, 0.0, duration_);
    const auto it = std::upper_bound(start_times_.begin(), start_times_.end(), t);
    const int k = std::max(0, static_cast<int>(it - start_times_.begin()) - 1);
    return evaluate_piece(k, std::min(t - start_times_[k], pieces_[k].duration_s), order);
}

double PiecewisePolynomial::jerk_cost() const {
    double cost = 0.0;
    for (const PolynomialPiece& p : pieces_)
        for (const Eigen::VectorXd* c : {&p.x, &p.y}) {
            // jerk coefficients d_j of t^j, then integral of (sum d_j t^j)^2 over [0, T].
            const Eigen::Index n = c->size();
            if (n < 4) continue;
            Eigen::VectorXd d(n - 3);
            for (Eigen::Index j = 3; j < n; ++j) d[j - 3] = (*c)[j] * static_cast<double>(j * (j - 1) * (j - 2));
            for (Eigen::Index a = 0; a < d.size(); ++a)
                for (Eigen::Index b = 0; b < d.size(); ++b)
                    cost += d[a] * d[b] * std::pow(p.duration_s, static_cast<double>(a + b + 1)) / static_cast<double>(a + b + 1);
        }
    return cost;
}

}  // namespace coex
