#include "kernels/magnetic/magnetization.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <stdexcept>

namespace tonerdem::kernels::magnetic {
namespace {

/// Below this |x| the Langevin function and its relatives use the Taylor series.
constexpr double kSeriesLimit = 0.6;

/// c_n = 2^{2n} B_{2n} / (2n)!: coth x - 1/x = sum_{n>=1} c_n x^{2n-1}. At |x| < 0.6 the first
/// omitted term is below 1e-16 of the sum.
constexpr std::array<double, 11> kCoth = {
    0.3333333333333333,       // 1/3
    -0.022222222222222223,    // -1/45
    0.0021164021164021165,    // 2/945
    -0.00021164021164021165,  // -1/4725
    2.1377799155576935e-05,   // 2/93555
    -2.1644042808063972e-06,  // -1382/638512875
    2.1925947851873778e-07,   // 4/18243225
    -2.2214608789979678e-08,  // -3617/162820783125
    2.2507846516808994e-09,   // 87734/38979295480125
    -2.2805151204592183e-10,  // -349222/1531329465290625
    2.3106432599002624e-11,   // 310732/13447856940643125
};

/// sum_n w_n c_n z^{n-1} by Horner, with weights w_n = 1 (L(x)/x) or 2n - 1 (L'(x)), z = x^2.
double coth_series(double z, bool derivative) {
  double sum = 0.0;
  for (std::size_t k = kCoth.size(); k-- > 0;) {
    sum = sum * z + (derivative ? static_cast<double>(2 * k + 1) : 1.0) * kCoth[k];
  }
  return sum;
}

/// L(x)/x, even, 1/3 at x = 0.
double langevin_over_x(double x) {
  if (std::abs(x) < kSeriesLimit) return coth_series(x * x, false);
  return (1.0 / std::tanh(x) - 1.0 / x) / x;
}

/// L'(x) = 1/x^2 - 1/sinh^2 x, even, 1/3 at x = 0 (sinh overflows to inf for large x: L' -> 1/x^2).
double langevin_derivative(double x) {
  if (std::abs(x) < kSeriesLimit) return coth_series(x * x, true);
  const double s = std::sinh(x);
  return 1.0 / (x * x) - 1.0 / (s * s);
}

}  // namespace

void validate_magnetization(const MagnetizationParams& p) {
  if (!(std::isfinite(p.chi) && p.chi > 0.0)) {
    throw std::invalid_argument("magnetization: chi must be positive and finite");
  }
  if (!(std::isfinite(p.saturation) && p.saturation > 0.0)) {
    throw std::invalid_argument("magnetization: saturation M_s must be positive and finite");
  }
}

double langevin(double x) { return x * langevin_over_x(x); }

double magnetization(const MagnetizationParams& p, double h) {
  switch (p.law) {
    case MagnetizationLaw::linear_saturating:
      return std::min(p.chi * h, p.saturation);
    case MagnetizationLaw::langevin:
      return p.saturation * langevin(3.0 * p.chi * h / p.saturation);
    case MagnetizationLaw::froehlich_kennelly:
      return p.chi * p.saturation * h / (p.saturation + p.chi * h);
  }
  return 0.0;
}

double magnetization_slope(const MagnetizationParams& p, double h) {
  switch (p.law) {
    case MagnetizationLaw::linear_saturating:
      return p.chi * h < p.saturation ? p.chi : 0.0;
    case MagnetizationLaw::langevin:
      return 3.0 * p.chi * langevin_derivative(3.0 * p.chi * h / p.saturation);
    case MagnetizationLaw::froehlich_kennelly: {
      const double r = p.saturation / (p.saturation + p.chi * h);
      return p.chi * r * r;
    }
  }
  return 0.0;
}

double secant_susceptibility(const MagnetizationParams& p, double h) {
  switch (p.law) {
    case MagnetizationLaw::linear_saturating:
      return p.chi * h < p.saturation ? p.chi : p.saturation / h;
    case MagnetizationLaw::langevin:
      return 3.0 * p.chi * langevin_over_x(3.0 * p.chi * h / p.saturation);
    case MagnetizationLaw::froehlich_kennelly:
      return p.chi * p.saturation / (p.saturation + p.chi * h);
  }
  return 0.0;
}

Vec2 magnetic_moment(const MagnetizationParams& p, Vec2 b, double volume) {
  const double h =
      std::sqrt(b.x * b.x + b.y * b.y) / kMu0;  // |B| < 1e150: no overflow guard needed
  const double k = secant_susceptibility(p, h) * volume / kMu0;
  return {k * b.x, k * b.y};
}

}  // namespace tonerdem::kernels::magnetic
