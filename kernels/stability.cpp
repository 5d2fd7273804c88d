#include "kernels/stability.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace tonerdem::kernels {

double stability_limit(Integrator integrator, double k, double gamma, double m) {
  const double w = k / m, c = gamma / m;
  if (integrator == Integrator::velocity_verlet) return (std::sqrt(c * c + 4.0 * w) - c) / w;
  if (gamma <= 0.0) return 0.0;
  return std::min(2.0 * m / gamma, 2.0 * gamma / k);
}

double amplification_radius(Integrator integrator, double k, double gamma, double m, double dt) {
  // One step maps the state (x, v) linearly: the 2x2 matrix A, eigenvalues from trace and
  // determinant.
  const double w = k / m, c = gamma / m, h = dt;
  double a11, a12, a21, a22;
  if (integrator == Integrator::velocity_verlet) {
    // state (x_n, v_{n-1/2}): v' = v + h(-w x - c v), x' = x + h v'.
    a21 = -h * w;
    a22 = 1.0 - h * c;
    a11 = 1.0 + h * a21;
    a12 = h * a22;
  } else {
    // eq. 3.7: x' = (1 - w h^2/2) x + h (1 - c h/2) v,  v' = -w h x + (1 - c h) v.
    a11 = 1.0 - 0.5 * w * h * h;
    a12 = h * (1.0 - 0.5 * c * h);
    a21 = -w * h;
    a22 = 1.0 - c * h;
  }
  const double tr = a11 + a22, det = a11 * a22 - a12 * a21;
  const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr - 4.0 * det));
  const double l1 = std::abs(0.5 * (tr + disc)), l2 = std::abs(0.5 * (tr - disc));
  return std::max(l1, l2);
}

}  // namespace tonerdem::kernels
