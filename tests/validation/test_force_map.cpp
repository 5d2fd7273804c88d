// The force map of the nip (core/force_map.hpp) against the kernels evaluated independently (the
// bispherical series instead of the table, the knife's closed-form field instead of its tabulated
// map) and against the loads FieldPhysics puts on a lone particle; its behaviour with the drum
// off, the magnet off, along the gap; the CLI.
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <catch2/catch.hpp>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "core/field_setup.hpp"
#include "core/force_map.hpp"
#include "core/simulation.hpp"
#include "kernels/electric/sphere_plane.hpp"
#include "kernels/magnetic/magnet_blocks.hpp"
#include "kernels/magnetic/magnetization.hpp"
#include "support/temp_dir.hpp"

using namespace tonerdem;
namespace mag = kernels::magnetic;

namespace {

constexpr ForceMapSize kSize{81, 41};

ForceMap map_of(const Config& c) {
  return make_force_map(c, make_field_setup(c, nip_geometry(c)), kSize);
}

/// The drum's axis from the particle centre (x, y), as a unit vector.
mag::Vec2 towards_drum(const Config& c, double x, double y) {
  const double cy = c.rollers.gap + c.rollers.drum_radius;
  const double d = std::hypot(x, cy - y);
  return {-x / d, (cy - y) / d};
}

/// The knife's pull along the direction to the drum [N] from its closed-form field.
double magnet_part(const Config& c, double x, double y) {
  const mag::MagnetBlock block = knife_block(c.magnet);
  const mag::MagnetFieldSample s = mag::magnet_field({&block, 1}, {x, y});
  const double r = c.toner.radius_mean;
  const mag::MagnetizationParams law{mag::MagnetizationLaw::langevin,
                                     c.magnetization.susceptibility, c.magnetization.saturation};
  const mag::Vec2 m = mag::magnetic_moment(law, s.b, 4.0 / 3.0 * std::numbers::pi * r * r * r);
  const std::array<double, 2> f = mag::magnet_force(m, s.grad);
  const mag::Vec2 u = towards_drum(c, x, y);
  return f[0] * u.x + f[1] * u.y;
}

/// The sphere-plane force at surface gap g from the drum, the layer as d_l/eps_r of air, or the
/// bulk force when touching (g = 0) [N].
double electric_part(const Config& c, double g) {
  const ElectricConfig& e = c.electric;
  const double r = c.toner.radius_mean, v = e.drum_voltage;
  if (g >= e.range) return 0.0;
  if (g <= 0.0)
    return e.bulk_force_factor * e.layer_permittivity * kernels::kEpsilon0 * e.footprint * r * r *
           v * v / (e.layer_thickness * e.layer_thickness);
  return kernels::sphere_plane_force_series(r, g + e.layer_thickness / e.layer_permittivity, v);
}

}  // namespace

TEST_CASE("force map: sphere-plane force minus the magnet's pull, from the kernels directly",
          "[force-map]") {
  const Config c;  // knife magnet, drum at 40 V
  REQUIRE(c.magnetization.curve == MagnetizationCurve::langevin);
  const ForceMap m = map_of(c);
  REQUIRE(m.radius == c.toner.radius_mean);
  REQUIRE(m.voltage == c.electric.drum_voltage);
  double magnet_err = 0.0, electric_err = 0.0;
  int within = 0, beyond = 0;
  for (std::size_t j = 0; j < m.ny; ++j) {
    for (std::size_t i = 0; i < m.nx; ++i) {
      const std::size_t k = j * m.nx + i;
      if (!std::isfinite(m.on[k])) continue;
      const double fm = magnet_part(c, m.x(i), m.y(j)), g = m.drum_gap[k];
      magnet_err = std::max(magnet_err, std::fabs(m.off[k] - fm) / std::fabs(fm));
      if (g < c.electric.range) {
        ++within;
        const double fe = electric_part(c, g);
        electric_err = std::max(electric_err, std::fabs(m.on[k] - m.off[k] - fe) / fe);
      } else {
        ++beyond;
        CHECK(m.on[k] == m.off[k]);
      }
    }
  }
  // The tabulated knife (5 um grid, bicubic) against its closed form; the table in d/R against
  // the series.
  INFO("measured: force map against the kernels, max relative error of the magnet part "
       << magnet_err << ", of the electric part " << electric_err);
  CHECK(magnet_err < 1e-4);
  CHECK(electric_err < 1e-7);
  CHECK(within > 10);
  CHECK(beyond > 10);
}

TEST_CASE("force map: each node is the load FieldPhysics puts on a lone grounded particle there",
          "[force-map]") {
  const Config c;
  const ForceMap m = map_of(c);
  const double r = m.radius, rho = c.toner.density;
  int checked = 0;
  for (std::size_t j = 1; j < m.ny; j += 4) {
    for (std::size_t i = 3; i < m.nx; i += 11) {
      const std::size_t k = j * m.nx + i;
      if (!(m.drum_gap[k] > 0.0)) continue;  // outside the gap, or touching (C = c_ul)
      // One sphere at the node, its charge the grounded steady state within the range,
      // q = -C_id V (u = 0: the drum sees V); no roller boundary, so no path holds it, and no
      // contact force.
      ParticleStore p;
      p.add_body(ClusterTemplate::single(), r, rho, toner, m.x(i), m.y(j), 0.0);
      p.charge[0] = -c.electric.c_id * m.voltage;
      SimulationSetup s;
      s.dt = 2e-9;
      s.skin = 1e-6;
      s.fields = make_field_setup(c, nip_geometry(c));
      s.fields->imaging_roller_boundary = -1;
      const Simulation sim(std::move(p), std::move(s));  // evaluates the loads at t = 0
      const mag::Vec2 u = towards_drum(c, m.x(i), m.y(j));
      const double f = sim.particles().fx[0] * u.x + sim.particles().fy[0] * u.y;
      CHECK(f == Approx(m.on[k]).epsilon(1e-12));
      ++checked;
    }
  }
  CHECK(checked > 20);
}

