// The point-body kernels (every body one sphere at its centre) against the general body <-> sphere
// mappings: identical results, bit for bit.
#include <catch2/catch.hpp>

#include "core/particle_store.hpp"
#include "core/rng.hpp"
#include "kernels/integrators.hpp"

using namespace tonerdem;

namespace {

ParticleStore point_bodies(int n) {
  ParticleStore p(FieldColumns::omitted);
  const ClusterTemplate disc = ClusterTemplate::single();
  for (int i = 0; i < n; ++i) {
    CounterRng r(11, static_cast<std::uint64_t>(i), RngPurpose::velocity);
    const auto b = static_cast<std::size_t>(
        p.add_body(disc, r.uniform(3e-6, 4e-6), 1700.0, 0, r.uniform(-1e-3, 1e-3),
                   r.uniform(-1e-3, 1e-3), r.uniform(0.0, 6.0)));
    p.vx[b] = r.normal();
    p.vy[b] = r.normal();
    p.omega[b] = 1e5 * r.normal();
    p.sfx[b] = 1e-6 * r.normal();
    p.sfy[b] = 1e-6 * r.normal();
    p.storque[b] = 1e-12 * r.normal();
  }
  return p;
}

}  // namespace

TEST_CASE("the point-body kernels give the general mappings' results exactly", "[kernels]") {
  ParticleStore general = point_bodies(1000), point = point_bodies(1000);
  const double gx = 0.3, gy = -9.81;
  kernels::sync_spheres(general.bodies(), general.kinematics());
  kernels::reduce_body_loads(general.bodies(), general.kinematics(), general.sphere_forces(), gx,
                             gy);
  kernels::sync_point_spheres(point.bodies(), point.kinematics());
  kernels::reduce_point_loads(point.bodies(), point.sphere_forces(), gx, gy);
  CHECK(point.sx == general.sx);
  CHECK(point.sy == general.sy);
  CHECK(point.svx == general.svx);
  CHECK(point.svy == general.svy);
  CHECK(point.somega == general.somega);
  CHECK(point.fx == general.fx);
  CHECK(point.fy == general.fy);
  CHECK(point.torque == general.torque);
  CHECK(point.sx == point.x);  // and the spheres sit at their bodies
}
