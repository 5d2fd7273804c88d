#pragma once
// Long-range and field forces on the toner bodies, evaluated after the contacts in each step
// (docs/PHYSICS.md §6-§8):
//   magnet      F_m = (m . grad) B_m at the body centre, m = M(|B|) V B/|B| with B = B_m + B_a
//   dipoles     F_a = sum_j (m . grad) B_j over a truncated cell list, updated every few steps
//   charge      conducting paths to the imaging roller -> 1-D RC circuit per particle (exact)
//   electric    bulk force (eq. 6.10) on particles touching the drum, bispherical sphere-plane
//               force (eq. 6.11-6.38, corrected) on exposed particles within range of it
// Per-body state (charge, moment, the lagged dipole field and force, path resistance) lives in
// ParticleStore columns so it follows the bodies through reordering and removal.
#include <cstdint>
#include <limits>
#include <optional>

#include "core/config.hpp"
#include "core/contact_store.hpp"
#include "core/particle_store.hpp"
#include "kernels/charge/charge_network.hpp"
#include "kernels/electric/sphere_plane.hpp"
#include "kernels/magnetic/dipole_sum.hpp"
#include "kernels/magnetic/field_map.hpp"
#include "kernels/magnetic/magnetization.hpp"

namespace tonerdem {

/// The electric force towards the drum on a particle coupled to it (radius r of its sphere nearest
/// the drum, surface gap g, potential difference dv): the bulk form eq. 6.10 (times
/// bulk_force_factor) when touching (g <= 0), the sphere-plane force at g + d_l/eps_r (the layer's
/// air-equivalent thickness) within electric.range, 0 beyond it.
double drum_attraction(const ElectricConfig& e, const kernels::SpherePlaneForceTable& table,
                       double r, double g, double dv);

struct FieldSetup {
  std::optional<kernels::magnetic::FieldMap> magnet;  ///< B_m of the magnet; none: no magnet
  kernels::magnetic::MagnetizationParams magnetization;
  bool dipoles = false;
  double dipole_cutoff = 0.0;         ///< r_c [m]
  std::uint64_t dipole_interval = 1;  ///< steps between dipole-sum updates
  bool electric = false;
  ElectricConfig electric_params;
  double drum_cx = 0.0, drum_cy = 0.0, drum_radius = 0.0;
  /// Print schedule: the track is at electric_params.drum_voltage for t in [track_on, track_off)
  /// and at 0 V otherwise (default: always on).
  double track_on = -std::numeric_limits<double>::infinity();
  double track_off = std::numeric_limits<double>::infinity();
  int imaging_roller_boundary = -1;  ///< boundary index of the grounded roller in the ContactStore
};

class FieldPhysics {
 public:
  explicit FieldPhysics(FieldSetup setup);

  /// Adds the field forces to the body loads at time t. `dt` advances the charges (0: evaluation
  /// only); `step` schedules the dipole and path updates.
  void add_loads(ParticleStore& p, const ContactStore& contacts, const kernels::PeriodicBox& box,
                 double t, double dt, std::uint64_t step);

  const FieldSetup& setup() const { return setup_; }
  /// Track voltage at time t (the print schedule).
  double drum_voltage(double t) const {
    return t >= setup_.track_on && t < setup_.track_off ? setup_.electric_params.drum_voltage : 0.0;
  }
  /// Surface gap of each body's sphere nearest the drum, from the last evaluation (electric on).
  const std::vector<double>& drum_gap() const { return gap_; }

 private:
  void add_magnetic(ParticleStore& p, const kernels::PeriodicBox& box, std::uint64_t step);
  void add_electric(ParticleStore& p, const ContactStore& contacts, const kernels::PeriodicBox& box,
                    double t, double dt, std::uint64_t step);
  void update_paths(ParticleStore& p, const ContactStore& contacts,
                    const kernels::PeriodicBox& box);

  FieldSetup setup_;
  kernels::SpherePlaneForceTable sphere_plane_;
  kernels::magnetic::DipoleCellSum dipole_sum_;
  kernels::PathScratch path_scratch_;
  kernels::GroundPaths paths_;
  kernels::ScreeningScratch screening_;
  std::vector<kernels::ResistorEdge> edges_;
  std::vector<kernels::GroundEdge> ground_;
  // Per-body work arrays of the electric stage (rebuilt every step).
  std::vector<double> gap_, tangential_, radius_, capacitance_, leak_, delta_v_;
  std::vector<std::uint32_t> nearest_;
};

}  // namespace tonerdem
