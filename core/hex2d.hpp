#pragma once
// The hex2d peer benchmark (../shared/peers/README.md): discs on a hexagonal lattice in a periodic
// box, linear spring-dashpot contacts with tangential history, no gravity. Own random draws from
// the same distributions as the peers' generator.
#include <cstdint>
#include <utility>

#include "core/simulation.hpp"

namespace tonerdem {

enum class Hex2dVariant { dense, sparse };

struct Hex2dProblem {
  ParticleStore particles{FieldColumns::omitted};  ///< contacts only
  SimulationSetup setup;
  long nx = 0, ny = 0;
};

/// The seed of the peers' generator (gen_hex2d.py), used by default.
inline constexpr std::uint64_t hex2d_default_seed = 20240611;

Hex2dProblem build_hex2d(Hex2dVariant variant, long n_target, std::uint64_t seed);

}  // namespace tonerdem
