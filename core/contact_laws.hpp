#pragma once
// The contact laws of every material pair, calibrated from e_n and t_n, and the time-step check
// against the integrators' stability limits for the stiffest contact.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/config.hpp"
#include "kernels/contact_forces.hpp"
#include "kernels/stability.hpp"

namespace tonerdem {

/// Material indices shared by particles and boundaries.
enum Material : std::uint8_t { toner = 0, imaging_roller = 1, drum = 2, wall = 3 };
inline constexpr int material_count = 4;

class ContactLaws {
 public:
  /// Calibrates the pair (a, b) so that a head-on collision of reduced mass m_reference has the
  /// configured e_n and t_n. m_min is the smallest reduced mass the pair can meet (stability
  /// check).
  void set(std::uint8_t a, std::uint8_t b, const ContactConfig& c, double m_reference, double m_min,
           std::string name);

  /// Sets the constants of pair (a, b) directly (peer benchmarks that prescribe k and gamma).
  void set_law(std::uint8_t a, std::uint8_t b, const kernels::ContactLaw& law, double m_min,
               std::string name);

  kernels::ContactLawTable view() const { return {table_.data(), material_count}; }
  const kernels::ContactLaw& law(std::uint8_t a, std::uint8_t b) const {
    return table_[a * material_count + b];
  }

  /// Largest gap at which any pair still interacts (adhesion pull-off distance; 0 without).
  double max_reach() const;

  /// Largest stable dt over the pairs set, for normal and tangential (sphere: m_t = 2/7 m) modes.
  double stability_limit(kernels::Integrator integrator) const;
  /// Throws InputError naming the limit and the limiting pair when dt is not below it.
  void check_time_step(double dt, kernels::Integrator integrator) const;

 private:
  struct PairInfo {
    std::uint8_t a, b;
    double m_min;
    std::string name;
  };
  double pair_limit(const PairInfo& p, kernels::Integrator integrator) const;
  std::array<kernels::ContactLaw, material_count * material_count> table_{};
  std::vector<PairInfo> pairs_;
};

kernels::Integrator to_kernel(IntegratorKind k);
const char* integrator_name(kernels::Integrator k);

}  // namespace tonerdem
