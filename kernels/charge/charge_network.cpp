#include "kernels/charge/charge_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "kernels/parallel.hpp"

namespace tonerdem::kernels {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr std::uint32_t kNone = std::numeric_limits<std::uint32_t>::max();

/// Min-heap order of the Dijkstra labels: by resistance, then stable ID.
bool settles_later(const PathScratch::Label& p, const PathScratch::Label& q) {
  return p.resistance > q.resistance || (p.resistance == q.resistance && p.id > q.id);
}

/// Resistors are positive, +inf allowed (an open contact); NaN is rejected.
bool valid_resistance(double r) { return r > 0.0; }

/// Builds the symmetric CSR adjacency of the contact graph in the scratch buffers.
void build_adjacency(std::size_t n, const std::vector<ResistorEdge>& edges, PathScratch& s) {
  s.offsets.assign(n + 1, 0);
  for (const ResistorEdge& e : edges) {
    ++s.offsets[e.a + 1];
    ++s.offsets[e.b + 1];
  }
  for (std::size_t i = 0; i < n; ++i) s.offsets[i + 1] += s.offsets[i];
  s.cursor.assign(s.offsets.begin(), s.offsets.end() - 1);
  s.links.resize(2 * edges.size());
  for (const ResistorEdge& e : edges) {
    s.links[s.cursor[e.a]++] = {e.b, e.resistance};
    s.links[s.cursor[e.b]++] = {e.a, e.resistance};
  }
}

}  // namespace

void least_resistance_to_ground(std::size_t n, const std::uint32_t* stable_id,
                                const std::vector<ResistorEdge>& edges,
                                const std::vector<GroundEdge>& ground, PathScratch& scratch,
                                GroundPaths& out) {
  for (const ResistorEdge& e : edges)
    if (e.a >= n || e.b >= n || !valid_resistance(e.resistance))
      throw std::invalid_argument("least_resistance_to_ground: resistor edge out of range");
  for (const GroundEdge& g : ground)
    if (g.node >= n || !valid_resistance(g.resistance))
      throw std::invalid_argument("least_resistance_to_ground: ground edge out of range");

  PathScratch& s = scratch;
  build_adjacency(n, edges, s);
  out.resistance.assign(n, kInf);
  out.next.assign(n, kNoPath);
  s.settled.assign(n, 0);
  s.heap.clear();

  // `from` precedes `other` as a predecessor: the ground first, then by stable ID.
  const auto precedes = [&](std::uint32_t from, std::uint32_t other) {
    if (from == kNextIsGround) return other != kNextIsGround;
    return other != kNextIsGround && stable_id[from] < stable_id[other];
  };
  // Offers node v the path resistance r through `from` (a settled node or the ground).
  const auto offer = [&](std::uint32_t v, double r, std::uint32_t from) {
    double& best = out.resistance[v];
    if (r < best) {
      best = r;
      out.next[v] = from;
      s.heap.push_back({r, stable_id[v], v});
      std::push_heap(s.heap.begin(), s.heap.end(), settles_later);
    } else if (r == best && r < kInf && precedes(from, out.next[v])) {
      out.next[v] = from;
    }
  };

  for (const GroundEdge& g : ground) offer(g.node, g.resistance, kNextIsGround);
  while (!s.heap.empty()) {
    std::pop_heap(s.heap.begin(), s.heap.end(), settles_later);
    const std::uint32_t u = s.heap.back().node;
    s.heap.pop_back();
    if (s.settled[u]) continue;  // a stale label: u was settled with a smaller resistance
    s.settled[u] = 1;
    const double r_u = out.resistance[u];
    for (std::uint32_t k = s.offsets[u]; k < s.offsets[u + 1]; ++k) {
      const PathScratch::Link& l = s.links[k];
      if (!s.settled[l.to]) offer(l.to, r_u + l.resistance, u);
    }
  }
}