TEST_CASE("force map: nodes outside the gap are NaN, inside the sphere fits", "[force-map]") {
  const Config c;
  const ForceMap m = map_of(c);
  const double r = m.radius, cy = c.rollers.gap + c.rollers.drum_radius;
  std::size_t inside = 0;
  for (std::size_t j = 0; j < m.ny; ++j) {
    for (std::size_t i = 0; i < m.nx; ++i) {
      const double x = m.x(i), y = m.y(j);
      const double g_drum = std::hypot(x, cy - y) - c.rollers.drum_radius - r;
      const double g_roller =
          std::hypot(x, y + c.rollers.imaging_radius) - c.rollers.imaging_radius - r;
      const bool fits = g_drum >= 0.0 && g_roller >= 0.0;
      const std::size_t k = j * m.nx + i;
      inside += std::isfinite(m.on[k]);
      if (std::fabs(g_drum) < 1e-12 || std::fabs(g_roller) < 1e-12) continue;  // touching
      CHECK(std::isfinite(m.on[k]) == fits);
      CHECK(std::isfinite(m.off[k]) == fits);
    }
  }
  // The nip at x = 0 holds gap - 2 r of centres; the rectangle spans the window's widest gap.
  CHECK(inside > m.nx * m.ny / 3);
  CHECK(inside < m.nx * m.ny);
}

TEST_CASE("force map: with the drum at 0 V only the magnet acts, never towards the drum",
          "[force-map]") {
  Config c;
  c.electric.drum_voltage = 0.0;
  const ForceMap m = map_of(c);
  std::size_t finite = 0;
  for (std::size_t k = 0; k < m.on.size(); ++k) {
    if (!std::isfinite(m.on[k])) continue;
    ++finite;
    CHECK(m.on[k] == m.off[k]);
    CHECK(m.on[k] < 0.0);
  }
  CHECK(finite > 0);
  const ForceMapSummary s = summarize(m.on);
  CHECK(s.drum_wins_fraction == 0.0);
  CHECK(s.max_force < 0.0);
  // The knife's pull on a 4 um toner sphere is of order a nN.
  CHECK(s.min_force < -1e-10);
  CHECK(s.min_force > -1e-7);
}

TEST_CASE("force map: without the magnet the on-map is the electric force, zero beyond the range",
          "[force-map]") {
  Config c;
  c.magnet.model = MagnetModel::none;
  const ForceMap m = map_of(c);
  std::size_t within = 0;
  for (std::size_t k = 0; k < m.on.size(); ++k) {
    if (!std::isfinite(m.on[k])) continue;
    CHECK(m.off[k] == 0.0);
    if (m.drum_gap[k] < c.electric.range) {
      ++within;
      CHECK(m.on[k] > 0.0);
      CHECK(m.on[k] == Approx(electric_part(c, m.drum_gap[k])).epsilon(1e-7));
    } else {
      CHECK(m.on[k] == 0.0);
    }
  }
  CHECK(within > 0);
  const ForceMapSummary on = summarize(m.on), off = summarize(m.off);
  CHECK(on.drum_wins_fraction > 0.0);
  CHECK(on.drum_wins_fraction < 1.0);
  CHECK(off.drum_wins_fraction == 0.0);
  CHECK(off.max_force == 0.0);
}

TEST_CASE("force map: the net force falls with the gap from the drum along every column",
          "[force-map]") {
  const Config c;
  const ForceMap m = map_of(c);
  int pairs = 0;
  for (std::size_t i = 0; i < m.nx; ++i) {
    for (std::size_t j = 0; j + 1 < m.ny; ++j) {  // j + 1 is nearer the drum
      const std::size_t k = j * m.nx + i, up = k + m.nx;
      if (!std::isfinite(m.on[k]) || !std::isfinite(m.on[up])) continue;
      REQUIRE(m.drum_gap[up] < m.drum_gap[k]);
      if (m.drum_gap[k] >= c.electric.range) continue;
      ++pairs;
      CHECK(m.on[up] > m.on[k]);
    }
  }
  CHECK(pairs > 100);
}

TEST_CASE("tonerdem forces map: two PNGs and the summary as JSON", "[force-map][cli]") {
  const testing::TempDir d;
  const std::string png = d.file("fm.png");
  const std::string cmd =
      std::string(TONERDEM_CLI) + " forces map --nx 41 --ny 21 --json --output " + png;
  FILE* p = popen(cmd.c_str(), "r");
  REQUIRE(p != nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) out += buf;
  const int status = pclose(p);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const nlohmann::json j = nlohmann::json::parse(out);
  CHECK(j["voltage_V"].get<double>() == 40.0);
  CHECK(j["on_max_force_N"].get<double>() > 1e-7);
  CHECK(j["off_max_force_N"].get<double>() < 0.0);
  CHECK(j["on_drum_wins_fraction"].get<double>() > 0.0);
  CHECK(j["off_drum_wins_fraction"].get<double>() == 0.0);
  CHECK(std::filesystem::file_size(d.file("fm_on.png")) > 0);
  CHECK(std::filesystem::file_size(d.file("fm_off.png")) > 0);
}
