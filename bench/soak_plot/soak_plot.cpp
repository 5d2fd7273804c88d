// tonerdem_soak_plot DIR: the pictures of a soak run (bench/soak.sh) from DIR/particles.csv
// (step,particles,added,removed,rss_mib,peak_mib) and DIR/rss.csv (wall_s,step,rss_kib,hwm_kib):
// DIR/soak_particles.png (particles present, inflow and outflow so far, against the step) and
// DIR/soak_rss.png (the sampled resident set and its peak against the step). Both y axes start at
// 0, so flat reads flat.
#include <algorithm>
#include <cstdio>
#include <exception>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "core/plot/charts.hpp"

namespace {

/// The numeric rows of a CSV file with a header line.
std::vector<std::vector<double>> read_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<std::vector<double>> rows;
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    std::vector<double> row;
    std::stringstream fields(line);
    std::string f;
    while (std::getline(fields, f, ',')) row.push_back(std::stod(f));
    if (!row.empty()) rows.push_back(row);
  }
  return rows;
}

tonerdem::plot::Series column(const std::vector<std::vector<double>>& rows, std::size_t x,
                              std::size_t y, double y_scale, const std::string& label) {
  tonerdem::plot::Series s{label, {}, {}, {}};
  for (const auto& r : rows)
    if (r.size() > std::max(x, y)) {
      s.x.push_back(r[x] * 1e-6);
      s.y.push_back(r[y] * y_scale);
    }
  s.markers = false;
  return s;
}

/// rss.csv's step column is the last progress line's (every 20,000 steps): the step of each
/// sample interpolated in wall time between the samples where a new progress line appeared.
void interpolate_steps(std::vector<std::vector<double>>& rows) {
  std::vector<std::pair<double, double>> knots;  // (wall_s, step) where the step first appears
  for (const auto& r : rows)
    if (r.size() >= 2 && (knots.empty() || r[1] > knots.back().second))
      knots.push_back({r[0], r[1]});
  if (knots.size() < 2) return;
  for (auto& r : rows) {
    if (r.size() < 2 || r[0] < knots.front().first || r[0] > knots.back().first) continue;
    std::size_t k = 1;
    while (k + 1 < knots.size() && knots[k].first < r[0]) ++k;
    const auto [t0, s0] = knots[k - 1];
    const auto [t1, s1] = knots[k];
    r[1] = t1 > t0 ? s0 + (s1 - s0) * (r[0] - t0) / (t1 - t0) : s1;
  }
}

/// An invisible point at (0, 0): the y axis starts at zero.
tonerdem::plot::Series origin() {
  tonerdem::plot::Series s{"", {0.0}, {0.0}, {}};
  s.line = s.markers = false;
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: tonerdem_soak_plot DIR (with DIR/particles.csv, DIR/rss.csv)\n");
    return 2;
  }
  const std::string dir = argv[1];
  try {
    namespace plot = tonerdem::plot;
    const auto counts = read_csv(dir + "/particles.csv");
    plot::SeriesFigure p;
    p.title = "Soak: particles in the window";
    p.x_label = "step (millions)";
    p.y_label = "particles";
    p.series = {column(counts, 0, 1, 1.0, "present"), column(counts, 0, 2, 1.0, "inflow so far"),
                column(counts, 0, 3, 1.0, "outflow so far"), origin()};
    plot::plot_series(dir + "/soak_particles.png", p);

    auto rss = read_csv(dir + "/rss.csv");
    interpolate_steps(rss);
    plot::SeriesFigure m;
    m.title = "Soak: resident set of the process";
    m.x_label = "step (millions)";
    m.y_label = "MiB";
    m.series = {column(rss, 1, 2, 1.0 / 1024.0, "VmRSS"),
                column(rss, 1, 3, 1.0 / 1024.0, "VmHWM (peak)"), origin()};
    plot::plot_series(dir + "/soak_rss.png", m);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "tonerdem_soak_plot: %s\n", e.what());
    return 1;
  }
  return 0;
}
