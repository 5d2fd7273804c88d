#pragma once
// Rigid-body time integration in the plane (x, y, theta) and the body <-> sphere mappings.
//
// Velocity Verlet (default):       v += h/2 a;  x += h v;  [forces];  v += h/2 a
// Newmark purely explicit (eq. 3.6): [forces at (x_n, v_n)];  x += h v + h^2/2 a;  v += h a
// Angular coordinates follow the same scheme with alpha = M / I.
#include <cstddef>

#include "kernels/views.hpp"

namespace tonerdem::kernels {

/// Verlet first half: half kick with the current loads, then drift; wraps periodic coordinates.
void verlet_kick_drift(BodyView b, double dt, const PeriodicBox& box);
/// Verlet second half: half kick with the new loads.
void verlet_kick(BodyView b, double dt);
/// One Newmark purely explicit step with the loads evaluated at (x_n, v_n).
void newmark_advance(BodyView b, double dt, const PeriodicBox& box);

/// World position, velocity and spin of every sphere from its body's pose and velocity.
void sync_spheres(const BodyView& b, SphereKinematics s);

/// Body loads from sphere loads: F = sum f + m g, M = sum (t + r x f), r = R(theta) offset (the
/// rel_x, rel_y written by the last sync_spheres).
void reduce_body_loads(BodyView b, const SphereKinematics& s, const SphereForces& f, double gx,
                       double gy);

/// The same two mappings when every body is one sphere at its centre of mass and sphere i belongs
/// to body i (a point-body store: hex2d, single-sphere toner): straight column copies, no
/// indirection, no rotation. Identical results to the general forms.
void sync_point_spheres(const BodyView& b, SphereKinematics s);
void reduce_point_loads(BodyView b, const SphereForces& f, double gx, double gy);

/// The same kernels over the bodies [begin, end) (and their spheres), for a caller that runs
/// several per-body stages in one parallel region (parallel_chunks): a stage reads only what the
/// earlier ones wrote for the same bodies, so no barrier is needed between them. Same arithmetic.
void verlet_kick_drift_range(BodyView b, double dt, PeriodicBox box, std::size_t begin,
                             std::size_t end);
void verlet_kick_range(BodyView b, double dt, std::size_t begin, std::size_t end);
void newmark_advance_range(BodyView b, double dt, PeriodicBox box, std::size_t begin,
                           std::size_t end);
void sync_spheres_range(BodyView b, SphereKinematics s, std::size_t begin, std::size_t end);
void sync_point_spheres_range(BodyView b, SphereKinematics s, std::size_t begin, std::size_t end);
void reduce_body_loads_range(BodyView b, SphereKinematics s, SphereForces f, double gx, double gy,
                             std::size_t begin, std::size_t end);
void reduce_point_loads_range(BodyView b, SphereForces f, double gx, double gy, std::size_t begin,
                              std::size_t end);

/// The spheres of the bodies [begin, end) of a store of n_spheres spheres: contiguous, as each
/// body's spheres follow those of the body before.
inline IndexRange spheres_of(const BodyView& b, std::size_t n_spheres, std::size_t begin,
                             std::size_t end) {
  if (begin == end) return {0, 0};
  return {b.first_sphere[begin], end == b.n ? n_spheres : std::size_t{b.first_sphere[end]}};
}

}  // namespace tonerdem::kernels
