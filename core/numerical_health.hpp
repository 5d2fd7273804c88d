#pragma once
// Blow-up detection (docs/robustness.md, "Numerical faults"). Every health.check_interval steps
// the monitor looks at the state of a Simulation between steps:
//   - a non-finite position, angle, velocity, spin, load (force, torque) or charge of a body;
//   - the largest overlap of a pair (spheres of different bodies) or of a sphere with a wall or
//     roller beyond health.max_overlap_fraction of the smaller sphere radius;
//   - a rise of the kinetic energy since the previous check by more than health.energy_jump_factor,
//     measured from at least M v_f^2 / 2 (M the total mass, v_f = health.energy_floor_speed), so
//     that bodies at rest starting to move are no fault.
// A fault throws NumericalFault (core/errors.hpp) whose message names the body (stable ID), the
// step, the time, what was found and the likely cause with its numbers: the time step against the
// integrator's stability limit of the contact concerned (with the masses of its spheres, next to
// the limit the contact laws were checked against at the start), or the contact stiffness against
// the loads that press it. The checks only read the state: a run's results do not depend on them.
#include <cstdint>

#include "core/config.hpp"
#include "core/simulation.hpp"

namespace tonerdem {

class HealthMonitor {
 public:
  /// Checks the initial state of `sim` (the baseline of the energy check), unless
  /// config.check_interval is 0 (no checks at all).
  HealthMonitor(const HealthConfig& config, const Simulation& sim);

  /// Call after every step: checks when the step count is a multiple of check_interval.
  void after_step(const Simulation& sim) {
    if (interval_ > 0 && sim.step_count() % interval_ == 0) check(sim);
  }
  /// Checks now; throws NumericalFault.
  void check(const Simulation& sim);
  /// Checks made so far.
  [[nodiscard]] std::uint64_t checks() const { return checks_; }
  /// The largest overlap / smaller sphere radius and the largest rise of the kinetic energy
  /// (energy / max(previous, floor)) the checks have seen: a healthy run's margins.
  [[nodiscard]] double largest_overlap_fraction() const { return largest_overlap_; }
  [[nodiscard]] double largest_energy_rise() const { return largest_rise_; }

 private:
  HealthConfig config_;
  std::uint64_t interval_ = 0;
  std::uint64_t checks_ = 0;
  bool have_energy_ = false;
  double last_energy_ = 0.0;
  double largest_overlap_ = 0.0, largest_rise_ = 0.0;
  std::uint64_t last_step_ = 0;
};

}  // namespace tonerdem
