#include "kernels/integrators.hpp"

#include <cmath>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels {

// Each kernel over [begin, end); its arguments are by value, so the loop keeps them in registers.

void verlet_kick_drift_range(BodyView b, double dt, PeriodicBox box, std::size_t begin,
                             std::size_t end) {
  const double h2 = 0.5 * dt;
  for (std::size_t i = begin; i < end; ++i) {
    b.vx[i] += h2 * b.fx[i] * b.inv_mass[i];
    b.vy[i] += h2 * b.fy[i] * b.inv_mass[i];
    b.omega[i] += h2 * b.torque[i] * b.inv_inertia[i];
    b.x[i] = PeriodicBox::wrap(b.x[i] + dt * b.vx[i], box.origin_x, box.period_x);
    b.y[i] = PeriodicBox::wrap(b.y[i] + dt * b.vy[i], box.origin_y, box.period_y);
    b.theta[i] += dt * b.omega[i];
  }
}

void verlet_kick_range(BodyView b, double dt, std::size_t begin, std::size_t end) {
  const double h2 = 0.5 * dt;
  for (std::size_t i = begin; i < end; ++i) {
    b.vx[i] += h2 * b.fx[i] * b.inv_mass[i];
    b.vy[i] += h2 * b.fy[i] * b.inv_mass[i];
    b.omega[i] += h2 * b.torque[i] * b.inv_inertia[i];
  }
}

void newmark_advance_range(BodyView b, double dt, PeriodicBox box, std::size_t begin,
                           std::size_t end) {
  const double hh = 0.5 * dt * dt;
  for (std::size_t i = begin; i < end; ++i) {
    const double ax = b.fx[i] * b.inv_mass[i], ay = b.fy[i] * b.inv_mass[i];
    const double alpha = b.torque[i] * b.inv_inertia[i];
    b.x[i] = PeriodicBox::wrap(b.x[i] + dt * b.vx[i] + hh * ax, box.origin_x, box.period_x);
    b.y[i] = PeriodicBox::wrap(b.y[i] + dt * b.vy[i] + hh * ay, box.origin_y, box.period_y);
    b.theta[i] += dt * b.omega[i] + hh * alpha;
    b.vx[i] += dt * ax;
    b.vy[i] += dt * ay;
    b.omega[i] += dt * alpha;
  }
}

void sync_spheres_range(BodyView b, SphereKinematics s, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t f0 = b.first_sphere[i];
    if (b.sphere_count[i] == 1 && s.offset_x[f0] == 0.0 && s.offset_y[f0] == 0.0) {
      s.x[f0] = b.x[i];  // single sphere at the centre of mass: no trigonometry
      s.y[f0] = b.y[i];
      s.vx[f0] = b.vx[i];
      s.vy[f0] = b.vy[i];
      s.omega[f0] = b.omega[i];
      continue;
    }
    const double c = std::cos(b.theta[i]), sn = std::sin(b.theta[i]);
    const std::uint32_t first = b.first_sphere[i], last = first + b.sphere_count[i];
    for (std::uint32_t k = first; k < last; ++k) {
      const double rx = c * s.offset_x[k] - sn * s.offset_y[k];
      const double ry = sn * s.offset_x[k] + c * s.offset_y[k];
      s.rel_x[k] = rx;
      s.rel_y[k] = ry;
      s.x[k] = b.x[i] + rx;
      s.y[k] = b.y[i] + ry;
      s.vx[k] = b.vx[i] - b.omega[i] * ry;
      s.vy[k] = b.vy[i] + b.omega[i] * rx;
      s.omega[k] = b.omega[i];
    }
  }
}

void sync_point_spheres_range(BodyView b, SphereKinematics s, std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    s.x[i] = b.x[i];
    s.y[i] = b.y[i];
    s.vx[i] = b.vx[i];
    s.vy[i] = b.vy[i];
    s.omega[i] = b.omega[i];
  }
}

void reduce_point_loads_range(BodyView b, SphereForces f, double gx, double gy, std::size_t begin,
                              std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    b.fx[i] = b.mass[i] * gx + f.fx[i];
    b.fy[i] = b.mass[i] * gy + f.fy[i];
    b.torque[i] = 0.0 + f.torque[i];  // as reduce_body_loads: 0 + t, a -0 sum becomes +0
  }
}

void reduce_body_loads_range(BodyView b, SphereKinematics s, SphereForces f, double gx, double gy,
                             std::size_t begin, std::size_t end) {
  for (std::size_t i = begin; i < end; ++i) {
    const std::uint32_t f0 = b.first_sphere[i];
    if (b.sphere_count[i] == 1 && s.offset_x[f0] == 0.0 && s.offset_y[f0] == 0.0) {
      b.fx[i] = b.mass[i] * gx + f.fx[f0];
      b.fy[i] = b.mass[i] * gy + f.fy[f0];
      b.torque[i] = 0.0 + f.torque[f0];
      continue;
    }
    double fx = b.mass[i] * gx, fy = b.mass[i] * gy, tq = 0.0;
    const std::uint32_t first = b.first_sphere[i], last = first + b.sphere_count[i];
    for (std::uint32_t k = first; k < last; ++k) {
      const double rx = s.rel_x[k], ry = s.rel_y[k];
      fx += f.fx[k];
      fy += f.fy[k];
      tq += f.torque[k] + rx * f.fy[k] - ry * f.fx[k];
    }
    b.fx[i] = fx;
    b.fy[i] = fy;
    b.torque[i] = tq;
  }
}

void verlet_kick_drift(BodyView b, double dt, const PeriodicBox& box) {
  parallel_chunks(b.n, [&](std::size_t begin, std::size_t end) {
    verlet_kick_drift_range(b, dt, box, begin, end);
  });
}

void verlet_kick(BodyView b, double dt) {
  parallel_chunks(
      b.n, [&](std::size_t begin, std::size_t end) { verlet_kick_range(b, dt, begin, end); });
}

void newmark_advance(BodyView b, double dt, const PeriodicBox& box) {
  parallel_chunks(b.n, [&](std::size_t begin, std::size_t end) {
    newmark_advance_range(b, dt, box, begin, end);
  });
}

void sync_spheres(const BodyView& b, SphereKinematics s) {
  parallel_chunks(
      b.n, [&](std::size_t begin, std::size_t end) { sync_spheres_range(b, s, begin, end); });
}

void sync_point_spheres(const BodyView& b, SphereKinematics s) {
  parallel_chunks(
      b.n, [&](std::size_t begin, std::size_t end) { sync_point_spheres_range(b, s, begin, end); });
}

void reduce_point_loads(BodyView b, const SphereForces& f, double gx, double gy) {
  parallel_chunks(b.n, [&](std::size_t begin, std::size_t end) {
    reduce_point_loads_range(b, f, gx, gy, begin, end);
  });
}

void reduce_body_loads(BodyView b, const SphereKinematics& s, const SphereForces& f, double gx,
                       double gy) {
  parallel_chunks(b.n, [&](std::size_t begin, std::size_t end) {
    reduce_body_loads_range(b, s, f, gx, gy, begin, end);
  });
}

}  // namespace tonerdem::kernels
