#pragma once
// A parameter sweep: one ensemble per value of one configuration key (e.g. electric.drum_voltage),
// with the edge sharpness of each; `tonerdem sweep`.
#include <functional>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "core/ensemble.hpp"

namespace tonerdem {

struct SweepRow {
  double value = 0.0;
  Config config;            ///< the base with the key set to value
  EnsembleResult ensemble;  ///< its sharpness is empty when the fits failed (reason in it)
};

/// `base` with the dotted key (e.g. "electric.drum_voltage", "contact.toner_drum.mu_static") set
/// to `value`, validated as a config file would be: InputError for an unknown key or a value out
/// of its range.
Config with_value(const Config& base, const std::string& key, double value);

/// Runs one ensemble per value, in order; `done(row)` after each (e.g. to write its file).
std::vector<SweepRow> run_sweep(const Config& base, const std::string& key,
                                const std::vector<double>& values, const EnsembleOptions& o,
                                const std::function<void(const SweepRow&)>& done = {});

}  // namespace tonerdem
