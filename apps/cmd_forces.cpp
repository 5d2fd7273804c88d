// tonerdem forces: evaluates the field-physics kernels for one configuration
// (docs/physics-fields.md).
//   forces sphere-plane  electrostatic force on a grounded sphere near a plane at voltage V
//   forces dipole-pair   magnetic force on point dipole 1 from point dipole 2
//   forces magnet        the magnet's field, its gradient and the force on a default toner particle
//   forces map           the net force towards the drum on a test particle over the nip, drum on
//                        and off (core/force_map.hpp): two PNGs and a summary
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <string>

#include "apps/commands.hpp"
#include "apps/json.hpp"
#include "core/cluster_template.hpp"
#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/field_setup.hpp"
#include "core/figures.hpp"
#include "core/force_map.hpp"
#include "kernels/electric/sphere_plane.hpp"
#include "kernels/magnetic/dipole.hpp"

namespace tonerdem::cli {
namespace {

struct SpherePlaneOptions {
  double radius = 0.0, gap = 0.0, voltage = 0.0;
  bool json = false;
};

struct MagnetOptions {
  std::string config;
  double x = 0.0, y = 0.0;
  bool json = false;
};

/// B, grad B of the configured magnet at (x, y) in the nip frame, and the moment of and force on a
/// default toner particle there (mean radius, configured cluster; no dipole fields of others).
void run_magnet(const MagnetOptions& o) {
  namespace mag = kernels::magnetic;
  const Config c = load_config_or_default(o.config);
  if (c.magnet.model == MagnetModel::none) throw InputError("magnet.model is \"none\": no magnet");
  const std::optional<FieldSetup> f = make_field_setup(c, nip_geometry(c));
  const mag::FieldSample s = f->magnet->sample(o.x, o.y);
  if (!s.inside) throw InputError("the point is outside the magnet's field map");
  const ClusterTemplate shape =
      ClusterTemplate::from_config(c.toner.cluster, c.toner.centre_distance_ratio);
  const double volume = cluster_mass(shape, c.toner.radius_mean, 1.0).mass;  // density 1: volume
  const mag::Vec2 m = mag::magnetic_moment(f->magnetization, s.b, volume);
  const std::array<double, 2> force = mag::magnet_force(m, s.grad);
  if (o.json) {
    JsonObject j;
    j.add("bx_T", s.b.x).add("by_T", s.b.y);
    j.add("dbx_dx_T_per_m", s.grad.xx).add("dbx_dy_T_per_m", s.grad.xy);
    j.add("dby_dx_T_per_m", s.grad.yx).add("dby_dy_T_per_m", s.grad.yy);
    j.add("mx_A_m2", m.x).add("my_A_m2", m.y).add("fx_N", force[0]).add("fy_N", force[1]);
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("B = (%.6g, %.6g) T, grad B = [[%.6g, %.6g], [%.6g, %.6g]] T/m\n", s.b.x, s.b.y,
                s.grad.xx, s.grad.xy, s.grad.yx, s.grad.yy);
    std::printf("toner particle: m = (%.6g, %.6g) A m^2, F = (%.6g, %.6g) N\n", m.x, m.y, force[0],
                force[1]);
  }
}

struct MapOptions {
  std::string config, output = "force_map.png";
  std::size_t nx = ForceMapSize{}.nx, ny = ForceMapSize{}.ny;
  bool json = false;
};

/// FILE.png -> FILE_<panel>.png
std::string panel_path(const std::string& png, const char* panel) {
  return png.substr(0, png.size() - 4) + "_" + panel + ".png";
}

void run_map(const MapOptions& o) {
  if (o.output.size() < 5 || o.output.substr(o.output.size() - 4) != ".png")
    throw InputError("--output must be a file name ending in .png");
  if (o.nx < 2 || o.ny < 2 || static_cast<double>(o.nx) * static_cast<double>(o.ny) > 1e7)
    throw InputError("--nx and --ny must be at least 2, with at most 1e7 nodes in all");
  const Config c = load_config_or_default(o.config);
  const ForceMap m = make_force_map(c, make_field_setup(c, nip_geometry(c)), {o.nx, o.ny});
  char on_title[160];
  std::snprintf(on_title, sizeof on_title,
                "Force towards the DI-drum at %g V (electric only within %g µm of it)", m.voltage,
                c.electric.range * 1e6);
  const std::string on_png = panel_path(o.output, "on"), off_png = panel_path(o.output, "off");
  write_force_map_png(on_png, m, m.on, c, on_title);
  write_force_map_png(off_png, m, m.off, c, "Force towards the DI-drum at 0 V (the magnet alone)");
  const ForceMapSummary on = summarize(m.on), off = summarize(m.off);
  if (o.json) {
    JsonObject j;
    j.add("voltage_V", m.voltage).add("radius_m", m.radius).add("range_m", c.electric.range);
    j.add("on_max_force_N", on.max_force).add("on_min_force_N", on.min_force);
    j.add("on_drum_wins_fraction", on.drum_wins_fraction);
    j.add("off_max_force_N", off.max_force).add("off_min_force_N", off.min_force);
    j.add("off_drum_wins_fraction", off.drum_wins_fraction);
    j.add("png_on", on_png).add("png_off", off_png);
    std::printf("%s\n", j.str().c_str());
  } else {
    for (const auto& [name, s] : {std::pair{"on ", on}, std::pair{"off", off}})
      std::printf("drum %s: F from %.4g to %.4g N, the drum wins on %.1f%% of the gap\n", name,
                  s.min_force, s.max_force, 100.0 * s.drum_wins_fraction);
    std::printf("wrote %s and %s\n", on_png.c_str(), off_png.c_str());
  }
}

struct DipolePairOptions {
  std::string m1, m2, r;
  bool json = false;
};

/// Parses "X,Y" (two finite numbers, nothing else) or throws InputError naming the option.
kernels::magnetic::Vec2 parse_vec2(const std::string& text, const char* option) {
  const auto fail = [&] {
    return InputError(std::string(option) + ": expected two comma-separated numbers X,Y, got '" +
                      text + "'");
  };
  const std::size_t comma = text.find(',');
  if (comma == std::string::npos || text.find(',', comma + 1) != std::string::npos) throw fail();
  double v[2];
  const std::string parts[2] = {text.substr(0, comma), text.substr(comma + 1)};
  for (int k = 0; k < 2; ++k) {
    const char* begin = parts[k].c_str();
    char* end = nullptr;
    errno = 0;
    v[k] = std::strtod(begin, &end);
    if (parts[k].empty() || end != begin + parts[k].size() || errno == ERANGE ||
        !std::isfinite(v[k]))
      throw fail();
  }
  return {v[0], v[1]};
}

void run_sphere_plane(const SpherePlaneOptions& o) {
  if (!(o.radius > 0.0) || !std::isfinite(o.radius)) throw InputError("--radius must be > 0");
  if (!(o.gap > 0.0) || !std::isfinite(o.gap)) throw InputError("--gap must be > 0");
  if (o.gap < 1e-12 * o.radius) throw InputError("--gap must be at least 1e-12 times --radius");
  if (!std::isfinite(o.voltage)) throw InputError("--voltage must be finite");
  const double f_series = kernels::sphere_plane_force_series(o.radius, o.gap, o.voltage);
  const double f_table = kernels::SpherePlaneForceTable().force(o.radius, o.gap, o.voltage);
  if (o.json) {
    JsonObject j;
    j.add("force_N", f_series).add("force_table_N", f_table);
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("attractive force, bispherical series: %.17g N\n", f_series);
    std::printf("attractive force, table:              %.17g N\n", f_table);
  }
}

void run_dipole_pair(const DipolePairOptions& o) {
  const auto m1 = parse_vec2(o.m1, "--m1");
  const auto m2 = parse_vec2(o.m2, "--m2");
  const auto r = parse_vec2(o.r, "--r");
  if (r.x == 0.0 && r.y == 0.0) throw InputError("--r must not be zero (coincident dipoles)");
  const auto f = kernels::magnetic::dipole_pair_force(m1, m2, r);
  if (!std::isfinite(f.x) || !std::isfinite(f.y))
    throw InputError("the force overflows the double range: --m1, --m2 or --r are out of scale");
  if (o.json) {
    JsonObject j;
    j.add("fx_N", f.x).add("fy_N", f.y);
    std::printf("%s\n", j.str().c_str());
  } else {
    std::printf("force on dipole 1: (%.17g, %.17g) N\n", f.x, f.y);
  }
}

}  // namespace

void register_forces(CLI::App& app) {
  CLI::App* forces = app.add_subcommand("forces", "Evaluate one field-physics force (SI units)");
  forces->require_subcommand(1);

  auto sp = std::make_shared<SpherePlaneOptions>();
  CLI::App* s = forces->add_subcommand(
      "sphere-plane", "Electrostatic attraction of a grounded sphere by a plane at voltage V");
  s->add_option("--radius", sp->radius, "sphere radius R [m], > 0")->required();
  s->add_option("--gap", sp->gap, "gap d between sphere surface and plane [m], >= 1e-12 R")
      ->required();
  s->add_option("--voltage", sp->voltage, "plane voltage V relative to the sphere [V]")->required();
  s->add_flag("--json", sp->json,
              R"(print one JSON object {"force_N": ..., "force_table_N": ...})");
  s->callback([sp] { run_sphere_plane(*sp); });

  auto dp = std::make_shared<DipolePairOptions>();
  CLI::App* d = forces->add_subcommand(
      "dipole-pair",
      "Magnetic force on point dipole 1 from point dipole 2 (in-plane vectors X,Y; write a "
      "negative first component as --m1=-1e-13,2e-13, with '=')");
  d->add_option("--m1", dp->m1, "moment of dipole 1 [A m^2], MX,MY")->required();
  d->add_option("--m2", dp->m2, "moment of dipole 2 [A m^2], MX,MY")->required();
  d->add_option("--r", dp->r, "offset x1 - x2 [m], RX,RY, non-zero")->required();
  d->add_flag("--json", dp->json, R"(print one JSON object {"fx_N": ..., "fy_N": ...})");
  d->callback([dp] { run_dipole_pair(*dp); });

  auto mo = std::make_shared<MagnetOptions>();
  CLI::App* mg = forces->add_subcommand(
      "magnet", "Magnet field and force on a default toner particle at a point of the nip");
  mg->add_option("--config", mo->config, "TOML configuration (default: the embedded one)");
  mg->add_option("--x", mo->x, "x in the nip frame [m] (imaging roller top at y = 0)")->required();
  mg->add_option("--y", mo->y, "y in the nip frame [m]")->required();
  mg->add_flag("--json", mo->json, "print one JSON object");
  mg->callback([mo] { run_magnet(*mo); });

  auto ma = std::make_shared<MapOptions>();
  CLI::App* mp = forces->add_subcommand(
      "map",
      "Net force towards the DI-drum on a grounded test particle over the nip, drum on and off");
  mp->add_option("--config", ma->config, "TOML configuration (default: the embedded one)");
  mp->add_option("--output", ma->output, "FILE.png: writes FILE_on.png and FILE_off.png")
      ->capture_default_str();
  mp->add_option("--nx", ma->nx, "grid nodes along the window, >= 2")->capture_default_str();
  mp->add_option("--ny", ma->ny, "grid nodes across the gap, >= 2")->capture_default_str();
  mp->add_flag("--json", ma->json, "print one JSON object with the summary");
  mp->callback([ma] { run_map(*ma); });
}

}  // namespace tonerdem::cli
