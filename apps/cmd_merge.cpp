// tonerdem merge: the slices of an ensemble (tonerdem ensemble --members A:B) into the whole
// ensemble file, with the aggregate a single run would have written.
#include <cstdio>
#include <memory>

#include "apps/commands.hpp"
#include "apps/ensemble_report.hpp"
#include "core/config_toml.hpp"
#include "core/ensemble_merge.hpp"

namespace tonerdem::cli {

namespace {

struct MergeOptions {
  std::string output;
  std::vector<std::string> slices;
  bool json = false;
};

void run(const MergeOptions& o) {
  const EnsembleFile merged = merge_slices(o.slices);
  const Config c = load_config(merged.slice.config_toml, o.slices.front());
  const EnsembleResult r = aggregate_ensemble(c, merged.members, 1000);
  write_ensemble_file(o.output, merged.slice, merged.members, 0, 0, &r);
  if (!r.sharpness) analysis_failed(r.members, o.output, r.analysis_error);
  const std::string png = report_ensemble(o.output, r.members, *r.sharpness, o.json);
  if (!o.json)
    std::printf("%zu members (%zu failed) from %zu slices, results: %s, picture: %s\n",
                r.members.size(), r.failed.size(), o.slices.size(), o.output.c_str(), png.c_str());
}

}  // namespace

void register_merge(CLI::App& app) {
  auto o = std::make_shared<MergeOptions>();
  CLI::App* m = app.add_subcommand(
      "merge", "Merge ensemble slices (ensemble --members A:B) into the whole ensemble file");
  m->add_option("output", o->output, "the ensemble file to write")->required();
  m->add_option("slices", o->slices, "slice files covering members 0..N-1 once")->required();
  m->add_flag("--json", o->json, "print a JSON summary");
  m->callback([o] { run(*o); });
}

}  // namespace tonerdem::cli
