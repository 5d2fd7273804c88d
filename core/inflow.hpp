#pragma once
// The toner supply of the print (docs/PHYSICS.md §8): a layer of given thickness and packing,
// built by ballistic deposition (each particle dropped towards the surface until it touches it or
// the layer), riding on a roller surface into the window through its upstream edge (-x or +x, with
// the surface's direction). Where the two rollers come closer than the layer is thick, the layer
// stops at the opposite roller (the nip meters it); the DI-drum's layer takes that clearance first
// and the imaging roller's gets what is left. At t = 0 the layer covers the surface up to the nip;
// then a new slab enters at the upstream edge each time the surface has advanced one slab length.
// Each slab's random draws come from its own counter-based stream (seed, member, surface, slab), so
// a member's supply is reproducible.
#include <cstdint>
#include <optional>
#include <vector>

#include "core/config.hpp"
#include "core/contact_laws.hpp"
#include "core/particle_store.hpp"
#include "core/rng.hpp"

namespace tonerdem {

/// Which roller carries the layer: the DI-drum (above the nip, the layer hangs below its surface)
/// or the imaging roller (below, the layer lies on its surface: toner its dredger profile brings
/// back into the nip).
enum class InflowSurface { drum, imaging_roller };

class LayerInflow {
 public:
  LayerInflow(const Config& c, InflowSurface surface, std::uint64_t member);
  /// Places the layer from the upstream edge of the window up to the nip (x = 0): downstream of it
  /// the drum at t = 0 would hold toner that never passed the nip.
  void fill_to_nip(ParticleStore& p);
  /// Places the layer over the whole window, slab by slab from the downstream edge back to the
  /// upstream one, in the order the inflow would have brought them in: the window then holds the
  /// layer the inflow keeps up (a steady state from the start, `print.fill_window`).
  void fill_window(ParticleStore& p);
  /// Places the layer over [x_lo, x_hi) without overlapping the spheres already there.
  void fill(ParticleStore& p, double x_lo, double x_hi);
  /// The number of slabs due by time t (the initial fill excluded).
  std::uint64_t slabs_due(double t) const;
  /// Adds the next slab at the upstream edge.
  void add_slab(ParticleStore& p);
  std::uint64_t slabs_added() const { return slabs_; }
  std::uint64_t particles_added() const { return particles_; }
  bool active() const { return thickness_ > 0.0; }

  /// The supply's progress (core/state_archive.hpp); the rest follows from the configuration.
  template <class Archive>
  void visit_state(Archive& a) {
    a("slabs", slabs_);
    a("streams", streams_);
    a("particles", particles_);
  }

 private:
  struct Disc {
    double x, y, r;
  };
  double surface_y(double x) const;  ///< y of the roller surface above/below x
  /// Room for the layer at x: its thickness, or less where the opposite roller (and its layer, for
  /// the imaging roller's) comes closer [m].
  double room(double x) const;
  /// Ballistic deposition: the centre y at which a body with sphere offsets (ox, oy) and radius r,
  /// dropped from `start` out towards the surface at x, first touches it or a sphere in `near`;
  /// empty when it would start overlapping (the layer is full there).
  std::optional<double> deposit(double x, const std::vector<double>& ox,
                                const std::vector<double>& oy, double r, double start,
                                const std::vector<Disc>& near) const;

  Config c_;
  std::uint64_t member_;
  double cy_, radius_, omega_, side_;     ///< centre y, radius, angular velocity, +1 up / -1 down
  double opposite_cy_, opposite_radius_;  ///< the other roller
  double reserved_;                       ///< clearance left to the other roller's layer [m]
  double speed_, thickness_, packing_;
  RngPurpose purpose_;
  double slab_ = 0.0, x_in_ = 0.0;
  std::uint64_t slabs_ = 0, streams_ = 0, particles_ = 0;
};

}  // namespace tonerdem
