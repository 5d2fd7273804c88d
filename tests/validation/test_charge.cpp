// Charge model: the exact RC update against the analytic responses (charging through contact
// chains, leakage, discharge, frozen charge), the least-resistance search against Bellman–Ford
// and its independence of edge and storage order, and the screening rule. Run with -s to see the
// measured figures (docs/physics-charge.md §6).
#include <omp.h>

#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
#include <stdexcept>
#include <vector>

#include "kernels/charge/charge_network.hpp"

using namespace tonerdem::kernels;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kRti = 5e7, kRtt = 1e8, kC = 1e-15;  // [ohm], [ohm], [F]

double rel_diff(double a, double b) { return std::abs(a - b) / std::abs(b); }

/// A chain ground --R_ti-- 0 --R_tt-- 1 -- ... -- k-1: the last node is the drum-side particle.
struct Chain {
  std::vector<ResistorEdge> edges;
  std::vector<GroundEdge> ground;
  std::vector<std::uint32_t> ids;
};

Chain make_chain(std::uint32_t k) {
  Chain c;
  c.ground.push_back({0, kRti});
  for (std::uint32_t i = 0; i + 1 < k; ++i) c.edges.push_back({i, i + 1, kRtt});
  for (std::uint32_t i = 0; i < k; ++i) c.ids.push_back(100 + 3 * i);
  return c;
}

GroundPaths solve(const Chain& c) {
  PathScratch scratch;
  GroundPaths p;
  least_resistance_to_ground(c.ids.size(), c.ids.data(), c.edges, c.ground, scratch, p);
  return p;
}

/// One particle's circuit stepped alone: r_path, C, R_ul fixed, V_d given per call.
struct Particle {
  double r_path, c, r_leak, q = 0.0, dv = 0.0;
  void step(double v_drum, double dt) {
    update_charges(1, &r_path, &c, &r_leak, v_drum, dt, &q, &dv);
  }
};

/// Steps a particle from q(0) and returns the largest relative error against q_exact(t).
template <class Exact>
double max_error_along(Particle& p, double v_drum, double dt, int steps, Exact q_exact) {
  double err = 0.0;
  for (int s = 1; s <= steps; ++s) {
    p.step(v_drum, dt);
    const double qa = q_exact(s * dt);
    err = std::max({err, rel_diff(p.q, qa), rel_diff(p.dv, -qa / p.c)});
  }
  return err;
}

const std::vector<double> kDtOverTau = {1e-3, 1.0 / 7.0, 0.9, 3.0, 40.0, 1e3};
int steps_for(double dt_over_tau) { return static_cast<int>(std::ceil(8.0 / dt_over_tau)) + 4; }

}  // namespace

TEST_CASE("RC charging through a chain of k contacts is exact for any dt", "[charge]") {
  const double v = 40.0;
  double worst = 0.0;
  for (std::uint32_t k = 1; k <= 5; ++k) {
    const GroundPaths paths = solve(make_chain(k));
    double r_expected = kRti;  // accumulated from the ground outward, as the kernel does
    for (std::uint32_t i = 1; i < k; ++i) r_expected += kRtt;
    REQUIRE(paths.resistance[k - 1] == r_expected);
    const double tau = r_expected * kC, q_inf = -kC * v;
    for (double ratio : kDtOverTau) {
      Particle p{paths.resistance[k - 1], kC, kInf};
      worst = std::max(worst, max_error_along(p, v, ratio * tau, steps_for(ratio), [&](double t) {
                         return q_inf * -std::expm1(-t / tau);
                       }));
    }
  }
  INFO("measured: RC charging, max relative error over k = 1..5, dt/tau 1e-3..1e3 = " << worst);
  CHECK(worst < 1e-12);
}

