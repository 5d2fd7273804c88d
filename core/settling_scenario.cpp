#include "core/settling_scenario.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <unordered_map>

#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "core/rng.hpp"

namespace tonerdem {
namespace {

/// Random sequential placement of non-overlapping toner particles, with a hash grid for the
/// overlap test. Each particle's draws come from its own counter-based stream (its index).
class Placer {
 public:
  explicit Placer(double cell) : cell_(cell) {}

  bool free(const std::vector<double>& xs, const std::vector<double>& ys, double r) const {
    for (std::size_t k = 0; k < xs.size(); ++k) {
      const long cx = cell_index(xs[k]), cy = cell_index(ys[k]);
      for (long j = cy - 1; j <= cy + 1; ++j)
        for (long i = cx - 1; i <= cx + 1; ++i) {
          const auto it = grid_.find(key(i, j));
          if (it == grid_.end()) continue;
          for (const Disc& d : it->second)
            if (std::hypot(d.x - xs[k], d.y - ys[k]) < d.r + r) return false;
        }
    }
    return true;
  }
  void add(const std::vector<double>& xs, const std::vector<double>& ys, double r) {
    for (std::size_t k = 0; k < xs.size(); ++k)
      grid_[key(cell_index(xs[k]), cell_index(ys[k]))].push_back({xs[k], ys[k], r});
  }

 private:
  struct Disc {
    double x, y, r;
  };
  long cell_index(double v) const { return static_cast<long>(std::floor(v / cell_)); }
  static long long key(long i, long j) {
    return (static_cast<long long>(i) << 32) ^ (j & 0xffffffffLL);
  }
  double cell_;
  std::unordered_map<long long, std::vector<Disc>> grid_;
};

double sphere_mass(double r, double rho) { return 4.0 / 3.0 * std::numbers::pi * r * r * r * rho; }

}  // namespace

void set_toner_laws(const Config& c, ContactLaws& laws) {
  const TonerConfig& t = c.toner;
  const ClusterTemplate shape = ClusterTemplate::from_config(t.cluster, t.centre_distance_ratio);
  const double m_body = cluster_mass(shape, t.radius_mean, t.density).mass;
  const double m_min = sphere_mass(t.radius_mean * (1.0 - t.radius_spread), t.density);
  laws.set(toner, toner, c.toner_toner, 0.5 * m_body, 0.5 * m_min, "toner-toner");
  laws.set(toner, imaging_roller, c.toner_imaging_roller, m_body, m_min, "toner-imaging roller");
  laws.set(toner, drum, c.toner_drum, m_body, m_min, "toner-DI-drum");
}

SimulationSetup nip_setup(const Config& c) {
  const RollersConfig& rc = c.rollers;
  SimulationSetup setup;
  // Imaging roller: centre below the nip, top at y = 0, turning clockwise so its top moves +x.
  setup.rollers.push_back({0.0,
                           -rc.imaging_radius,
                           rc.imaging_radius,
                           -rc.imaging_surface_speed / rc.imaging_radius,
                           imaging_roller,
                           {}});
  // DI-drum: bottom at y = gap, turning counter-clockwise so its bottom moves +x.
  setup.rollers.push_back({0.0,
                           rc.gap + rc.drum_radius,
                           rc.drum_radius,
                           rc.drum_surface_speed / rc.drum_radius,
                           drum,
                           {}});
  setup.gx = c.domain.gravity[0];
  setup.gy = c.domain.gravity[1];
  setup.dt = c.simulation.dt;
  setup.integrator = to_kernel(c.simulation.integrator);
  setup.skin = c.simulation.skin;
  const double half = 0.5 * c.domain.width;
  setup.keep_x = std::make_pair(-half, half);
  set_toner_laws(c, setup.laws);
  setup.fields = make_field_setup(c, nip_geometry(c));  // the imaging roller is boundary 0
  return setup;
}

Scenario build_settling_scenario(const Config& c) {
  Scenario s;
  const RollersConfig& rc = c.rollers;
  const TonerConfig& tc = c.toner;
  s.setup = nip_setup(c);
  const double half = 0.5 * c.domain.width;
  const ClusterTemplate shape = ClusterTemplate::from_config(tc.cluster, tc.centre_distance_ratio);
  const double r_min = tc.radius_mean * (1.0 - tc.radius_spread);
  const double r_max = tc.radius_mean * (1.0 + tc.radius_spread);

  // Extent of a particle from its centre of mass, in sphere radii.
  double extent = 1.0;
  for (std::size_t k = 0; k < shape.size(); ++k)
    extent = std::fmax(extent, 1.0 + std::hypot(shape.offset_x[k], shape.offset_y[k]));
  Placer placer(2.0 * r_max * extent);
  const long attempts_max = 1000 * tc.count;
  long attempts = 0;
  std::vector<double> xs(shape.size()), ys(shape.size());
  for (std::int64_t i = 0; i < tc.count; ++i) {
    CounterRng rng(c.simulation.seed, static_cast<std::uint64_t>(i), RngPurpose::placement);
    const double r = rng.uniform(r_min, r_max), angle = rng.uniform(0.0, 2.0 * std::numbers::pi);
    const double reach = r * extent;
    for (;;) {
      if (++attempts > attempts_max)
        throw InputError("cannot place " + std::to_string(tc.count) +
                         " toner particles in the fill region (placed " + std::to_string(i) +
                         "): lower toner.count or raise toner.fill_height / domain.width");
      const double x = rng.uniform(-half + reach, half - reach);
      const double surface =
          -rc.imaging_radius + std::sqrt(rc.imaging_radius * rc.imaging_radius - x * x);
      const double y = rng.uniform(surface + reach, tc.fill_height - reach);
      const double co = std::cos(angle), si = std::sin(angle);
      for (std::size_t k = 0; k < shape.size(); ++k) {
        xs[k] = x + r * (co * shape.offset_x[k] - si * shape.offset_y[k]);
        ys[k] = y + r * (si * shape.offset_x[k] + co * shape.offset_y[k]);
      }
      if (!placer.free(xs, ys, r)) continue;
      placer.add(xs, ys, r);
      s.particles.add_body(shape, r, tc.density, toner, x, y, angle);
      break;
    }
  }
  return s;
}

}  // namespace tonerdem
