#pragma once
// The DI-unit nip printing a line (docs/PHYSICS.md §9): toner enters on the DI-drum as a layer of
// given thickness and packing moving with the drum surface, the magnet in the imaging roller pulls
// it across the gap, the track is on voltage while the line is printed, and a recorder downstream
// of the nip records which stretches of the drum leave it covered with toner.
#include <cstdint>
#include <vector>

#include "core/analysis/coverage.hpp"
#include "core/config.hpp"
#include "core/settling_scenario.hpp"

namespace tonerdem {

/// Times and places of one line print, derived from the configuration.
struct PrintPlan {
  double drum_speed = 0.0;                 ///< v_d [m/s]
  double track_on = 0.0, track_off = 0.0;  ///< [s]
  double line_length = 0.0;                ///< pixels * 25.4 mm / dpi [m]
  double record_x = 0.0;                   ///< [m]
  double duration = 0.0;  ///< until the line's end and a tail passed the recorder [s]
  /// Drum positions p = v_d t - x of the coverage curve: the line spans [v_d t_on, v_d t_off)
  /// plus a margin of half a line length on either side.
  double curve_x0 = 0.0;
  std::size_t curve_bins = 0;
};

PrintPlan plan_print(const Config& c);

/// The inflow of toner on the DI-drum: slabs of the drum layer entering at the upstream edge of the
/// window each time the drum has advanced one slab length. Each slab's random draws come from its
/// own counter-based stream (seed, member, slab index), so a member's inflow is reproducible.
class DrumInflow {
 public:
  DrumInflow(const Config& c, std::uint64_t member);
  /// Places the drum layer over [x_lo, x_hi) (without overlapping the spheres already there).
  void fill(ParticleStore& p, double x_lo, double x_hi);
  /// The number of slabs due by time t (the initial fill excluded).
  std::uint64_t slabs_due(double t) const;
  /// Adds the next slab at the upstream edge.
  void add_slab(ParticleStore& p);
  std::uint64_t slabs_added() const { return slabs_; }
  std::uint64_t particles_added() const { return particles_; }

 private:
  Config c_;
  std::uint64_t member_;
  double slab_ = 0.0, x_in_ = 0.0;
  std::uint64_t slabs_ = 0, streams_ = 0, particles_ = 0;
};

/// Records, for each toner particle that crosses x = record_x while on the drum, its footprint in
/// drum positions p = v_d t - x.
class CoverageRecorder {
 public:
  CoverageRecorder(const Config& c, const PrintPlan& plan);
  void observe(const ParticleStore& p, double t);
  const std::vector<analysis::Interval>& footprints() const { return footprints_; }

 private:
  double x_rec_, v_d_, drum_cy_, drum_r_, on_gap_;
  std::vector<double> prev_x_;  ///< by body ID; NaN before a body is first seen
  std::vector<analysis::Interval> footprints_;
};

/// The simulation set-up of a print for ensemble member `member` (rollers, fields with the print
/// schedule, the initial drum layer upstream of the nip).
Scenario build_print_scenario(const Config& c, const PrintPlan& plan, DrumInflow& inflow);

}  // namespace tonerdem
