#include "core/toner_layer.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "core/rng.hpp"

namespace tonerdem {

Scenario build_toner_layer(const Config& c, long n_target, bool fields) {
  if (n_target < 40) throw InputError("the toner layer needs at least 40 particles");
  constexpr long rows = 20;
  constexpr double flat_radius = 1e3;  // [m]: flat rollers (sag 6 nm over 7 mm)
  const TonerConfig& t = c.toner;
  const ClusterTemplate shape = ClusterTemplate::from_config(t.cluster, t.centre_distance_ratio);
  double half_length = 1.0;  // particle half-extent along the body axis, in sphere radii
  for (std::size_t k = 0; k < shape.size(); ++k)
    half_length = std::fmax(half_length, 1.0 + std::fabs(shape.offset_x[k]));
  const double r = t.radius_mean;
  const double pitch_x = 2.0 * half_length * r * 0.98, pitch_y = 2.0 * r * 0.98;  // 2% overlap
  const long per_row = std::max(2L, n_target / rows);
  const double width = static_cast<double>(per_row) * pitch_x;
  const double height = static_cast<double>(rows) * pitch_y;
  const double gap = height + 1e-6;  // the drum 1 um above the top row

  Scenario s;
  SimulationSetup& setup = s.setup;
  setup.box = {-0.5 * width, 0.0, width, 0.0};
  setup.rollers.push_back({0.0, -flat_radius, flat_radius, 0.0, imaging_roller, {}});
  setup.rollers.push_back({0.0, gap + flat_radius, flat_radius, 0.0, drum, {}});
  setup.dt = c.simulation.dt;
  setup.skin = c.simulation.skin;
  set_toner_laws(c, setup.laws);

  for (long j = 0; j < rows; ++j)
    for (long i = 0; i < per_row; ++i) {
      const long id = j * per_row + i;
      CounterRng rng(c.simulation.seed, static_cast<std::uint64_t>(id), RngPurpose::velocity);
      const double x =
          -0.5 * width + (static_cast<double>(i) + 0.5 * static_cast<double>(j % 2)) * pitch_x;
      const double y = (static_cast<double>(j) + 0.5) * pitch_y;
      const BodyIndex b = s.particles.add_body(shape, r, t.density, toner, x, y, 0.0);
      s.particles.vx[static_cast<std::size_t>(b)] = 0.01 * rng.normal();
      s.particles.vy[static_cast<std::size_t>(b)] = 0.01 * rng.normal();
    }
  if (fields) {
    Config fc = c;
    fc.domain.width = width;
    fc.rollers = {flat_radius, 0.0, flat_radius, 0.0, gap};
    setup.fields = make_field_setup(fc, nip_geometry(fc));
  }
  return s;
}

}  // namespace tonerdem
