#include "apps/ensemble_report.hpp"

#include <cstdio>
#include <filesystem>

#include "apps/json.hpp"
#include "core/figures.hpp"

namespace tonerdem::cli {

namespace {

/// FILE.h5 -> FILE_coverage.png beside it.
std::string coverage_png_path(const std::string& h5) {
  std::filesystem::path p(h5);
  return (p.parent_path() / (p.stem().string() + "_coverage.png")).string();
}

}  // namespace

std::string report_ensemble(const std::string& h5,
                            const std::vector<analysis::CoverageCurve>& members,
                            const analysis::BootstrapResult& s, bool json) {
  const std::string png = coverage_png_path(h5);
  write_coverage_png(png, members, analysis::average(members), s.estimate);
  const analysis::LineFit& e = s.estimate;
  if (json) {
    JsonObject j;
    j.add("edge_front_um", e.front.sharpness_um()).add("edge_back_um", e.back.sharpness_um());
    j.add("edge_front_ci95_um", std::vector<double>{s.front_um.lower, s.front_um.upper});
    j.add("edge_back_ci95_um", std::vector<double>{s.back_um.lower, s.back_um.upper});
    j.add("members", static_cast<long>(members.size()));
    j.add("fits_converged", static_cast<long>(e.converged()));
    j.add("bootstrap_failed", static_cast<long>(s.failed));
    std::printf("%s\n", j.str().c_str());
    return png;
  }
  std::printf(
      "edge sharpness (10-90%% distance, sigmoid fit of the average of %zu members,\n"
      "95%% bootstrap intervals over members, %zu resamples, %zu failed):\n",
      members.size(), s.resamples, s.failed);
  std::printf("  front  %8.2f um   [%.2f, %.2f]%s\n", e.front.sharpness_um(), s.front_um.lower,
              s.front_um.upper, e.front.converged ? "" : "  (fit did not converge)");
  std::printf("  back   %8.2f um   [%.2f, %.2f]%s\n", e.back.sharpness_um(), s.back_um.lower,
              s.back_um.upper, e.back.converged ? "" : "  (fit did not converge)");
  return png;
}

}  // namespace tonerdem::cli
