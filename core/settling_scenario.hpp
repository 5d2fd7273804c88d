#pragma once
// The built-in demo scenario: toner settling in the nip between the two rotating rollers (the
// DI-drum above, the imaging roller below), pulled towards the imaging roller by the configured
// body acceleration. Particles that leave the window around the nip are removed (outflow).
#include "core/config.hpp"
#include "core/simulation.hpp"

namespace tonerdem {

struct Scenario {
  ParticleStore particles;
  SimulationSetup setup;
};

/// Builds the scenario from a validated config; InputError if the toner cannot be placed.
Scenario build_settling_scenario(const Config& config);

}  // namespace tonerdem
