#include "kernels/contact_calibration.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tonerdem::kernels {
namespace {

constexpr double pi = std::numbers::pi;

// Bisection for the root of a monotonically increasing f on [lo, hi] to full double precision.
template <class F>
double bisect_increasing(F f, double target, double lo, double hi) {
  for (int it = 0; it < 200 && hi - lo > 0.0; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (mid <= lo || mid >= hi) break;
    (f(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

// With beta = gamma/(2m), w0^2 = k/m and xi(0) = 0, dxi/dt(0) = v0:
//  underdamped (beta < w0, wd = sqrt(w0^2 - beta^2)):  F_n = 0 at wd t_c = pi - 2 atan(beta/wd),
//  critical (beta = w0): t_c = 2/beta,
//  overdamped (s = sqrt(beta^2 - w0^2)):                F_n = 0 at s t_c = 2 artanh(s/beta),
// and in every case the velocity at t_c is exactly -v0 exp(-beta t_c), so e_n = exp(-beta t_c).
CollisionOutcome predict_collision(double k, double gamma, double m_eff) {
  const double beta = gamma / (2.0 * m_eff);
  const double w0sq = k / m_eff;
  double t_c;
  if (beta * beta < w0sq) {
    const double wd = std::sqrt(w0sq - beta * beta);
    t_c = (pi - 2.0 * std::atan(beta / wd)) / wd;
  } else if (beta * beta == w0sq) {
    t_c = 2.0 / beta;
  } else {
    const double s = std::sqrt(beta * beta - w0sq);
    t_c = 2.0 * std::atanh(s / beta) / s;
  }
  return {std::exp(-beta * t_c), t_c};
}

// Inverse: L = -ln e_n = beta t_n. Underdamped when L < 2: with u = atan(beta/wd) in [0, pi/2),
// L = tan(u) (pi - 2u), increasing in u. Overdamped when L > 2: with y = s/beta in (0, 1),
// L = 2 artanh(y) / y, increasing in y.
NormalConstants calibrate_normal(double restitution, double contact_time, double m_eff) {
  if (!(restitution > 0.0 && restitution <= 1.0))
    throw std::invalid_argument("calibrate_normal: restitution must be in (0, 1]");
  if (!(contact_time > 0.0) || !(m_eff > 0.0))
    throw std::invalid_argument("calibrate_normal: contact time and mass must be positive");
  const double L = -std::log(restitution);
  const double t = contact_time;
  if (L < 2.0) {
    const double u =
        bisect_increasing([](double v) { return std::tan(v) * (pi - 2.0 * v); }, L, 0.0, 0.5 * pi);
    const double wd = (pi - 2.0 * u) / t;
    const double beta = std::tan(u) * wd;
    return {m_eff * (wd * wd + beta * beta), 2.0 * m_eff * beta};
  }
  if (L == 2.0) {
    const double beta = 2.0 / t;
    return {m_eff * beta * beta, 2.0 * m_eff * beta};
  }
  const double y =
      bisect_increasing([](double v) { return 2.0 * std::atanh(v) / v; }, L, 1e-300, 1.0);
  const double s = 2.0 * std::atanh(y) / t;
  const double beta = s / y;
  return {m_eff * (beta * beta - s * s), 2.0 * m_eff * beta};
}

}  // namespace tonerdem::kernels
