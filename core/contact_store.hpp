#pragma once
// Contact history and per-contact results. Pair history is keyed by stable sphere IDs (the pair
// list is sorted by key) and carried over neighbour rebuilds by a merge-join; boundary history is
// one column of spheres per boundary and moves with the spheres when storage is reordered.
#include <cstdint>
#include <vector>

#include "kernels/contact_forces.hpp"

namespace tonerdem {

class ContactStore {
 public:
  explicit ContactStore(int n_boundaries = 0) : n_boundaries_(n_boundaries) {}

  /// Replaces the pair list with `fresh` (sorted by key), keeping the springs of listed pairs.
  void adopt_pairs(std::vector<kernels::SpherePair>&& fresh, std::size_t n_spheres);
  /// Carries boundary history to a new sphere order: new sphere i was old sphere old_of_new[i].
  void remap_spheres(const std::vector<std::uint32_t>& old_of_new);
  void resize_spheres(std::size_t n_spheres);
  /// Grows the boundary history to n_spheres, the new spheres (appended) without history.
  void append_spheres(std::size_t n_spheres);

  kernels::PairState pair_state();
  kernels::BoundaryState boundary_state();
  const std::uint32_t* incidence_offsets() const { return offsets_.data(); }
  const std::uint32_t* incidence_entries() const { return entries_.data(); }

  std::size_t pair_count() const { return pairs_.size(); }
  std::size_t touching_pairs() const;
  std::size_t touching_boundaries() const;
  /// Spring energy and largest overlap of all touching contacts (pairs and boundaries).
  kernels::ContactEnergy contact_energy(const kernels::SphereView& s,
                                        const kernels::PeriodicBox& box,
                                        const kernels::ContactLawTable& laws,
                                        const std::vector<kernels::PlaneWall>& walls,
                                        const std::vector<kernels::Roller>& rollers) const;
  const std::vector<kernels::SpherePair>& pairs() const { return pairs_; }
  const std::vector<double>& pair_eta() const { return eta_; }
  const std::vector<std::uint8_t>& pair_touching() const { return touching_; }
  /// Largest boundary overlap of each sphere, from the last evaluation [m].
  const std::vector<double>& boundary_overlap() const { return boundary_overlap_; }
  /// Touching flags of boundary w (walls first, then rollers), one per sphere.
  const std::uint8_t* boundary_touching(int w) const {
    return boundary_touching_.data() + static_cast<std::size_t>(w) * boundary_overlap_.size();
  }

  /// The pair list with its history and last results, and the boundary history
  /// (core/state_archive.hpp).
  template <class Archive>
  void visit_state(Archive& a) {
    using kernels::PairResult, kernels::SpherePair;
    a.fields("pairs", pairs_, &SpherePair::a, &SpherePair::b, &SpherePair::key);
    a("pair_eta", eta_);
    a.fields("pair_result", result_, &PairResult::fx, &PairResult::fy, &PairResult::torque_a,
             &PairResult::torque_b);
    a("pair_touching", touching_);
    a("incidence_offsets", offsets_);
    a("incidence_entries", entries_);
    a("boundary_eta", boundary_eta_);
    a("boundary_overlap", boundary_overlap_);
    a("boundary_touching", boundary_touching_);
  }

 private:
  int n_boundaries_;
  std::vector<kernels::SpherePair> pairs_;
  std::vector<double> eta_;
  std::vector<kernels::PairResult> result_;
  std::vector<std::uint8_t> touching_;
  std::vector<std::uint32_t> within_, within_count_;  ///< the pair loop's touching pairs per block
  std::vector<std::uint32_t> offsets_, entries_;
  std::vector<double> boundary_eta_, boundary_overlap_;
  std::vector<std::uint8_t> boundary_touching_;
};

}  // namespace tonerdem
