#pragma once
// Electrostatic force between a grounded conducting sphere and a conducting plane at voltage V
// (vacuum). Only the potential difference matters, so this is also the sphere at -V in front of a
// grounded plane. Derivations and measured errors: docs/physics-fields.md §1.
//
// Notation: R sphere radius, d gap between the sphere surface and the plane, x = d/R,
// h = R + d centre height, cosh(alpha) = h/R (bispherical coordinate of the sphere surface, the
// paper's eta_0), a = R sinh(alpha) = sqrt(d (d + 2R)) (the paper's focal distance a).
//
// The force is F = pi eps0 V^2 f(x): F/(eps0 V^2) is dimensionless and, in vacuum, the lengths
// R and d are the only parameters, so f depends on x = d/R alone. Limits:
//   x -> 0:   f = 1/x + ln(x)/3 + c0 + O(x ln x),  c0 = -0.50475 (F -> pi eps0 V^2 R/d),
//   x -> inf: f = u^2 + u^3 + 3/4 u^4 + ...,  u = 1/(1 + x)   (F -> pi eps0 V^2 R^2/(d+R)^2).
#include <cstddef>
#include <numbers>
#include <vector>

namespace tonerdem::kernels {

/// Vacuum permittivity [F/m] (CODATA 2018).
inline constexpr double kEpsilon0 = 8.8541878128e-12;

/// Sphere-plane capacitance [F] in bispherical coordinates (Smythe, Static and Dynamic
/// Electricity, 3rd ed., 1968, §5.08):
///   C = 4 pi eps0 R sinh(alpha) sum_{n>=1} 1 / sinh(n alpha).
/// Requires R > 0, d >= 1e-12 R (throws std::invalid_argument otherwise).
double sphere_plane_capacitance(double R, double d);

/// Attractive force magnitude [N] from the energy route at fixed potential,
/// F = -(V^2/2) dC/dd, differentiating the capacitance series above term by term:
///   F = 2 pi eps0 V^2 sum_{n>=2} (n coth(n alpha) - coth(alpha)) / sinh(n alpha)
/// (the n = 1 term vanishes; every term is positive). Summed until the geometric tail is below
/// 1e-17 of the sum: about 44/sqrt(2 d/R) terms near contact (974 at d/R = 1e-3, 33 at 1).
/// This equals the paper's bispherical solution (eq. 6.22) integrated with the correct surface
/// pressure sigma^2/(2 eps0): the paper's eq. 6.30 prints 4 pi eps0 V^2 (F_2 + F_3), which is
/// -2 times this force. Requires R > 0, d >= 1e-12 R (throws std::invalid_argument otherwise).
double sphere_plane_force_series(double R, double d, double V);

/// The same force by the method of images (independent of the bispherical series): the sphere at
/// potential U = -V relative to the grounded plane holds q_0 = 4 pi eps0 R U at its centre; the
/// plane images q_k at height s_k into -q_k at -s_k, whose image in the sphere is
///   q_{k+1} = q_k R / (h + s_k)  at  s_{k+1} = h - R^2/(h + s_k) = (a^2 + h s_k)/(h + s_k).
/// Iterated until the remaining charge is below 1e-17 of the total; the force is the Coulomb
/// attraction between the sphere's charges and the plane's images,
///   F = sum_k sum_l q_k q_l / (4 pi eps0 (s_k + s_l)^2).
/// Cost grows as (d/R)^-1 (a double sum over ~44/sqrt(2 d/R) images): a reference, not a kernel.
/// Requires R > 0, d >= 1e-6 R (throws std::invalid_argument otherwise).
double sphere_plane_force_images(double R, double d, double V);

/// Dimensionless force f(x) = F / (pi eps0 V^2) from the series, x = d/R >= 1e-12.
double sphere_plane_dimensionless_force(double x);

/// Precomputed f(x) for the hot loop: cubic Hermite interpolation of ln f against ln x on
/// log-spaced nodes, with exact node slopes d ln f / d ln x from the differentiated series.
/// Outside [x_min, x_max] it uses the limits:
///   x < x_min:  f = 1/x + ln(x)/3 + c,  c chosen so that f is continuous at x_min
///               (relative error below 1e-9 for x_min = 1e-4, measured);
///   x > x_max:  the large-distance expansion f = sum_{k=2}^{12} c_k u^k, u = 1/(1+x)
///               (coefficients from the series in q = exp(-alpha); truncation error ~u^11,
///               below 1e-20 for x_max = 1e2; it meets the table within rounding).
/// Measured interpolation error with the defaults: docs/physics-fields.md §1.4.
class SpherePlaneForceTable {
 public:
  /// nodes_per_decade >= 4, 0 < x_min < x_max (throws std::invalid_argument otherwise).
  explicit SpherePlaneForceTable(int nodes_per_decade = 32, double x_min = 1e-4,
                                 double x_max = 1e2);

  /// Attractive force magnitude [N]; R > 0 and d > 0 are preconditions (not checked: callers
  /// clamp the gap of touching particles to a physical minimum first).
  double force(double R, double d, double V) const {
    return kPiEpsilon0 * V * V * dimensionless(d / R);
  }

  /// f(x) = F / (pi eps0 V^2), x = d/R > 0.
  double dimensionless(double x) const;

  double x_min() const { return x_min_; }
  double x_max() const { return x_max_; }
  std::size_t size() const { return ln_f_.size(); }

 private:
  static constexpr double kPiEpsilon0 = std::numbers::pi * kEpsilon0;
  double x_min_, x_max_;
  double ln_x_min_, step_, inv_step_;
  double near_shift_;          ///< c of the x < x_min continuation
  std::vector<double> ln_f_;   ///< ln f at the nodes
  std::vector<double> slope_;  ///< d ln f / d ln x at the nodes
};

}  // namespace tonerdem::kernels
