// tonerdem ensemble: N line prints concurrently, the averaged coverage and the edge sharpness;
// tonerdem analyze: the same analysis from an ensemble file.
#include <cstdio>
#include <memory>
#include <stdexcept>

#include "apps/commands.hpp"
#include "apps/json.hpp"
#include "core/config_toml.hpp"
#include "core/ensemble.hpp"
#include "core/figures.hpp"

#include <filesystem>

namespace tonerdem::cli {
namespace {

struct EnsembleCliOptions {
  std::string config, output = "tonerdem_ensemble.h5";
  long members = 0;  ///< 0: print.members of the config
  int workers = 1;
  bool json = false, quiet = false;
};

/// FILE.h5 -> FILE_coverage.png beside it.
std::string coverage_png_path(const std::string& h5) {
  std::filesystem::path p(h5);
  return (p.parent_path() / (p.stem().string() + "_coverage.png")).string();
}

void report(const analysis::BootstrapResult& s, std::size_t members, bool json) {
  const analysis::LineFit& e = s.estimate;
  if (json) {
    JsonObject j;
    j.add("edge_front_um", e.front.sharpness_um()).add("edge_back_um", e.back.sharpness_um());
    j.add("edge_front_ci95_um", std::vector<double>{s.front_um.lower, s.front_um.upper});
    j.add("edge_back_ci95_um", std::vector<double>{s.back_um.lower, s.back_um.upper});
    j.add("members", static_cast<long>(members));
    j.add("fits_converged", static_cast<long>(e.converged()));
    j.add("bootstrap_failed", static_cast<long>(s.failed));
    std::printf("%s\n", j.str().c_str());
    return;
  }
  std::printf(
      "edge sharpness (10-90%% distance, sigmoid fit of the average of %zu members,\n"
      "95%% bootstrap intervals over members, %zu resamples, %zu failed):\n",
      members, s.resamples, s.failed);
  std::printf("  front  %8.2f um   [%.2f, %.2f]%s\n", e.front.sharpness_um(), s.front_um.lower,
              s.front_um.upper, e.front.converged ? "" : "  (fit did not converge)");
  std::printf("  back   %8.2f um   [%.2f, %.2f]%s\n", e.back.sharpness_um(), s.back_um.lower,
              s.back_um.upper, e.back.converged ? "" : "  (fit did not converge)");
}

void run(const EnsembleCliOptions& o) {
  const Config c = load_config_or_default(o.config);
  EnsembleOptions eo;
  eo.members = static_cast<std::size_t>(o.members > 0 ? o.members : c.print.members);
  eo.workers = o.workers;
  eo.progress = !o.quiet && !o.json;
  const EnsembleResult r = run_ensemble(c, eo);
  write_ensemble_file(o.output, c, eo, r);
  if (!r.sharpness)
    throw std::runtime_error("the members are saved in " + o.output +
                             ", but their coverage could not be analysed: " + r.analysis_error);
  std::vector<analysis::CoverageCurve> curves;
  for (const LinePrintResult& m : r.members) curves.push_back(m.coverage);
  const std::string png = coverage_png_path(o.output);
  write_coverage_png(png, curves, r.average, r.sharpness->estimate);
  report(*r.sharpness, r.members.size(), o.json);
  if (!o.json)
    std::printf(
        "%zu members in %.1f s (%.3g particle-steps/s, %d workers); results: %s, picture: %s\n",
        r.members.size(), r.wall_seconds, r.particle_steps / r.wall_seconds, o.workers,
        o.output.c_str(), png.c_str());
}

}  // namespace

void register_ensemble(CLI::App& app) {
  auto o = std::make_shared<EnsembleCliOptions>();
  CLI::App* c = app.add_subcommand(
      "ensemble", "N stochastic line prints, averaged coverage and edge sharpness");
  c->add_option("--config", o->config, "TOML configuration (default: the embedded one)");
  c->add_option("--members", o->members, "ensemble size (default: print.members)");
  c->add_option("--workers", o->workers, "concurrent members (oneTBB)")->check(CLI::PositiveNumber);
  c->add_option("--output", o->output, "HDF5 ensemble file");
  c->add_flag("--json", o->json, "print a JSON summary");
  c->add_flag("--quiet", o->quiet, "no progress line");
  c->callback([o] { run(*o); });

  auto file = std::make_shared<std::string>();
  auto json = std::make_shared<bool>(false);
  CLI::App* a =
      app.add_subcommand("analyze", "Coverage fits and edge sharpness of an ensemble file");
  a->add_option("file", *file, "ensemble HDF5 file")->required();
  a->add_flag("--json", *json, "print a JSON summary");
  a->callback([file, json] {
    const std::vector<analysis::CoverageCurve> members = read_ensemble_members(*file);
    const Config stored = load_config(read_config_text(*file), *file);
    const analysis::BootstrapResult s = analyse_members(members, stored.simulation.seed, 1000);
    const std::string png = coverage_png_path(*file);
    write_coverage_png(png, members, analysis::average(members), s.estimate);
    report(s, members.size(), *json);
    if (!*json) std::printf("picture: %s\n", png.c_str());
  });
}

}  // namespace tonerdem::cli
