#pragma once
// 2-D permanent magnets: rectangular blocks, infinitely long in z, uniformly magnetized in the
// plane, as a closed-form stand-in for the paper's Flux2D field map of the magnetic knife (§5).
// Derivations and checks: docs/physics-fields.md §3.
//
// Model (equivalent magnetic charge; Furlani, Permanent Magnet and Electromechanical Devices,
// 2001, §4.2-4.3): a uniform M has no volume charge (div M = 0) and surface charge
// sigma_m = M.n [A/m] on each face with outward normal n. A face from corner c_1 to corner c_2
// (unit tangent t, length L) is a uniformly charged strip; with complex positions z = x + i y its
// field, integrating the 2-D line-charge field H = lambda/(2 pi) r/|r|^2 along the strip, is
//   H_x - i H_y = sigma_m conj(t)/(2 pi) log((z - c_1)/(z - c_2))
//               = sigma_m conj(t)/(2 pi) log1p(L t/(z - c_2)),
// that is H = sigma_m/(2 pi) (ln(r_1/r_2) t + theta n), r_k = |z - c_k|, theta the angle the
// face subtends at z (positive on the side n points to): log and atan terms. Its derivative, the
// gradient, is
//   d(H_x - i H_y)/dz = -sigma_m L / (2 pi (z - c_1)(z - c_2)),
// and, H_x - i H_y being analytic outside the faces, dHx/dx = -dHy/dy = Re, dHy/dx = dHx/dy = -Im.
// B = mu0 H outside the magnets and mu0 (H + M) inside. The field is singular at the corners
// and discontinuous across the faces (normal H, tangential B).
#include <span>

#include "kernels/magnetic/dipole.hpp"

namespace tonerdem::kernels::magnetic {

/// One uniformly magnetized block. Its local axes are the global ones rotated by `angle`
/// (counter-clockwise); it spans |u| <= half_width along the local x axis and |v| <= half_height
/// along the local y axis. Preconditions: positive, finite half-widths.
struct MagnetBlock {
  Vec2 centre;         ///< [m]
  double half_width;   ///< along the rotated x axis [m]
  double half_height;  ///< along the rotated y axis [m]
  double angle;        ///< rotation of the block axes from the global axes [rad]
  Vec2 magnetization;  ///< M in global axes [A/m]; B_r = mu0 |M| is the remanence [T]
};

/// Flux density and its gradient at one point of the plane.
struct MagnetFieldSample {
  Vec2 b;              ///< B [T]
  FieldGradient grad;  ///< dB_i/dx_j [T/m]; zz = 0 (the field does not depend on z)
};

/// B and grad B of the sum of the blocks at point p [m]. Not defined on faces and corners.
MagnetFieldSample magnet_field(std::span<const MagnetBlock> blocks, Vec2 p);

}  // namespace tonerdem::kernels::magnetic
