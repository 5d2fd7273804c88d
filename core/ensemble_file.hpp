#pragma once
// The ensemble file (layout: docs/OUTPUT.md): the resolved configuration, the members a run or a
// slice computed, and for a complete ensemble the aggregate (average curve, fits, intervals).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "core/ensemble.hpp"

namespace tonerdem {

/// Which members of which ensemble: the resolved configuration (TOML; its print.members is the
/// ensemble size) and the members [first, last) of 0..total-1.
struct EnsembleSlice {
  std::string config_toml;
  std::size_t first = 0, last = 0, total = 0;

  [[nodiscard]] bool complete() const { return first == 0 && last == total; }
  [[nodiscard]] std::size_t size() const { return last - first; }
  /// "members 4:8 of 12"
  [[nodiscard]] std::string describe() const;
};

struct EnsembleFile {
  EnsembleSlice slice;
  std::vector<LinePrintResult> members;  ///< slice.first .. slice.last - 1
};

/// Writes the file atomically (FILE.h5.partial, then renamed). `members` are those of the slice in
/// order; `aggregate` (complete ensembles only, else null) adds /aggregate and /fit.
void write_ensemble_file(const std::string& path, const EnsembleSlice& s,
                         std::span<const LinePrintResult> members, int workers, int ranks,
                         const EnsembleResult* aggregate);

/// Reads an ensemble or slice file (InputError for a foreign or inconsistent layout).
EnsembleFile read_ensemble_file(const std::string& path);

/// The resolved configuration (TOML) stored in a result file.
std::string read_config_text(const std::string& path);

}  // namespace tonerdem
