#include "core/contact_store.hpp"

#include <algorithm>
#include <numeric>

namespace tonerdem {

void ContactStore::adopt_pairs(std::vector<kernels::SpherePair>&& fresh, std::size_t n_spheres) {
  std::vector<double> eta(fresh.size(), 0.0);
  std::size_t j = 0;
  for (std::size_t i = 0; i < fresh.size(); ++i) {
    while (j < pairs_.size() && pairs_[j].key < fresh[i].key) ++j;
    if (j < pairs_.size() && pairs_[j].key == fresh[i].key) eta[i] = eta_[j];
  }
  pairs_ = std::move(fresh);
  eta_ = std::move(eta);
  const std::size_t n = pairs_.size();
  result_.assign(n, {});
  touching_.assign(n, 0);
  kernels::build_incidence(pairs_, n_spheres, offsets_, entries_);
}

void ContactStore::resize_spheres(std::size_t n_spheres) {
  const std::size_t n = n_spheres * static_cast<std::size_t>(n_boundaries_);
  boundary_eta_.resize(n, 0.0);
  boundary_touching_.resize(n, 0);
  boundary_overlap_.resize(n_spheres, 0.0);
}

void ContactStore::append_spheres(std::size_t n_spheres) {
  const std::size_t n_old = boundary_overlap_.size();
  std::vector<double> eta(n_spheres * n_boundaries_, 0.0);
  std::vector<std::uint8_t> touching(n_spheres * n_boundaries_, 0);
  for (int w = 0; w < n_boundaries_; ++w)
    for (std::size_t i = 0; i < n_old; ++i) {
      eta[w * n_spheres + i] = boundary_eta_[w * n_old + i];
      touching[w * n_spheres + i] = boundary_touching_[w * n_old + i];
    }
  boundary_eta_.swap(eta);
  boundary_touching_.swap(touching);
  boundary_overlap_.resize(n_spheres, 0.0);
}

void ContactStore::remap_spheres(const std::vector<std::uint32_t>& old_of_new) {
  const std::size_t n_old = boundary_overlap_.size(), n_new = old_of_new.size();
  std::vector<double> eta(n_new * n_boundaries_);
  std::vector<std::uint8_t> touching(n_new * n_boundaries_);
  for (int w = 0; w < n_boundaries_; ++w)
    for (std::size_t i = 0; i < n_new; ++i) {
      eta[w * n_new + i] = boundary_eta_[w * n_old + old_of_new[i]];
      touching[w * n_new + i] = boundary_touching_[w * n_old + old_of_new[i]];
    }
  boundary_eta_.swap(eta);
  boundary_touching_.swap(touching);
  boundary_overlap_.assign(n_new, 0.0);
}

kernels::PairState ContactStore::pair_state() {
  // Scratch of the step, sized here whatever built or restored the list.
  within_.resize(pairs_.size());
  within_count_.resize(kernels::pair_block_count(pairs_.size()));
  kernels::PairState st{pairs_.size(), pairs_.data(), eta_.data(), touching_.data(),
                        result_.data()};
  st.within = within_.data();
  st.within_count = within_count_.data();
  return st;
}

kernels::BoundaryState ContactStore::boundary_state() {
  return {boundary_eta_.data(), boundary_touching_.data(), boundary_overlap_.data()};
}

std::size_t ContactStore::touching_pairs() const {
  return static_cast<std::size_t>(std::count(touching_.begin(), touching_.end(), 1));
}

std::size_t ContactStore::touching_boundaries() const {
  return static_cast<std::size_t>(
      std::count(boundary_touching_.begin(), boundary_touching_.end(), 1));
}

kernels::ContactEnergy ContactStore::contact_energy(
    const kernels::SphereView& s, const kernels::PeriodicBox& box,
    const kernels::ContactLawTable& laws, const std::vector<kernels::PlaneWall>& walls,
    const std::vector<kernels::Roller>& rollers) const {
  kernels::ContactEnergy e = kernels::pair_contact_energy(
      s, box, laws, pairs_.size(), pairs_.data(), eta_.data(), touching_.data());
  // Boundary overlaps are kept per sphere (the largest); it stands for each touching boundary.
  const std::size_t n = boundary_overlap_.size();
  for (std::size_t w = 0; w < static_cast<std::size_t>(n_boundaries_); ++w) {
    const std::uint8_t mw =
        w < walls.size() ? walls[w].material : rollers[w - walls.size()].material;
    for (std::size_t i = 0; i < n; ++i) {
      if (!boundary_touching_[w * n + i]) continue;
      const kernels::ContactLaw& law = laws(s.material[i], mw);
      const double xi = boundary_overlap_[i], eta = boundary_eta_[w * n + i];
      e.elastic += 0.5 * law.k * xi * xi + 0.5 * law.k_s * eta * eta;
      e.max_overlap = std::max(e.max_overlap, xi);
    }
  }
  return e;
}

}  // namespace tonerdem
