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

/// The contact laws of toner on toner, on the imaging roller and on the DI-drum, calibrated for a
/// mean-sized particle (the stability check uses the smallest sphere).
void set_toner_laws(const Config& c, ContactLaws& laws);

/// The nip of the configuration without particles: both rollers turning, the body acceleration,
/// the time integration, outflow at the window's ends, the toner's contact laws and the fields.
SimulationSetup nip_setup(const Config& c);

/// Builds the scenario from a validated config; InputError if the toner cannot be placed.
Scenario build_settling_scenario(const Config& config);

}  // namespace tonerdem
