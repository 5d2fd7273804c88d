#include "core/sweep.hpp"

#include <sstream>
#include <string_view>

#include "core/config_toml.hpp"
#include "core/errors.hpp"

namespace tonerdem {

Config with_value(const Config& base, const std::string& key, double value) {
  const std::size_t dot = key.rfind('.');
  if (dot == std::string::npos || dot == 0 || dot + 1 == key.size())
    throw InputError("sweep: '" + key + "' is not a dotted key such as electric.drum_voltage");
  std::ostringstream text, source;
  text.precision(17);  // round-trips; integral values stay TOML integers
  text << '[' << std::string_view(key).substr(0, dot) << "]\n"
       << std::string_view(key).substr(dot + 1) << " = " << value << '\n';
  source << "sweep " << key << " = " << value;
  return load_config(text.str(), source.str(), base);
}

std::vector<SweepRow> run_sweep(const Config& base, const std::string& key,
                                const std::vector<double>& values, const EnsembleOptions& o,
                                const std::function<void(const SweepRow&)>& done) {
  if (values.empty()) throw InputError("sweep: no values given");
  std::vector<Config> configs;  // all checked before the first ensemble runs
  for (double v : values) configs.push_back(with_value(base, key, v));
  std::vector<SweepRow> rows;
  for (std::size_t i = 0; i < values.size(); ++i) {
    rows.push_back({values[i], configs[i], run_ensemble(configs[i], o)});
    if (done) done(rows.back());
  }
  return rows;
}

}  // namespace tonerdem
