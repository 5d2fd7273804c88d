#pragma once
// Small trivially-copyable views over the structure-of-arrays stores of core/. Kernels take these,
// never the containers, so the storage layout can change (AoSoA, GPU) touching only core/.
#include <cstddef>
#include <cstdint>

namespace tonerdem::kernels {

/// The half-open index range [begin, end).
struct IndexRange {
  std::size_t begin, end;
};

/// Periodic box: a dimension with period > 0 is periodic (minimum image), 0 means open.
struct PeriodicBox {
  double origin_x = 0.0, origin_y = 0.0;
  double period_x = 0.0, period_y = 0.0;

  /// Minimum-image difference along one dimension, for |d| < 1.5 period (positions are wrapped
  /// every step and clustered spheres lie within a particle size of their wrapped body).
  static double min_image(double d, double period) {
    // Selects, not branches (the pair loop meets the three cases in no predictable order);
    // d - (0.0 - 0.0) is d exactly, -0.0 included. For period = 0 neither shift applies.
    const double half = 0.5 * period;
    const double down = d > half && period > 0.0 ? period : 0.0;
    const double up = d < -half && period > 0.0 ? period : 0.0;
    return d - (down - up);
  }
  double dx(double d) const { return min_image(d, period_x); }
  double dy(double d) const { return min_image(d, period_y); }
  /// Wraps a coordinate into [origin, origin + period), for a coordinate that moved by less than a
  /// period since it was last wrapped (one time step).
  static double wrap(double x, double origin, double period) {
    if (period <= 0.0) return x;
    if (x < origin) {
      const double w = x + period;
      return w < origin + period ? w : origin;  // guards the round-up case w == origin + period
    }
    return x >= origin + period ? x - period : x;
  }
};

/// Spheres: the contact-bearing components of the rigid bodies.
struct SphereView {
  std::size_t n = 0;
  const double* __restrict x = nullptr;
  const double* __restrict y = nullptr;
  const double* __restrict vx = nullptr;
  const double* __restrict vy = nullptr;
  const double* __restrict omega = nullptr;
  const double* __restrict radius = nullptr;
  const std::uint32_t* __restrict id = nullptr;    ///< stable sphere ID (contact-history key)
  const std::uint32_t* __restrict body = nullptr;  ///< owner body (storage index)
  const std::uint8_t* __restrict material = nullptr;
};

/// Per-sphere force and torque accumulators (z torque in the plane).
struct SphereForces {
  double* __restrict fx = nullptr;
  double* __restrict fy = nullptr;
  double* __restrict torque = nullptr;
};

/// Rigid bodies (toner particles): planar pose, velocity, loads and inverse inertia.
struct BodyView {
  std::size_t n = 0;
  double* __restrict x = nullptr;
  double* __restrict y = nullptr;
  double* __restrict theta = nullptr;
  double* __restrict vx = nullptr;
  double* __restrict vy = nullptr;
  double* __restrict omega = nullptr;
  double* __restrict fx = nullptr;
  double* __restrict fy = nullptr;
  double* __restrict torque = nullptr;
  const double* __restrict mass = nullptr;
  const double* __restrict inv_mass = nullptr;
  const double* __restrict inv_inertia = nullptr;
  const std::uint32_t* __restrict first_sphere = nullptr;
  const std::uint32_t* __restrict sphere_count = nullptr;
};

/// Sphere geometry inside its body: offset in the body frame and the writable world state.
struct SphereKinematics {
  const double* __restrict offset_x = nullptr;
  const double* __restrict offset_y = nullptr;
  double* __restrict rel_x = nullptr;  ///< R(theta) offset, written by sync_spheres
  double* __restrict rel_y = nullptr;
  double* __restrict x = nullptr;
  double* __restrict y = nullptr;
  double* __restrict vx = nullptr;
  double* __restrict vy = nullptr;
  double* __restrict omega = nullptr;
};

}  // namespace tonerdem::kernels