TEST_CASE("breaking the chain freezes the charge exactly, reconnecting resumes", "[charge]") {
  Chain c = make_chain(3);
  const double v = 40.0, r = solve(c).resistance[2], tau = r * kC, q_inf = -kC * v;
  Particle p{r, kC, kInf};
  p.step(v, 0.7 * tau);
  const double q0 = p.q, dv0 = p.dv;
  c.edges.erase(c.edges.begin() + 1);  // the contact 1-2 opens
  const GroundPaths broken = solve(c);
  CHECK(broken.resistance[2] == kInf);
  CHECK(broken.next[2] == kNoPath);
  p.r_path = broken.resistance[2];
  for (double dt : {1e-12, 1e-6, 1.0, 1e6}) {
    for (int s = 0; s < 100; ++s) p.step(s % 2 ? v : 0.0, dt);
    CHECK(p.q == q0);
    CHECK(p.dv == dv0);
  }
  p.r_path = r;  // reconnected: q(t) = q_inf + (q0 - q_inf) exp(-t/tau)
  const double err = max_error_along(
      p, v, 0.05 * tau, 200, [&](double t) { return q_inf + (q0 - q_inf) * std::exp(-t / tau); });
  INFO("measured: resumed charging after a frozen interval, max relative error = " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("leakage through the drum contact: steady state and pure decay", "[charge]") {
  const double v = 40.0, r_path = 3e8, r_ul = 7e8;  // comparable, so the divider shows
  const double tau = kC / (1.0 / r_path + 1.0 / r_ul), w_inf = -v * r_ul / (r_ul + r_path);
  double err = 0.0;
  for (double ratio : kDtOverTau) {
    Particle p{r_path, kC, r_ul};
    err = std::max(err, max_error_along(p, v, ratio * tau, steps_for(ratio), [&](double t) {
                     return kC * w_inf * -std::expm1(-t / tau);
                   }));
    p.step(v, 1e3 * tau);  // steady state w = -V_d R_ul / (R_ul + R_path)
    CHECK(rel_diff(p.q / kC, w_inf) < 1e-15);
  }
  INFO("measured: charging with leakage, max relative error = " << err);
  CHECK(err < 1e-12);

  // No conducting path: pure exponential decay with tau = R_ul C, whatever V_d.
  const double tau_ul = r_ul * kC, q0 = -kC * v;
  double err_decay = 0.0;
  for (double v_drum : {40.0, 0.0}) {
    for (double ratio : kDtOverTau) {
      Particle p{kInf, kC, r_ul, q0};
      err_decay = std::max(err_decay,
                           max_error_along(p, v_drum, ratio * tau_ul, steps_for(ratio),
                                           [&](double t) { return q0 * std::exp(-t / tau_ul); }));
    }
  }
  INFO("measured: leakage decay without a path, max relative error = " << err_decay);
  CHECK(err_decay < 1e-12);
}

TEST_CASE("switching V_d from 40 V to 0 V discharges through the path", "[charge]") {
  const double r = solve(make_chain(4)).resistance[3], tau = r * kC;
  double err = 0.0;
  for (double ratio : kDtOverTau) {
    Particle p{r, kC, kInf};
    p.step(40.0, 1e3 * tau);  // charged: q = -C V_d
    const double q_s = p.q;
    CHECK(rel_diff(q_s, -kC * 40.0) < 1e-15);
    err = std::max(err, max_error_along(p, 0.0, ratio * tau, steps_for(ratio),
                                        [&](double t) { return q_s * std::exp(-t / tau); }));
  }
  INFO("measured: discharge after switching to 0 V, max relative error = " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("a change of capacitance conserves the charge, C = 0 keeps it", "[charge]") {
  const double r = 4e8, v = 40.0;
  Particle p{r, kC, kInf};
  p.step(v, 0.3 * r * kC);
  const double q0 = p.q;
  p.c = 0.0;  // out of range: charge kept, no voltage to the drum
  p.step(v, 1.0);
  CHECK(p.q == q0);
  CHECK(p.dv == 0.0);
  p.c = 2.5 * kC;  // back, closer: the same charge relaxes to the new q_inf with the new tau
  const double tau = r * p.c, q_inf = -p.c * v;
  const double err = max_error_along(
      p, v, 0.1 * tau, 100, [&](double t) { return q_inf + (q0 - q_inf) * std::exp(-t / tau); });
  INFO("measured: relaxation after a change of C, max relative error = " << err);
  CHECK(err < 1e-12);
}

TEST_CASE("the parallel charge update equals the serial one bitwise", "[charge]") {
  const std::size_t n = 20000;  // above the kernel's threshold for a parallel loop
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> r(n), c(n), leak(n), q0(n);
  for (std::size_t i = 0; i < n; ++i) {
    r[i] = u(rng) < 0.2 ? kInf : 1e8 * (1.0 + 9.0 * u(rng));
    c[i] = u(rng) < 0.3 ? 0.0 : kC * (0.5 + u(rng));
    leak[i] = u(rng) < 0.7 ? kInf : 1e9 * (1.0 + u(rng));
    q0[i] = -kC * 40.0 * u(rng);
  }
  std::vector<double> q = q0, dv(n), q1 = q0, dv1(n);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(std::max(2, threads));
  update_charges(n, r.data(), c.data(), leak.data(), 40.0, 3e-7, q.data(), dv.data());
  omp_set_num_threads(threads);
  for (std::size_t i = 0; i < n; ++i)  // one node per call: the serial path
    update_charges(1, &r[i], &c[i], &leak[i], 40.0, 3e-7, &q1[i], &dv1[i]);
  CHECK(q == q1);
  CHECK(dv == dv1);
}

namespace {

struct Graph {
  std::size_t n = 0;
  std::vector<std::uint32_t> ids;
  std::vector<ResistorEdge> edges;
  std::vector<GroundEdge> ground;
};

/// Random contact graph: ~1.5 n edges (parallel edges and self loops included), ~n/8 ground
/// contacts (duplicates included). `tied` draws resistances from {1, 2, 3} x 1e7 (many exact
/// ties), otherwise log-uniform in [1e6, 1e9] with a few open (+inf) contacts.
Graph random_graph(std::size_t n, bool tied, std::mt19937_64& rng) {
  Graph g;
  g.n = n;
  g.ids.resize(n);
  std::iota(g.ids.begin(), g.ids.end(), 0u);
  std::shuffle(g.ids.begin(), g.ids.end(), rng);
  for (auto& id : g.ids) id = 7 * id + 3;
  std::uniform_int_distribution<std::uint32_t> node(0, static_cast<std::uint32_t>(n - 1));
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto resistance = [&] {
    if (tied) return 1e7 * static_cast<double>(1 + rng() % 3);
    return u(rng) < 0.03 ? kInf : 1e6 * std::pow(1e3, u(rng));
  };
  for (std::size_t e = 0; e < n + n / 2; ++e)
    g.edges.push_back({node(rng), node(rng), resistance()});
  for (std::size_t e = 0; e < n / 8 + 1; ++e) g.ground.push_back({node(rng), resistance()});
  return g;
}

GroundPaths dijkstra(const Graph& g) {
  PathScratch scratch;
  GroundPaths p;
  least_resistance_to_ground(g.n, g.ids.data(), g.edges, g.ground, scratch, p);
  return p;
}

/// Bellman–Ford to the fixed point, sums accumulated from the ground outward.
std::vector<double> bellman_ford(const Graph& g) {
  std::vector<double> d(g.n, kInf);
  for (const GroundEdge& e : g.ground) d[e.node] = std::min(d[e.node], e.resistance);
  for (bool changed = true; changed;) {
    changed = false;
    for (const ResistorEdge& e : g.edges) {
      for (auto [from, to] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
        if (d[from] + e.resistance < d[to]) {
          d[to] = d[from] + e.resistance;
          changed = true;
        }
      }
    }
  }
  return d;
}

/// The canonical predecessor by brute force: a ground edge reproducing d[v], else the lowest
/// stable ID among the neighbours u with d[u] + R(u, v) == d[v].
std::uint32_t expected_next(const Graph& g, const std::vector<double>& d, std::uint32_t v) {
  if (d[v] == kInf) return kNoPath;
  for (const GroundEdge& e : g.ground)
    if (e.node == v && e.resistance == d[v]) return kNextIsGround;
  std::uint32_t best = kNoPath;
  for (const ResistorEdge& e : g.edges) {
    for (auto [from, to] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
      if (to == v && from != v && d[from] + e.resistance == d[v] &&
          (best == kNoPath || g.ids[from] < g.ids[best]))
        best = from;
    }
  }
  return best;
}

/// Storage permutation (node i moves to perm[i]), edge shuffle and random edge orientation.
Graph reorder(const Graph& g, std::mt19937_64& rng, std::vector<std::uint32_t>& perm) {
  perm.resize(g.n);
  std::iota(perm.begin(), perm.end(), 0u);
  std::shuffle(perm.begin(), perm.end(), rng);
  Graph h = g;
  for (std::size_t i = 0; i < g.n; ++i) h.ids[perm[i]] = g.ids[i];
  for (ResistorEdge& e : h.edges) {
    e = {perm[e.a], perm[e.b], e.resistance};
    if (rng() % 2) std::swap(e.a, e.b);
  }
  for (GroundEdge& e : h.ground) e.node = perm[e.node];
  std::shuffle(h.edges.begin(), h.edges.end(), rng);
  std::shuffle(h.ground.begin(), h.ground.end(), rng);
  return h;
}

}  // namespace

TEST_CASE("least resistance equals Bellman-Ford, canonical under any ordering", "[charge]") {
  std::mt19937_64 rng(20240611);
  int graphs = 0, reachable = 0;
  for (std::size_t n : {1, 2, 10, 60, 300}) {
    for (bool tied : {false, true}) {
      for (int rep = 0; rep < 6; ++rep, ++graphs) {
        const Graph g = random_graph(n, tied, rng);
        const GroundPaths p = dijkstra(g);
        const std::vector<double> d = bellman_ford(g);
        for (std::uint32_t v = 0; v < n; ++v) {
          REQUIRE(p.resistance[v] == d[v]);
          REQUIRE(p.next[v] == expected_next(g, d, v));
          if (d[v] < kInf) ++reachable;
        }
        std::vector<std::uint32_t> perm;
        const Graph h = reorder(g, rng, perm);
        const GroundPaths q = dijkstra(h);
        for (std::uint32_t v = 0; v < n; ++v) {
          REQUIRE(q.resistance[perm[v]] == p.resistance[v]);
          const std::uint32_t nv = p.next[v];
          REQUIRE(q.next[perm[v]] == (nv >= kNextIsGround ? nv : perm[nv]));
        }
      }
    }
  }
  INFO("measured: " << graphs << " random graphs, " << reachable
                    << " reachable nodes, Dijkstra == Bellman-Ford bitwise, next canonical");
  CHECK(reachable > 0);
}

TEST_CASE("least resistance rejects malformed edges", "[charge]") {
  const std::vector<std::uint32_t> ids = {1, 2};
  PathScratch s;
  GroundPaths p;
  const std::vector<GroundEdge> ok_ground = {{0, 1e7}};
  CHECK_THROWS_AS(least_resistance_to_ground(2, ids.data(), {{0, 2, 1e7}}, ok_ground, s, p),
                  std::invalid_argument);
  CHECK_THROWS_AS(least_resistance_to_ground(2, ids.data(), {{0, 1, 0.0}}, ok_ground, s, p),
                  std::invalid_argument);
  CHECK_THROWS_AS(
      least_resistance_to_ground(2, ids.data(), {{0, 1, std::nan("")}}, ok_ground, s, p),
      std::invalid_argument);
  CHECK_THROWS_AS(least_resistance_to_ground(2, ids.data(), {}, {{2, 1e7}}, s, p),
                  std::invalid_argument);
  least_resistance_to_ground(2, ids.data(), {{0, 1, kInf}}, ok_ground, s, p);
  CHECK(p.resistance[0] == 1e7);
  CHECK(p.next[0] == kNextIsGround);
  CHECK(p.resistance[1] == kInf);  // an open contact conducts nothing
}

TEST_CASE("screening marks the particles nearest the drum, per tangential bin", "[charge]") {
  // Lengths in micrometres (the rule is scale-free). Bins of 2 um, range 10 um.
  const double hollow = std::sqrt(48.0);  // hexagonal second layer: centre 4 sqrt(3) above A, B
  // A, B: front layer; C: in the hollow behind A and B (in range, hidden); D: alone (exposed);
  // E: alone but beyond the range; F: behind E; S: small front particle, G: big particle behind
  // S, visible at its flanks; T, U: equal gaps at the same place (lower stable ID wins).
  const std::vector<double> x = {0.0, 8.0, 4.0, 30.0, 60.0, 60.0, 100.0, 100.0, 150.0, 150.0};
  const std::vector<double> g = {0.0, 0.5, hollow + 1.0, 3.0, 12.0, 20.0, 0.0, 4.5, 1.0, 1.0};
  const std::vector<double> r = {4.0, 4.0, 4.0, 4.0, 4.0, 4.0, 2.0, 6.0, 4.0, 4.0};
  const std::vector<std::uint32_t> ids = {10, 11, 12, 13, 14, 15, 16, 17, 19, 18};
  const std::vector<std::uint8_t> expected = {1, 1, 0, 1, 0, 0, 1, 1, 0, 1};
  ScreeningScratch scratch;
  std::vector<std::uint8_t> exposed(x.size());
  mark_exposed(x.size(), x.data(), g.data(), r.data(), ids.data(), {0.0, 2.0, 0.0}, 10.0, scratch,
               exposed.data());
  CHECK(exposed == expected);

  // Storage order does not matter (reversed).
  const std::vector<double> xr(x.rbegin(), x.rend()), gr(g.rbegin(), g.rend());
  const std::vector<double> rr(r.rbegin(), r.rend());
  const std::vector<std::uint32_t> ir(ids.rbegin(), ids.rend());
  mark_exposed(x.size(), xr.data(), gr.data(), rr.data(), ir.data(), {0.0, 2.0, 0.0}, 10.0, scratch,
               exposed.data());
  CHECK(exposed == std::vector<std::uint8_t>(expected.rbegin(), expected.rend()));

  // A range below the front gap of B leaves B uncharged although it is in front.
  mark_exposed(x.size(), x.data(), g.data(), r.data(), ids.data(), {0.0, 2.0, 0.0}, 0.4, scratch,
               exposed.data());
  CHECK(exposed == std::vector<std::uint8_t>{1, 0, 0, 0, 0, 0, 1, 0, 0, 0});
}

TEST_CASE("screening wraps across a periodic boundary", "[charge]") {
  // P near the end of a 40 um period hides the small Q at the start; without the period Q shows.
  const std::vector<double> x = {39.0, 1.0}, g = {0.0, 2.0}, r = {4.0, 1.0};
  const std::vector<std::uint32_t> ids = {1, 2};
  ScreeningScratch scratch;
  std::vector<std::uint8_t> exposed(2);
  mark_exposed(2, x.data(), g.data(), r.data(), ids.data(), {0.0, 2.0, 40.0}, 10.0, scratch,
               exposed.data());
  CHECK(exposed == std::vector<std::uint8_t>{1, 0});
  mark_exposed(2, x.data(), g.data(), r.data(), ids.data(), {0.0, 2.0, 0.0}, 10.0, scratch,
               exposed.data());
  CHECK(exposed == std::vector<std::uint8_t>{1, 1});
  CHECK_THROWS_AS(mark_exposed(2, x.data(), g.data(), r.data(), ids.data(), {0.0, 0.0, 0.0}, 10.0,
                               scratch, exposed.data()),
                  std::invalid_argument);
}
