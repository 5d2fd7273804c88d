#include "core/ensemble_file.hpp"

#include <cstdint>
#include <cstdio>

#include "core/config_toml.hpp"
#include "core/errors.hpp"
#include "core/io/hdf5_file.hpp"
#include "tonerdem/provenance.hpp"

namespace tonerdem {

namespace {

template <class T, class F>
std::vector<T> column(std::span<const LinePrintResult> members, F field) {
  std::vector<T> out;
  for (const LinePrintResult& m : members) out.push_back(static_cast<T>(field(m)));
  return out;
}

std::string failure_group(std::size_t member) {
  char name[40];
  std::snprintf(name, sizeof name, "/failures/member_%06zu", member);
  return name;
}

void write_aggregate(io::Hdf5File& f, const EnsembleResult& r) {
  const std::size_t bins = r.average.value.size();
  std::vector<double> x_um(bins);
  for (std::size_t i = 0; i < bins; ++i) x_um[i] = r.average.centre(i) * 1e6;
  if (bins > 0) {  // none when no member finished
    f.write("/aggregate/position_um", x_um);
    f.write("/aggregate/coverage", r.average.value);
    f.set_attribute("/aggregate", "x0_m", r.average.x0);
    f.set_attribute("/aggregate", "bin_width_m", r.average.bin_width);
  }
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
}

}  // namespace

std::string EnsembleSlice::describe() const {
  return "members " + std::to_string(first) + ":" + std::to_string(last) + " of " +
         std::to_string(total);
}

void write_ensemble_file(const std::string& path, const EnsembleSlice& s,
                         std::span<const LinePrintResult> members, int workers, int ranks,
                         const EnsembleResult* aggregate) {
  const Config c = load_config(s.config_toml, path);
  io::Hdf5File f = io::Hdf5File::create(path);
  f.set_attribute("/provenance", "version", std::string(provenance::version));
  f.set_attribute("/provenance", "git_hash", std::string(provenance::git_hash));
  f.set_attribute("/provenance", "build_type", std::string(provenance::build_type));
  f.set_attribute("/provenance", "seed", static_cast<std::int64_t>(c.simulation.seed));
  f.set_attribute("/provenance", "workers", static_cast<std::int64_t>(workers));
  f.set_attribute("/provenance", "ranks", static_cast<std::int64_t>(ranks));
  f.set_attribute("/provenance", "scenario", std::string("line print ensemble"));
  f.set_attribute("/config", "toml", s.config_toml);
  const analysis::CoverageCurve& grid = members.front().coverage;
  std::vector<double> matrix;
  for (const LinePrintResult& m : members)
    matrix.insert(matrix.end(), m.coverage.value.begin(), m.coverage.value.end());
  f.write_matrix("/members/coverage", matrix, members.size(), grid.value.size());
  f.set_attribute("/members", "first_member", static_cast<std::int64_t>(s.first));
  f.set_attribute("/members", "ensemble_members", static_cast<std::int64_t>(s.total));
  f.set_attribute("/members", "x0_m", grid.x0);
  f.set_attribute("/members", "bin_width_m", grid.bin_width);
  f.write("/members/wall_seconds",
          column<double>(members, [](const LinePrintResult& m) { return m.wall_seconds; }));
  f.write("/members/particle_steps",
          column<double>(members, [](const LinePrintResult& m) { return m.particle_steps; }));
  f.write("/members/steps",
          column<std::int64_t>(members, [](const LinePrintResult& m) { return m.steps; }));
  f.write("/members/bodies_end",
          column<std::int64_t>(members, [](const LinePrintResult& m) { return m.bodies_end; }));
  f.write("/members/footprints",
          column<std::int64_t>(members, [](const LinePrintResult& m) { return m.footprints; }));
  f.write("/members/inflow_particles", column<std::int64_t>(members, [](const LinePrintResult& m) {
            return m.inflow_particles;
          }));
  const std::vector<std::int64_t> failed =
      column<std::int64_t>(members, [](const LinePrintResult& m) { return m.failed(); });
  f.write("/members/failed", failed);
  std::int64_t failed_count = 0;
  for (std::size_t i = 0; i < members.size(); ++i) {
    if (!members[i].failed()) continue;
    ++failed_count;
    const std::string g = failure_group(s.first + i);
    f.ensure_group(g);
    f.set_attribute(g, "message", members[i].failure);
  }
  f.set_attribute("/members", "failed_members", failed_count);
  if (aggregate) write_aggregate(f, *aggregate);
  f.commit();
}

EnsembleFile read_ensemble_file(const std::string& path) {
  const io::Hdf5File f = io::Hdf5File::open_read(path);
  if (!f.exists("/members/coverage") || !f.has_attribute("/members", "first_member"))
    throw InputError(path + ": not a tonerdem ensemble file (no /members/coverage)");
  EnsembleFile e;
  e.slice.config_toml = f.get_attribute_string("/config", "toml");
  const std::vector<std::uint64_t> dims = f.dims("/members/coverage");
  const std::int64_t first = f.get_attribute_int64("/members", "first_member");
  const std::int64_t total = f.get_attribute_int64("/members", "ensemble_members");
  if (dims.size() != 2 || first < 0 ||
      static_cast<std::uint64_t>(first) + dims[0] > static_cast<std::uint64_t>(total))
    throw InputError(path + ": inconsistent /members (rows, first_member, ensemble_members)");
  e.slice.first = static_cast<std::size_t>(first);
  e.slice.last = e.slice.first + dims[0];
  e.slice.total = static_cast<std::size_t>(total);
  const std::vector<double> values = f.read_doubles("/members/coverage");
  const std::vector<double> wall = f.read_doubles("/members/wall_seconds");
  const std::vector<double> psteps = f.read_doubles("/members/particle_steps");
  const std::vector<std::int64_t> steps = f.read_int64("/members/steps");
  const std::vector<std::int64_t> bodies = f.read_int64("/members/bodies_end");
  const std::vector<std::int64_t> prints = f.read_int64("/members/footprints");
  const std::vector<std::int64_t> inflow = f.read_int64("/members/inflow_particles");
  for (std::size_t n :
       {wall.size(), psteps.size(), steps.size(), bodies.size(), prints.size(), inflow.size()})
    if (n != dims[0]) throw InputError(path + ": /members datasets differ in length");
  std::vector<std::int64_t> failed(dims[0], 0);  // files before numerical faults: none
  if (f.exists("/members/failed")) {
    failed = f.read_int64("/members/failed");
    if (failed.size() != dims[0]) throw InputError(path + ": /members datasets differ in length");
  }
  const double x0 = f.get_attribute_double("/members", "x0_m");
  const double w = f.get_attribute_double("/members", "bin_width_m");
  e.members.resize(dims[0]);
  for (std::size_t k = 0; k < dims[0]; ++k) {
    LinePrintResult& m = e.members[k];
    m.coverage.x0 = x0;
    m.coverage.bin_width = w;
    m.coverage.value.assign(values.begin() + static_cast<std::ptrdiff_t>(k * dims[1]),
                            values.begin() + static_cast<std::ptrdiff_t>((k + 1) * dims[1]));
    m.wall_seconds = wall[k];
    m.particle_steps = psteps[k];
    m.steps = static_cast<std::uint64_t>(steps[k]);
    m.bodies_end = static_cast<std::size_t>(bodies[k]);
    m.footprints = static_cast<std::size_t>(prints[k]);
    m.inflow_particles = static_cast<std::uint64_t>(inflow[k]);
    if (failed[k] != 0) {
      m.failure = f.get_attribute_string(failure_group(e.slice.first + k), "message");
      if (m.failure.empty()) m.failure = "failed";
    }
  }
  return e;
}

std::string read_config_text(const std::string& path) {
  const io::Hdf5File f = io::Hdf5File::open_read(path);
  return f.get_attribute_string("/config", "toml");
}

}  // namespace tonerdem
