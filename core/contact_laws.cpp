#include "core/contact_laws.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>

#include "core/errors.hpp"
#include "kernels/contact_calibration.hpp"

namespace tonerdem {

void ContactLaws::set(std::uint8_t a, std::uint8_t b, const ContactConfig& c, double m_reference,
                      double m_min, std::string name) {
  const kernels::NormalConstants nc =
      kernels::calibrate_normal(c.restitution, c.contact_time, m_reference);
  kernels::ContactLaw law;
  law.k = nc.k;
  law.gamma = nc.gamma;
  law.k_s = c.tangential_stiffness_ratio * nc.k;
  law.gamma_s = c.tangential_damping_ratio * nc.gamma;
  law.mu_s = c.mu_static;
  law.mu_d = c.mu_dynamic;
  law.adhesion = c.adhesion == AdhesionKind::surface ? kernels::AdhesionModel::surface
                 : c.adhesion == AdhesionKind::centre_distance
                     ? kernels::AdhesionModel::centre_distance
                     : kernels::AdhesionModel::none;
  law.hamaker = c.hamaker_constant;
  law.z0 = c.adhesion_z0;
  law.pull_off = c.pull_off_distance;
  set_law(a, b, law, m_min, std::move(name));
}

void ContactLaws::set_law(std::uint8_t a, std::uint8_t b, const kernels::ContactLaw& law,
                          double m_min, std::string name) {
  table_[a * material_count + b] = law;
  table_[b * material_count + a] = law;
  pairs_.push_back({a, b, m_min, std::move(name)});
}

double ContactLaws::pair_limit(const PairInfo& p, kernels::Integrator integrator) const {
  const kernels::ContactLaw& l = law(p.a, p.b);
  double limit = kernels::stability_limit(integrator, l.k, l.gamma, p.m_min);
  // Tangential mode of a sphere: effective mass m/(1 + m R^2/I) = 2/7 m. The Newmark scheme is
  // unstable for an undamped spring (gamma_s = 0) at any dt; there the Coulomb cap bounds it.
  if (integrator == kernels::Integrator::velocity_verlet || l.gamma_s > 0.0)
    limit = std::min(limit,
                     kernels::stability_limit(integrator, l.k_s, l.gamma_s, 2.0 / 7.0 * p.m_min));
  return limit;
}

double ContactLaws::max_reach() const {
  double reach = 0.0;
  for (const PairInfo& p : pairs_) reach = std::max(reach, law(p.a, p.b).reach());
  return reach;
}

double ContactLaws::stability_limit(kernels::Integrator integrator) const {
  double limit = std::numeric_limits<double>::infinity();
  for (const PairInfo& p : pairs_) limit = std::min(limit, pair_limit(p, integrator));
  return limit;
}

void ContactLaws::check_time_step(double dt, kernels::Integrator integrator) const {
  for (const PairInfo& p : pairs_) {
    const double limit = pair_limit(p, integrator);
    if (dt < limit) continue;
    const kernels::ContactLaw& l = law(p.a, p.b);
    char msg[512];
    std::snprintf(msg, sizeof msg,
                  "time step dt = %.6g s is not below the %s stability limit %.6g s of the %s "
                  "contact (k = %.6g N/m, gamma = %.6g kg/s, smallest reduced mass %.6g kg)",
                  dt, integrator_name(integrator), limit, p.name.c_str(), l.k, l.gamma, p.m_min);
    throw InputError(msg);
  }
}

kernels::Integrator to_kernel(IntegratorKind k) {
  return k == IntegratorKind::newmark_explicit ? kernels::Integrator::newmark_explicit
                                               : kernels::Integrator::velocity_verlet;
}

const char* integrator_name(kernels::Integrator k) {
  return k == kernels::Integrator::newmark_explicit ? "Newmark explicit" : "velocity Verlet";
}

}  // namespace tonerdem