void update_charges(std::size_t n, const double* r_path, const double* capacitance,
                    const double* r_leak, double v_drum, double dt, double* charge,
                    double* delta_v) {
  const auto update = [&](std::size_t i) {
    const double c = capacitance[i];
    if (!(c > 0.0)) {  // not coupled to the drum: the charge is kept, no voltage to the drum
      delta_v[i] = 0.0;
      return;
    }
    const double g_path = 1.0 / r_path[i], g_leak = 1.0 / r_leak[i];
    const double g = g_path + g_leak;  // 1/tau = g/C
    double q = charge[i];
    if (g > 0.0) {  // otherwise isolated: the charge is frozen
      const double q_inf = -c * v_drum * (g_path / g), x = dt * g / c;
      q = q * std::exp(-x) + q_inf * -std::expm1(-x);  // both terms to full relative accuracy
      charge[i] = q;
    }
    delta_v[i] = -q / c;
  };
  // ~10 ns per node: below a few thousand nodes a fork/join costs more than it saves.
  if (n < 4096)
    for (std::size_t i = 0; i < n; ++i) update(i);
  else
    parallel_for(n, update);
}

void mark_exposed(std::size_t n, const double* x, const double* gap, const double* radius,
                  const std::uint32_t* stable_id, const ScreeningBins& bins, double range,
                  ScreeningScratch& scratch, std::uint8_t* exposed) {
  if (!(bins.bin_width > 0.0) || !(bins.period >= 0.0))
    throw std::invalid_argument("mark_exposed: bin_width must be > 0 and period >= 0");
  std::fill(exposed, exposed + n, std::uint8_t{0});
  if (n == 0) return;

  const bool periodic = bins.period > 0.0;
  double w = bins.bin_width;
  long long n_bins = 0, k_base = 0;
  if (periodic) {
    n_bins = std::max(1LL, static_cast<long long>(std::floor(bins.period / w)));
    w = bins.period / static_cast<double>(n_bins);
  }
  const auto bin_of = [&](double xx) {
    return static_cast<long long>(std::floor((xx - bins.origin) / w));
  };
  if (!periodic) {
    long long k_lo = bin_of(x[0] - radius[0]), k_hi = bin_of(x[0] + radius[0]);
    for (std::size_t i = 1; i < n; ++i) {
      k_lo = std::min(k_lo, bin_of(x[i] - radius[i]));
      k_hi = std::max(k_hi, bin_of(x[i] + radius[i]));
    }
    k_base = k_lo;
    n_bins = k_hi - k_lo + 1;
  }
  const auto slot = [&](long long k) {
    const long long j = periodic ? ((k % n_bins) + n_bins) % n_bins : k - k_base;
    return static_cast<std::size_t>(j);
  };

  std::vector<ScreeningScratch::Winner>& winner = scratch.winner;
  winner.assign(static_cast<std::size_t>(n_bins), {kInf, kNone, kNone});
  for (std::size_t i = 0; i < n; ++i) {
    const double xi = x[i], ri = radius[i];
    for (long long k = bin_of(xi - ri); k <= bin_of(xi + ri); ++k) {
      const double lo = bins.origin + static_cast<double>(k) * w;
      const double s = std::clamp(xi, lo, lo + w) - xi;
      // R - sqrt(R^2 - s^2) without cancellation; exactly 0 in the centre's bin.
      const double h = gap[i] + s * s / (ri + std::sqrt(std::max(0.0, ri * ri - s * s)));
      ScreeningScratch::Winner& b = winner[slot(k)];
      if (h < b.gap || (h == b.gap && stable_id[i] < b.id))
        b = {h, stable_id[i], static_cast<std::uint32_t>(i)};
    }
  }
  for (const ScreeningScratch::Winner& b : winner)
    if (b.node != kNone && gap[b.node] < range) exposed[b.node] = 1;
}

}  // namespace tonerdem::kernels
