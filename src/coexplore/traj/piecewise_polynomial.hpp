#pragma once
// A planar trajectory made of polynomial pieces in local time: piece k is
// p_k(t) = sum_j c_{k,j} t^j for t in [0, T_k], one coefficient vector per axis.
#include <Eigen/Core>

#include <vector>

#include "coexplore/map/grid.hpp"

namespace coex {

struct PolynomialPiece {
    double duration_s = 0.0;
    Eigen::VectorXd x, y;  ///< monomial coefficients in local time, lowest order first
};

class PiecewisePolynomial {
public:
    PiecewisePolynomial() = default;
    explicit PiecewisePolynomial(std::vector<PolynomialPiece> pieces);

    double duration() const { return duration_; }
    int pieces() const { return static_cast<int>(pieces_.size()); }
    const std::vector<PolynomialPiece>& piece_list() const { return pieces_; }
    /// Derivative `order` (0 position, 1 velocity, 2 acceleration, 3 jerk) at time t, clamped
    /// to [0, duration].
    Vec2 evaluate(double t, int order = 0) const;
    /// Same, on one piece at its local time.
    Vec2 evaluate_piece(int k, double t, int order) const;
    /// Integral of the squared jerk norm (exact, by polynomial integration).
    double jerk_cost() const;

private:
    std::vector<PolynomialPiece> pieces_;
    std::vector<double> start_times_;
    double duration_ = 0.0;
};

/// A straight stop from p at velocity v: constant deceleration decel_mps2 against v over
/// |v| / decel_mps2 (one quadratic piece), ending at rest |v|^2 / (2 decel_mps2) further on.
/// An empty trajectory when v is zero.
PiecewisePolynomial braking_stop(Vec2 p, Vec2 v, double decel_mps2);

/// Value of the `order`-th derivative of sum_j c_j t^j.
double polynomial_derivative(const Eigen::VectorXd& c, double t, int order);

}  // namespace coex
