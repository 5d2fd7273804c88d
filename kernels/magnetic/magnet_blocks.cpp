#include "kernels/magnetic/magnet_blocks.hpp"

#include <cmath>
#include <complex>
#include <numbers>

namespace tonerdem::kernels::magnetic {
namespace {

using Complex = std::complex<double>;

/// log((z - c1)/(z - c2)) with (z - c1)/(z - c2) = 1 + w, w = L t/(z - c2): log1p of w far from
/// the face (where the ratio is close to 1), the plain log near it (where the ratio may be
/// close to 0). Principal branch: the cut is the face itself, where theta jumps by 2 pi.
Complex log_ratio(Complex z, Complex c1, Complex c2, Complex length_t) {
  const Complex w = length_t / (z - c2);
  if (std::norm(w) < 0.25)
    return {0.5 * std::log1p(2.0 * w.real() + std::norm(w)), std::atan2(w.imag(), 1.0 + w.real())};
  return std::log((z - c1) / (z - c2));
}

}  // namespace

MagnetFieldSample magnet_field(std::span<const MagnetBlock> blocks, Vec2 p) {
  const Complex z{p.x, p.y};
  Complex w_sum{0.0, 0.0};   // H_x - i H_y [A/m]
  Complex dw_sum{0.0, 0.0};  // d(H_x - i H_y)/dz [A/m^2]
  Vec2 inside_m{0.0, 0.0};   // sum of M of the blocks containing p
  for (const MagnetBlock& blk : blocks) {
    const Complex axis = std::polar(1.0, blk.angle);  // rotated unit x axis
    const Complex centre{blk.centre.x, blk.centre.y};
    // Corners counter-clockwise; face k runs from corner k to corner k+1 with tangent
    // t_k = axis i^k and outward normal n_k = -i t_k.
    const Complex local[4] = {{-blk.half_width, -blk.half_height},
                              {blk.half_width, -blk.half_height},
                              {blk.half_width, blk.half_height},
                              {-blk.half_width, blk.half_height}};
    Complex corner[4];
    for (int k = 0; k < 4; ++k) corner[k] = centre + axis * local[k];
    Complex t = axis;
    for (int k = 0; k < 4; ++k) {
      const double length = 2.0 * (k % 2 == 0 ? blk.half_width : blk.half_height);
      const Complex n = Complex{0.0, -1.0} * t;
      const double sigma = blk.magnetization.x * n.real() + blk.magnetization.y * n.imag();
      const Complex c1 = corner[k], c2 = corner[(k + 1) % 4];
      w_sum += sigma * std::conj(t) * log_ratio(z, c1, c2, length * t);
      dw_sum -= sigma * length / ((z - c1) * (z - c2));
      t *= Complex{0.0, 1.0};
    }
    const Complex rel = (z - centre) * std::conj(axis);  // p in the block's axes
    if (std::abs(rel.real()) < blk.half_width && std::abs(rel.imag()) < blk.half_height)
      inside_m = {inside_m.x + blk.magnetization.x, inside_m.y + blk.magnetization.y};
  }
  constexpr double k = kMu0 / (2.0 * std::numbers::pi);  // mu0 times the 1/(2 pi) of the strips
  MagnetFieldSample out;
  out.b = {k * w_sum.real() + kMu0 * inside_m.x, -k * w_sum.imag() + kMu0 * inside_m.y};
  out.grad.xx = k * dw_sum.real();
  out.grad.yy = -k * dw_sum.real();
  out.grad.xy = -k * dw_sum.imag();
  out.grad.yx = -k * dw_sum.imag();
  return out;
}

}  // namespace tonerdem::kernels::magnetic
