#include "core/hex2d.hpp"

#include <cmath>
#include <numbers>
#include <tuple>

#include "core/errors.hpp"
#include "core/rng.hpp"

namespace tonerdem {
namespace {

constexpr double rho = 1700.0, v_rms = 0.1, t_n = 1e-7, e_n = 0.5, r_ref = 3.9e-6;

/// nx = round(sqrt(N)), ny = round(N / nx) made even (nearest), as gen_hex2d.py.
std::pair<long, long> lattice_dims(long n) {
  const long nx = std::max(2L, std::lround(std::sqrt(static_cast<double>(n))));
  long ny = std::max(2L, std::lround(static_cast<double>(n) / nx));
  if (ny % 2) ny = std::labs(nx * (ny + 1) - n) <= std::labs(nx * (ny - 1) - n) ? ny + 1 : ny - 1;
  return {nx, ny};
}

}  // namespace

Hex2dProblem build_hex2d(Hex2dVariant variant, long n_target, std::uint64_t seed) {
  if (n_target < 4) throw InputError("hex2d needs at least 4 particles");
  const bool dense = variant == Hex2dVariant::dense;
  const double a = dense ? 7.8e-6 : 8.0e-6;
  const double r_min = dense ? 3.9e-6 : 3.8e-6, r_max = 4.0e-6;
  Hex2dProblem h;
  std::tie(h.nx, h.ny) = lattice_dims(n_target);
  const double dy = a * std::sqrt(3.0) / 2.0;
  SimulationSetup& s = h.setup;
  s.box = {0.0, 0.0, static_cast<double>(h.nx) * a, static_cast<double>(h.ny) * dy};
  s.dt = 2e-9;
  s.skin = 0.5e-6;

  // Peer parameters: k = m*(pi^2/t_n^2 + beta^2), gamma = 2 m* beta, beta = ln 2 / t_n (contact end
  // at xi = 0, as the peers define it), k_t = 2/7 k, gamma_t = gamma/2, mu = 0.3.
  const double m_star = 0.5 * 4.0 / 3.0 * std::numbers::pi * std::pow(r_ref, 3) * rho;
  const double beta = -std::log(e_n) / t_n;
  const double k = m_star * (std::numbers::pi * std::numbers::pi / (t_n * t_n) + beta * beta);
  const double gamma = 2.0 * m_star * beta;
  const double m_min = 0.5 * 4.0 / 3.0 * std::numbers::pi * std::pow(r_min, 3) * rho;
  s.laws.set_law(toner, toner,
                 {.k = k,
                  .gamma = gamma,
                  .k_s = 2.0 / 7.0 * k,
                  .gamma_s = 0.5 * gamma,
                  .mu_s = 0.3,
                  .mu_d = 0.3},
                 m_min, "hex2d disc-disc");

  const ClusterTemplate disc = ClusterTemplate::single();
  ParticleStore& p = h.particles;
  const long n = h.nx * h.ny;
  for (long j = 0; j < h.ny; ++j)
    for (long i = 0; i < h.nx; ++i) {
      const long id = j * h.nx + i;
      CounterRng rr(seed, static_cast<std::uint64_t>(id), RngPurpose::radius);
      const double x = (static_cast<double>(i) + 0.5 + 0.5 * static_cast<double>(j % 2)) * a;
      p.add_body(disc, rr.uniform(r_min, r_max), rho, toner, x, (static_cast<double>(j) + 0.5) * dy,
                 0.0);
    }
  // Gaussian velocities; mass-weighted mean removed, each component scaled to exactly v_rms.
  for (long id = 0; id < n; ++id) {
    CounterRng rv(seed, static_cast<std::uint64_t>(id), RngPurpose::velocity);
    p.vx[id] = v_rms * rv.normal();
    p.vy[id] = v_rms * rv.normal();
  }
  for (auto* v : {&p.vx, &p.vy}) {
    double pm = 0.0, mt = 0.0;
    for (long i = 0; i < n; ++i) {
      pm += p.mass[i] * (*v)[i];
      mt += p.mass[i];
    }
    double sq = 0.0;
    for (long i = 0; i < n; ++i) {
      (*v)[i] -= pm / mt;
      sq += (*v)[i] * (*v)[i];
    }
    const double scale = v_rms / std::sqrt(sq / static_cast<double>(n));
    for (long i = 0; i < n; ++i) (*v)[i] *= scale;
  }
  return h;
}

}  // namespace tonerdem
