#include "core/ensemble.hpp"

#include <omp.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <mutex>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem {

analysis::BootstrapResult analyse_members(const std::vector<analysis::CoverageCurve>& members,
                                          std::uint64_t seed, std::size_t resamples) {
  analysis::BootstrapOptions b;
  b.seed = seed;
  b.resamples = resamples;
  return analysis::bootstrap_sharpness(members, b);
}

EnsembleResult run_ensemble(const Config& c, const EnsembleOptions& o) {
  if (o.members < 2) throw InputError("an ensemble needs at least 2 members");
  if (o.workers < 1) throw InputError("workers must be >= 1");
  EnsembleResult r;
  r.members.resize(o.members);
  std::atomic<std::size_t> done{0};
  std::mutex report;
  const auto t0 = std::chrono::steady_clock::now();
  double steps_done = 0.0;
  tbb::task_arena arena(o.workers);
  arena.execute([&] {
    tbb::parallel_for(std::size_t{0}, o.members, [&](std::size_t k) {
      omp_set_num_threads(1);  // members are the parallel unit
      r.members[k] = run_line_print(c, k);
      const std::size_t n = ++done;
      if (!o.progress) return;
      const std::lock_guard<std::mutex> lock(report);
      steps_done += r.members[k].particle_steps;
      const double el =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::fprintf(stderr, "\r[ensemble] %zu/%zu members  ETA %.0f s  %.3g particle-steps/s   ", n,
                   o.members, el * static_cast<double>(o.members - n) / static_cast<double>(n),
                   steps_done / el);
    });
  });
  if (o.progress) std::fprintf(stderr, "\n");
  r.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::vector<analysis::CoverageCurve> curves;
  for (const LinePrintResult& m : r.members) {
    curves.push_back(m.coverage);
    r.particle_steps += m.particle_steps;
  }
  r.average = analysis::average(curves);
  try {
    r.sharpness = analyse_members(curves, c.simulation.seed, o.bootstrap_resamples);
  } catch (const InputError& e) {
    r.analysis_error = e.what();
  }
  return r;
}

void write_ensemble_file(const std::string& path, const Config& c, const EnsembleOptions& o,
                         const EnsembleResult& r) {
  io::Hdf5File f = io::Hdf5File::create(path);
  f.set_attribute("/provenance", "version", std::string(provenance::version));
  f.set_attribute("/provenance", "git_hash", std::string(provenance::git_hash));
  f.set_attribute("/provenance", "build_type", std::string(provenance::build_type));
  f.set_attribute("/provenance", "seed", static_cast<std::int64_t>(c.simulation.seed));
  f.set_attribute("/provenance", "workers", static_cast<std::int64_t>(o.workers));
  f.set_attribute("/provenance", "scenario", std::string("line print ensemble"));
  f.set_attribute("/config", "toml", to_toml(c));
  const std::size_t n = r.members.size(), bins = r.average.value.size();
  std::vector<double> matrix;
  for (const LinePrintResult& m : r.members)
    matrix.insert(matrix.end(), m.coverage.value.begin(), m.coverage.value.end());
  f.write_matrix("/members/coverage", matrix, n, bins);
  std::vector<double> wall, steps;
  for (const LinePrintResult& m : r.members) {
    wall.push_back(m.wall_seconds);
    steps.push_back(m.particle_steps);
  }
  f.write("/members/wall_seconds", wall);
  f.write("/members/particle_steps", steps);
  std::vector<double> x_um(bins);
  for (std::size_t i = 0; i < bins; ++i) x_um[i] = r.average.centre(i) * 1e6;
  f.write("/aggregate/position_um", x_um);
  f.write("/aggregate/coverage", r.average.value);
  f.set_attribute("/aggregate", "x0_m", r.average.x0);
  f.set_attribute("/aggregate", "bin_width_m", r.average.bin_width);
  const auto edge = [&](const std::string& g, const analysis::EdgeFit& e,
                        const analysis::ConfidenceInterval& ci) {
    f.set_attribute(g, "sharpness_um", e.sharpness_um());
    f.set_attribute(g, "ci95_lower_um", ci.lower);
    f.set_attribute(g, "ci95_upper_um", ci.upper);
    f.set_attribute(g, "amplitude", e.curve.amplitude);
    f.set_attribute(g, "centre_m", e.curve.centre);
    f.set_attribute(g, "scale_m", e.curve.scale);
    f.set_attribute(g, "converged", static_cast<std::int64_t>(e.converged));
  };
  if (r.sharpness) {
    const analysis::BootstrapResult& s = *r.sharpness;
    edge("/fit/front", s.estimate.front, s.front_um);
    edge("/fit/back", s.estimate.back, s.back_um);
    f.set_attribute(
        "/fit", "model",
        std::string(analysis::kDefaultModel == analysis::SigmoidModel::erf ? "erf" : "logistic"));
    f.set_attribute("/fit", "bootstrap_resamples", static_cast<std::int64_t>(s.resamples));
    f.set_attribute("/fit", "bootstrap_failed", static_cast<std::int64_t>(s.failed));
  } else {
    f.set_attribute("/fit", "error", r.analysis_error);
  }
  f.commit();
}

std::string read_config_text(const std::string& path) {
  const io::Hdf5File f = io::Hdf5File::open_read(path);
  return f.get_attribute_string("/config", "toml");
}

std::vector<analysis::CoverageCurve> read_ensemble_members(const std::string& path) {
  const io::Hdf5File f = io::Hdf5File::open_read(path);
  if (!f.exists("/members/coverage") || !f.exists("/aggregate"))
    throw InputError(path + ": not a tonerdem ensemble file (no /members/coverage)");
  const std::vector<std::uint64_t> dims = f.dims("/members/coverage");
  if (dims.size() != 2) throw InputError(path + ": /members/coverage must be members x bins");
  const std::vector<double> values = f.read_doubles("/members/coverage");
  const double x0 = f.get_attribute_double("/aggregate", "x0_m");
  const double w = f.get_attribute_double("/aggregate", "bin_width_m");
  std::vector<analysis::CoverageCurve> curves(dims[0]);
  for (std::size_t k = 0; k < dims[0]; ++k) {
    curves[k].x0 = x0;
    curves[k].bin_width = w;
    curves[k].value.assign(values.begin() + static_cast<std::ptrdiff_t>(k * dims[1]),
                           values.begin() + static_cast<std::ptrdiff_t>((k + 1) * dims[1]));
  }
  return curves;
}

}  // namespace tonerdem
