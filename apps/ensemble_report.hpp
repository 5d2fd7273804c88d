#pragma once
// The summary of a complete ensemble, shared by ensemble, analyze and merge: the edge sharpness on
// stdout (text or JSON) and the coverage picture FILE_coverage.png beside the ensemble file.
#include <string>
#include <vector>

#include "core/analysis/bootstrap.hpp"
#include "core/analysis/coverage.hpp"

namespace tonerdem::cli {

/// Writes the picture beside `h5`, prints the summary, and returns the picture's path.
std::string report_ensemble(const std::string& h5,
                            const std::vector<analysis::CoverageCurve>& members,
                            const analysis::BootstrapResult& s, bool json);

}  // namespace tonerdem::cli
